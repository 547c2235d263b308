// NLopt's Nelder–Mead over the Problem interface: an interior minimum, a constraint through
// the default quadratic penalty, and the evaluation limit reported as a failure.
#include "optimise/nelder_mead.h"

#include <gtest/gtest.h>

#include "toy_problems.h"

namespace tmdfe::optimise {
namespace {

TEST(NelderMead, InteriorMinimumOfAQuadratic) {
  test::Quadratic q(Vector{{1.0, -0.5}}, Vector{{1.0, 10.0}}, Vector::Constant(2, -2.0),
                    Vector::Constant(2, 2.0), Vector{{0.3, 0.7}});
  const DesignResult r = solve_nelder_mead(q);
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_NEAR(r.design[0], 1.0, 1e-6);
  EXPECT_NEAR(r.design[1], -0.5, 1e-6);
  EXPECT_EQ(r.n_objective_evaluations, r.iterations);
  EXPECT_EQ(r.n_gradient_evaluations, 0);
}

TEST(NelderMead, PenaltyHoldsALinearConstraint) {
  // min (x₀ − 1)² + (x₁ − 2)² s.t. x₀ + x₁ ≤ 1: (0, 1), multiplier 2, so the penalty
  // optimum violates the constraint by about λ/(2ρ) = 1e-6.
  test::Quadratic q(Vector{{1.0, 2.0}}, Vector::Ones(2), Vector::Constant(2, -5.0),
                    Vector::Constant(2, 5.0), Vector{{-0.5, 0.5}});
  q.constrain(Vector::Ones(2), -1e20, 1.0);
  NelderMeadOptions o;
  o.penalty = 1e6;
  const DesignResult r = solve_nelder_mead(q, o);
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_NEAR(r.design[0], 0.0, 1e-4);
  EXPECT_NEAR(r.design[1], 1.0, 1e-4);
  EXPECT_NEAR(r.objective, 2.0, 1e-3);
  ASSERT_EQ(r.active_constraints.size(), 1u);
}

TEST(NelderMead, EvaluationLimitIsAFailure) {
  test::Quadratic q(Vector{{1.0, -0.5}}, Vector{{1.0, 10.0}}, Vector::Constant(2, -2.0),
                    Vector::Constant(2, 2.0), Vector{{0.3, 0.7}});
  NelderMeadOptions o;
  o.max_evaluations = 5;
  const DesignResult r = solve_nelder_mead(q, o);
  EXPECT_EQ(r.status, DesignStatus::failed);
  EXPECT_NE(r.message.find("evaluation limit reached"), std::string::npos) << r.message;
  EXPECT_EQ(r.design.size(), 0);
}

}  // namespace
}  // namespace tmdfe::optimise
