#pragma once
/// \file Runs the analyses of a case on its built model. No file output here
/// (study::write_results does that), so a failed run leaves nothing behind.
#include <functional>
#include <string>
#include <vector>

#include "fem/assembly.h"
#include "fem/constraints.h"
#include "solver/modal_solver.h"
#include "study/build_model.h"
#include "study/case.h"

namespace tmdfe::study {

/// Mass properties of the whole model (including mass sitting on supported DOFs).
struct MassProperties {
  double mass = 0.0;
  Vec3 centre = Vec3::Zero();
  Mat6 rigid_mass = Mat6::Zero();  ///< Rᵀ M R for rigid motions about `centre`
  Vec6 free_mass = Vec6::Zero();   ///< diag of the same on the unsupported DOFs only
};

struct ModalRun {
  std::string name;
  solver::ModalResult result;
  Matrix modes_full;         ///< n_full × n_modes, expanded through the constraints
  Matrix participation;      ///< n_modes × 6 (x y z rx ry rz about the centre of mass)
  Matrix effective_mass;     ///< participation², n_modes × 6 (kg, kg·m²)
  double seconds = 0.0;
};

/// The assembled, reduced system, shared by all analyses of one run.
struct System {
  fem::GlobalMatrices full;
  fem::Constraints constraints;
  SparseMatrix K, M, C;  ///< reduced
  MassProperties mass;
  double seconds = 0.0;  ///< assembly, reduction and the mechanism check
};

/// Assembles and reduces the model; throws InputError if the model has a mechanism and some
/// analysis does not allow rigid-body modes (names the node and DOF, at its case position).
System build_system(const Case& c, const BuiltModel& m);

/// Progress messages go to `log` (may be empty).
using Log = std::function<void(const std::string&)>;

struct RunResults {
  std::vector<ModalRun> modal;
};

/// Runs every analysis. Throws NumericalError (eigen not converged, missed modes) or
/// InputError (mechanism detected while solving).
RunResults run_analyses(const Case& c, const BuiltModel& m, const System& s, const Log& log);

}  // namespace tmdfe::study
