// Variable transforms (VariableMap, Problem::transform): the map's derivatives against
// finite differences; a log-posed problem spanning decades reaches the closed-form optimum
// that the linear one reaches, passes Ipopt's first- and (with the chain rule's first-
// derivative term in the Hessian) second-order derivative checks; the barrier's push from a
// bound is a factor, not a step across the box; a log variable without a positive lower
// bound is refused by name.
#include <gtest/gtest.h>

#include <cmath>

#include "optimise/ipopt_adapter.h"
#include "optimise/variable_map.h"
#include "toy_problems.h"

namespace tmdfe::optimise {
namespace {

using T = VariableTransform;

TEST(VariableMap, InverseAndDerivativesMatchFiniteDifferences) {
  const VariableMap map({T::linear, T::log}, Vector{{2.0, 1e-3}}, Vector{{-1.0, 1e-6}}, {"a", "b"});
  const Vector x{{0.7, 3e-4}};
  const Vector z = map.to_internal(x);
  EXPECT_NEAR(z[0], 0.35, 1e-15);
  EXPECT_NEAR(z[1], std::log(0.3), 1e-15);
  EXPECT_NEAR((map.to_problem(z) - x).norm(), 0.0, 1e-15);
  const double h = 1e-6;
  for (Index i = 0; i < 2; ++i) {
    Vector zp = z, zm = z;
    zp[i] += h;
    zm[i] -= h;
    const double d1 = (map.to_problem(zp)[i] - map.to_problem(zm)[i]) / (2 * h);
    const double d2 = (map.to_problem(zp)[i] - 2 * x[i] + map.to_problem(zm)[i]) / (h * h);
    EXPECT_NEAR(d1, map.dx_dz(x)[i], 1e-8 * std::abs(map.dx_dz(x)[i])) << i;
    EXPECT_NEAR(d2, map.d2x_dz2(x)[i], 1e-3 * std::abs(x[i]) + 1e-12) << i;
  }
  EXPECT_NEAR(map.internal_bound(1, 1e-6), std::log(1e-3), 1e-14);
  EXPECT_GE(map.internal_bound(1, 1e20), 1e19);
}

/// min 1e6 (x₀ − 1e-3)² + 1e-2 (x₁ − 50)² s.t. 1000 x₀ + 0.01 x₁ ≤ 1.2 on [1e-6, 1] × [1, 1e3]:
/// variables six decades apart. With s = aᵀc − b = 0.3 and D = Σ aᵢ²/wᵢ = 1.01 the optimum is
/// xᵢ = cᵢ − aᵢ s / (wᵢ D), multiplier 2s/D.
test::Quadratic decades(std::vector<T> transforms) {
  test::Quadratic q(Vector{{1e-3, 50.0}}, Vector{{1e6, 1e-2}}, Vector{{1e-6, 1.0}},
                    Vector{{1.0, 1e3}}, Vector{{0.5, 500.0}});
  q.constrain(Vector{{1000.0, 0.01}}, -1e20, 1.2);
  q.xt_ = Vector{{1e-3, 10.0}};
  q.transforms_ = std::move(transforms);
  return q;
}

TEST(VariableTransform, LogReachesTheClosedFormOptimumLikeLinear) {
  const double s = 0.3, d = 1.01;
  const Vector exact{{1e-3 - 1000 * s / (1e6 * d), 50 - 0.01 * s / (1e-2 * d)}};
  for (const auto& t :
       {std::vector<T>{}, std::vector<T>{T::log, T::log}, std::vector<T>{T::log, T::linear}}) {
    test::Quadratic q = decades(t);
    const DesignResult r = solve_ipopt(q);
    ASSERT_TRUE(r.ok()) << r.message;
    EXPECT_NEAR(r.design[0], exact[0], 1e-6 * exact[0]);  // Ipopt tol 1e-9 on the scaled NLP
    EXPECT_NEAR(r.design[1], exact[1], 1e-6 * exact[1]);
    ASSERT_FALSE(r.binding.empty());
    EXPECT_EQ(r.binding[0].name, "linear");
    EXPECT_NEAR(r.binding[0].multiplier, 2 * s / d, 1e-6);
  }
}

TEST(VariableTransform, FirstOrderDerivativeTestPassesWithLogVariables) {
  test::Quadratic q = decades({T::log, T::log});
  IpoptOptions o;
  o.derivative_test = IpoptDerivativeTest::first_order;
  o.capture_output = true;
  const DesignResult r = solve_ipopt(q, o);
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_NE(r.log.find("No errors detected by derivative checker"), std::string::npos) << r.log;
}

TEST(VariableTransform, ExactHessianCarriesTheChainRuleFirstDerivativeTerm) {
  // Rosenbrock on [0.1, 5]² from (0.5, 2), where ∇f ≠ 0: without diag(d²x/dẑ² ∂f/∂x) the
  // second-order check fails.
  test::Rosenbrock p(Vector{{1.0, 2.0}}, 100.0, Vector{{0.1, 0.1}}, Vector{{5.0, 5.0}},
                     Vector{{0.5, 2.0}}, {T::log, T::log});
  IpoptOptions o;
  o.hessian = IpoptHessian::exact;
  o.derivative_test = IpoptDerivativeTest::second_order;
  o.capture_output = true;
  const DesignResult r = solve_ipopt(p, o);
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_NE(r.log.find("No errors detected by derivative checker"), std::string::npos) << r.log;
  EXPECT_NEAR(r.design[0], 1.0, 1e-6);
  EXPECT_NEAR(r.design[1], 1.0, 1e-6);
}

TEST(VariableTransform, LogBarrierPushIsAFactorNotAStepAcrossTheBox) {
  // A start 1e-5 on [1e-6, 100]: linear, Ipopt's bound push (0.01 of max(1, |bound|) in x̂)
  // moves it to ≥ 0.01; in log it stays within 1 % of itself.
  for (const T t : {T::linear, T::log}) {
    test::Quadratic q(Vector::Constant(1, 1e-5), Vector::Ones(1), Vector::Constant(1, 1e-6),
                      Vector::Constant(1, 100.0), Vector::Constant(1, 1e-5));
    q.transforms_ = {t};
    solve_ipopt(q);
    ASSERT_FALSE(q.f_points.empty());
    const double first = q.f_points.front()[0];
    if (t == T::linear) {
      EXPECT_GE(first, 0.01);
    } else {
      EXPECT_NEAR(first, 1e-5, 1e-7);
    }
  }
}

TEST(VariableTransform, LogWithoutPositiveLowerBoundIsRefusedByName) {
  test::Quadratic q(Vector::Constant(2, 0.5), Vector::Ones(2), Vector::Zero(2), Vector::Ones(2),
                    Vector::Constant(2, 0.5));
  q.transforms_ = {T::linear, T::log};
  try {
    solve_ipopt(q);
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("x1: lower bound 0"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace tmdfe::optimise
