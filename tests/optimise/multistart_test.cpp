// Multi-start Ipopt and its space-filling starts: the points are deterministic, strictly
// inside the box and stratified like a Halton sequence; multi-start finds the global minimum
// of a multimodal toy that Ipopt from a bad start misses; ties go to the earlier start;
// auxiliaries are completed; a run where no start solves says so.
#include "optimise/multistart.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "toy_problems.h"

namespace tmdfe::optimise {
namespace {

TEST(SpaceFilling, DeterministicStrictlyInsideAndSeedDependent) {
  const Vector lo{{-1.0, 1e-6, 0.0}}, hi{{1.0, 1.0, 20.0}};
  const std::vector<VariableTransform> t = {VariableTransform::linear, VariableTransform::log,
                                            VariableTransform::linear};
  const auto a = space_filling_points(lo, hi, 50, 7, t);
  const auto b = space_filling_points(lo, hi, 50, 7, t);
  const auto c = space_filling_points(lo, hi, 50, 8, t);
  ASSERT_EQ(a.size(), 50u);
  int differ = 0;
  for (size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(a[k], b[k]);
    differ += a[k] != c[k];
    EXPECT_TRUE((a[k].array() > lo.array()).all() && (a[k].array() < hi.array()).all()) << k;
  }
  EXPECT_GT(differ, 0);  // base 2 has no scrambling freedom; bases 3 and 5 do
}

TEST(SpaceFilling, EachDimensionIsStratifiedLikeHalton) {
  // Points 1..b² of the radical inverse in base b fill the b² cells of width 1/b² once each
  // (digit permutations keep this); log dimensions in ln x.
  const Vector lo{{0.0, 1e-3, 0.0}}, hi{{1.0, 1e3, 1.0}};
  const std::vector<VariableTransform> t = {VariableTransform::linear, VariableTransform::log,
                                            VariableTransform::linear};
  const int bases[] = {2, 3, 5};
  for (Index i = 0; i < 3; ++i) {
    const int n = bases[i] * bases[i];
    std::set<int> cells;
    for (const Vector& x : space_filling_points(lo, hi, n, 3, t)) {
      const double u = i == 1 ? (std::log(x[i]) - std::log(1e-3)) / std::log(1e6) : x[i];
      cells.insert(static_cast<int>(std::floor(u * n + 1e-9)));  // u = m/b² exactly, mostly
    }
    EXPECT_EQ(static_cast<int>(cells.size()), n) << "dimension " << i;
  }
}

TEST(SpaceFilling, InfiniteOrNonPositiveLogBoxIsAnInputError) {
  EXPECT_THROW(space_filling_points(Vector{{0.0}}, Vector{{1e20}}, 4, 1), InputError);
  EXPECT_THROW(space_filling_points(Vector{{0.0}}, Vector{{1.0}}, 4, 1, {VariableTransform::log}),
               InputError);
}

/// The Rastrigin toy's constrained global minimum: Ipopt from inside its well near (1, 0),
/// checked against a grid (no feasible grid point is lower).
double rastrigin_reference(Vector* at) {
  test::Rastrigin p(Vector{{1.0, 0.0}});
  const DesignResult r = solve_ipopt(p);
  EXPECT_TRUE(r.ok()) << r.message;
  for (double x0 = -2.5; x0 <= 2.5; x0 += 0.01) {
    for (double x1 = -2.5; x1 <= 2.5; x1 += 0.01) {
      if (x0 + x1 >= 0.5) {
        EXPECT_GE(p.f(Vector{{x0, x1}}), r.objective - 1e-12);
      }
    }
  }
  *at = r.design;
  return r.objective;
}

TEST(MultiStart, FindsTheGlobalMinimumThatABadStartMisses) {
  Vector x_ref;
  const double f_ref = rastrigin_reference(&x_ref);
  EXPECT_NEAR(x_ref[0], 0.95, 0.05);
  EXPECT_NEAR(x_ref[1], 0.0, 1e-6);
  test::Rastrigin p(Vector{{2.2, 2.2}});
  const DesignResult single = solve_ipopt(p);
  ASSERT_TRUE(single.ok()) << single.message;
  EXPECT_GT(single.objective, f_ref + 1.0);  // a local minimum near (1, 1)

  std::vector<StartPoint> starts = {{"bad", Vector{{2.2, 2.2}}}};
  for (StartPoint& s : space_filling_starts(p, 16, 1)) starts.push_back(std::move(s));
  const MultiStartResult m = solve_multistart(p, starts, {});
  ASSERT_TRUE(m.ok()) << m.best.message;
  EXPECT_NEAR(m.best.objective, f_ref, 1e-9);
  EXPECT_NEAR((m.best.design - x_ref).norm(), 0.0, 1e-6);
  EXPECT_GT(m.best_index, 0);
  ASSERT_EQ(m.starts.size(), 17u);
  EXPECT_EQ(m.starts[0].label, "bad");
  EXPECT_EQ(m.starts[1].label, "space-filling 1");
  EXPECT_NEAR(m.starts[0].objective, single.objective, 1e-9);
  int values = 0, gradients = 0;
  for (const StartOutcome& o : m.starts) {
    values += o.value_evaluations;
    gradients += o.gradient_evaluations;
    EXPECT_EQ(o.evaluations, o.value_evaluations + o.gradient_evaluations);
    if (o.status == DesignStatus::solved) {
      EXPECT_GE(o.objective, m.best.objective - 1e-12);
    }
  }
  EXPECT_EQ(m.total_value_evaluations, values);
  EXPECT_EQ(m.total_gradient_evaluations, gradients);
  EXPECT_GT(m.seconds, 0);
}

TEST(MultiStart, TiesGoToTheEarlierStart) {
  test::Quadratic q(Vector{{1.0, 2.0}}, Vector::Ones(2), Vector::Constant(2, -5.0),
                    Vector::Constant(2, 5.0), Vector::Zero(2));
  const MultiStartResult m =
      solve_multistart(q, {{"a", Vector{{0.5, 0.5}}}, {"b", Vector{{0.5, 0.5}}}}, {});
  ASSERT_TRUE(m.ok());
  EXPECT_EQ(m.best_index, 0);
}

TEST(MultiStart, EpigraphStartsAreCompleted) {
  test::MinMax p(-1.5);
  const MultiStartResult m =
      solve_multistart(p, {{"left", Vector{{-1.9}}}, {"right", Vector{{1.9}}}}, {});
  ASSERT_TRUE(m.ok()) << m.best.message;
  EXPECT_DOUBLE_EQ(m.starts[0].start_objective, test::MinMax::peak(-1.9));
  EXPECT_DOUBLE_EQ(m.starts[1].start_objective, test::MinMax::peak(1.9));
  EXPECT_TRUE(m.starts[0].feasible_start);
  EXPECT_NEAR(m.best.design[0], 1.0 / 3, 1e-7);
}

TEST(MultiStart, NoStartSolvingSaysSo) {
  test::Quadratic q(Vector{{1.0, 2.0}}, Vector::Ones(2), Vector::Zero(2), Vector::Ones(2),
                    Vector::Constant(2, 0.5));
  q.constrain(Vector::Ones(2), 5.0, 1e20);  // x₀ + x₁ ≥ 5 on [0, 1]²
  const MultiStartResult m =
      solve_multistart(q, {{"a", Vector{{0.2, 0.2}}}, {"b", Vector{{0.8, 0.8}}}}, {});
  EXPECT_FALSE(m.ok());
  EXPECT_EQ(m.best_index, -1);
  EXPECT_EQ(m.best.message.rfind("multi-start: none of 2 starts gave a design; first start: ", 0),
            0u)
      << m.best.message;
  EXPECT_THROW(m.best.require_design(), NumericalError);
}

}  // namespace
}  // namespace tmdfe::optimise
