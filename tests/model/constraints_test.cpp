// Constraint elimination: supports remove DOFs, rigid links carry the master's motion.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include "fem/mass_element.h"
#include "model_fixtures.h"

namespace tmdfe {
namespace {

TEST(Constraints, SlaveFollowsMasterRigidly) {
  fem::Model m;
  const Index a = m.mesh.add_node(Vec3(0.2, -0.1, 0.3), "a");
  const Index b = m.mesh.add_node(Vec3(1.0, 0.5, -0.4), "b");
  m.masses.push_back({a, 1.0, Mat3::Identity(), Vec3::Zero()});
  m.links.push_back({a, b});
  fem::Constraints con(m);
  ASSERT_EQ(con.n_reduced(), 6);
  Vector ur(6);
  ur << 0.1, -0.2, 0.3, 0.01, 0.02, -0.03;
  const Vector u = con.expand(ur);
  const Vec3 theta = ur.tail<3>();
  const Vec3 expected = ur.head<3>() + theta.cross(m.mesh.x(b) - m.mesh.x(a));
  EXPECT_NEAR((u.segment<3>(6) - expected).norm(), 0.0, 1e-15);
  EXPECT_NEAR((u.segment<3>(9) - theta).norm(), 0.0, 1e-15);
}

TEST(Constraints, SpringOnSlaveEqualsSpringWithRigidArmOnMaster) {
  // Route 1: spring to ground at the slave's position, slave tied to master.
  // Route 2: the same spring attached directly to the master, located at that position.
  const Vec3 xm(0.0, 0.0, 0.0), xs(0.3, -0.2, 0.1);
  Vec6 k;
  k << 1e5, 2e5, 3e5, 10, 20, 30;
  fem::Model m1;
  const Index a1 = m1.mesh.add_node(xm), s1 = m1.mesh.add_node(xs);
  m1.links.push_back({a1, s1});
  m1.springs.push_back({s1, -1, xs, Mat3::Identity(), k, Vec6::Zero()});
  fem::Model m2;
  const Index a2 = m2.mesh.add_node(xm);
  m2.springs.push_back({a2, -1, xs, Mat3::Identity(), k, Vec6::Zero()});
  testing::Reduced r1(m1), r2(m2);
  ASSERT_EQ(r1.K.rows(), 6);
  EXPECT_LT((Matrix(r1.K) - Matrix(r2.K)).norm(), 1e-9 * Matrix(r2.K).norm());
  // and the lever arm matters: a rotation about z at the master stretches the x spring
  EXPECT_NEAR(Matrix(r2.K)(5, 0), -k(0) * -xs.y() * -1.0, 1e-6);
}

TEST(Constraints, FixedDofsAndUnusedNodesAreDropped) {
  fem::Model m;
  const Index a = m.mesh.add_node(Vec3::Zero());
  const Index b = m.mesh.add_node(Vec3(1, 0, 0));
  m.mesh.add_node(Vec3(5, 5, 5));  // touched by nothing
  m.springs.push_back({a, b, Vec3::Zero(), Mat3::Identity(), Vec6::Ones(), Vec6::Zero()});
  m.fixed.push_back({a, 0});
  m.fixed.push_back({a, 5});
  fem::Constraints con(m);
  EXPECT_EQ(con.n_full(), 18);
  EXPECT_EQ(con.n_reduced(), 10);
  for (Index i = 0; i < con.n_reduced(); ++i) {
    EXPECT_NE(con.full_dof(i), fem::dof_index(a, 0));
    EXPECT_LT(con.full_dof(i), 12);
  }
}

TEST(Constraints, SupportOnSlaveIsRejected) {
  fem::Model m;
  const Index a = m.mesh.add_node(Vec3::Zero(), "body");
  const Index b = m.mesh.add_node(Vec3(1, 0, 0), "body.p");
  m.links.push_back({a, b});
  m.fixed.push_back({b, 2});
  EXPECT_THROW(fem::Constraints{m}, std::invalid_argument);
}

TEST(Constraints, PartialLinkLeavesUntiedDofsIndependent) {
  fem::Model m;
  const Index a = m.mesh.add_node(Vec3(0.2, -0.1, 0.3), "a");
  const Index b = m.mesh.add_node(Vec3(1.0, 0.5, -0.4), "b");
  m.masses.push_back({a, 1.0, Mat3::Identity(), Vec3::Zero()});
  fem::RigidLink link{a, b};
  link.dofs = {false, true, true, true, true, false};  // ux and rz of b stay free
  m.links.push_back(link);
  fem::Constraints con(m);
  ASSERT_EQ(con.n_reduced(), 8);
  Vector ur(8);
  ur << 0.1, -0.2, 0.3, 0.01, 0.02, -0.03, 0.7, -0.9;
  const Vector u = con.expand(ur);
  const Vec3 theta = ur.segment<3>(3);
  const Vec3 rigid = ur.head<3>() + theta.cross(m.mesh.x(b) - m.mesh.x(a));
  EXPECT_DOUBLE_EQ(u(6), 0.7);   // ux of b: its own DOF
  EXPECT_NEAR(u(7), rigid(1), 1e-15);
  EXPECT_NEAR(u(8), rigid(2), 1e-15);
  EXPECT_NEAR(u(9), theta(0), 1e-15);
  EXPECT_NEAR(u(10), theta(1), 1e-15);
  EXPECT_DOUBLE_EQ(u(11), -0.9);  // rz of b: its own DOF
  // a support on an untied DOF of the slave is allowed; on a tied one it is not
  m.fixed.push_back({b, 5});
  EXPECT_EQ(fem::Constraints(m).n_reduced(), 7);
  m.fixed.push_back({b, 1});
  EXPECT_THROW(fem::Constraints{m}, std::invalid_argument);
}

TEST(Constraints, PartialLinkGivesTheOneDofAbsorberClosedForm) {
  // Body M on springs K (x) and Ky (y) to ground; absorber mass m on a partial link that
  // frees ux only, joined to the body by a spring k along x. Along y the absorber rides with
  // the body: ω² = Ky/(M+m). Along x: the 2-DOF eigenvalues of
  // [K+k, −k; −k, k] − ω² diag(M, m).
  const double M = 10, K = 4e4, Ky = 9e4, mass = 0.5, k = 1.5e3;
  fem::Model mdl;
  const Index body = mdl.mesh.add_node(Vec3::Zero(), "body");
  const Index abs = mdl.mesh.add_node(Vec3::Zero(), "abs");
  Vec6 kb;
  kb << K, Ky, 1e5, 1e3, 1e3, 1e3;
  mdl.springs.push_back({body, -1, Vec3::Zero(), Mat3::Identity(), kb, Vec6::Zero()});
  mdl.masses.push_back({body, M, Mat3::Identity(), Vec3::Zero()});
  mdl.masses.push_back({abs, mass, Mat3::Zero(), Vec3::Zero()});
  Vec6 ka = Vec6::Zero();
  ka(0) = k;
  mdl.springs.push_back({body, abs, Vec3::Zero(), Mat3::Identity(), ka, Vec6::Zero()});
  fem::RigidLink link{body, abs};
  link.dofs = {false, true, true, true, true, true};
  mdl.links.push_back(link);
  testing::Reduced r(mdl);
  ASSERT_EQ(r.K.rows(), 7);
  Eigen::GeneralizedSelfAdjointEigenSolver<Matrix> es(Matrix(r.K), Matrix(r.M));
  const Vector lam = es.eigenvalues();
  // 2-DOF x pair: M m λ² − (M k + m (K + k)) λ + K k = 0
  const double b = M * k + mass * (K + k), disc = std::sqrt(b * b - 4 * M * mass * K * k);
  const double l1 = (b - disc) / (2 * M * mass), l2 = (b + disc) / (2 * M * mass);
  const double ly = Ky / (M + mass);
  auto has = [&](double want) {
    for (Index i = 0; i < lam.size(); ++i)
      if (std::abs(lam(i) - want) < 1e-9 * want) return true;
    return false;
  };
  EXPECT_TRUE(has(l1));
  EXPECT_TRUE(has(l2));
  EXPECT_TRUE(has(ly));
}

TEST(Constraints, ReducedMatricesKeepOneSharedPattern) {
  fem::Model m;
  const Index a = m.mesh.add_node(Vec3::Zero());
  const Index b = m.mesh.add_node(Vec3(1, 0, 0));
  m.springs.push_back({a, b, Vec3(0.5, 0, 0), Mat3::Identity(), Vec6::Ones(), Vec6::Zero()});
  m.masses.push_back({b, 2.0, Mat3::Identity(), Vec3::Zero()});
  testing::Reduced r(m);
  ASSERT_EQ(r.K.nonZeros(), r.M.nonZeros());
  SparseMatrix diff = r.K - r.M;
  EXPECT_EQ(diff.nonZeros(), r.K.nonZeros());
}

}  // namespace
}  // namespace tmdfe
