/// Direct vs modal harmonic response on a beam with non-proportional dashpots, partial
/// hysteretic damping and a gyroscopic disc (static correction and modal truncation
/// augmentation); scaling of the direct solver.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <iostream>
#include <numbers>
#include <vector>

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

/// Unit vectors of the given DOFs as columns (n × p): load shapes for augmentation.
Matrix unit_shapes(Index n, const std::vector<Index>& dofs) {
  Matrix s = Matrix::Zero(n, static_cast<Index>(dofs.size()));
  for (size_t j = 0; j < dofs.size(); ++j) s(dofs[j], static_cast<Index>(j)) = 1.0;
  return s;
}

/// DOFs where some load case of f is non-zero.
std::vector<Index> loaded_dofs(const ComplexMatrix& f) {
  std::vector<Index> dofs;
  for (Index i = 0; i < f.rows(); ++i) {
    if (f.row(i).cwiseAbs().maxCoeff() > 0.0) dofs.push_back(i);
  }
  return dofs;
}

/// DOFs a dashpot acts on (non-zero rows of C): the dashpot forces load the structure there.
std::vector<Index> damped_dofs(const SparseMatrix& c) {
  std::vector<Index> dofs;
  const Matrix cd(c);
  for (Index i = 0; i < cd.rows(); ++i) {
    if (cd.row(i).cwiseAbs().maxCoeff() > 0.0) dofs.push_back(i);
  }
  return dofs;
}

/// The beam with its dashpots scaled by damping_scale, truncated to the modes below
/// cutoff × the band top (band: up to 1.2 × the 6th frequency, as above).
struct TruncatedBeam {
  test::BeamModel model = test::make_beam(30);
  ComplexMatrix f;
  Matrix phi;
  Vector lambda;
  double f_band = 0.0;
  TruncatedBeam(double damping_scale, double cutoff) {
    model.sys.C *= damping_scale;
    f = test::beam_loads(model);
    const auto [phi_all, lambda_all] = test::dense_modes(model.sys.K, model.sys.M);
    f_band = 1.2 * std::sqrt(lambda_all[5]) / (2 * pi);
    Index m = 0;
    while (std::sqrt(lambda_all[m]) / (2 * pi) < cutoff * f_band) ++m;
    phi = phi_all.leftCols(m);
    lambda = lambda_all.head(m);
  }
};

TEST(ModalHarmonic, AugmentationCouplesTheResidualThroughStrongDashpots) {
  // Dashpots 20× stronger (500–800 N·s/m: beyond critical for the first modes). Modes up to
  // 10 × the band top (17 of 120), so that the error left is that of the residual part not
  // being damped, not the ω² truncation error (which dominates at 3 × the band top).
  const TruncatedBeam b(20.0, 10.0);
  const DynamicSystem& s = b.model.sys;
  const Index n = s.n_dofs();
  ModalHarmonicSolver corrected(s, b.phi, b.lambda);
  ModalHarmonicOptions at_loads, at_loads_and_dashpots;
  at_loads.load_shapes = unit_shapes(n, loaded_dofs(b.f));
  std::vector<Index> dofs = loaded_dofs(b.f);
  for (Index d : damped_dofs(s.C)) dofs.push_back(d);
  at_loads_and_dashpots.load_shapes = unit_shapes(n, dofs);
  ModalHarmonicSolver mta_loads(s, b.phi, b.lambda, at_loads);
  ModalHarmonicSolver mta_all(s, b.phi, b.lambda, at_loads_and_dashpots);
  ASSERT_TRUE(corrected.static_correction_active());
  ASSERT_TRUE(mta_loads.augmented()) << mta_loads.augmentation_message();
  ASSERT_TRUE(mta_all.augmented()) << mta_all.augmentation_message();
  EXPECT_FALSE(mta_all.static_correction_active());
  EXPECT_EQ(mta_loads.n_augmentation_vectors(), 3);
  EXPECT_EQ(mta_all.n_augmentation_vectors(), 7);
  EXPECT_EQ(mta_all.n_basis(), b.lambda.size() + 7);

  const double spin = 100.0;
  const double err_corrected = sweep_error(s, b.f, corrected, b.f_band, spin);
  const double err_loads = sweep_error(s, b.f, mta_loads, b.f_band, spin);
  const double err_all = sweep_error(s, b.f, mta_all, b.f_band, spin);
  std::cout << "[ measured ] " << b.lambda.size() << " modes, dashpots ×20: max rel error "
            << "static correction " << err_corrected << ", augmented at the loaded DOFs "
            << err_loads << ", at the loaded and dashpot DOFs " << err_all << "\n";
  // The dashpot forces are loads too: augmenting at the loaded DOFs alone helps little
  // (measured 2.5e-3 against 3.5e-3); adding the dashpot DOFs brings the error to 2e-4.
  EXPECT_LT(err_loads, err_corrected);
  EXPECT_LT(err_all, 5e-4);
  EXPECT_LT(err_all, 0.1 * err_corrected);
}

