#pragma once
/// \file Assembly of the global (unconstrained, 6 DOF per node) stiffness, mass and
/// viscous damping matrices from a Model.
#include "common/types.h"
#include "fem/model.h"

namespace tmdfe::fem {

struct GlobalMatrices {
  SparseMatrix K;  ///< stiffness (N/m, ...), symmetric, full storage
  SparseMatrix M;  ///< mass, symmetric
  SparseMatrix C;  ///< viscous: spring dashpots + element Rayleigh terms, symmetric
  SparseMatrix Kh; ///< hysteretic: Σ ηₑ Kₑ (beams by material, springs by mount), symmetric
  SparseMatrix G;  ///< gyroscopic per unit spin speed (rad/s), skew-symmetric
};

/// Assembles K, M, C, K_h and G, all on the same sparsity pattern (the union of the
/// element patterns), so that K − σM and D(ω) share one symbolic factorisation.
GlobalMatrices assemble(const Model& model);

}  // namespace tmdfe::fem
