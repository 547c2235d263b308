// Point mass with offset CG: kinetic energy, parallel axes, definiteness, sign convention.
#include "fem/mass_element.h"

#include <gtest/gtest.h>

#include <random>

namespace tmdfe::fem {
namespace {

Vec3 random_vec(std::mt19937& gen) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  return Vec3(u(gen), u(gen), u(gen));
}

Mat3 random_inertia(std::mt19937& gen) {
  Mat3 A;
  for (int i = 0; i < 3; ++i) A.col(i) = random_vec(gen);
  return A * A.transpose() + 0.1 * Mat3::Identity();
}

TEST(MassElement, SkewIsCrossProduct) {
  std::mt19937 gen(1);
  for (int trial = 0; trial < 5; ++trial) {
    const Vec3 a = random_vec(gen), b = random_vec(gen);
    EXPECT_LT((skew(a) * b - a.cross(b)).norm(), 1e-15);
  }
}

TEST(MassElement, KineticEnergyEqualsRigidBody) {
  std::mt19937 gen(2);
  for (int trial = 0; trial < 20; ++trial) {
    const double m = 0.5 + 10.0 * std::abs(random_vec(gen).x());
    const Mat3 J = random_inertia(gen);
    const Vec3 r = 0.7 * random_vec(gen);
    const Vec3 du = random_vec(gen), dtheta = random_vec(gen);
    const Vec3 v_cg = du + dtheta.cross(r);
    const double T_exact = 0.5 * m * v_cg.squaredNorm() + 0.5 * dtheta.dot(J * dtheta);
    Vec6 q;
    q << du, dtheta;
    const double T = 0.5 * q.dot(mass_matrix(m, J, r) * q);
    EXPECT_NEAR(T, T_exact, 1e-12 * T_exact);
  }
}

TEST(MassElement, RotationalBlockIsParallelAxisInertia) {
  std::mt19937 gen(3);
  const double m = 3.7;
  const Mat3 J = random_inertia(gen);
  const Vec3 r(0.2, -0.5, 0.3);
  const Mat6 M = mass_matrix(m, J, r);
  const Mat3 J_node = J + m * (r.squaredNorm() * Mat3::Identity() - r * r.transpose());
  EXPECT_LT((M.block<3, 3>(3, 3) - J_node).norm(), 1e-13);
  EXPECT_LT((M.block<3, 3>(0, 0) - m * Mat3::Identity()).norm(), 1e-14);
}

TEST(MassElement, CouplingSignForMassAboveNode) {
  // CG 1 m above the node: a rotation +θx carries the CG to −y, so the y-momentum per unit
  // θ̇x is −m, and the moment about x per unit ÿ is −m as well.
  const double m = 2.0;
  const Mat6 M = mass_matrix(m, Mat3::Zero(), Vec3(0.0, 0.0, 1.0));
  EXPECT_DOUBLE_EQ(M(1, 3), -m);
  EXPECT_DOUBLE_EQ(M(3, 1), -m);
  EXPECT_DOUBLE_EQ(M(0, 4), m);  // +θy carries the CG to +x
  EXPECT_DOUBLE_EQ(M(2, 3), 0.0);
  EXPECT_DOUBLE_EQ(M(3, 3), m);  // m r² about x
  EXPECT_DOUBLE_EQ(M(5, 5), 0.0);
}

TEST(MassElement, SymmetricPositiveSemiDefinite) {
  std::mt19937 gen(4);
  const Mat6 M = mass_matrix(5.0, random_inertia(gen), random_vec(gen));
  EXPECT_LT((M - M.transpose()).norm(), 1e-14);
  const Eigen::SelfAdjointEigenSolver<Mat6> eig(M);
  EXPECT_GT(eig.eigenvalues().minCoeff(), 0.0);
  // A point mass (no own inertia) is semi-definite: three zero modes (rotations about CG).
  const Eigen::SelfAdjointEigenSolver<Mat6> point(mass_matrix(5.0, Mat3::Zero(), Vec3(1, 2, 3)));
  const Vec6 lambda = point.eigenvalues();
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(lambda(i), 0.0, 1e-12 * lambda(5));
  EXPECT_GT(lambda(3), 1e-3 * lambda(5));
}

}  // namespace
}  // namespace tmdfe::fem
