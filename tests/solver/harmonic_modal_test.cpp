/// Direct vs modal harmonic response on a beam with non-proportional dashpots, partial
/// hysteretic damping and a gyroscopic disc; scaling of the direct solver.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <iostream>
#include <numbers>

#include "harmonic_test_models.h"
#include "solver/harmonic_solver.h"

namespace tmdfe::solver {
namespace {

using std::numbers::pi;

/// Worst relative Frobenius error of modal vs direct over a sweep through the first modes.
double sweep_error(const DynamicSystem& s, const ComplexMatrix& f, ModalHarmonicSolver& modal,
                   double f_max_hz, double spin) {
  DirectHarmonicSolver direct(s);
  ComplexMatrix qd, qm;
  double worst = 0.0;
  for (int i = 1; i <= 120; ++i) {
    const double w = 2 * pi * f_max_hz * i / 120.0;
    EXPECT_EQ(direct.solve(w, spin, f, qd), HarmonicStatus::success);
    EXPECT_EQ(modal.solve(w, spin, f, qm), HarmonicStatus::success);
    worst = std::max(worst, test::rel_err(qm, qd));
  }
  return worst;
}

TEST(ModalHarmonic, AllModesAgreeWithDirect) {
  const test::BeamModel model = test::make_beam(30);
  const auto [phi, lambda] = test::dense_modes(model.sys.K, model.sys.M);
  const ComplexMatrix f = test::beam_loads(model);
  ModalHarmonicSolver modal(model.sys, phi, lambda);
  EXPECT_FALSE(modal.static_correction_active());  // complete basis: nothing to correct
  const double f6 = std::sqrt(lambda[5]) / (2 * pi);
  const double err = sweep_error(model.sys, f, modal, 1.2 * f6, 700.0);
  std::cout << "[ measured ] all " << lambda.size() << " modes: max rel error " << err << "\n";
  EXPECT_LT(err, 1e-6);
}

TEST(ModalHarmonic, StaticCorrectionRepairsTruncation) {
  const test::BeamModel model = test::make_beam(30);
  const auto [phi_all, lambda_all] = test::dense_modes(model.sys.K, model.sys.M);
  const ComplexMatrix f = test::beam_loads(model);
  // Band: up to 1.2 × the 6th frequency (270 Hz); keep the modes below 3 × the band top
  // (10 of 120). Moderate spin: at high spin (700 rad/s here) the gyroscopic disc changes
  // the mode shapes so much that no quasi-static correction rescues a basis of non-spinning
  // modes (measured: 3e-2 with, 1e-1 without correction).
  const double f_band = 1.2 * std::sqrt(lambda_all[5]) / (2 * pi);
  Index m = 0;
  while (std::sqrt(lambda_all[m]) / (2 * pi) < 3.0 * f_band) ++m;
  const Matrix phi = phi_all.leftCols(m);
  const Vector lambda = lambda_all.head(m);

  ModalHarmonicSolver corrected(model.sys, phi, lambda);
  ModalHarmonicOptions no_correction;
  no_correction.static_correction = false;
  ModalHarmonicSolver plain(model.sys, phi, lambda, no_correction);
  ASSERT_TRUE(corrected.static_correction_active());
  EXPECT_FALSE(plain.static_correction_active());
  const double spin = 100.0;
  const double err_corrected = sweep_error(model.sys, f, corrected, f_band, spin);
  const double err_plain = sweep_error(model.sys, f, plain, f_band, spin);
  std::cout << "[ measured ] " << m << " of " << lambda_all.size()
            << " modes: max rel error with static correction " << err_corrected << ", without "
            << err_plain << "\n";
  EXPECT_LT(err_corrected, 1.5e-2);
  EXPECT_GT(err_plain, 10.0 * err_corrected);
}

TEST(ModalHarmonic, FreeStructureDisablesStaticCorrection) {
  // Free–free three-mass chain: K singular, one rigid mode.
  DynamicSystem s;
  s.K = test::sparse_from(3, {{0, 0, 1e4},
                              {0, 1, -1e4},
                              {1, 0, -1e4},
                              {1, 1, 2e4},
                              {1, 2, -1e4},
                              {2, 1, -1e4},
                              {2, 2, 1e4}});
  s.M = test::sparse_from(3, {{0, 0, 1.0}, {1, 1, 2.0}, {2, 2, 1.5}});
  s.C = test::sparse_from(3, {{2, 2, 3.0}});
  const auto [phi, lambda] = test::dense_modes(s.K, s.M);
  // Elastic modes only: K itself fails to factorise.
  ModalHarmonicSolver elastic(s, phi.rightCols(2), lambda.tail(2));
  EXPECT_FALSE(elastic.static_correction_active());
  EXPECT_NE(elastic.static_correction_message().find("not positive definite"), std::string::npos);
  // Rigid mode kept: Λ⁻¹ does not exist.
  ModalHarmonicSolver rigid(s, phi.leftCols(2), lambda.head(2));
  EXPECT_FALSE(rigid.static_correction_active());
  EXPECT_NE(rigid.static_correction_message().find("rigid"), std::string::npos);
  // All modes: still exact.
  ModalHarmonicSolver all(s, phi, lambda);
  ComplexMatrix f = ComplexMatrix::Zero(3, 1), qm, qd;
  f(0, 0) = 1.0;
  DirectHarmonicSolver direct(s);
  ASSERT_EQ(all.solve(30.0, 0.0, f, qm), HarmonicStatus::success);
  ASSERT_EQ(direct.solve(30.0, 0.0, f, qd), HarmonicStatus::success);
  EXPECT_LT(test::rel_err(qm, qd), 1e-10);
  ASSERT_EQ(rigid.solve(30.0, 0.0, f, qm), HarmonicStatus::success);
}

TEST(DirectHarmonic, UndampedAtNaturalFrequencyIsSingular) {
  DynamicSystem s;
  s.K = test::sparse_from(1, {{0, 0, 4.0}});
  s.M = test::sparse_from(1, {{0, 0, 1.0}});
  DirectHarmonicSolver direct(s);
  ComplexMatrix f = ComplexMatrix::Constant(1, 1, 1.0), q;
  EXPECT_EQ(direct.solve(2.0, 0.0, f, q), HarmonicStatus::singular);
  EXPECT_EQ(direct.solve(1.0, 0.0, f, q), HarmonicStatus::success);
  EXPECT_NEAR(q(0, 0).real(), 1.0 / 3.0, 1e-15);
}

TEST(DirectHarmonic, ThousandsOfDofsSweepReusesSymbolic) {
  const test::BeamModel model = test::make_beam(800);  // 3200 DOFs
  const ComplexMatrix f = test::beam_loads(model);
  DirectHarmonicSolver direct(model.sys);
  ComplexMatrix q;
  const int n_points = 40;
  const auto t0 = std::chrono::steady_clock::now();
  for (int i = 1; i <= n_points; ++i) {
    ASSERT_EQ(direct.solve(2 * pi * 5.0 * i, 500.0, f, q), HarmonicStatus::success);
  }
  const double ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count() /
      n_points;
  std::cout << "[ measured ] " << model.sys.n_dofs() << " DOFs, 2 RHS: " << ms
            << " ms per frequency point\n";
  EXPECT_EQ(direct.lu().n_symbolic(), 1);
  EXPECT_EQ(direct.lu().n_numeric(), n_points);
  // Normwise backward error ‖DQ − F‖ / (‖D‖‖Q‖ + ‖F‖) (K spans ~1e13 between DOF kinds, so
  // ‖DQ − F‖/‖F‖ alone would say little).
  const ComplexSparse d = dynamic_stiffness(model.sys, 2 * pi * 5.0 * n_points, 500.0);
  EXPECT_LT((d * q - f).norm() / (d.norm() * q.norm() + f.norm()), 1e-14);
}

}  // namespace
}  // namespace tmdfe::solver