TEST(ModalHarmonic, AugmentedBasisIsExactForStaticLoads) {
  // Without K_h, the ω = 0 response K⁻¹F of a load in span(S) lies in span(V).
  TruncatedBeam b(20.0, 3.0);
  DynamicSystem s = b.model.sys;
  s.Kh = SparseMatrix();
  // S = [Re F, Im F]: the real column of load case 0's imaginary part is zero and dropped.
  ModalHarmonicOptions options;
  options.load_shapes.resize(s.n_dofs(), 4);
  options.load_shapes << b.f.real(), b.f.imag();
  ModalHarmonicSolver mta(s, b.phi, b.lambda, options);
  ASSERT_TRUE(mta.augmented()) << mta.augmentation_message();
  EXPECT_EQ(mta.n_augmentation_vectors(), 3);
  EXPECT_NE(mta.augmentation_message().find("1 of 4"), std::string::npos);

  DirectHarmonicSolver direct(s);
  ComplexMatrix qd, qm;
  ASSERT_EQ(direct.solve(0.0, 0.0, b.f, qd), HarmonicStatus::success);
  ASSERT_EQ(mta.solve(0.0, 0.0, b.f, qm), HarmonicStatus::success);
  const double err_static = test::rel_err(qm, qd);
  // Off ω = 0 the first-order term −iωK⁻¹CK⁻¹F is not in span(V): the error grows like ω.
  double err_low[2];
  for (int k = 0; k < 2; ++k) {
    const double w = (k == 0 ? 1e-3 : 1e-6) * std::sqrt(b.lambda[0]);
    ASSERT_EQ(direct.solve(w, 100.0, b.f, qd), HarmonicStatus::success);
    ASSERT_EQ(mta.solve(w, 100.0, b.f, qm), HarmonicStatus::success);
    err_low[k] = test::rel_err(qm, qd);
  }
  std::cout << "[ measured ] " << b.lambda.size() << " modes + " << mta.n_augmentation_vectors()
            << " vectors: rel error at ω = 0 " << err_static << ", at 1e-6 ω₁ " << err_low[1]
            << ", at 1e-3 ω₁ " << err_low[0] << "\n";
  EXPECT_LT(err_static, 1e-10);
  EXPECT_LT(err_low[1], 1e-8);
  EXPECT_LT(err_low[0], 1e-5);
}

TEST(ModalHarmonic, AugmentationWithAllModesAgreesWithDirect) {
  const test::BeamModel model = test::make_beam(30);
  const auto [phi, lambda] = test::dense_modes(model.sys.K, model.sys.M);
  const ComplexMatrix f = test::beam_loads(model);
  ModalHarmonicOptions options;
  options.load_shapes = unit_shapes(model.sys.n_dofs(), loaded_dofs(f));
  ModalHarmonicSolver modal(model.sys, phi, lambda, options);
  ASSERT_TRUE(modal.augmented()) << modal.augmentation_message();
  EXPECT_EQ(modal.n_augmentation_vectors(), 0);  // complete basis: every residual drops out
  const double f6 = std::sqrt(lambda[5]) / (2 * pi);
  const double err = sweep_error(model.sys, f, modal, 1.2 * f6, 700.0);
  std::cout << "[ measured ] all " << lambda.size() << " modes + load shapes: max rel error " << err
            << "\n";
  EXPECT_LT(err, 1e-6);
}

TEST(ModalHarmonic, AugmentationFallsBackWhenKIsSingular) {
  // Free–free three-mass chain, as below.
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
  ModalHarmonicOptions options;
  options.load_shapes = unit_shapes(3, {0});
  ModalHarmonicSolver elastic(s, phi.rightCols(2), lambda.tail(2), options);
  EXPECT_FALSE(elastic.augmented());
  EXPECT_FALSE(elastic.static_correction_active());
  EXPECT_EQ(elastic.n_augmentation_vectors(), 0);
  EXPECT_NE(elastic.augmentation_message().find("not positive definite"), std::string::npos);
  ModalHarmonicSolver rigid(s, phi.leftCols(2), lambda.head(2), options);
  EXPECT_FALSE(rigid.augmented());
  EXPECT_NE(rigid.augmentation_message().find("rigid"), std::string::npos);
  ComplexMatrix f = ComplexMatrix::Zero(3, 1), q;
  f(0, 0) = 1.0;
  EXPECT_EQ(elastic.solve(30.0, 0.0, f, q), HarmonicStatus::success);
  EXPECT_EQ(rigid.solve(30.0, 0.0, f, q), HarmonicStatus::success);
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
