#include "solver/self_checks.h"

#include <gtest/gtest.h>

#include <complex>

#include "solver/harmonic_solver.h"
#include "test_matrices.h"

namespace tmdfe::solver {
namespace {

TEST(SelfChecks, BackwardErrorOfAnExactSolutionIsZeroAndOfAPerturbedOneItsSize) {
  // D = diag(2, 4i), f = (2, 4i): q = (1, 1) exactly.
  ComplexSparse D(2, 2);
  D.insert(0, 0) = 2.0;
  D.insert(1, 1) = Complex(0, 4);
  Eigen::VectorXcd q(2), f(2);
  q << 1.0, 1.0;
  f << 2.0, Complex(0, 4);
  EXPECT_EQ(backward_error(D, q, f), 0.0);
  // q₀ off by 1e-6: residual 2e-6, ‖D‖∞ = 4, ‖q‖∞ ≈ 1, ‖f‖∞ = 4 → η ≈ 2e-6 / 8.
  q(0) += 1e-6;
  EXPECT_NEAR(backward_error(D, q, f), 2e-6 / (4 * (1 + 1e-6) + 4), 1e-15);
}

TEST(SelfChecks, MassOrthogonalityErrorOfModes) {
  const auto [k, m] = test::grid_problem(6, 5, 1.0, 0.85, 7);
  const ModalResult r = solve_modes(k, m, ModalOptions{});
  ASSERT_EQ(r.status, ModalStatus::success);
  EXPECT_LT(mass_orthogonality_error(r.modes, m), 1e-12);
  Matrix skewed = r.modes;
  skewed.col(1) += 1e-4 * skewed.col(0);
  // φ₀ᵀMφ₁ = 1e-4 (and φ₁ᵀMφ₁ − 1 = 1e-8): the largest entry is the coupling.
  EXPECT_NEAR(mass_orthogonality_error(skewed, m), 1e-4, 1e-10);
}

TEST(SelfChecks, HarmonicBackwardErrorsOfTheDirectSolveAreAtRoundingLevel) {
  const auto [k, m] = test::grid_problem(8, 6, 1.0, 0.85, 3);
  DynamicSystem sys{k, m, SparseMatrix(0.01 * k), SparseMatrix(), SparseMatrix()};
  HarmonicDriverOptions o;
  o.method = HarmonicMethod::direct;
  HarmonicDriver driver(sys, o);
  const Index n = k.rows();
  const HarmonicLoadFunction F = [n](double) { return Eigen::VectorXcd::Ones(n); };
  ASSERT_EQ(driver.choose_method(Matrix(), {1.0, 5.0}, SparseMatrix(n, n), F),
            HarmonicStatus::success);
  const auto errors = harmonic_backward_errors(driver, sys, 0.0, F, {0.1, 1.0, 10.0});
  ASSERT_EQ(errors.size(), 3u);
  for (const BackwardError& e : errors) EXPECT_LT(e.value, kBackwardErrorTolerance) << e.frequency_hz;
}

}  // namespace
}  // namespace tmdfe::solver
