#pragma once
/// \file Lumped rigid mass attached to one node (6×6), possibly offset from it.
#include "common/types.h"

namespace tmdfe::fem {

/// 6×6 mass matrix at a node of a rigid mass m (kg) with inertia tensor `inertia_cg`
/// (kg·m², about its own centre of gravity, global axes) whose centre of gravity lies at
/// `offset` = x_cg − x_node (m). With S = skew(offset) (S v = offset × v):
///   M = [ m I      −m S          ]
///       [ m S   J_cg − m S S     ]   (parallel-axis theorem)
/// Linear in (m, inertia) jointly. Symmetric positive semi-definite.
Mat6 mass_matrix(double m, const Mat3& inertia_cg, const Vec3& offset);

/// Skew-symmetric cross-product matrix: skew(a) * b = a × b.
Mat3 skew(const Vec3& a);

}  // namespace tmdfe::fem
