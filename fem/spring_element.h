#pragma once
/// \file Spring/dashpot ("bushing"): 3 translational + 3 rotational stiffnesses (or viscous
/// dampings) acting in a local frame at a point P, joined to its node(s) by rigid arms.
///
/// The spring sits at `location` P. Node displacements are carried to P rigidly
/// (u_P = u_i + θ_i × (P − x_i)), so a rigid-body motion of the two nodes produces no force
/// even when the nodes are apart. Relative motion at P, in the local frame R (rows = local
/// axes in global coordinates), is resisted by diag(k). The same functions build the damping
/// matrix from c (the matrices are linear in the six values).
#include "common/types.h"

namespace tmdfe::fem {

/// 12×12 matrix (node 1 DOFs, then node 2) of a bushing between two nodes.
/// \param k six values: kx ky kz (N/m), krx kry krz (N·m/rad), in frame R.
void spring_matrix(const Vec3& x1, const Vec3& x2, const Vec3& location, const Mat3& R,
                   const Vec6& k, Mat12& K);

/// 6×6 matrix of a bushing from a node to ground at `location`.
void ground_spring_matrix(const Vec3& x1, const Vec3& location, const Mat3& R, const Vec6& k,
                          Mat6& K);

/// The 6×6 map from a node's DOFs to the rigid-arm motion of point P:
/// [u_P; θ_P] = A [u; θ],  A = [I, −skew(P − x); 0, I].
Mat6 rigid_arm(const Vec3& x_node, const Vec3& point);

}  // namespace tmdfe::fem
