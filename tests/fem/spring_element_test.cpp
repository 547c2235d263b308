// Bushing element: rigid-body modes, hand cases, rotated frames, ground spring.
#include "fem/spring_element.h"

#include <gtest/gtest.h>

#include <random>

#include "fem/mass_element.h"

namespace tmdfe::fem {
namespace {

Vec3 random_vec(std::mt19937& gen) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  return Vec3(u(gen), u(gen), u(gen));
}

Mat3 random_rotation(std::mt19937& gen) {
  std::normal_distribution<double> n(0.0, 1.0);
  return Eigen::Quaterniond(n(gen), n(gen), n(gen), n(gen)).normalized().toRotationMatrix();
}

Vec6 stiffness_values() {
  Vec6 k;
  k << 1e5, 2e5, 4e5, 3e3, 5e3, 7e3;
  return k;
}

TEST(SpringElement, RigidArmCarriesRotation) {
  // Node at origin, P at +x: rotation +θz moves P along +y.
  const Mat6 A = rigid_arm(Vec3::Zero(), Vec3(2.0, 0.0, 0.0));
  Vec6 q = Vec6::Zero();
  q(5) = 0.1;
  const Vec6 p = A * q;
  EXPECT_NEAR(p(1), 0.2, 1e-15);
  EXPECT_NEAR(p(0), 0.0, 1e-15);
  EXPECT_NEAR(p(5), 0.1, 1e-15);
}

TEST(SpringElement, SeparatedNodesHaveSixRigidModes) {
  std::mt19937 gen(11);
  const Vec3 x1(0.1, 0.2, 0.3), x2(1.1, -0.4, 0.8), P(0.5, 0.5, -0.2);
  Mat12 K;
  spring_matrix(x1, x2, P, random_rotation(gen), stiffness_values(), K);
  EXPECT_LT((K - K.transpose()).norm(), 1e-10 * K.norm());
  for (int mode = 0; mode < 6; ++mode) {
    Eigen::Matrix<double, 12, 1> q;
    if (mode < 3) {
      q << Vec3::Unit(mode), Vec3::Zero(), Vec3::Unit(mode), Vec3::Zero();
    } else {
      const Vec3 w = Vec3::Unit(mode - 3);
      const Vec3 c(-0.3, 0.7, 0.2);  // arbitrary centre of rotation
      q << w.cross(x1 - c), w, w.cross(x2 - c), w;
    }
    EXPECT_LT((K * q).norm(), 1e-10 * K.norm() * q.norm()) << "rigid mode " << mode;
  }
  const Eigen::SelfAdjointEigenSolver<Mat12> eig(K);
  const auto lambda = eig.eigenvalues();
  for (int i = 0; i < 6; ++i) EXPECT_LT(std::abs(lambda(i)), 1e-10 * lambda(11));
  EXPECT_GT(lambda(6), 1e-6 * lambda(11));
}

TEST(SpringElement, CoincidentNodesReduceToPlusMinusK) {
  const Vec3 x(1.0, 2.0, 3.0);
  const Vec6 k = stiffness_values();
  Mat12 K;
  spring_matrix(x, x, x, Mat3::Identity(), k, K);
  Mat12 expected = Mat12::Zero();
  const Mat6 D = k.asDiagonal();
  expected << D, -D, -D, D;
  EXPECT_LT((K - expected).norm(), 1e-12 * k.maxCoeff());
}

TEST(SpringElement, RotatedFrameActsAlongLocalAxes) {
  // Local x along global y (90° about z): kx resists global y, ky resists global −x.
  Mat3 R;
  R << 0, 1, 0,  //
      -1, 0, 0,  //
      0, 0, 1;
  const Vec3 x(0.0, 0.0, 0.0);
  const Vec6 k = stiffness_values();
  Mat12 K;
  spring_matrix(x, x, x, R, k, K);
  EXPECT_DOUBLE_EQ(K(1, 1), k(0));
  EXPECT_DOUBLE_EQ(K(0, 0), k(1));
  EXPECT_DOUBLE_EQ(K(2, 2), k(2));
  EXPECT_DOUBLE_EQ(K(4, 4), k(3));
  EXPECT_DOUBLE_EQ(K(3, 3), k(4));
  EXPECT_DOUBLE_EQ(K(1, 7), -k(0));
  EXPECT_DOUBLE_EQ(K(0, 1), 0.0);
  // A general rotation: the node-1 block is diag(Rᵀ kt R, Rᵀ kr R).
  std::mt19937 gen(12);
  const Mat3 Q = random_rotation(gen);
  spring_matrix(x, x, x, Q, k, K);
  const Mat3 kt = Q.transpose() * k.head<3>().asDiagonal() * Q;
  const Mat3 kr = Q.transpose() * k.tail<3>().asDiagonal() * Q;
  EXPECT_LT((K.block<3, 3>(0, 0) - kt).norm(), 1e-9 * k.maxCoeff());
  EXPECT_LT((K.block<3, 3>(3, 3) - kr).norm(), 1e-9 * k.maxCoeff());
  EXPECT_LT((K.block<3, 3>(0, 3)).norm(), 1e-9 * k.maxCoeff());
}

TEST(SpringElement, StrainEnergyOfRelativeMotionAtPoint) {
  std::mt19937 gen(13);
  const Vec3 x1 = random_vec(gen), x2 = random_vec(gen), P = random_vec(gen);
  const Mat3 R = random_rotation(gen);
  const Vec6 k = stiffness_values();
  Mat12 K;
  spring_matrix(x1, x2, P, R, k, K);
  for (int trial = 0; trial < 5; ++trial) {
    const Vec3 u1 = random_vec(gen), t1 = random_vec(gen);
    const Vec3 u2 = random_vec(gen), t2 = random_vec(gen);
    const Vec3 du = R * ((u2 + t2.cross(P - x2)) - (u1 + t1.cross(P - x1)));
    const Vec3 dt = R * (t2 - t1);
    const double U_exact =
        0.5 * (du.cwiseProduct(du).dot(k.head<3>()) + dt.cwiseProduct(dt).dot(k.tail<3>()));
    Eigen::Matrix<double, 12, 1> q;
    q << u1, t1, u2, t2;
    EXPECT_NEAR(0.5 * q.dot(K * q), U_exact, 1e-10 * U_exact);
  }
}

TEST(SpringElement, GroundSpringEqualsSpringToFixedNode) {
  std::mt19937 gen(14);
  const Vec3 x1(0.3, -0.2, 0.5), P(0.0, 0.1, -0.4), ground(5.0, 5.0, 5.0);
  const Mat3 R = random_rotation(gen);
  const Vec6 k = stiffness_values();
  Mat6 Kg;
  ground_spring_matrix(x1, P, R, k, Kg);
  Mat12 K;
  spring_matrix(ground, x1, P, R, k, K);
  EXPECT_LT((Kg - K.block<6, 6>(6, 6)).norm(), 1e-10 * Kg.norm());
  // Hand case: node at origin, spring at P = (0, 0, h), identity frame. A rotation θy moves
  // P by (h θy, 0, 0): the restoring moment about y is kx h² + kry.
  const double h = 0.25;
  ground_spring_matrix(Vec3::Zero(), Vec3(0.0, 0.0, h), Mat3::Identity(), k, Kg);
  EXPECT_NEAR(Kg(4, 4), k(0) * h * h + k(4), 1e-9);
  EXPECT_NEAR(Kg(0, 4), k(0) * h, 1e-9);
  EXPECT_NEAR(Kg(3, 3), k(1) * h * h + k(3), 1e-9);
  EXPECT_NEAR(Kg(1, 3), -k(1) * h, 1e-9);
  EXPECT_NEAR(Kg(5, 5), k(5), 1e-9);
}

}  // namespace
}  // namespace tmdfe::fem
