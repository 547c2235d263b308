// MUMPS inertia (Sturm counts) against dense eigenvalue counts and CHOLMOD's LDLᵀ.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include "solver/cholmod_solver.h"
#include "solver/modal_solver.h"
#include "solver/mumps_inertia.h"
#include "test_matrices.h"

namespace tmdfe::solver::test {
namespace {

Index dense_count_below(const SparseMatrix& K, const SparseMatrix& M, double sigma) {
  const Eigen::GeneralizedSelfAdjointEigenSolver<Matrix> es{Matrix(K), Matrix(M)};
  return static_cast<Index>((es.eigenvalues().array() < sigma).count());
}

TEST(MumpsInertia, CountsEqualDenseEigenvalueCountsAtShiftsBetweenEigenvalues) {
  const auto [K, M] = grid_problem(9, 7, 0.1, 0.13, 5);
  const Eigen::GeneralizedSelfAdjointEigenSolver<Matrix> es{Matrix(K), Matrix(M)};
  const Vector lam = es.eigenvalues();
  MumpsInertia mumps;
  mumps.analyze_pattern(SparseMatrix(K + M));
  for (Index j : {0, 1, 5, 20, 40, 62}) {
    // shifts midway between neighbours (and below the lowest, above the highest)
    const double sigma = j == 0 ? 0.5 * lam(0) : j == 62 ? 2 * lam(62) : 0.5 * (lam(j - 1) + lam(j));
    ASSERT_EQ(mumps.factorize(K, sigma, &M), InertiaStatus::success) << mumps.message();
    EXPECT_EQ(mumps.n_negative(), dense_count_below(K, M, sigma)) << "sigma " << sigma;
    EXPECT_EQ(mumps.n_negative(), sturm_count(K, M, sigma));  // CHOLMOD's simplicial LDLᵀ
  }
}

TEST(MumpsInertia, NeedsPivotingWhereCholmodHasNone) {
  // [0 1; 1 0] has eigenvalues ±1: no LDLᵀ without pivoting exists (zero first pivot).
  SparseMatrix A = from_triplets(2, {{0, 1, 1.0}, {1, 0, 1.0}});
  MumpsInertia mumps;
  ASSERT_EQ(mumps.factorize(A, 0.0, nullptr), InertiaStatus::success) << mumps.message();
  EXPECT_EQ(mumps.n_negative(), 1);
  CholmodSolver ldlt(FactorKind::simplicial_ldlt);
  ldlt.analyze_pattern(A);
  EXPECT_NE(ldlt.factorize(A), FactorStatus::success);
}

TEST(MumpsInertia, ShiftOnAnEigenvalueIsSingular) {
  // Free spring chain: λ = 0 is an eigenvalue (rigid translation), K itself is singular.
  const SparseMatrix K = chain_stiffness(12, 3.0, false);
  SparseMatrix M(12, 12);
  M.setIdentity();
  MumpsInertia mumps;
  mumps.analyze_pattern(SparseMatrix(K + M));
  EXPECT_EQ(mumps.factorize(K, 0.0, &M), InertiaStatus::singular);
  EXPECT_EQ(mumps.factorize(K, -1e-3, &M), InertiaStatus::success);
  EXPECT_EQ(mumps.n_negative(), 0);
  EXPECT_EQ(mumps.factorize(K, 1e-3, &M), InertiaStatus::success);
  EXPECT_EQ(mumps.n_negative(), 1);
}

TEST(MumpsInertia, RejectsEntriesOutsideThePattern) {
  const SparseMatrix K = chain_stiffness(5, 1.0, true);
  SparseMatrix D(5, 5);
  D.setIdentity();
  MumpsInertia mumps;
  mumps.analyze_pattern(D);
  EXPECT_THROW(mumps.factorize(K, 0.0, nullptr), std::invalid_argument);
}

}  // namespace
}  // namespace tmdfe::solver::test
