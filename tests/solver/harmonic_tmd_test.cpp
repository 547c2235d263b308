/// Closed-form checks of the harmonic solvers on a primary mass with a tuned mass damper.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "harmonic_test_models.h"
#include "solver/harmonic_solver.h"

namespace tmdfe::solver {
namespace {

using std::numbers::pi;

/// Primary M, K to ground (DOF 0), absorber m, k, c between DOF 0 and DOF 1; optional primary
/// dashpot C1 to ground.
DynamicSystem two_dof(double M, double K, double m, double k, double c, double c1 = 0.0) {
  DynamicSystem s;
  s.K = test::sparse_from(2, {{0, 0, K + k}, {0, 1, -k}, {1, 0, -k}, {1, 1, k}});
  s.M = test::sparse_from(2, {{0, 0, M}, {1, 1, m}});
  s.C = test::sparse_from(2, {{0, 0, c + c1}, {0, 1, -c}, {1, 0, -c}, {1, 1, c}});
  return s;
}

/// X1/F = (k − mω² + iωc) / [(K − Mω²)(k − mω²) − mkω² + iωc(K − Mω² − mω²)]: eliminate X2
/// from −(k + iωc)X1 + (k − mω² + iωc)X2 = 0 in (K + k − Mω² + iωc)X1 − (k + iωc)X2 = F.
Complex closed_form_x1(double M, double K, double m, double k, double c, double w) {
  const Complex num(k - m * w * w, w * c);
  const Complex den((K - M * w * w) * (k - m * w * w) - m * k * w * w,
                    w * c * (K - M * w * w - m * w * w));
  return num / den;
}

Complex x1_direct(const DynamicSystem& s, double w) {
  DirectHarmonicSolver solver(s);
  ComplexMatrix f = ComplexMatrix::Zero(s.n_dofs(), 1), q;
  f(0, 0) = 1.0;
  EXPECT_EQ(solver.solve(w, 0.0, f, q), HarmonicStatus::success);
  return q(0, 0);
}

Complex x1_modal(const DynamicSystem& s, double w) {
  const auto [phi, lambda] = test::dense_modes(s.K, s.M);
  ModalHarmonicSolver solver(s, phi, lambda);
  ComplexMatrix f = ComplexMatrix::Zero(s.n_dofs(), 1), q;
  f(0, 0) = 1.0;
  EXPECT_EQ(solver.solve(w, 0.0, f, q), HarmonicStatus::success);
  return q(0, 0);
}

TEST(HarmonicTmd, DirectAndModalMatchClosedFormFrfOverSweep) {
  const double M = 100.0, K = 4e5, mu = 0.05, m = mu * M;
  const double w1 = std::sqrt(K / M), wa = 0.95 * w1, k = m * wa * wa;
  const double c = 2.0 * 0.1 * m * wa;
  const DynamicSystem s = two_dof(M, K, m, k, c);
  DirectHarmonicSolver direct(s);
  const auto [phi, lambda] = test::dense_modes(s.K, s.M);
  ModalHarmonicSolver modal(s, phi, lambda);
  ComplexMatrix f = ComplexMatrix::Zero(2, 1), qd, qm;
  f(0, 0) = 1.0;
  double worst_direct = 0.0, worst_modal = 0.0;
  for (int i = 0; i <= 400; ++i) {
    const double w = w1 * (0.2 + 1.6 * i / 400.0);
    const Complex exact = closed_form_x1(M, K, m, k, c, w);
    ASSERT_EQ(direct.solve(w, 0.0, f, qd), HarmonicStatus::success);
    ASSERT_EQ(modal.solve(w, 0.0, f, qm), HarmonicStatus::success);
    worst_direct = std::max(worst_direct, std::abs(qd(0, 0) - exact) / std::abs(exact));
    worst_modal = std::max(worst_modal, std::abs(qm(0, 0) - exact) / std::abs(exact));
  }
  EXPECT_LT(worst_direct, 1e-12);
  EXPECT_LT(worst_modal, 1e-10);
}

TEST(HarmonicTmd, DenHartogFixedPointsAreIndependentOfDamping) {
  const double M = 100.0, K = 4e5, mu = 0.05, m = mu * M;
  const double w1 = std::sqrt(K / M), x_static = 1.0 / K;
  const double f = 1.0 / (1.0 + mu), k = m * (f * w1) * (f * w1);
  // Fixed points g = ω/ω₁ (Den Hartog 1956, §3.3): roots in g² of
  // g⁴ − 2g²(1 + f² + μf²)/(2 + μ) + 2f²/(2 + μ) = 0.
  const double b = 2.0 * (1.0 + f * f + mu * f * f) / (2.0 + mu), c0 = 2.0 * f * f / (2.0 + mu);
  const double disc = std::sqrt(b * b - 4.0 * c0);
  const double g_low = std::sqrt((b - disc) / 2.0), g_high = std::sqrt((b + disc) / 2.0);
  const double height = std::sqrt(1.0 + 2.0 / mu);  // = 6.4031 for μ = 0.05

  const double cc = 2.0 * m * w1;  // Den Hartog's c_c
  for (const double c_ratio : {1e-9, 0.05, 0.134, 0.3, 1.0, 1e6}) {
    const DynamicSystem s = two_dof(M, K, m, k, c_ratio * cc);
    for (const double g : {g_low, g_high}) {
      const double xd = std::abs(x1_direct(s, g * w1)) / x_static;
      const double xm = std::abs(x1_modal(s, g * w1)) / x_static;
      EXPECT_NEAR(xd, height, 1e-6 * height) << "c/cc = " << c_ratio << ", g = " << g;
      EXPECT_NEAR(xm, height, 1e-6 * height) << "c/cc = " << c_ratio << ", g = " << g;
    }
  }

  // At the H∞ damping ζ_a = √(3μ / (8(1+μ))) the peak sits just above the fixed points
  // (benchmarks.md: 6.403 fixed points, 6.408 true minimax).
  const double zeta_a = std::sqrt(3.0 * mu / (8.0 * (1.0 + mu)));
  const DynamicSystem s = two_dof(M, K, m, k, 2.0 * zeta_a * m * f * w1);
  DirectHarmonicSolver direct(s);
  ComplexMatrix force = ComplexMatrix::Zero(2, 1), q;
  force(0, 0) = 1.0;
  double peak = 0.0;
  for (int i = 0; i <= 4000; ++i) {
    ASSERT_EQ(direct.solve(w1 * (0.7 + 0.6 * i / 4000.0), 0.0, force, q), HarmonicStatus::success);
    peak = std::max(peak, std::abs(q(0, 0)) / x_static);
  }
  EXPECT_GE(peak, height * (1.0 - 1e-6));
  EXPECT_LT(peak, height * 1.01);
}

TEST(HarmonicTmd, PumpOnMountsMatchesMeasuredAmplitude) {
  // benchmarks.md, "The study's rig": 65 kg on k = 4e5 N/m, c = 356 N·s/m, 3 N at 47 Hz.
  DynamicSystem s;
  s.K = test::sparse_from(1, {{0, 0, 4e5}});
  s.M = test::sparse_from(1, {{0, 0, 65.0}});
  s.C = test::sparse_from(1, {{0, 0, 356.0}});
  const double w = 2.0 * pi * 47.0;
  EXPECT_NEAR(std::abs(x1_direct(s, w)) * 3.0, 5.69e-7, 0.005 * 5.69e-7);
  EXPECT_NEAR(std::abs(x1_modal(s, w)) * 3.0, 5.69e-7, 0.005 * 5.69e-7);
}

}  // namespace
}  // namespace tmdfe::solver
