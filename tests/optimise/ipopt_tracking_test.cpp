// The Ipopt adapter's start override and best-point tracking: the given start is where Ipopt
// starts; a run that ends worse than its feasible start or than an evaluated iterate reports
// that point, says so, and is never worse than any feasible point it evaluated; a converged
// run is left alone; epigraph problems are valued with the auxiliary eliminated.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "optimise/ipopt_adapter.h"
#include "toy_problems.h"

namespace tmdfe::optimise {
namespace {

/// min (x₀ − 1)² + (x₁ − 2)² s.t. x₀ + x₁ ≤ 1 on [−5, 5]²: (0, 1).
test::Quadratic half_plane_quadratic() {
  test::Quadratic q(Vector{{1.0, 2.0}}, Vector::Ones(2), Vector::Constant(2, -5.0),
                    Vector::Constant(2, 5.0), Vector::Zero(2));
  q.constrain(Vector::Ones(2), -1e20, 1.0);
  return q;
}

/// min (x + 1)² on [0, 10] from the optimum x = 0, on the bound: Ipopt pushes the start to
/// 0.01 and its barrier holds the iterate off the bound for the first iterations.
test::Quadratic bound_optimum_start() {
  return test::Quadratic(Vector::Constant(1, -1.0), Vector::Ones(1), Vector::Zero(1),
                         Vector::Constant(1, 10.0), Vector::Zero(1));
}

bool contains(const std::string& s, const std::string& part) {
  return s.find(part) != std::string::npos;
}

TEST(IpoptStart, OverrideIsWhereIpoptStarts) {
  test::Quadratic q = half_plane_quadratic();
  const Vector start{{-0.5, 0.5}};
  const DesignResult r = solve_ipopt(q, {}, start);
  ASSERT_TRUE(r.ok()) << r.message;
  ASSERT_FALSE(q.f_points.empty());
  EXPECT_EQ(q.f_points.front(), start);   // inside the bounds by more than Ipopt's push
  EXPECT_EQ(q.start(), Vector::Zero(2));  // the problem's own start is untouched
  EXPECT_DOUBLE_EQ(r.start_objective, 4.5);
  EXPECT_TRUE(r.start_feasible);
  EXPECT_NEAR(r.design[0], 0.0, 1e-7);
  EXPECT_NEAR(r.design[1], 1.0, 1e-7);
}

TEST(IpoptStart, OverrideIsClippedIntoTheBounds) {
  test::Quadratic q = half_plane_quadratic();
  const DesignResult r = solve_ipopt(q, {}, Vector{{9.0, 0.0}});
  ASSERT_TRUE(r.ok()) << r.message;
  for (const Vector& x : q.f_points) EXPECT_LE(x[0], 5.0);
  // Evaluated at the clipped start (5, 0): 16 + 4, infeasible (5 > 1).
  EXPECT_DOUBLE_EQ(r.start_objective, 20.0);
  EXPECT_FALSE(r.start_feasible);
  EXPECT_NEAR(r.design[0], 0.0, 1e-7);
}

TEST(IpoptTracking, ConvergedRunKeepsItsEndPointWithoutWarning) {
  test::Quadratic q = half_plane_quadratic();
  const DesignResult r = solve_ipopt(q);
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_EQ(r.best_source, "final");
  EXPECT_FALSE(r.ended_worse);
  EXPECT_TRUE(r.warnings.empty());
  EXPECT_EQ(r.message, "Ipopt: optimal solution found");
  EXPECT_DOUBLE_EQ(r.objective, r.final_objective);
}

TEST(IpoptTracking, RunEndingWorseThanItsFeasibleStartReportsTheStart) {
  test::Quadratic q = bound_optimum_start();
  IpoptOptions o;
  o.max_iter = 1;
  const DesignResult r = solve_ipopt(q, o);
  ASSERT_TRUE(r.ok()) << r.message;  // accept_best_feasible
  EXPECT_TRUE(r.ended_worse);
  EXPECT_EQ(r.best_source, "start");
  EXPECT_EQ(r.design[0], 0.0);
  EXPECT_DOUBLE_EQ(r.objective, 1.0);
  EXPECT_GT(r.final_objective, 1.0);
  ASSERT_EQ(r.warnings.size(), 1u);
  EXPECT_TRUE(contains(r.warnings[0],
                       "Ipopt did not converge (maximum number of iterations "
                       "exceeded) and ended at 1.0002, worse than its feasible "
                       "start (1); the start is reported"))
      << r.warnings[0];
  EXPECT_TRUE(contains(r.message, r.warnings[0]));
}

TEST(IpoptTracking, WithoutAcceptingTheBestPointAFailedRunStaysFailed) {
  test::Quadratic q = bound_optimum_start();
  IpoptOptions o;
  o.max_iter = 1;
  o.accept_best_feasible = false;
  const DesignResult r = solve_ipopt(q, o);
  EXPECT_EQ(r.status, DesignStatus::failed);
  EXPECT_EQ(r.design.size(), 0);
  EXPECT_TRUE(contains(r.message, "maximum number of iterations exceeded")) << r.message;
}

TEST(IpoptTracking, RunEndingWorseThanAnIterateReportsTheIterate) {
  // From (2.2, 2.2) Ipopt's second iterate is worse than its first (the Rastrigin wells).
  test::Rastrigin p(Vector{{2.2, 2.2}});
  IpoptOptions o;
  o.max_iter = 2;
  const DesignResult r = solve_ipopt(p, o);
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_EQ(r.best_source, "iterate");
  EXPECT_TRUE(r.ended_worse);
  EXPECT_LT(r.objective, r.final_objective);
  EXPECT_LT(r.objective, r.start_objective);
  EXPECT_GE(r.design[0] + r.design[1], 0.5 - 1e-6);
  ASSERT_EQ(r.warnings.size(), 1u);
  EXPECT_TRUE(contains(r.warnings[0], "worse than the best feasible point it evaluated"))
      << r.warnings[0];
  // The binding report's multipliers belong to the end point, not to this design.
  for (const BindingEntry& b : r.binding) EXPECT_TRUE(std::isnan(b.multiplier)) << b.name;
}

/// f over the feasible points of the Rastrigin toy among `points` (inside the box, sum ≥ 0.5).
double best_feasible(test::Rastrigin& p, const std::vector<Vector>& points) {
  double best = INFINITY;
  for (const Vector& x : points) {
    const bool inside = (x.array() >= -2.5).all() && (x.array() <= 2.5).all();
    if (inside && x[0] + x[1] >= 0.5 - 1e-6) best = std::min(best, p.f(x));
  }
  return best;
}

TEST(IpoptTracking, NeverWorseThanAFeasiblePointItEvaluated) {
  for (int max_iter = 1; max_iter <= 12; ++max_iter) {
    test::Rastrigin p(Vector{{2.2, 2.2}});
    IpoptOptions o;
    o.max_iter = max_iter;
    const DesignResult r = solve_ipopt(p, o);
    ASSERT_TRUE(r.ok()) << max_iter << ": " << r.message;
    const std::vector<Vector> seen = p.f_points;
    EXPECT_LE(r.objective, best_feasible(p, seen) * (1 + 1e-9)) << max_iter;
    EXPECT_LE(r.objective, r.start_objective) << max_iter;
    EXPECT_DOUBLE_EQ(r.objective, p.f(r.design)) << max_iter;
  }
}

TEST(IpoptTracking, ConvergedRunEndingWorseThanItsStartReportsTheStart) {
  // The rig's case in small: Ipopt converges ("optimal") from the feasible (0.8, 0) with
  // f = 2.02 to a worse local minimum (3.90) across a Rastrigin ridge.
  test::Rastrigin p(Vector{{0.8, 0.0}});
  const DesignResult r = solve_ipopt(p);
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_EQ(r.optimiser_message, "Ipopt: optimal solution found");
  EXPECT_EQ(r.best_source, "start");
  EXPECT_EQ(r.design, Vector({{0.8, 0.0}}));
  EXPECT_DOUBLE_EQ(r.objective, r.start_objective);
  EXPECT_GT(r.final_objective, r.objective + 1.0);
  ASSERT_EQ(r.warnings.size(), 1u);
  EXPECT_EQ(r.message,
            "Ipopt: optimal solution found; Ipopt ended at 3.9, worse than its "
            "feasible start (2.02); the start is reported");
}

TEST(IpoptTracking, EpigraphProblemIsValuedWithTheBoundEliminated) {
  // min max((p − 1)², (p + 1)²/4) by t: p = 1/3, value 4/9, multipliers 1/3 and 2/3
  // (∇t + λ₀∇(r₀ − t) + λ₁∇(r₁ − t) = 0: λ₀ + λ₁ = 1, −4/3 λ₀ + 2/3 λ₁ = 0).
  for (int max_iter = 1; max_iter <= 10; ++max_iter) {
    test::MinMax p(-1.5);
    IpoptOptions o;
    o.max_iter = max_iter;
    const DesignResult r = solve_ipopt(p, o);
    ASSERT_TRUE(r.ok()) << max_iter << ": " << r.message;
    EXPECT_DOUBLE_EQ(r.start_objective, 6.25);
    EXPECT_LE(r.objective, r.start_objective) << max_iter;
    EXPECT_DOUBLE_EQ(r.objective, test::MinMax::peak(r.design[0])) << max_iter;
  }
  test::MinMax p(-1.5);
  const DesignResult r = solve_ipopt(p);
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_NEAR(r.design[0], 1.0 / 3, 1e-8);
  EXPECT_NEAR(r.objective, 4.0 / 9, 1e-8);
  ASSERT_EQ(r.binding.size(), 2u);
  EXPECT_NEAR(r.binding[0].multiplier, 1.0 / 3, 1e-6);
  EXPECT_NEAR(r.binding[1].multiplier, 2.0 / 3, 1e-6);
}

}  // namespace
}  // namespace tmdfe::optimise
