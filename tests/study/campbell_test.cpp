// Campbell analyses through the study layer: case text → read_case → build_model →
// build_system → run_analyses, checked against the closed form of a rigid rotor on mounts.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "read_case_fixture.h"
#include "study/analyses/run_case.h"

namespace tmdfe::study::test {
namespace {

using std::numbers::pi;

// A rigid disc body (mass 20 kg, diametral inertia J_d = 0.5, polar inertia of the body 0.7,
// a rotor of J_p = 0.3 kg·m² spinning about the body's axis a) on four mounts in the plane of
// its centre of gravity, at distance r = 0.2 m from it on the two axes normal to a. Each mount
// has k_a = 1e5 N/m along a and 4e4, 6e4 N/m across it. In the mounts' plane the tilts about
// the two axes e₁, e₂ normal to a decouple from the translations and from each other at rest:
// each is resisted by k_θ = Σ k_a r² = 2·k_a·r² = 8000 N·m/rad. Spinning at Ω about a, the
// rotor's gyroscopic moment couples them (Genta, "Dynamics of Rotating Systems", 2005,
// §4.3; Childs, "Turbomachinery Rotordynamics", 1993, ch. 3):
//   J_d θ̈₁ + J_p Ω θ̇₂ + k_θ θ₁ = 0,   J_d θ̈₂ − J_p Ω θ̇₁ + k_θ θ₂ = 0.
// With θ₂ = ∓iθ₁ (θ turning with / against the spin), J_d ω² ∓ J_p Ω ω − k_θ = 0:
//   ω_fwd,bwd = (±J_p Ω + √((J_p Ω)² + 4 J_d k_θ)) / (2 J_d):
// the forward whirl rises with speed, the backward whirl falls. The 1× line ω = Ω crosses them
// at (J_d ∓ J_p) Ω² = k_θ: Ω_fwd = √(k_θ / (J_d − J_p)) = 200 rad/s,
// Ω_bwd = √(k_θ / (J_d + J_p)) = 100 rad/s. The four other rigid-body modes (two
// translations across a, the bounce along a, the torsion about a) do not depend on Ω.
constexpr double Jd = 0.5, Jp = 0.3, k_theta = 8000.0;

double whirl_omega(double spin, int sense) {
  const double h = Jp * spin;
  return (sense * h + std::sqrt(h * h + 4.0 * Jd * k_theta)) / (2.0 * Jd);
}

/// The disc case spinning about z or about x; `analyses` follows.
std::string disc_case(char axis, const std::string& analyses) {
  const bool z = axis == 'z';
  // points at ±r on the two axes normal to a; inertia and mount rates in global axes
  const std::string points = z ? "{p1: [0.2, 0, 0], p2: [-0.2, 0, 0], p3: [0, 0.2, 0], "
                                 "p4: [0, -0.2, 0]}"
                               : "{p1: [0, 0.2, 0], p2: [0, -0.2, 0], p3: [0, 0, 0.2], "
                                 "p4: [0, 0, -0.2]}";
  const std::string k = z ? "[4e4, 6e4, 1e5]" : "[1e5, 4e4, 6e4]";
  std::string text = std::string("bodies:\n  disc:\n    mass: 20\n    cg: [0, 0, 0]\n") +
                     "    inertia: " + (z ? "[0.5, 0.5, 0.7]" : "[0.7, 0.5, 0.5]") + "\n" +
                     "    rotor: {polar_inertia: 0.3, axis: " + (z ? "[0, 0, 1]" : "[2, 0, 0]") +
                     "}\n    points: " + points + "\nmounts:\n";
  for (int i = 1; i <= 4; ++i) {
    text += "  - {between: [disc.p" + std::to_string(i) + ", ground], k: " + k + "}\n";
  }
  return text + "analyses:\n" + analyses;
}

class Campbell : public ReadCase {
 protected:
  RunResults run(const std::string& text) {
    c_ = read_case(write(text));
    m_ = build_model(c_);
    s_ = std::make_unique<System>(build_system(c_, m_));
    return run_analyses(c_, {}, m_, *s_, {});
  }
  Case c_;
  BuiltModel m_;
  std::unique_ptr<System> s_;
};

/// The curve whose whirl at the last speed is `sense`; fails if there is not exactly one.
const CampbellCurve* curve_with_whirl(const CampbellRun& r, int sense) {
  const CampbellCurve* found = nullptr;
  for (const CampbellCurve& c : r.curves) {
    if (c.whirl.back() != sense) continue;
    EXPECT_EQ(found, nullptr) << "two curves whirl " << whirl_name(sense);
    found = &c;
  }
  EXPECT_NE(found, nullptr) << "no curve whirls " << whirl_name(sense);
  return found;
}

TEST_F(Campbell, TiltWhirlFrequenciesFollowTheClosedForm) {
  const std::vector<double> speeds = {0, 5, 12.5, 25, 40};
  for (const char axis : {'z', 'x'}) {
    const RunResults r =
        run(disc_case(axis, "  - {type: campbell, speeds_hz: [0, 5, 12.5, 25, 40]}\n"));
    ASSERT_EQ(r.campbell.size(), 1u);
    const CampbellRun& cr = r.campbell[0];
    EXPECT_EQ(cr.rotor_body, "disc");
    EXPECT_EQ(cr.modes_used, 6);  // the default 20, capped at the model's 6 DOF
    ASSERT_EQ(cr.curves.size(), 6u);
    const CampbellCurve* fwd = curve_with_whirl(cr, +1);
    const CampbellCurve* bwd = curve_with_whirl(cr, -1);
    ASSERT_TRUE(fwd && bwd);
    for (std::size_t k = 0; k < speeds.size(); ++k) {
      const double spin = 2 * pi * speeds[k];
      const double f_fwd = whirl_omega(spin, +1) / (2 * pi);
      const double f_bwd = whirl_omega(spin, -1) / (2 * pi);
      EXPECT_NEAR(fwd->frequency_hz[k], f_fwd, 1e-6 * f_fwd) << axis << " " << speeds[k];
      EXPECT_NEAR(bwd->frequency_hz[k], f_bwd, 1e-6 * f_bwd) << axis << " " << speeds[k];
      if (k == 0) continue;
      // whirl judged with spin only; the tilt pair is forward and backward at every speed
      EXPECT_EQ(fwd->whirl[k], +1) << axis << " " << speeds[k];
      EXPECT_EQ(bwd->whirl[k], -1) << axis << " " << speeds[k];
      EXPECT_GT(fwd->frequency_hz[k], fwd->frequency_hz[k - 1]);
      EXPECT_LT(bwd->frequency_hz[k], bwd->frequency_hz[k - 1]);
    }
    EXPECT_EQ(fwd->whirl[0], 0);
    // The other four modes neither move with speed nor whirl (planar or along the axis).
    for (const CampbellCurve& c : cr.curves) {
      if (&c == fwd || &c == bwd) continue;
      for (std::size_t k = 0; k < speeds.size(); ++k) {
        EXPECT_NEAR(c.frequency_hz[k], c.frequency_hz[0], 1e-9 * c.frequency_hz[0]);
        EXPECT_EQ(c.whirl[k], 0) << axis << " " << speeds[k];
      }
      EXPECT_GT(c.min_tracking_mac, 0.999);
    }
    EXPECT_TRUE(cr.warnings.empty());
  }
}

TEST_F(Campbell, AtRestEqualsTheModalAnalysis) {
  const RunResults r = run(disc_case('z',
                                     "  - {type: modal, modes: 6}\n"
                                     "  - {type: campbell, speed_hz: {from: 0, to: 40}}\n"));
  ASSERT_EQ(r.modal.size(), 1u);
  ASSERT_EQ(r.campbell.size(), 1u);
  const CampbellRun& cr = r.campbell[0];
  const Vector& f_modal = r.modal[0].result.frequencies_hz;
  ASSERT_EQ(static_cast<Index>(cr.curves.size()), f_modal.size());
  EXPECT_EQ(cr.speeds_hz.size(), 51u);  // the default number of points
  for (Index i = 0; i < f_modal.size(); ++i) {
    // curves are numbered in frequency order at the first speed
    const CampbellCurve& c = cr.curves[static_cast<std::size_t>(i)];
    EXPECT_NEAR(c.frequency_hz[0], f_modal[i], 1e-9 * f_modal[i]) << i;
    EXPECT_NEAR(c.damping_ratio[0], 0.0, 1e-9) << i;
    EXPECT_NEAR(cr.basis_frequencies_hz[static_cast<std::size_t>(i)], f_modal[i],
                1e-12 * f_modal[i]);
  }
}

TEST_F(Campbell, CriticalSpeedsOfTheSynchronousLineMatchTheClosedForm) {
  // A coarse grid: the crossings are bracketed by it and then solved on the model.
  const RunResults r = run(disc_case('z',
                                     "  - {type: campbell, speed_hz: {from: 0, to: 40, points: 9}, "
                                     "excitation_orders: [1, 2]}\n"));
  const CampbellRun& cr = r.campbell[0];
  const double n_fwd = std::sqrt(k_theta / (Jd - Jp)) / (2 * pi);  // 31.83 Hz
  const double n_bwd = std::sqrt(k_theta / (Jd + Jp)) / (2 * pi);  // 15.92 Hz
  int found = 0;
  for (const CriticalSpeed& x : cr.critical_speeds) {
    EXPECT_TRUE(x.refined);
    EXPECT_NEAR(x.frequency_hz, x.order * x.speed_hz, 1e-12 * x.frequency_hz);
    if (x.order != 1 || x.whirl == 0) continue;
    const double expected = x.whirl > 0 ? n_fwd : n_bwd;
    EXPECT_NEAR(x.speed_hz, expected, 1e-6 * expected) << whirl_name(x.whirl);
    ++found;
  }
  EXPECT_EQ(found, 2);
  // The 2× line: ω = 2Ω on the backward branch, J_d·4Ω² + J_p·2Ω² = k_θ; the forward branch
  // (J_d·4 − J_p·2)Ω² = k_θ: both below 40 Hz.
  for (const CriticalSpeed& x : cr.critical_speeds) {
    if (x.order != 2 || x.whirl == 0) continue;
    const double expected = std::sqrt(k_theta / (4 * Jd + (x.whirl > 0 ? -2 : 2) * Jp)) / (2 * pi);
    EXPECT_NEAR(x.speed_hz, expected, 1e-6 * expected) << whirl_name(x.whirl);
  }
  // Sorted by speed; the four non-whirling modes cross each line once too.
  EXPECT_TRUE(std::is_sorted(
      cr.critical_speeds.begin(), cr.critical_speeds.end(),
      [](const CriticalSpeed& a, const CriticalSpeed& b) { return a.speed_hz < b.speed_hz; }));
  EXPECT_EQ(cr.critical_speeds.size(), 12u);
}

TEST_F(Campbell, ModalDampingSetsTheDampingRatioAtRest) {
  const RunResults r = run(
      disc_case('z', "  - {type: campbell, speeds_hz: [0, 20], modal_damping: 0.02, modes: 5}\n"));
  const CampbellRun& cr = r.campbell[0];
  EXPECT_EQ(cr.modes_used, 5);
  ASSERT_EQ(cr.curves.size(), 5u);
  for (const CampbellCurve& c : cr.curves) EXPECT_NEAR(c.damping_ratio[0], 0.02, 1e-9);
}

TEST_F(Campbell, ABandWithoutModesIsAnInputErrorAtTheBand) {
  // the disc's six modes lie between 14 and 23 Hz; the analysis is on line 14
  try {
    run(disc_case('z', "  - {type: campbell, speeds_hz: [0, 20], band_hz: [100, 200]}\n"));
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr(
                              "case.yaml:14:51: analyses[0].band_hz: no modes in [100, 200] Hz; "
                              "expected a band with at least one mode as the modal basis"));
  }
}

}  // namespace
}  // namespace tmdfe::study::test
