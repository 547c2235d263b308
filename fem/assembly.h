#pragma once
/// \file Assembly of the global (unconstrained, 6 DOF per node) stiffness, mass and
/// viscous damping matrices from a Model.
#include "common/types.h"
#include "fem/model.h"

namespace tmdfe::fem {

struct GlobalMatrices {
  SparseMatrix K;  ///< stiffness (N/m, ...), symmetric, full storage
  SparseMatrix M;  ///< mass, symmetric
  SparseMatrix C;  ///< viscous damping of the springs/dashpots, symmetric
};

/// Assembles K, M and C, all on the same sparsity pattern (the union of the element
/// patterns), so that K − σM and K + iωC − ω²M share one symbolic factorisation.
GlobalMatrices assemble(const Model& model);

}  // namespace tmdfe::fem
