// The binding report: every variable at a bound within a span-relative tolerance, every
// active constraint, with multipliers in problem units that match hand-derived KKT values
// under any scaling and transform; slacks of the inactive constraints; NaN multipliers where
// the optimiser gives none (Nelder–Mead).
#include <gtest/gtest.h>

#include <cmath>

#include "optimise/ipopt_adapter.h"
#include "optimise/nelder_mead.h"
#include "toy_problems.h"

namespace tmdfe::optimise {
namespace {

/// Scalings to unscale the multipliers through: weights w (f = w (x − c)²), f_typ, g_typ,
/// x_typ, and Ipopt's scaling (typical_and_gradient acts for w = 1000: |∇f| > 100).
struct Scaling {
  double w, ft, gt, xt;
  IpoptScaling scaling;
};
const Scaling kScalings[] = {{1, 1, 1, 1, IpoptScaling::none},
                             {1, 3, 5, 0.5, IpoptScaling::typical},
                             {1000, 1, 1, 1, IpoptScaling::typical_and_gradient},
                             {1000, 7, 0.2, 4, IpoptScaling::typical_and_gradient}};

TEST(BindingReport, ConstraintMultiplierIsTheHandKktValue) {
  // min w (x − 2)² s.t. x ≤ 1 (a constraint): x = 1, 2w(x − 2) + λ = 0, λ = 2w.
  for (const Scaling& s : kScalings) {
    test::Quadratic q(Vector::Constant(1, 2.0), Vector::Constant(1, s.w), Vector::Constant(1, -5.0),
                      Vector::Constant(1, 5.0), Vector::Zero(1));
    q.constrain(Vector::Ones(1), -1e20, 1.0, s.gt);
    q.ft_ = s.ft;
    q.xt_ = Vector::Constant(1, s.xt);
    IpoptOptions o;
    o.scaling = s.scaling;
    const DesignResult r = solve_ipopt(q, o);
    ASSERT_TRUE(r.ok()) << r.message;
    ASSERT_EQ(r.binding.size(), 1u);
    const BindingEntry& b = r.binding[0];
    EXPECT_EQ(b.name, "linear");
    EXPECT_EQ(b.kind, "upper");
    EXPECT_DOUBLE_EQ(b.bound, 1.0);
    EXPECT_NEAR(b.value, 1.0, 1e-7);
    EXPECT_NEAR(b.slack, 0.0, 1e-7);
    EXPECT_NEAR(b.multiplier, 2 * s.w, 1e-6 * s.w) << s.w << " " << s.ft << " " << s.gt;
    EXPECT_TRUE(r.active_bounds.empty());
  }
}

TEST(BindingReport, LowerConstraintAndEqualityMultipliersAreSignedAsDocumented) {
  // min (x + 2)² s.t. x ≥ −1: λ_Ipopt = −2, reported 2 ("lower").
  test::Quadratic q(Vector::Constant(1, -2.0), Vector::Ones(1), Vector::Constant(1, -5.0),
                    Vector::Constant(1, 5.0), Vector::Zero(1));
  q.constrain(Vector::Ones(1), -1.0, 1e20);
  const DesignResult r = solve_ipopt(q);
  ASSERT_EQ(r.binding.size(), 1u);
  EXPECT_EQ(r.binding[0].kind, "lower");
  EXPECT_NEAR(r.binding[0].multiplier, 2.0, 1e-6);
  EXPECT_NEAR(r.multipliers.lambda[0], -2.0, 1e-6);
  // min (x₀ − 1)² + (x₁ − 2)² s.t. x₀ + x₁ = 1: (0, 1), ∇f = (−2, −2) = −λ a, λ = 2.
  test::Quadratic e(Vector{{1.0, 2.0}}, Vector::Ones(2), Vector::Constant(2, -5.0),
                    Vector::Constant(2, 5.0), Vector::Zero(2));
  e.constrain(Vector::Ones(2), 1.0, 1.0);
  const DesignResult re = solve_ipopt(e);
  ASSERT_EQ(re.binding.size(), 1u);
  EXPECT_EQ(re.binding[0].kind, "equal");
  EXPECT_NEAR(re.binding[0].multiplier, 2.0, 1e-6);
}

TEST(BindingReport, BoundMultipliersAreTheHandKktValue) {
  // min w (x − 2)² on [lower, 1]: z_U = 2w; min w (x + 2)² on [−1, 5]: z_L = 2w; also with
  // the variable log-transformed (z = ẑ f_typ / x).
  for (const Scaling& s : kScalings) {
    for (const VariableTransform t : {VariableTransform::linear, VariableTransform::log}) {
      const bool log = t == VariableTransform::log;
      test::Quadratic up(Vector::Constant(1, 2.0), Vector::Constant(1, s.w),
                         Vector::Constant(1, log ? 0.1 : -5.0), Vector::Ones(1),
                         Vector::Constant(1, 0.5));
      up.ft_ = s.ft;
      up.xt_ = Vector::Constant(1, s.xt);
      up.transforms_ = {t};
      IpoptOptions o;
      o.scaling = s.scaling;
      const DesignResult r = solve_ipopt(up, o);
      ASSERT_TRUE(r.ok()) << r.message;
      ASSERT_EQ(r.binding.size(), 1u);
      EXPECT_EQ(r.binding[0].name, "x0");
      EXPECT_EQ(r.binding[0].kind, "upper");
      EXPECT_NEAR(r.binding[0].multiplier, 2 * s.w, 1e-6 * s.w) << s.w << " log " << log;
      EXPECT_EQ(r.active_bounds, std::vector<std::string>{"x0=upper"});
    }
    test::Quadratic lo(Vector::Constant(1, -2.0), Vector::Constant(1, s.w),
                       Vector::Constant(1, -1.0), Vector::Constant(1, 5.0), Vector::Zero(1));
    lo.ft_ = s.ft;
    lo.xt_ = Vector::Constant(1, s.xt);
    IpoptOptions o;
    o.scaling = s.scaling;
    const DesignResult r = solve_ipopt(lo, o);
    ASSERT_EQ(r.binding.size(), 1u);
    EXPECT_EQ(r.binding[0].kind, "lower");
    EXPECT_NEAR(r.binding[0].multiplier, 2 * s.w, 1e-6 * s.w);
  }
}

TEST(BindingReport, VariablesAtABoundAreNamedWithASpanRelativeTolerance) {
  // The rig: a tip length 0.0599999 of [0.02, 0.06] and a damper 5e-6 of [0, 20] are
  // at their bounds (1e-4 of the span: 4e-6 and 2e-3); 3e-3 of [0, 20] is not.
  test::Quadratic q(Vector{{0.1, -1.0, 3.0}}, Vector::Ones(3), Vector{{0.02, 0.0, 0.0}},
                    Vector{{0.06, 20.0, 20.0}}, Vector{{0.04, 1.0, 1.0}});
  DesignResult r;
  describe_constraints(q, Vector{{0.0599999, 5e-6, 3e-3}}, BindingOptions{}, r);
  EXPECT_EQ(r.active_bounds, (std::vector<std::string>{"x0=upper", "x1=lower"}));
  ASSERT_EQ(r.binding.size(), 2u);
  EXPECT_NEAR(r.binding[0].slack, 1e-7, 1e-12);
  EXPECT_DOUBLE_EQ(r.binding[1].bound, 0.0);
  EXPECT_TRUE(std::isnan(r.binding[0].multiplier));
  // Ipopt's design of this problem: both at their bounds, with multipliers 2|x − c|.
  const DesignResult s = solve_ipopt(q);
  ASSERT_TRUE(s.ok()) << s.message;
  ASSERT_EQ(s.binding.size(), 2u);
  EXPECT_EQ(s.active_bounds, (std::vector<std::string>{"x0=upper", "x1=lower"}));
  EXPECT_NEAR(s.binding[0].multiplier, 2 * 0.04, 1e-6);
  EXPECT_NEAR(s.binding[1].multiplier, 2 * 1.0, 1e-6);
}

TEST(BindingReport, InactiveConstraintsListTheirSlack) {
  test::Quadratic q(Vector{{1.0, 2.0}}, Vector::Ones(2), Vector::Constant(2, -5.0),
                    Vector::Constant(2, 5.0), Vector::Zero(2));
  q.constrain(Vector::Ones(2), -1e20, 4.0);  // at (1, 2): 3 ≤ 4, slack 1
  const DesignResult r = solve_ipopt(q);
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_TRUE(r.binding.empty());
  ASSERT_EQ(r.constraint_slacks.size(), 1u);
  EXPECT_EQ(r.constraint_slacks[0].kind, "upper");
  EXPECT_NEAR(r.constraint_slacks[0].slack, 1.0, 1e-7);
  EXPECT_NEAR(r.constraint_slacks[0].multiplier, 0.0, 1e-6);
}

TEST(BindingReport, NelderMeadMultipliersAreNaN) {
  test::Quadratic q(Vector::Constant(1, 2.0), Vector::Ones(1), Vector::Constant(1, -5.0),
                    Vector::Constant(1, 5.0), Vector::Zero(1));
  q.constrain(Vector::Ones(1), -1e20, 1.0);
  NelderMeadOptions o;
  o.penalty = 1e6;
  const DesignResult r = solve_nelder_mead(q, o);
  ASSERT_TRUE(r.ok()) << r.message;
  ASSERT_EQ(r.binding.size(), 1u);
  EXPECT_TRUE(std::isnan(r.binding[0].multiplier));
}

}  // namespace
}  // namespace tmdfe::optimise
