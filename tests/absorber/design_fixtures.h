#pragma once
// Small design models built in code for the absorber design tests and bench/absorber_bench.
#include <cmath>
#include <numbers>
#include <vector>

#include "absorber/lumped_absorber.h"

namespace tmdfe::absorber::test {

inline SparseMatrix sparse(Index n, const std::vector<Triplet>& t) {
  SparseMatrix a(n, n);
  a.setFromTriplets(t.begin(), t.end());
  return a;
}

/// SDOF primary M, K (optional dashpot C) to ground.
inline solver::DynamicSystem sdof(double M, double K, double C = 0.0) {
  solver::DynamicSystem s;
  s.K = sparse(1, {{0, 0, K}});
  s.M = sparse(1, {{0, 0, M}});
  if (C > 0) s.C = sparse(1, {{0, 0, C}});
  return s;
}

inline Vector unit(Index n, Index i) {
  Vector e = Vector::Zero(n);
  e[i] = 1.0;
  return e;
}

/// Primary + one 1-DOF absorber with k, c as design variables (bounds [lo, hi]·start).
inline LumpedAbsorberDesign sdof_with_tmd(double M, double K, double m, double k, double c,
                                          double lo = 0.2, double hi = 5.0, double C = 0.0) {
  LumpedAbsorber a = single_absorber("tmd", "x", unit(1, 0), m, k, c);
  a.directions[0].k_choice = {true, lo * k, hi * k, k};
  a.directions[0].c_choice = {true, lo * c, hi * c, c};
  return LumpedAbsorberDesign(sdof(M, K, C), {a});
}

/// u_p = u + θ × r = u − [r]× θ: the 3 × 6 map from rigid-body DOFs (u, θ) to a point r.
inline Eigen::Matrix<double, 3, 6> point_map(const Vec3& r) {
  Eigen::Matrix<double, 3, 6> t = Eigen::Matrix<double, 3, 6>::Zero();
  t.leftCols(3).setIdentity();
  t(0, 4) = r.z();
  t(0, 5) = -r.y();
  t(1, 3) = -r.z();
  t(1, 5) = r.x();
  t(2, 3) = r.y();
  t(2, 4) = -r.x();
  return t;
}

/// The study's pump (cases/pump_on_mounts.yaml): 65 kg rigid body, inertia (2.32, 2.32, 0.73)
/// kg·m² at the CG, four mounts at (±0.15, ±0.15, 0) to ground, per mount k = (1e5, 2.375e5,
/// 2.375e5) N/m and c = (89, 181.25, 169.25) N·s/m. 6 DOFs (x, y, z, rx, ry, rz) at the CG.
inline solver::DynamicSystem pump_on_mounts() {
  Mat6 K = Mat6::Zero(), C = Mat6::Zero(), M = Mat6::Zero();
  const Vec3 k(1.0e5, 2.375e5, 2.375e5), c(89, 181.25, 169.25);
  for (double sx : {-1.0, 1.0}) {
    for (double sy : {-1.0, 1.0}) {
      const auto t = point_map(Vec3(0.15 * sx, 0.15 * sy, 0.0));
      K += t.transpose() * k.asDiagonal() * t;
      C += t.transpose() * c.asDiagonal() * t;
    }
  }
  M.diagonal() << 65, 65, 65, 2.32, 2.32, 0.73;
  solver::DynamicSystem s;
  s.K = K.sparseView();
  s.C = C.sparseView();
  s.M = M.sparseView();
  return s;
}

inline double two_pi() { return 2 * std::numbers::pi; }

}  // namespace tmdfe::absorber::test
