/// solver::HarmonicDriver: the method choice (work estimate, modal-vs-direct check) and the
/// sweep by the chosen method, against the direct solver on the two-plane beam.
#include "solver/harmonic_driver.h"

#include <gtest/gtest.h>

#include <numbers>
#include <vector>

#include "harmonic_test_models.h"

namespace tmdfe::solver {
namespace {

using std::numbers::pi;

std::vector<double> grid(double f_max_hz, int n) {
  std::vector<double> f;
  for (int i = 1; i <= n; ++i) f.push_back(f_max_hz * i / n);
  return f;
}

/// Selection of the first output DOFs: the tip v and the mid-span w.
SparseMatrix outputs(const test::BeamModel& model) {
  SparseMatrix S(2, model.sys.n_dofs());
  S.insert(0, model.dof(model.n_el, 0)) = 1.0;
  S.insert(1, model.dof(model.n_el / 2, 2)) = 1.0;
  return S;
}

/// The beam's first load case at every frequency.
HarmonicLoadFunction loads(const test::BeamModel& model) {
  const Eigen::VectorXcd f = test::beam_loads(model).col(0);
  return [f](double) { return f; };
}

/// S q by the direct solver alone, column per frequency.
ComplexMatrix direct_sweep(const test::BeamModel& model, const std::vector<double>& f_hz,
                           const SparseMatrix& S, double spin) {
  DirectHarmonicSolver direct(model.sys);
  const ComplexMatrix F = test::beam_loads(model).col(0);
  ComplexMatrix Y(S.rows(), static_cast<Index>(f_hz.size())), Q;
  for (std::size_t k = 0; k < f_hz.size(); ++k) {
    EXPECT_EQ(direct.solve(2 * pi * f_hz[k], spin, F, Q), HarmonicStatus::success);
    Y.col(static_cast<Index>(k)) = S * Q.col(0);
  }
  return Y;
}

TEST(HarmonicDriver, AutomaticChoiceSolvesASmallModelDirectly) {
  const test::BeamModel model = test::make_beam(30);
  HarmonicDriverOptions o;
  o.n_frequencies = 40;  // 120 DOF × 40 points: far below the work limit
  o.f_max_hz = 200;
  o.spin = 300;
  HarmonicDriver driver(model.sys, o);
  EXPECT_FALSE(driver.modal_wanted());
  EXPECT_FALSE(driver.needs_modes());
  const std::vector<double> f = grid(o.f_max_hz, o.n_frequencies);
  const SparseMatrix S = outputs(model);
  ASSERT_EQ(driver.choose_method(Matrix(), f, S, loads(model)), HarmonicStatus::success);
  EXPECT_EQ(driver.method(), "direct");
  EXPECT_EQ(driver.method_reason(),
            "automatic: direct (exact for any damping; model small enough)");
  EXPECT_EQ(driver.modal_check_error(), -1);
  ComplexMatrix Y;
  ASSERT_EQ(driver.sweep(f, S, loads(model), Y), HarmonicStatus::success);
  EXPECT_EQ(Y, direct_sweep(model, f, S, o.spin));  // the same solves, to the last bit
}

/// Automatic choice with a work estimate (120 DOF × 2e5 points) that asks for the modal
/// method, `modes` kept (0: up to twice the band).
HarmonicDriverOptions modal_candidate(int modes) {
  HarmonicDriverOptions o;
  o.n_frequencies = 200000;
  o.f_max_hz = 200;
  o.modes = modes;
  o.spin = 300;
  return o;
}

TEST(HarmonicDriver, AutomaticChoiceFallsBackToDirectWhenTheModalCheckFails) {
  // Modes up to twice the band and the load shape alone: the discrete dashpots' residual
  // motion is left undamped, which the check at three points sees.
  const test::BeamModel model = test::make_beam(30);
  HarmonicDriver driver(model.sys, modal_candidate(0));
  ASSERT_TRUE(driver.modal_wanted());
  ASSERT_EQ(driver.compute_modes().status, ModalStatus::success);
  const std::vector<double> f = grid(200, 40);
  const SparseMatrix S = outputs(model);
  const Matrix shapes = test::beam_loads(model).col(0).real();
  ASSERT_EQ(driver.choose_method(shapes, f, S, loads(model)), HarmonicStatus::success);
  EXPECT_GT(driver.modal_check_error(), kModalTolerance);
  EXPECT_EQ(driver.method(), "direct");
  EXPECT_EQ(driver.method_reason().rfind("automatic: modal method error ", 0), 0u);
  ComplexMatrix Y;
  ASSERT_EQ(driver.sweep(f, S, loads(model), Y), HarmonicStatus::success);
  EXPECT_EQ(Y, direct_sweep(model, f, S, 300));
}

TEST(HarmonicDriver, AutomaticChoiceKeepsTheModalMethodThatPassesTheCheck) {
  const test::BeamModel model = test::make_beam(30);
  HarmonicDriver driver(model.sys, modal_candidate(60));
  ASSERT_TRUE(driver.modal_wanted());
  ASSERT_EQ(driver.compute_modes().status, ModalStatus::success);
  const std::vector<double> f = grid(200, 40);
  const SparseMatrix S = outputs(model);
  const Matrix shapes = test::beam_loads(model).col(0).real();
  ASSERT_EQ(driver.choose_method(shapes, f, S, loads(model)), HarmonicStatus::success);
  EXPECT_GE(driver.modal_check_error(), 0.0);
  EXPECT_LT(driver.modal_check_error(), kModalTolerance);
  EXPECT_EQ(driver.method(), "modal");
  EXPECT_EQ(driver.modes_used(), 60);
  EXPECT_TRUE(driver.static_correction());
  ComplexMatrix Y;
  ASSERT_EQ(driver.sweep(f, S, loads(model), Y), HarmonicStatus::success);
  EXPECT_LT(test::rel_err(Y, direct_sweep(model, f, S, 300)), kModalTolerance);
}

TEST(HarmonicDriver, RequestedModalWithTooFewModesIsKept) {
  const test::BeamModel model = test::make_beam(30);
  HarmonicDriverOptions o;
  o.method = HarmonicMethod::modal;
  o.modes = 2;
  o.f_max_hz = 200;
  HarmonicDriver driver(model.sys, o);
  ASSERT_EQ(driver.compute_modes().status, ModalStatus::success);
  EXPECT_EQ(driver.modes().eigenvalues.size(), 2);
  const std::vector<double> f = grid(o.f_max_hz, 10);
  ASSERT_EQ(driver.choose_method(Matrix(), f, outputs(model), loads(model)),
            HarmonicStatus::success);
  EXPECT_EQ(driver.method(), "modal");  // no check when the method is requested
  EXPECT_EQ(driver.method_reason(), "requested");
  EXPECT_EQ(driver.modal_check_error(), -1);
  Eigen::VectorXcd q;
  ASSERT_EQ(driver.solve_direct(f[3], loads(model), q), HarmonicStatus::success);
  EXPECT_EQ(q.size(), model.sys.n_dofs());
}

}  // namespace
}  // namespace tmdfe::solver
