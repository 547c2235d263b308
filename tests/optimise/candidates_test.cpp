// The candidate set of best-point tracking: feasibility (bounds up to rounding, constraints
// within the tolerance), and the merit that prices a violation within the tolerance at the
// end point's multipliers, so that a point "better" only by using the tolerance on an active
// constraint does not win.
#include "optimise/candidates.h"

#include <gtest/gtest.h>

#include "toy_problems.h"

namespace tmdfe::optimise {
namespace {

/// min (x₀ − 1)² + (x₁ − 2)² s.t. x₀ + x₁ ≤ 1 on [−5, 5]²: (0, 1), λ = 2.
test::Quadratic half_plane() {
  test::Quadratic q(Vector{{1.0, 2.0}}, Vector::Ones(2), Vector::Constant(2, -5.0),
                    Vector::Constant(2, 5.0), Vector::Zero(2));
  q.constrain(Vector::Ones(2), -1e20, 1.0);
  return q;
}

TEST(Candidates, FeasibleInsideTheBoundsAndWithinTheConstraintTolerance) {
  test::Quadratic q = half_plane();
  CandidateSet set(q, 1e-6);
  const auto g = [&](const Vector& x) { return q.g(x); };
  const Vector in{{0.0, 1.0 + 5e-7}}, over{{0.0, 1.0 + 2e-6}}, outside{{-5.0 - 1e-8, 0.0}};
  EXPECT_TRUE(set.offer(in, q.f(in), g(in), false));
  EXPECT_FALSE(set.offer(over, q.f(over), g(over), false));
  EXPECT_FALSE(set.offer(outside, q.f(outside), g(outside), false));  // Ipopt's relaxed bound
  EXPECT_FALSE(set.offer(in, std::nan(""), g(in), false));
  EXPECT_EQ(set.all().size(), 1u);
  EXPECT_EQ(set.find(in), 0);
  EXPECT_EQ(set.find(over), -1);
}

TEST(Candidates, ViolationWithinTheToleranceIsPricedAtTheMultipliers) {
  // At (−2e-7, 1 + 6e-7) the constraint is violated by 4e-7 (within the tolerance) and f is
  // lower than at the optimum by 8e-7 = λ·4e-7 to first order: priced at λ = 2 it is no
  // longer better (its second-order terms are positive).
  test::Quadratic q = half_plane();
  CandidateSet set(q, 1e-6);
  const Vector opt{{0.0, 1.0}}, cheat{{-2e-7, 1.0 + 6e-7}};
  set.offer(opt, q.f(opt), q.g(opt), false);
  set.offer(cheat, q.f(cheat), q.g(cheat), false);
  ASSERT_LT(q.f(cheat), q.f(opt));
  const BestCandidate unpriced = best_candidate(q, set, nullptr, 5);
  EXPECT_EQ(unpriced.index, 1);
  Multipliers m;
  m.lambda = Vector::Constant(1, 2.0);
  m.z_lower = m.z_upper = Vector::Zero(2);
  const BestCandidate priced = best_candidate(q, set, &m, 5);
  EXPECT_EQ(priced.index, 0);
  EXPECT_DOUBLE_EQ(priced.value, 2.0);
  EXPECT_NEAR(violation_price(q, cheat, q.g(cheat), &m), 2 * 4e-7, 1e-15);
}

TEST(Candidates, EpigraphCandidatesAreValuedWithTheBoundEliminated) {
  // Ranked by t, valued by objective_at: a loose t (5) at p = 1/3 loses to t = 1 at p = 0
  // by f, but is the better design (4/9 < 1) once t is eliminated, when it is re-scored.
  test::MinMax p(0.0);
  CandidateSet set(p, 1e-6);
  const Vector tight{{0.0, 1.0}}, loose{{1.0 / 3, 5.0}};
  set.offer(tight, p.f(tight), p.g(tight), false);
  set.offer(loose, p.f(loose), p.g(loose), false);
  EXPECT_EQ(best_candidate(p, set, nullptr, 1).index, 0);  // only the best by f re-scored
  const BestCandidate b = best_candidate(p, set, nullptr, 2);
  EXPECT_EQ(b.index, 1);
  EXPECT_NEAR(b.value, 4.0 / 9, 1e-15);
}

}  // namespace
}  // namespace tmdfe::optimise
