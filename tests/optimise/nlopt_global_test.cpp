// NLopt's global methods over the Problem interface, on the multimodal Rastrigin toy with a
// constraint that cuts off its unconstrained minimum: each finds the constrained global
// minimum that Ipopt from a bad start misses, reports a feasible design, counts its
// evaluations within the budget, and is deterministic for a seed.
#include "optimise/nlopt_global.h"

#include <gtest/gtest.h>

#include <cmath>

#include "optimise/ipopt_adapter.h"
#include "toy_problems.h"

namespace tmdfe::optimise {
namespace {

double reference(Vector* at) {
  test::Rastrigin p(Vector{{1.0, 0.0}});
  const DesignResult r = solve_ipopt(p);
  EXPECT_TRUE(r.ok()) << r.message;
  *at = r.design;
  return r.objective;
}

struct Case {
  NloptGlobal method;
  int budget;
  double tol;  ///< on the objective (DIRECT and ISRES sample; MLSL's local searches converge)
};

TEST(NloptGlobal, EachMethodFindsTheConstrainedGlobalMinimum) {
  Vector x_ref;
  const double f_ref = reference(&x_ref);
  test::Rastrigin bad(Vector{{2.2, 2.2}});
  const DesignResult local = solve_ipopt(bad);
  ASSERT_TRUE(local.ok());
  EXPECT_GT(local.objective, f_ref + 1.0);
  for (const Case& c :
       {Case{NloptGlobal::mlsl_lds, 3000, 1e-7}, Case{NloptGlobal::direct_l, 3000, 1e-4},
        Case{NloptGlobal::isres, 6000, 1e-3}}) {
    test::Rastrigin p(Vector{{2.2, 2.2}});
    const DesignResult r = solve_nlopt_global(p, c.method, c.budget, 42);
    ASSERT_TRUE(r.ok()) << to_string(c.method) << ": " << r.message;
    EXPECT_NEAR(r.objective, f_ref, c.tol) << to_string(c.method) << ": " << r.message;
    EXPECT_GE(r.objective, f_ref - 1e-9) << to_string(c.method);  // a feasible point
    EXPECT_GE(r.design[0] + r.design[1], 0.5 - 1e-6) << to_string(c.method);
    EXPECT_NEAR((r.design - x_ref).norm(), 0.0, 0.05) << to_string(c.method);
    EXPECT_LE(r.iterations, c.budget + 5) << to_string(c.method);
    EXPECT_EQ(r.iterations, r.n_objective_evaluations + r.n_gradient_evaluations);
    EXPECT_GT(r.iterations, 0);
  }
}

TEST(NloptGlobal, SameSeedSameResult) {
  test::Rastrigin a(Vector{{2.2, 2.2}}), b(Vector{{2.2, 2.2}});
  const DesignResult ra = solve_nlopt_global(a, NloptGlobal::isres, 500, 3);
  const DesignResult rb = solve_nlopt_global(b, NloptGlobal::isres, 500, 3);
  ASSERT_TRUE(ra.ok() && rb.ok());
  EXPECT_EQ(ra.design, rb.design);
}

TEST(NloptGlobal, EpigraphProblemIsSearchedOverItsSolution) {
  // min max((p − 1)², (p + 1)²/4): p = 1/3, value 4/9.
  for (const NloptGlobal m : {NloptGlobal::mlsl_lds, NloptGlobal::direct_l, NloptGlobal::isres}) {
    test::MinMax p(-1.5);
    const DesignResult r = solve_nlopt_global(p, m, 2000, 1);
    ASSERT_TRUE(r.ok()) << to_string(m) << ": " << r.message;
    EXPECT_NEAR(r.design[0], 1.0 / 3, 1e-2) << to_string(m);
    EXPECT_NEAR(r.objective, 4.0 / 9, 1e-3) << to_string(m);
    EXPECT_DOUBLE_EQ(r.objective, test::MinMax::peak(r.design[0])) << to_string(m);
  }
}

}  // namespace
}  // namespace tmdfe::optimise
