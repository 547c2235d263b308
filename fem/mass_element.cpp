/// \file Rigid point mass with an offset centre of gravity, as a 6×6 nodal mass matrix.
#include "fem/mass_element.h"

namespace tmdfe::fem {

Mat3 skew(const Vec3& a) {
  Mat3 S;
  S << 0.0, -a.z(), a.y(),  //
      a.z(), 0.0, -a.x(),   //
      -a.y(), a.x(), 0.0;
  return S;
}

/// Kinetic energy of a rigid body whose node translates u and rotates θ (small rotations):
/// the centre of gravity moves with \f$v = \dot u + \dot\theta \times r = \dot u - S\dot\theta\f$
/// (S = skew(r), r = offset), so
/// \f$2T = m v^T v + \dot\theta^T J_{cg} \dot\theta
///      = \dot u^T m \dot u - 2\dot u^T m S \dot\theta + \dot\theta^T (J_{cg} - m S S)\dot\theta\f$
/// using \f$S^T = -S\f$. The lower-right block is the parallel-axis inertia about the node,
/// \f$J_{cg} + m(|r|^2 I - r r^T)\f$.
Mat6 mass_matrix(double m, const Mat3& inertia_cg, const Vec3& offset) {
  const Mat3 S = skew(offset);
  Mat6 M;
  M.block<3, 3>(0, 0) = m * Mat3::Identity();
  M.block<3, 3>(0, 3) = -m * S;
  M.block<3, 3>(3, 0) = m * S;
  M.block<3, 3>(3, 3) = inertia_cg - m * S * S;
  return M;
}

}  // namespace tmdfe::fem
