#pragma once
/// \file The assembled, constrained system of a model: the global matrices, the constraints
/// and the reduced K, M, C, K_h, G that every analysis solves with, plus mass properties.
#include "common/types.h"
#include "fem/assembly.h"
#include "fem/constraints.h"
#include "fem/model.h"

namespace tmdfe::fem {

/// Mass properties of the whole model (including mass sitting on supported DOFs).
struct MassProperties {
  double mass = 0.0;
  Vec3 centre = Vec3::Zero();
  Mat6 rigid_mass = Mat6::Zero();  ///< Rᵀ M R for rigid motions about `centre`
  Vec6 free_mass = Vec6::Zero();   ///< diag of the same on the unsupported DOFs only
};

/// The assembled, reduced system of one model.
struct System {
  GlobalMatrices full;
  Constraints constraints;
  /// Reduced matrices Tᵀ A T; C includes the global Rayleigh term α M + β K.
  SparseMatrix K, M, C, Kh, G;
  MassProperties mass;
  double seconds = 0.0;  ///< wall time of whoever built it (assembly, reduction, checks)
  /// The global Rayleigh coefficients in C (α 1/s, β s), for couplings to supported DOFs.
  double rayleigh_alpha = 0.0, rayleigh_beta = 0.0;
};

/// Mass properties from the full matrices and the reduced mass matrix M_r.
MassProperties mass_properties(const Model& model, const GlobalMatrices& g, const Constraints& con,
                               const SparseMatrix& M_r);

/// Assembles `model` and reduces it under `constraints`, with global Rayleigh damping
/// C += α M + β K on the reduced matrices (α in 1/s, β in s; both 0: none).
System reduced_system(const Model& model, Constraints constraints, double rayleigh_alpha,
                      double rayleigh_beta);

}  // namespace tmdfe::fem
