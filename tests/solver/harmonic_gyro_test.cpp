/// Complex modes: gyroscopic whirl of a rigid rotor, damping ratios, undamped limit.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "harmonic_test_models.h"
#include "solver/complex_modes.h"

namespace tmdfe::solver {
namespace {

using std::numbers::pi;

// Rigid rotor tilting about x and y (DOFs θx, θy), spin Ω about z:
//   Jt θ̈x + JpΩ θ̇y + kθ θx = 0,   Jt θ̈y − JpΩ θ̇x + kθ θy = 0,
// i.e. G = −Jp·skew(e_z) on (θx, θy) = [[0, Jp], [−Jp, 0]]. With θ = (X, Y)e^{iωt}:
// (kθ − Jtω²)² = (JpΩω)², so Jtω² ∓ JpΩω − kθ = 0 and
//   ω_fwd = (JpΩ + √((JpΩ)² + 4Jt kθ)) / 2Jt   (Y = −iX: θ turns from x to y, with the spin),
//   ω_bwd = (−JpΩ + √((JpΩ)² + 4Jt kθ)) / 2Jt  (Y = +iX: against the spin), for Ω > 0.
struct Rotor {
  double jt = 0.2, jp = 0.35, k_theta = 5e4;
  DynamicSystem sys;
  Matrix phi;
  Vector lambda;
  Rotor() {
    sys.K = test::sparse_from(2, {{0, 0, k_theta}, {1, 1, k_theta}});
    sys.M = test::sparse_from(2, {{0, 0, jt}, {1, 1, jt}});
    sys.G = test::sparse_from(2, {{0, 1, jp}, {1, 0, -jp}});
    phi = Matrix::Identity(2, 2) / std::sqrt(jt);
    lambda = Vector::Constant(2, k_theta / jt);
  }
  double omega(double spin, int sense) const {
    const double h = jp * std::abs(spin);
    return (sense * h + std::sqrt(h * h + 4.0 * jt * k_theta)) / (2.0 * jt);
  }
};

TEST(ComplexModes, RigidRotorWhirlFrequenciesAndDirections) {
  const Rotor rotor;
  const WhirlOptions whirl{.dof_a = 0, .dof_b = 1};
  for (const double spin : {50.0, 400.0, 3000.0, -400.0}) {
    const auto modes = complex_modes(rotor.sys, rotor.phi, rotor.lambda, spin, &whirl);
    ASSERT_EQ(modes.size(), 2u) << spin;
    const double f_bwd = rotor.omega(spin, -1) / (2 * pi), f_fwd = rotor.omega(spin, +1) / (2 * pi);
    EXPECT_NEAR(modes[0].frequency_hz, f_bwd, 1e-9 * f_bwd) << spin;
    EXPECT_NEAR(modes[1].frequency_hz, f_fwd, 1e-9 * f_fwd) << spin;
    EXPECT_EQ(modes[0].whirl, -1) << spin;
    EXPECT_EQ(modes[1].whirl, +1) << spin;
    for (const auto& mode : modes) EXPECT_NEAR(mode.damping_ratio, 0.0, 1e-9);
  }
  // No spin: a repeated, non-whirling pair at √(kθ/Jt).
  const auto still = complex_modes(rotor.sys, rotor.phi, rotor.lambda, 0.0, &whirl);
  ASSERT_EQ(still.size(), 2u);
  for (const auto& mode : still) {
    EXPECT_NEAR(mode.frequency_hz, std::sqrt(rotor.k_theta / rotor.jt) / (2 * pi), 1e-9);
    EXPECT_EQ(mode.whirl, 0);
  }
}

TEST(ComplexModes, CampbellTableFollowsClosedForm) {
  const Rotor rotor;
  const WhirlOptions whirl{.dof_a = 0, .dof_b = 1};
  const std::vector<double> spins = {0.0, 200.0, 600.0, 1200.0};
  const CampbellTable table = campbell_table(rotor.sys, rotor.phi, rotor.lambda, spins, &whirl);
  ASSERT_EQ(table.modes.size(), spins.size());
  for (size_t k = 1; k < spins.size(); ++k) {
    ASSERT_EQ(table.modes[k].size(), 2u);
    EXPECT_NEAR(table.modes[k][1].frequency_hz * 2 * pi, rotor.omega(spins[k], +1), 1e-7);
    EXPECT_EQ(table.modes[k][1].whirl, +1);
    // Forward branch stiffens, backward softens with spin.
    EXPECT_GT(table.modes[k][1].frequency_hz, table.modes[k - 1][1].frequency_hz);
    EXPECT_LT(table.modes[k][0].frequency_hz, table.modes[k - 1][0].frequency_hz);
  }
}

TEST(ComplexModes, ModalDampingRatiosAndUndampedLimit) {
  test::BeamModel model = test::make_beam(12);
  const auto [phi, lambda] = test::dense_modes(model.sys.K, model.sys.M);
  const Index m = static_cast<Index>(lambda.size());
  DynamicSystem bare;
  bare.K = model.sys.K;
  bare.M = model.sys.M;
  // Undamped, no spin: ±i√λ. The spread of λ here is ~1e9: checks the balancing.
  const auto undamped = complex_modes(bare, phi, lambda, 0.0);
  ASSERT_EQ(undamped.size(), static_cast<size_t>(m));
  for (Index i = 0; i < m; ++i) {
    const double f = std::sqrt(lambda[i]) / (2 * pi);
    EXPECT_NEAR(undamped[i].frequency_hz, f, 1e-8 * f) << i;
  }
  // Modal damping ζᵢ: s = −ζω ± iω√(1−ζ²), so damping_ratio = ζ and |s| = ω.
  const Vector zeta = Vector::LinSpaced(m, 0.01, 0.2);
  const auto damped = complex_modes(bare, phi, lambda, 0.0, nullptr, zeta);
  ASSERT_EQ(damped.size(), static_cast<size_t>(m));
  for (Index i = 0; i < m; ++i) {
    // Sorted by damped frequency; with these ζ the order of modes is unchanged.
    const double w = std::sqrt(lambda[i]);
    EXPECT_NEAR(damped[i].damping_ratio, zeta[i], 1e-8) << i;
    EXPECT_NEAR(damped[i].undamped_frequency_hz, w / (2 * pi), 1e-8 * w) << i;
    EXPECT_NEAR(damped[i].frequency_hz, w * std::sqrt(1 - zeta[i] * zeta[i]) / (2 * pi), 1e-8 * w)
        << i;
  }
}

}  // namespace
}  // namespace tmdfe::solver
