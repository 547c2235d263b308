/// Damping models and the power balance of the harmonic solution.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "harmonic_test_models.h"
#include "solver/harmonic_solver.h"

namespace tmdfe::solver {
namespace {

TEST(HarmonicEnergy, HystereticEtaEqualsTwiceZetaAtResonance) {
  const double m = 3.0, k = 2.7e4, zeta = 0.04, wn = std::sqrt(k / m);
  DynamicSystem viscous, hysteretic;
  viscous.K = hysteretic.K = test::sparse_from(1, {{0, 0, k}});
  viscous.M = hysteretic.M = test::sparse_from(1, {{0, 0, m}});
  viscous.C = test::sparse_from(1, {{0, 0, 2.0 * zeta * std::sqrt(k * m)}});
  hysteretic.Kh = test::sparse_from(1, {{0, 0, 2.0 * zeta * k}});  // η = 2ζ
  ComplexMatrix f = ComplexMatrix::Constant(1, 1, 1.0), qv, qh;
  DirectHarmonicSolver sv(viscous), sh(hysteretic);
  ASSERT_EQ(sv.solve(wn, 0.0, f, qv), HarmonicStatus::success);
  ASSERT_EQ(sh.solve(wn, 0.0, f, qh), HarmonicStatus::success);
  const double x_expected = 1.0 / (2.0 * zeta * k);
  EXPECT_NEAR(std::abs(qv(0, 0)), x_expected, 1e-12 * x_expected);
  EXPECT_NEAR(std::abs(qh(0, 0)), x_expected, 1e-12 * x_expected);
  // Off resonance they differ (viscous force grows with ω): the test can tell them apart.
  ASSERT_EQ(sv.solve(2.0 * wn, 0.0, f, qv), HarmonicStatus::success);
  ASSERT_EQ(sh.solve(2.0 * wn, 0.0, f, qh), HarmonicStatus::success);
  EXPECT_GT(std::abs(std::abs(qv(0, 0)) - std::abs(qh(0, 0))), 1e-3 * std::abs(qh(0, 0)));
}

// For q(t) = Re(Q e^{iωt}) the mean input power is P = ½Re(Fᴴ·iωQ) = ½ω·Im(Qᴴ F); from
// Qᴴ D Q = Qᴴ F the mean dissipated power is ½ω²·QᴴCQ (viscous) + ½ω·QᴴK_hQ (hysteretic;
// energy per cycle π·QᴴK_hQ); the gyroscopic force iωΩGQ does no work (QᴴGQ is imaginary).
TEST(HarmonicEnergy, InputPowerEqualsDissipatedPower) {
  const test::BeamModel model = test::make_beam(20);
  const DynamicSystem& s = model.sys;
  const ComplexMatrix f = test::beam_loads(model);
  DirectHarmonicSolver direct(s);
  ComplexMatrix q;
  const ComplexMatrix cd = Matrix(s.C).cast<Complex>(), khd = Matrix(s.Kh).cast<Complex>();
  for (const double freq_hz : {3.0, 17.0, 41.0, 160.0}) {
    const double w = 2.0 * std::numbers::pi * freq_hz, spin = 400.0;
    ASSERT_EQ(direct.solve(w, spin, f, q), HarmonicStatus::success);
    for (Index j = 0; j < f.cols(); ++j) {
      const ComplexVector qj = q.col(j);
      const double p_in = 0.5 * w * qj.dot(f.col(j)).imag();  // dot = Qᴴ F
      const double p_viscous = 0.5 * w * w * qj.dot(cd * qj).real();
      const double p_hysteretic = 0.5 * w * qj.dot(khd * qj).real();
      EXPECT_GT(p_viscous, 0.0);
      EXPECT_GT(p_hysteretic, 0.0);
      EXPECT_NEAR(p_in, p_viscous + p_hysteretic, 1e-9 * p_in) << freq_hz << " Hz, load " << j;
    }
  }
}

}  // namespace
}  // namespace tmdfe::solver
