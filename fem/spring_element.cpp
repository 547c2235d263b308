/// \file Bushing (spring or dashpot) at a point, joined to its node(s) by rigid arms.
#include "fem/spring_element.h"

#include "fem/mass_element.h"

namespace tmdfe::fem {

namespace {

/// B = diag(R, R): global [u; θ] at P to the bushing's local frame.
Mat6 frame_block(const Mat3& R) {
  Mat6 B = Mat6::Zero();
  B.block<3, 3>(0, 0) = R;
  B.block<3, 3>(3, 3) = R;
  return B;
}

}  // namespace

/// Small-rotation rigid arm from node x to point P: \f$u_P = u + \theta \times (P - x)
/// = u - \mathrm{skew}(P - x)\,\theta\f$, \f$\theta_P = \theta\f$.
Mat6 rigid_arm(const Vec3& x_node, const Vec3& point) {
  Mat6 A = Mat6::Identity();
  A.block<3, 3>(0, 3) = -skew(point - x_node);
  return A;
}

/// Relative motion at P in the local frame: \f$d = B(A_2 q_2 - A_1 q_1) = D q\f$ with
/// \f$D = B[-A_1,\ A_2]\f$; strain energy \f$\tfrac12 d^T \mathrm{diag}(k) d\f$ gives
/// \f$K = D^T \mathrm{diag}(k) D\f$. Linear in k: \f$\partial K/\partial k_i\f$ is this
/// function with k = e_i.
void spring_matrix(const Vec3& x1, const Vec3& x2, const Vec3& location, const Mat3& R,
                   const Vec6& k, Mat12& K) {
  const Mat6 B = frame_block(R);
  Eigen::Matrix<double, 6, 12> D;
  D.leftCols<6>() = -B * rigid_arm(x1, location);
  D.rightCols<6>() = B * rigid_arm(x2, location);
  K = D.transpose() * k.asDiagonal() * D;
}

/// \f$K = (BA)^T \mathrm{diag}(k) (BA)\f$, A = rigid_arm(x1, P), B = diag(R, R).
void ground_spring_matrix(const Vec3& x1, const Vec3& location, const Mat3& R, const Vec6& k,
                          Mat6& K) {
  const Mat6 D = frame_block(R) * rigid_arm(x1, location);
  K = D.transpose() * k.asDiagonal() * D;
}

}  // namespace tmdfe::fem
