// The dense small-model path of solve_modes against the Lanczos path and closed forms.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "solver/modal_solver.h"
#include "test_matrices.h"

namespace tmdfe::solver {
namespace {

TEST(DenseModes, LightSpringHeavyTipKeepsAllDigitsOfTheLowMode) {
  // Two DOFs: a stiff, nearly massless spring element (k1, m1) in series with a soft spring
  // (k2) carrying a heavy tip mass m2: the automatic shift scales with k1/m1, far above λ₁.
  const double k1 = 1e7, m1 = 1e-6, k2 = 2e4, m2 = 0.65;
  const SparseMatrix K = test::from_triplets(2, {{0, 0, k1 + k2}, {0, 1, -k2}, {1, 0, -k2}, {1, 1, k2}});
  const SparseMatrix M = test::from_triplets(2, {{0, 0, m1}, {1, 1, m2}});
  ModalOptions opt;
  opt.n_modes = 2;
  const ModalResult r = solve_modes(K, M, opt);
  ASSERT_EQ(r.status, ModalStatus::success);
  // det(K − λM) = 0: m1 m2 λ² − (m1 k2 + m2 (k1 + k2)) λ + k1 k2 = 0; the small root by the
  // cancellation-free form 2c / (b + √(b² − 4ac)).
  const double a = m1 * m2, b = m1 * k2 + m2 * (k1 + k2), c = k1 * k2;
  const double lambda1 = 2 * c / (b + std::sqrt(b * b - 4 * a * c));
  EXPECT_NEAR(r.eigenvalues(0), lambda1, 1e-12 * lambda1);
}

TEST(DenseModes, AgreesWithLanczosOnAGrid) {
  const auto [K, M] = test::grid_problem(12, 12, 0.1, 0.12, 7u);  // 144 DOF
  ModalOptions dense, lanczos;
  dense.n_modes = lanczos.n_modes = 10;
  lanczos.dense_limit = 0;
  const ModalResult a = solve_modes(K, M, dense), b = solve_modes(K, M, lanczos);
  ASSERT_EQ(a.status, ModalStatus::success) << a.message;
  ASSERT_EQ(b.status, ModalStatus::success) << b.message;
  for (int i = 0; i < 10; ++i) {
    EXPECT_NEAR(a.eigenvalues(i) / b.eigenvalues(i), 1.0, 1e-10) << i;
    EXPECT_NEAR(std::abs(a.modes.col(i).dot(M * b.modes.col(i))), 1.0, 1e-8) << i;
    EXPECT_LT(a.relative_residuals(i), 1e-10) << i;
  }
}

TEST(DenseModes, FreeChainEveryModeIncludingTheRigidOne) {
  // Free chain of n unit masses: λ_j = 4k sin²(jπ/2n), j = 0..n−1; ask for all n.
  const Index n = 8;
  const SparseMatrix K = test::chain_stiffness(n, 100.0, false);
  SparseMatrix M(n, n);
  M.setIdentity();
  ModalOptions o;
  o.n_modes = static_cast<int>(n);
  const ModalResult r = solve_modes(K, M, o);
  ASSERT_EQ(r.status, ModalStatus::success) << r.message;
  ASSERT_EQ(r.eigenvalues.size(), n);
  for (Index j = 0; j < n; ++j) {
    const double exact = 400.0 * std::pow(std::sin(j * std::numbers::pi / (2.0 * n)), 2);
    EXPECT_NEAR(r.eigenvalues(j), exact, 1e-10 * 400.0) << j;
  }
}

TEST(DenseModes, BandFromZeroKeepsTheRigidMode) {
  const Index n = 8;
  const SparseMatrix K = test::chain_stiffness(n, 100.0, false);
  SparseMatrix M(n, n);
  M.setIdentity();
  ModalOptions band;
  band.band_hz_max = std::sqrt(400.0) / (2 * std::numbers::pi);  // above every mode
  const ModalResult r = solve_modes(K, M, band);
  ASSERT_EQ(r.status, ModalStatus::success) << r.message;
  EXPECT_EQ(r.eigenvalues.size(), n);
  EXPECT_LT(std::abs(r.eigenvalues(0)), 1e-9);
}

TEST(DenseModes, MasslessDofsGiveNoInfiniteModesAndBandSelects) {
  // Chain of 6 with the odd DOFs massless: 3 finite modes, equal to the statically
  // condensed problem's.
  const Index n = 6;
  const SparseMatrix K = test::chain_stiffness(n, 50.0, true);
  std::vector<Triplet> t;
  for (Index i = 0; i < n; i += 2) t.emplace_back(i, i, 2.0);
  SparseMatrix M = test::from_triplets(n, t);
  ModalOptions all;
  all.n_modes = 6;
  const ModalResult r = solve_modes(K, M, all);
  ASSERT_EQ(r.status, ModalStatus::success) << r.message;
  ASSERT_EQ(r.eigenvalues.size(), 3);
  const Matrix Kd(K);
  std::vector<Index> m_dofs = {0, 2, 4}, s_dofs = {1, 3, 5};
  Matrix Kmm(3, 3), Kms(3, 3), Kss(3, 3);
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) {
      Kmm(a, b) = Kd(m_dofs[a], m_dofs[b]);
      Kms(a, b) = Kd(m_dofs[a], s_dofs[b]);
      Kss(a, b) = Kd(s_dofs[a], s_dofs[b]);
    }
  const Matrix Kc = Kmm - Kms * Kss.inverse() * Kms.transpose();
  Eigen::SelfAdjointEigenSolver<Matrix> es(Kc / 2.0);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(r.eigenvalues(i) / es.eigenvalues()(i), 1.0, 1e-10);
  ModalOptions band;
  const double f1 = std::sqrt(es.eigenvalues()(1)) / (2 * std::numbers::pi);
  band.band_hz_min = 0.99 * f1;
  band.band_hz_max = 1.01 * f1;
  const ModalResult b = solve_modes(K, M, band);
  ASSERT_EQ(b.eigenvalues.size(), 1);
  EXPECT_NEAR(b.frequencies_hz(0) / f1, 1.0, 1e-10);
}

TEST(DenseModes, MechanismNamesTheDof) {
  // DOF 3 has neither stiffness nor mass.
  std::vector<Triplet> tk = {{0, 0, 2.0}, {1, 1, 2.0}, {2, 2, 2.0}, {0, 1, -1.0}, {1, 0, -1.0}};
  const SparseMatrix K = test::from_triplets(4, tk);
  std::vector<Triplet> tm = {{0, 0, 1.0}, {1, 1, 1.0}, {2, 2, 1.0}};
  const ModalResult r = solve_modes(K, test::from_triplets(4, tm), ModalOptions{});
  EXPECT_EQ(r.status, ModalStatus::factorization_failed);
  EXPECT_EQ(r.failed_dof, 3);
}

}  // namespace
}  // namespace tmdfe::solver
