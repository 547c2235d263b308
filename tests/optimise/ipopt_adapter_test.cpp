// The Ipopt adapter on problems with closed-form solutions: a constrained quadratic (KKT by
// hand), Rosenbrock with the exact Hessian under non-unit scaling, an infeasible box, and the
// two kinds of callback exception (a rejected trial point, an error that ends the solve).
#include "optimise/ipopt_adapter.h"

#include <gtest/gtest.h>

#include <stdexcept>

#include "toy_problems.h"

namespace tmdfe::optimise {
namespace {

/// min (x₀ − 1)² + (x₁ − 2)² s.t. x₀ + x₁ ≤ 1 on [−5, 5]²: the projection of (1, 2) on the
/// half-plane, (0, 1), with the constraint active.
test::Quadratic half_plane_quadratic() {
  test::Quadratic q(Vector{{1.0, 2.0}}, Vector::Ones(2), Vector::Constant(2, -5.0),
                    Vector::Constant(2, 5.0), Vector::Zero(2));
  q.constrain(Vector::Ones(2), -1e20, 1.0);
  return q;
}

TEST(IpoptAdapter, ConstrainedQuadraticReachesTheProjection) {
  test::Quadratic q = half_plane_quadratic();
  const DesignResult r = solve_ipopt(q);
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_EQ(r.message, "Ipopt: optimal solution found");
  EXPECT_NEAR(r.design[0], 0.0, 1e-7);
  EXPECT_NEAR(r.design[1], 1.0, 1e-7);
  EXPECT_NEAR(r.objective, 2.0, 1e-7);
  ASSERT_EQ(r.active_constraints.size(), 1u);
  EXPECT_EQ(r.active_constraints[0], "linear");
  EXPECT_TRUE(r.active_bounds.empty());
  EXPECT_GT(r.n_gradient_evaluations, 0);
  EXPECT_EQ(r.iterations, r.history.back().iteration);
}

TEST(IpoptAdapter, ExactHessianIsScaledWithTheVariables) {
  for (const Vector& typical : {Vector(Vector::Ones(2)), Vector{{10.0, 0.1}}}) {
    test::Rosenbrock p(typical, 100.0);
    IpoptOptions o;
    o.hessian = IpoptHessian::exact;
    o.scaling = IpoptScaling::typical;
    const DesignResult r = solve_ipopt(p, o);
    ASSERT_TRUE(r.ok()) << r.message;
    EXPECT_NEAR(r.design[0], 1.0, 1e-6);
    EXPECT_NEAR(r.design[1], 1.0, 1e-6);
  }
}

TEST(IpoptAdapter, SecondOrderDerivativeTestFindsNoError) {
  test::Rosenbrock p(Vector{{10.0, 0.1}}, 100.0);
  IpoptOptions o;
  o.hessian = IpoptHessian::exact;
  o.derivative_test = IpoptDerivativeTest::second_order;
  o.capture_output = true;
  const DesignResult r = solve_ipopt(p, o);
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_NE(r.log.find("No errors detected by derivative checker"), std::string::npos) << r.log;
}

TEST(IpoptAdapter, ContradictoryConstraintIsInfeasibleNotADesign) {
  test::Quadratic q(Vector{{1.0, 2.0}}, Vector::Ones(2), Vector::Zero(2), Vector::Ones(2),
                    Vector::Constant(2, 0.5));
  q.constrain(Vector::Ones(2), 5.0, 1e20);
  const DesignResult r = solve_ipopt(q);
  EXPECT_EQ(r.status, DesignStatus::infeasible);
  EXPECT_EQ(r.design.size(), 0);
  EXPECT_NE(r.message.find("binding: linear (violated by"), std::string::npos) << r.message;
  EXPECT_THROW(r.require_design(), NumericalError);
}

TEST(IpoptAdapter, RejectedTrialPointIsCutBackAndCounted) {
  test::Quadratic q = half_plane_quadratic();
  int calls = 0;
  q.before_f = [&](const Vector&) {
    if (++calls == 2) throw RejectedPoint("the first trial point");
  };
  const DesignResult r = solve_ipopt(q);
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_EQ(r.n_rejected_points, 1);
  EXPECT_EQ(r.last_rejection, "the first trial point");
  EXPECT_NEAR(r.design[0], 0.0, 1e-7);
  EXPECT_NEAR(r.design[1], 1.0, 1e-7);
}

TEST(IpoptAdapter, CallbackErrorIsRethrownAfterTheSolve) {
  test::Quadratic q = half_plane_quadratic();
  q.before_f = [](const Vector& x) {
    if (x[0] < 0.5) throw std::domain_error("x0 below 0.5");
  };
  EXPECT_THROW(solve_ipopt(q), std::domain_error);
}

}  // namespace
}  // namespace tmdfe::optimise
