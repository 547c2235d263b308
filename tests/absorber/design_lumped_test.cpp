/// Lumped absorbers: assembled matrices against hand-written ones, exact derivatives, the
/// 6-DOF absorber body's rigid-motion property, and input checks.
#include <gtest/gtest.h>

#include <random>

#include "absorber/lumped_absorber.h"
#include "common/error.h"
#include "design_fixtures.h"

namespace tmdfe::absorber {
namespace {

TEST(LumpedAbsorber, SingleAbsorberMatchesHandWrittenTwoDof) {
  const double M = 100, K = 4e5, m = 5, k = 1.8e4, c = 60, C1 = 30;
  const LumpedAbsorberDesign d = test::sdof_with_tmd(M, K, m, k, c, 0.2, 5.0, C1);
  solver::DynamicSystem s;
  d.assemble(d.initial_design(), s);
  Matrix Kx(2, 2), Mx(2, 2), Cx(2, 2);
  Kx << K + k, -k, -k, k;
  Mx << M, 0, 0, m;
  Cx << C1 + c, -c, -c, c;
  EXPECT_EQ((Matrix(s.K) - Kx).norm(), 0.0);
  EXPECT_EQ((Matrix(s.M) - Mx).norm(), 0.0);
  EXPECT_EQ((Matrix(s.C) - Cx).norm(), 0.0);
  ASSERT_EQ(d.n_parameters(), 2);
  EXPECT_EQ(d.parameters()[0].name, "tmd.k_x");
  EXPECT_EQ(d.parameters()[1].name, "tmd.c_x");
}

/// Exactness of ∂/∂p: K, M, C are linear in p, so (A(p + h eᵢ) − A(p))/h equals ∂A/∂pᵢ up to
/// rounding for any h, for every parameter kind (mass, translational and rotational k and c).
TEST(LumpedAbsorber, DerivativesEqualDifferencesForEveryParameterKind) {
  const solver::DynamicSystem base = test::pump_on_mounts();
  Matrix a6(6, 6);
  a6.setIdentity();
  Mat6 body = Mat6::Zero();
  body.diagonal() << 0.65, 0.65, 0.65, 1e-3, 2e-3, 3e-3;
  LumpedAbsorber rb =
      rigid_body_absorber("body", a6, body, Vec6::Constant(1e4), Vec6::Constant(5.0));
  rb.mass_choice = {true, 0.1, 2.0, 0.65};
  for (int dd : {0, 4}) {
    rb.directions[static_cast<size_t>(dd)].k_choice = {true, 1e2, 1e6, 1e4};
    rb.directions[static_cast<size_t>(dd)].c_choice = {true, 0.1, 100, 5};
  }
  Matrix a3 = Matrix::Zero(3, 6);
  a3.leftCols(3) = test::point_map(Vec3(0.1, 0.2, 0.3));
  LumpedAbsorber three =
      three_direction_absorber("tri", a3, 0.3, Vec3(1e4, 2e4, 3e4), Vec3(1, 2, 3));
  three.mass_choice = {true, 0.1, 1.0, 0.3};
  three.directions[1].k_choice = {true, 1e2, 1e6, 2e4};
  const LumpedAbsorberDesign d(base, {rb, three});
  EXPECT_EQ(d.n_dofs(), 15);
  ASSERT_EQ(d.n_parameters(), 7);
  EXPECT_EQ(d.parameters()[4].name, "body.c_ry");
  EXPECT_EQ(d.parameters()[4].unit, "N·m·s/rad");
  const Vector p = d.initial_design();
  solver::DynamicSystem s0;
  d.assemble(p, s0);
  for (Index i = 0; i < d.n_parameters(); ++i) {
    const double h = 1e-3 * d.parameters()[static_cast<size_t>(i)].typical;
    Vector ph = p;
    ph[i] += h;
    solver::DynamicSystem s1, di;
    d.assemble(ph, s1);
    d.derivative(p, i, di);
    const auto diff = [&](const SparseMatrix& a1, const SparseMatrix& a0, const SparseMatrix& da) {
      const Matrix fd = (Matrix(a1) - Matrix(a0)) / h;
      const Matrix an = da.rows() ? Matrix(da) : Matrix::Zero(15, 15);
      return (fd - an).norm() / std::max(1.0, an.norm());
    };
    EXPECT_LT(diff(s1.K, s0.K, di.K), 1e-9) << i;
    EXPECT_LT(diff(s1.M, s0.M, di.M), 1e-9) << i;
    EXPECT_LT(diff(s1.C, s0.C, di.C), 1e-9) << i;
    EXPECT_GT(Matrix(di.K).norm() + Matrix(di.M).norm() + (di.C.rows() ? Matrix(di.C).norm() : 0.0),
              0.0)
        << i;
  }
}

/// The absorber springs carry no force when the absorber moves with its attachment:
/// K [q; A q] = 0 beyond the base contribution, and the pattern does not change with p.
TEST(LumpedAbsorber, RigidBodyAbsorberMovingWithAttachmentIsStressFree) {
  solver::DynamicSystem base;
  base.K.resize(6, 6);
  Mat6 mb = Mat6::Identity();
  base.M = mb.sparseView();
  Matrix a(6, 6);
  a.setZero();
  a.topRows(3) = test::point_map(Vec3(0.3, -0.1, 0.2));
  a.bottomRightCorner(3, 3).setIdentity();
  Mat6 body = Mat6::Identity() * 0.5;
  Vec6 k;
  k << 1e4, 2e4, 3e4, 40, 50, 60;
  const LumpedAbsorberDesign d(base, {rigid_body_absorber("b", a, body, k, k * 1e-3)});
  solver::DynamicSystem s;
  d.assemble(d.initial_design(), s);
  std::mt19937 rng(7);
  std::normal_distribution<double> n01;
  Vector z(12);
  for (Index i = 0; i < 6; ++i) z[i] = n01(rng);
  z.tail(6) = a * z.head(6);
  EXPECT_LT((s.K * z).norm(), 1e-10 * k.norm() * z.norm());
  EXPECT_LT((s.C * z).norm(), 1e-13 * k.norm() * z.norm());
  // ... and does when it does not: u = 0 with q ≠ 0 loads the spring.
  z.tail(6).setZero();
  EXPECT_GT((s.K * z).norm(), 1.0);
  // Zero stiffness values keep their entries: same pattern.
  LumpedAbsorber zero = rigid_body_absorber("b", a, body, Vec6::Zero(), Vec6::Zero());
  solver::DynamicSystem s0;
  LumpedAbsorberDesign(base, {zero}).assemble(Vector(), s0);
  EXPECT_EQ(s0.K.nonZeros(), s.K.nonZeros());
}

TEST(LumpedAbsorber, BadInputIsAnInputError) {
  const solver::DynamicSystem base = test::sdof(1, 1);
  EXPECT_THROW(LumpedAbsorberDesign(base, {single_absorber("a", "x", Vector::Ones(2), 1, 1, 1)}),
               InputError);
  EXPECT_THROW(LumpedAbsorberDesign(base, {single_absorber("a", "x", Vector::Ones(1), 0, 1, 1)}),
               InputError);
  LumpedAbsorber a = single_absorber("a", "x", Vector::Ones(1), 1, 1, 1);
  a.directions[0].k_choice = {true, 2.0, 1.0, 1.0};
  EXPECT_THROW(LumpedAbsorberDesign(base, {a}), InputError);
}

}  // namespace
}  // namespace tmdfe::absorber
