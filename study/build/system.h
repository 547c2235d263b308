#pragma once
/// \file The assembled, constrained system of a case, shared by all of its analyses.
#include <functional>
#include <string>

#include "fem/assembly.h"
#include "fem/constraints.h"
#include "study/build/build_model.h"
#include "study/case/case.h"

namespace tmdfe::study {

/// Mass properties of the whole model (including mass sitting on supported DOFs).
struct MassProperties {
  double mass = 0.0;
  Vec3 centre = Vec3::Zero();
  Mat6 rigid_mass = Mat6::Zero();  ///< Rᵀ M R for rigid motions about `centre`
  Vec6 free_mass = Vec6::Zero();   ///< diag of the same on the unsupported DOFs only
};

/// The assembled, reduced system, shared by all analyses of one run.
struct System {
  fem::GlobalMatrices full;
  fem::Constraints constraints;
  /// Reduced matrices; C includes the global Rayleigh term α M + β K of the case.
  SparseMatrix K, M, C, Kh, G;
  MassProperties mass;
  double seconds = 0.0;  ///< assembly, reduction and the mechanism check
};

/// Mass properties from the full matrices and the reduced mass matrix M_r.
MassProperties mass_properties(const fem::Model& model, const fem::GlobalMatrices& g,
                               const fem::Constraints& con, const SparseMatrix& M_r);

/// Assembles and reduces the model; throws InputError if the model has a mechanism and some
/// analysis does not allow rigid-body modes (names the node and DOF, at its case position).
System build_system(const Case& c, const BuiltModel& m);

/// The reduced matrices (global Rayleigh damping of the case in C) and mass properties of
/// `model` under `constraints`: the part of build_system without its checks. Also used to
/// rebuild the system at other parameter values (study/parameters.h).
System reduced_system(const Case& c, const fem::Model& model, fem::Constraints constraints);

/// Throws the InputError of a mechanism found at reduced DOF `reduced_dof`, naming the node at
/// its case-file position (`detail` says how it was found).
[[noreturn]] void throw_mechanism(const BuiltModel& m, const System& s, Index reduced_dof,
                                  const std::string& detail);

/// Progress messages go to `log` (may be empty).
using Log = std::function<void(const std::string&)>;

}  // namespace tmdfe::study
