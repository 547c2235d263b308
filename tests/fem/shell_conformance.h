#pragma once
/// \file The conformance suite the quadratic flat shells pass (shell_mitc6_test.cpp,
/// shell_mitc9_test.cpp), written once over an element-traits struct (DUNE testFE style):
/// symmetry, exactly six zero-energy modes spanned by the rigid motions, rotation invariance,
/// mass sums, linearity in E and ρ, offset as rigid links. Tolerances are the tests' own.
/// Patch and locking tools: shell_patch_tools.h.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "fem/mass_element.h"
#include "fem/shell_element.h"

namespace tmdfe::fem::shell_test {

inline const Material kSteel{210e9, 0.3, 7850.0};
inline constexpr double kT = 0.05;

/// An element as the suite sees it: N nodes (the first `Corners` span the frame), 6N × 6N
/// matrices and its stiffness, mass, pressure and resultant functions.
template <int N, int Corners, auto Stiffness, auto Mass, auto Pressure, auto Resultants>
struct ElementTraits {
  static constexpr int kNodes = N, kCorners = Corners;
  using X = std::array<Vec3, N>;
  using Mat = Eigen::Matrix<double, 6 * N, 6 * N>;
  using Vec = Eigen::Matrix<double, 6 * N, 1>;
  static constexpr auto stiffness = Stiffness;
  static constexpr auto mass = Mass;
  static constexpr auto pressure = Pressure;
  static constexpr auto resultants = Resultants;
};

/// MITC6: the 6-node triangle (corners, mid-sides 12 23 31).
using Mitc6Element = ElementTraits<6, 3, &shell_tri6_stiffness, &shell_tri6_mass,
                                   &shell_tri6_pressure, &shell_tri6_resultants>;
/// MITC9: the 9-node quadrilateral (corners, mid-sides 12 23 34 41, centre).
using Mitc9Element = ElementTraits<9, 4, &shell_quad9_stiffness, &shell_quad9_mass,
                                   &shell_quad9_pressure, &shell_quad9_resultants>;

/// One element of the conformance suite: its name (the test suffix), nodes and offset.
template <class E>
struct ElementCase {
  std::string name;
  typename E::X x;
  double offset = 0.0;
};

template <class E>
Matrix stiffness(const typename E::X& x, double offset, const Material& mat = kSteel,
                 double t = kT, const ShellOptions& o = {}) {
  typename E::Mat K;
  E::stiffness(x, t, mat, offset, K, o);
  return K;
}

template <class E>
Matrix mass(const typename E::X& x, double offset, const Material& mat = kSteel) {
  typename E::Mat M;
  E::mass(x, kT, mat, offset, M);
  return M;
}

template <class E>
Matrix rigid_modes(const typename E::X& x) {
  Matrix R = Matrix::Zero(6 * E::kNodes, 6);
  for (int i = 0; i < E::kNodes; ++i) {
    for (int k = 0; k < 3; ++k) {
      R(6 * i + k, k) = 1.0;
      R.block<3, 1>(6 * i, 3 + k) = Vec3::Unit(k).cross(x[i]);
      R(6 * i + 3 + k, 3 + k) = 1.0;
    }
  }
  return R;
}

/// Flat area from the pressure resultant (the element's own rule on its own interpolation:
/// 7 points for MITC6, 3×3 Gauss of |J| for MITC9, exact for these).
template <class E>
double area(const typename E::X& x) {
  typename E::Vec f;
  E::pressure(x, 1.0, 0.0, f);
  const Vec3 n = shell_frame(x.data(), E::kCorners).row(2).transpose();
  Vec3 force = Vec3::Zero();
  for (int i = 0; i < E::kNodes; ++i) force += f.template segment<3>(6 * i);
  return force.dot(n);
}

template <class E>
void expect_symmetric(const ElementCase<E>& c) {
  const Matrix K = stiffness<E>(c.x, c.offset), M = mass<E>(c.x, c.offset);
  EXPECT_LT((K - K.transpose()).norm(), 1e-13 * K.norm());
  EXPECT_LT((M - M.transpose()).norm(), 1e-13 * M.norm());
}

template <class E>
void expect_six_rigid_zero_modes(const ElementCase<E>& c) {
  const Matrix K = stiffness<E>(c.x, c.offset);
  const Vector ev = Eigen::SelfAdjointEigenSolver<Matrix>(K).eigenvalues();
  const double scale = ev.cwiseAbs().maxCoeff();
  for (int i = 0; i < 6; ++i) EXPECT_LT(std::abs(ev(i)), 1e-11 * scale) << c.name << " λ" << i;
  // The 7th is genuine bending of a t/h = 0.05 element; a spurious mode sits at round-off.
  EXPECT_GT(ev(6), 1e-7 * scale) << c.name;
  const Matrix R = rigid_modes<E>(c.x);
  EXPECT_LT((K * R).norm(), 1e-11 * scale * R.norm()) << c.name;
}

template <class E>
void expect_semi_definite_stiffness_definite_mass(const ElementCase<E>& c) {
  const Vector ek =
      Eigen::SelfAdjointEigenSolver<Matrix>(stiffness<E>(c.x, c.offset)).eigenvalues();
  const Vector em = Eigen::SelfAdjointEigenSolver<Matrix>(mass<E>(c.x, c.offset)).eigenvalues();
  EXPECT_GT(ek.minCoeff(), -1e-11 * ek.maxCoeff());
  EXPECT_GT(em.minCoeff(), 0.0);
}

template <class E>
void expect_rotation_invariant(const ElementCase<E>& c) {
  constexpr int n = 6 * E::kNodes;
  const Mat3 Q = Eigen::AngleAxisd(1.1, Vec3(0.3, -2, 1).normalized()).toRotationMatrix();
  const Vec3 shift(0.4, -1.3, 2.2);
  typename E::X y;
  for (int i = 0; i < E::kNodes; ++i) y[i] = Q * c.x[i] + shift;
  Matrix B = Matrix::Zero(n, n);
  for (int i = 0; i < n / 3; ++i) B.block<3, 3>(3 * i, 3 * i) = Q;
  const Matrix K = stiffness<E>(c.x, c.offset), M = mass<E>(c.x, c.offset);
  EXPECT_LT((stiffness<E>(y, c.offset) - B * K * B.transpose()).norm(), 1e-12 * K.norm());
  EXPECT_LT((mass<E>(y, c.offset) - B * M * B.transpose()).norm(), 1e-12 * M.norm());
}

template <class E>
void expect_mass_sums_and_linearity_in_rho_and_e(const ElementCase<E>& c) {
  const Matrix M = mass<E>(c.x, c.offset), R = rigid_modes<E>(c.x);
  const double m = kSteel.rho * kT * area<E>(c.x);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(R.col(k).dot(M * R.col(k)), m, 1e-12 * m);
  Material heavy = kSteel, stiff = kSteel;
  heavy.rho *= 2.5;
  stiff.E *= 3.0;
  EXPECT_LT((mass<E>(c.x, c.offset, heavy) - 2.5 * M).norm(), 1e-13 * M.norm());
  const Matrix K = stiffness<E>(c.x, c.offset);
  EXPECT_LT((stiffness<E>(c.x, c.offset, stiff) - 3.0 * K).norm(), 1e-13 * K.norm());
}

/// The rigid-link offset e equals the plain element on the shifted plane (two routes).
template <class E>
void expect_offset_is_rigid_link(const typename E::X& x, double e) {
  constexpr int n = 6 * E::kNodes;
  const Vec3 normal = shell_frame(x.data(), E::kCorners).row(2).transpose();
  typename E::X y;
  for (int i = 0; i < E::kNodes; ++i) y[i] = x[i] + e * normal;
  Matrix T = Matrix::Identity(n, n);
  for (int i = 0; i < E::kNodes; ++i) T.block<3, 3>(6 * i, 6 * i + 3) = -skew(e * normal);
  const Matrix K = stiffness<E>(x, e), M = mass<E>(x, e);
  EXPECT_LT((K - T.transpose() * stiffness<E>(y, 0.0) * T).norm(), 1e-12 * K.norm());
  EXPECT_LT((M - T.transpose() * mass<E>(y, 0.0) * T).norm(), 1e-12 * M.norm());
}

}  // namespace tmdfe::fem::shell_test
