// Eigenvalue sensitivities vs central finite differences (simple and repeated eigenvalues)
// and MAC pairing.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <numbers>
#include <random>

#include "solver/modal_sensitivity.h"
#include "test_matrices.h"

namespace tmdfe::solver::test {
namespace {

/// Dense generalised eigen solution, ascending, mass-normalised.
std::pair<Vector, Matrix> eig(const SparseMatrix& K, const SparseMatrix& M) {
  const Eigen::GeneralizedSelfAdjointEigenSolver<Matrix> es{Matrix(K), Matrix(M)};
  return {es.eigenvalues(), es.eigenvectors()};
}

SparseMatrix random_diagonal(Index n, unsigned seed, double lo, double hi) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(lo, hi);
  std::vector<Triplet> t;
  for (Index i = 0; i < n; ++i) t.emplace_back(i, i, u(rng));
  return from_triplets(n, t);
}

/// 5-point Laplacian on an n × n grid (Dirichlet), unit spacing, identity mass: eigenvalues
/// 4 sin²(iπ/2(n+1)) + 4 sin²(jπ/2(n+1)), exactly double for i ≠ j.
SparseMatrix square_laplacian(Index n) {
  std::vector<Triplet> t;
  auto id = [n](Index i, Index j) { return j * n + i; };
  for (Index j = 0; j < n; ++j) {
    for (Index i = 0; i < n; ++i) {
      t.emplace_back(id(i, j), id(i, j), 4.0);
      if (i + 1 < n) t.emplace_back(id(i, j), id(i + 1, j), -1.0), t.emplace_back(id(i + 1, j), id(i, j), -1.0);
      if (j + 1 < n) t.emplace_back(id(i, j), id(i, j + 1), -1.0), t.emplace_back(id(i, j + 1), id(i, j), -1.0);
    }
  }
  return from_triplets(n * n, t);
}

TEST(ModalSensitivity, SimpleEigenvaluesMatchCentralDifferences) {
  const auto [K0, M0] = grid_problem(7, 6, 0.1, 0.12, 3);
  const Index n = K0.rows();
  const SparseMatrix dK = random_diagonal(n, 11, 0.0, 50.0);
  const SparseMatrix dM = random_diagonal(n, 12, 0.0, 2e-3);
  const auto [lam, phi] = eig(K0, M0);
  const EigenSensitivity s = eigen_sensitivity(lam, phi, dK, dM);
  const double h = 1e-4;
  const auto [lp, vp] = eig(SparseMatrix(K0 + h * dK), SparseMatrix(M0 + h * dM));
  const auto [lm, vm] = eig(SparseMatrix(K0 - h * dK), SparseMatrix(M0 - h * dM));
  for (Index i = 0; i < n; ++i) {
    ASSERT_EQ(s.cluster[i], -1);
    const double fd = (lp(i) - lm(i)) / (2 * h);
    EXPECT_NEAR(s.dlambda(i), fd, 1e-6 * std::abs(fd) + 1e-9 * lam(n - 1)) << "mode " << i;
  }
  // df/dp = dλ/dp / (8π² f)
  const double f0 = std::sqrt(lam(0)) / (2 * std::numbers::pi);
  EXPECT_NEAR(s.dfreq_hz(0), s.dlambda(0) / (8 * std::numbers::pi * std::numbers::pi * f0), 1e-12 * std::abs(s.dfreq_hz(0)));
}

TEST(ModalSensitivity, RepeatedEigenvaluesGiveTheBranchSlopes) {
  const Index n = 6;
  const SparseMatrix K0 = square_laplacian(n);
  SparseMatrix M0(n * n, n * n);
  M0.setIdentity();
  const auto [lam, phi] = eig(K0, M0);
  ASSERT_NEAR(lam(1), lam(2), 1e-12);  // (1,2) and (2,1): a double eigenvalue
  // Stiffen a few DOFs off the grid's symmetry lines: the double eigenvalues split.
  std::vector<Triplet> t = {{1, 1, 0.7}, {8, 8, 0.3}, {15, 15, 0.5}};
  const SparseMatrix dK = from_triplets(n * n, t);
  const EigenSensitivity s = eigen_sensitivity(lam, phi, dK, SparseMatrix());
  ASSERT_GE(s.cluster[1], 0);
  ASSERT_EQ(s.cluster[1], s.cluster[2]);
  // One-sided differences: for p > 0 the sorted eigenvalues follow the sorted slopes.
  const double h = 1e-6;
  const auto [lp, vp] = eig(SparseMatrix(K0 + h * dK), M0);
  for (Index i = 0; i < n * n; ++i) {
    const double fd = (lp(i) - lam(i)) / h;
    EXPECT_NEAR(s.dlambda(i), fd, 1e-4 * std::max(1.0, std::abs(fd))) << "mode " << i;
  }
  // The single-branch formula on an arbitrary basis of the pair would give its diagonal,
  // which in general is not a branch slope: the cluster treatment matters here.
  const double d11 = phi.col(1).dot(dK * phi.col(1)), d22 = phi.col(2).dot(dK * phi.col(2));
  EXPECT_GT(std::abs(std::min(d11, d22) - s.dlambda(1)) + std::abs(std::max(d11, d22) - s.dlambda(2)),
            1e-6);
}

TEST(ModalSensitivity, MacPairsPermutedAndSignFlippedModes) {
  const auto [K, M] = grid_problem(5, 4, 0.1, 0.1, 9);
  const auto [lam, phi] = eig(K, M);
  Matrix B(phi.rows(), 4);
  B << -phi.col(3), phi.col(0), phi.col(2), -phi.col(1);
  const Matrix mac = mac_matrix(phi.leftCols(4), B, M);
  for (Index i = 0; i < 4; ++i) {
    for (Index j = 0; j < 4; ++j) EXPECT_NEAR(mac(i, j), (i == 0 && j == 1) || (i == 1 && j == 3) || (i == 2 && j == 2) || (i == 3 && j == 0) ? 1.0 : 0.0, 1e-10);
  }
  const std::vector<Index> pair = pair_by_mac(mac, 0.9);
  EXPECT_EQ(pair, (std::vector<Index>{1, 3, 2, 0}));
  // Unweighted MAC of a vector with itself is 1; orthogonality only holds through M.
  EXPECT_NEAR(mac_matrix(phi.col(0), phi.col(0))(0, 0), 1.0, 1e-14);
  EXPECT_EQ(pair_by_mac(Matrix::Zero(2, 2), 0.5), (std::vector<Index>{-1, -1}));
}

}  // namespace
}  // namespace tmdfe::solver::test
