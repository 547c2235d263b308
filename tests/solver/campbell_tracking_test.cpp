/// Campbell curves: modes followed by MAC through frequency crossings, and the speeds where
/// they cross an excitation-order line, on a rigid rotor beside an independent oscillator.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "harmonic_test_models.h"
#include "solver/complex_modes.h"

namespace tmdfe::solver {
namespace {

// DOFs θx, θy of a rigid rotor (J_t = 0.2, J_p = 0.35 kg·m², k_θ = 5e4 N·m/rad, spin about z)
// and a translation u of an oscillator ω_u = 400 rad/s that spin does not touch. The rotor's
// whirl frequencies (harmonic_gyro_test.cpp) solve J_t ω² ∓ J_p Ω ω − k_θ = 0; at rest both are
// √(k_θ/J_t) = 500 rad/s. The backward branch falls through ω_u at
// J_t ω_u² + J_p Ω ω_u = k_θ, i.e. Ω = 128.57 rad/s: in frequency order the two would swap.
// The 1× line ω = Ω meets the backward branch at (J_t + J_p)Ω² = k_θ and the oscillator at
// Ω = ω_u; the forward branch stays above it (J_p > J_t).
constexpr double jt = 0.2, jp = 0.35, k_theta = 5e4, w_u = 400.0;

struct RotorAndOscillator {
  DynamicSystem sys;
  Matrix phi;
  Vector lambda;
  RotorAndOscillator() {
    sys.K = test::sparse_from(3, {{0, 0, k_theta}, {1, 1, k_theta}, {2, 2, w_u * w_u}});
    sys.M = test::sparse_from(3, {{0, 0, jt}, {1, 1, jt}, {2, 2, 1.0}});
    sys.G = test::sparse_from(3, {{0, 1, jp}, {1, 0, -jp}});
    std::tie(phi, lambda) = test::dense_modes(sys.K, sys.M);
  }
};

double backward(double spin) {
  const double h = jp * spin;
  return (-h + std::sqrt(h * h + 4.0 * jt * k_theta)) / (2.0 * jt);
}

TEST(CampbellTracking, CurvesCrossInsteadOfSwapping) {
  const RotorAndOscillator m;
  const WhirlOptions whirl{.dof_a = 0, .dof_b = 1};
  const ComplexModeSolver solver(m.sys, m.phi, m.lambda, &whirl);
  std::vector<double> spins;
  for (int k = 0; k <= 10; ++k) spins.push_back(50.0 * k);
  const CampbellCurves c = track_modes(campbell_table(solver, spins));
  ASSERT_EQ(c.curves.size(), 3u);
  // curve 0 is the oscillator at rest (lowest); it keeps its frequency and never whirls
  for (std::size_t k = 0; k < spins.size(); ++k) {
    EXPECT_NEAR(c.curves[0][k].s.imag(), w_u, 1e-9 * w_u) << k;
    EXPECT_EQ(c.curves[0][k].whirl, 0);
  }
  // one of curves 1, 2 is the backward branch at every speed, through the crossing
  const std::size_t b = c.curves[1].back().whirl < 0 ? 1 : 2;
  for (std::size_t k = 1; k < spins.size(); ++k) {
    EXPECT_NEAR(c.curves[b][k].s.imag(), backward(spins[k]), 1e-9 * w_u) << k;
    EXPECT_EQ(c.curves[b][k].whirl, -1) << k;
    EXPECT_EQ(c.curves[3 - b][k].whirl, +1) << k;
  }
  EXPECT_LT(c.curves[b].back().s.imag(), w_u);         // it did cross the oscillator
  for (double mac : c.min_mac) EXPECT_GT(mac, 0.999);  // the pair at rest counts as one space
}

TEST(CampbellTracking, CrossingsOfTheSynchronousLine) {
  const RotorAndOscillator m;
  const WhirlOptions whirl{.dof_a = 0, .dof_b = 1};
  const ComplexModeSolver solver(m.sys, m.phi, m.lambda, &whirl);
  const std::vector<double> spins = {0, 100, 200, 350, 500, 800};
  const CampbellCurves c = track_modes(campbell_table(solver, spins));
  const double spin_bwd = std::sqrt(k_theta / (jt + jp));  // 301.5 rad/s
  const auto refined = crossings(c, {1.0}, &solver);
  ASSERT_EQ(refined.size(), 2u);
  EXPECT_NEAR(refined[0].spin, spin_bwd, 1e-10 * spin_bwd);
  EXPECT_EQ(refined[0].whirl, -1);
  EXPECT_NEAR(refined[1].spin, w_u, 1e-10 * w_u);
  EXPECT_EQ(refined[1].curve, 0);
  for (const auto& x : refined) {
    EXPECT_TRUE(x.refined);
    EXPECT_NEAR(x.frequency_hz, x.spin / (2 * std::numbers::pi), 1e-12 * x.frequency_hz);
  }
  // Without the solver: linear interpolation between 200 and 350 rad/s, not exact for the
  // curved branch, exact for the flat oscillator.
  const auto linear = crossings(c, {1.0});
  ASSERT_EQ(linear.size(), 2u);
  EXPECT_FALSE(linear[0].refined);
  EXPECT_NEAR(linear[0].spin, spin_bwd, 0.02 * spin_bwd);
  EXPECT_GT(std::abs(linear[0].spin - spin_bwd), 1e-6 * spin_bwd);
  EXPECT_NEAR(linear[1].spin, w_u, 1e-9 * w_u);
  // The 2× line ω = 2Ω: the backward branch at (4J_t + 2J_p)Ω² = k_θ, the forward one at
  // (4J_t − 2J_p)Ω² = k_θ, the oscillator at Ω = ω_u/2.
  const auto twice = crossings(c, {2.0}, &solver);
  ASSERT_EQ(twice.size(), 3u);
  EXPECT_NEAR(twice[0].spin, std::sqrt(k_theta / (4 * jt + 2 * jp)), 1e-9 * w_u);
  EXPECT_NEAR(twice[1].spin, w_u / 2, 1e-9 * w_u);
  EXPECT_NEAR(twice[2].spin, std::sqrt(k_theta / (4 * jt - 2 * jp)), 1e-9 * w_u);
  EXPECT_EQ(twice[2].whirl, +1);
}

}  // namespace
}  // namespace tmdfe::solver
