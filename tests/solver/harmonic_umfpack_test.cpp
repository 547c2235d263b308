#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "common/error.h"
#include "solver/umfpack_solver.h"

namespace tmdfe::solver {
namespace {

/// Random unsymmetric complex sparse matrix: ~density fill plus a diagonal large enough to be
/// comfortably non-singular (seeded).
ComplexSparse random_complex(Index n, double density, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::uniform_real_distribution<double> pick(0.0, 1.0);
  std::vector<Eigen::Triplet<Complex, Index>> t;
  for (Index j = 0; j < n; ++j) {
    for (Index i = 0; i < n; ++i) {
      if (i == j || pick(rng) < density) t.emplace_back(i, j, Complex(u(rng), u(rng)));
    }
    t.emplace_back(j, j, Complex(3.0 + u(rng), u(rng)));
  }
  ComplexSparse a(n, n);
  a.setFromTriplets(t.begin(), t.end());
  a.makeCompressed();
  return a;
}

ComplexMatrix random_rhs(Index n, Index cols, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  ComplexMatrix b(n, cols);
  for (Index j = 0; j < cols; ++j)
    for (Index i = 0; i < n; ++i) b(i, j) = Complex(u(rng), u(rng));
  return b;
}

TEST(UmfpackSolver, SolveMatchesDenseComplexLu) {
  for (unsigned seed : {1u, 2u, 3u}) {
    const Index n = 250;
    const ComplexSparse a = random_complex(n, 0.03, seed);
    const ComplexMatrix b = random_rhs(n, 3, seed + 100);
    UmfpackSolver lu;
    ASSERT_EQ(lu.compute(a), HarmonicStatus::success);
    EXPECT_GT(lu.rcond(), 0.0);
    const ComplexMatrix x = lu.solve(b);
    const ComplexMatrix x_dense = ComplexMatrix(a).partialPivLu().solve(b);
    EXPECT_LT((x - x_dense).norm() / x_dense.norm(), 1e-12) << "seed " << seed;
    EXPECT_LT((a * x - b).norm() / b.norm(), 1e-13);
  }
}

TEST(UmfpackSolver, SymbolicAnalysisIsReusedForNewValues) {
  const Index n = 180;
  const ComplexSparse a1 = random_complex(n, 0.04, 7);
  // Same pattern, different values: A2 = A1 with every value rotated and rescaled per column.
  ComplexSparse a2 = a1;
  std::mt19937 rng(8);
  std::uniform_real_distribution<double> u(0.5, 2.0);
  for (Index k = 0; k < a2.nonZeros(); ++k) a2.valuePtr()[k] *= Complex(u(rng), u(rng) - 1.0);
  for (Index j = 0; j < n; ++j) a2.coeffRef(j, j) += 5.0;
  const ComplexMatrix b = random_rhs(n, 2, 9);

  UmfpackSolver lu;
  ASSERT_EQ(lu.analyze_pattern(a1), HarmonicStatus::success);
  for (const ComplexSparse* a : {&a1, static_cast<const ComplexSparse*>(&a2), &a1}) {
    ASSERT_EQ(lu.factorize(*a), HarmonicStatus::success);
    const ComplexMatrix x_dense = ComplexMatrix(*a).partialPivLu().solve(b);
    EXPECT_LT((lu.solve(b) - x_dense).norm() / x_dense.norm(), 1e-12);
  }
  EXPECT_EQ(lu.n_symbolic(), 1);
  EXPECT_EQ(lu.n_numeric(), 3);
}

TEST(UmfpackSolver, DifferentPatternIsAMisuse) {
  const ComplexSparse a = random_complex(50, 0.05, 11);
  const ComplexSparse b = random_complex(50, 0.05, 12);
  UmfpackSolver lu;
  ASSERT_EQ(lu.analyze_pattern(a), HarmonicStatus::success);
  EXPECT_THROW(lu.factorize(b), InternalError);
}

TEST(UmfpackSolver, ReportsSingularAndUnanalysed) {
  UmfpackSolver fresh;
  const ComplexSparse a = random_complex(40, 0.05, 13);
  EXPECT_EQ(fresh.factorize(a), HarmonicStatus::failed);

  // Column 5 zeroed numerically (pattern kept): an exactly singular matrix.
  ComplexSparse s = a;
  for (ComplexSparse::InnerIterator it(s, 5); it; ++it) it.valueRef() = 0.0;
  UmfpackSolver lu;
  EXPECT_EQ(lu.compute(s), HarmonicStatus::singular);
  EXPECT_EQ(lu.status(), HarmonicStatus::singular);
  // The same object recovers on a regular matrix of the same pattern.
  EXPECT_EQ(lu.factorize(a), HarmonicStatus::success);

  ComplexSparse bad = a;
  bad.valuePtr()[0] = Complex(std::numeric_limits<double>::quiet_NaN(), 0.0);
  EXPECT_EQ(lu.factorize(bad), HarmonicStatus::failed);
}

}  // namespace
}  // namespace tmdfe::solver
