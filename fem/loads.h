#pragma once
/// \file Global (unconstrained, 6 DOF per node) load vectors: gravity, shell pressure and
/// point loads. Take them to the reduced space with Constraints::reduce_rhs.
#include <vector>

#include "common/types.h"
#include "fem/model.h"

namespace tmdfe::fem {

/// Body-force load of a uniform acceleration field: f = M r with r the rigid translation
/// u = `acceleration` at every node (m/s²; pass gravity itself, e.g. (0, 0, −9.81), to get
/// the weight). Consistent with M, so eccentric masses also give their moments. N, N·m.
Vector gravity_load(const SparseMatrix& M, const Vec3& acceleration);

/// Consistent load of a uniform pressure on each shell: `pressure[i]` (Pa) on
/// model.shells[i], acting along the element normal n (positive along +n; n follows the
/// counter-clockwise node order, see shell_frame). Size: model.shells.size().
Vector pressure_load(const Model& model, const std::vector<double>& pressure);

/// f(node) += load (Fx, Fy, Fz in N; Mx, My, Mz in N·m; global axes).
void add_point_load(Vector& f, Index node, const Vec6& load);

}  // namespace tmdfe::fem
