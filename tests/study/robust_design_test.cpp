// Robust absorber design (issue 13): the speed range with unbalance ∝ Ω², parameter
// scenarios (worst case), no amplification anywhere in the range, multi-start from the
// classical tuning, and damping only where the case declares a damper. On a 1-DOF primary
// with a 1-DOF absorber, where every figure has a closed form.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <fstream>
#include <numbers>

#include "study/analyses/run_case.h"
#include "study/build/build_model.h"

namespace tmdfe::study {
namespace {

using ::testing::HasSubstr;
constexpr double kTwoPi = 2 * std::numbers::pi;

// 100 kg on 1e5 N/m along x (f₁ = 5.03 Hz), a 5 kg absorber (μ = 0.05) started far from any
// tuning (k 4e3 N/m: 4.5 Hz; c 30 N·s/m).
std::string sdof(const std::string& analysis_keys, const std::string& mount_c = "0") {
  return "bodies: {m: {mass: 100, cg: [0, 0, 0], inertia: [1, 1, 1]}}\n"
         "supports: [{nodes: [m], fix: [uy, uz, rx, ry, rz]}]\n"
         "mounts: [{between: [m, ground], k: [1.0e5, 0, 0], c: [" + mount_c + ", 0, 0]}]\n"
         "absorbers:\n"
         "  tmd: {type: lumped, at: m, mass: 5, directions: [x], k: [4.0e3], c: [30],\n"
         "        form: per_direction}\n"
         "loads: {f: [{type: force, at: m, force: [1, 0, 0]}]}\n"
         "analyses:\n"
         "  - type: optimise\n"
         "    loads: [f]\n"
         "    outputs: [{at: m, directions: [x]}]\n"
         "    variables:\n"
         "      - {absorber: tmd, parameter: k_x, lower: 1.0e3, upper: 1.0e4}\n"
         "      - {absorber: tmd, parameter: c_x, lower: 1, upper: 200}\n" +
         analysis_keys;
}

Case read_text(const std::string& text, const std::string& name) {
  const std::string path = ::testing::TempDir() + "/tmdfe_robust_" + name + ".yaml";
  std::ofstream(path) << text;
  return read_case(path);
}

OptimiseRun optimise(const Case& c) {
  const BuiltModel m = build_model(c);
  const System s = build_system(c, m);
  return run_optimise(c, c.analyses.front(), m, s, {});
}

double value(const OptimiseRun& r, const std::string& name) {
  for (std::size_t i = 0; i < r.variables.size(); ++i)
    if (r.variables[i] == name) return r.runs[0].result.design(static_cast<Index>(i));
  throw std::logic_error("no variable " + name);
}

/// |x₁| of the primary (M, K, C) with the absorber (m, k, c) under F at ω.
double primary(double w, double F, double K, double C, double k, double c) {
  const double M = 100, m = 5;
  const std::complex<double> i(0, 1);
  const std::complex<double> za = k + i * w * c;            // absorber spring-dashpot
  const std::complex<double> da = za - m * w * w;           // absorber row
  const std::complex<double> d1 = K + i * w * C + za - M * w * w - za * za / da;
  return std::abs(F / d1);
}

TEST(RobustDesign, PeakOverABandFromAFarStartIsDenHartogsTuning) {
  // The H∞ optimum of an undamped primary (benchmarks.md, μ = 0.05): f = 1/(1 + μ) =
  // 0.952381, ζ_a = √(3μ/(8(1 + μ))) = 0.133631 (Den Hartog; the exact minimax of Nishihara &
  // Asami 2002 is ζ_a = 0.13394, 0.23 % away). The case starts at 4.5 Hz and ζ_a = 0.105; the
  // grid (61 points over 3.5–6.5 Hz) is refined between its points.
  const OptimiseRun r = optimise(read_text(
      sdof("    frequency_hz: {from: 3.5, to: 6.5, points: 61}\n    objective: peak\n"), "dh"));
  const double k = value(r, "tmd.k_x"), c = value(r, "tmd.c_x");
  const double w1 = std::sqrt(1e5 / 100.0), wa = std::sqrt(k / 5.0);
  const double f = wa / w1, zeta = c / (2 * 5.0 * wa);
  std::printf("[ measured ] f = %.6f (Den Hartog 0.952381), zeta_a = %.6f (0.133631), %d grid "
              "points added, %zu starts\n", f, zeta, r.refinements, r.starts.size());
  EXPECT_NEAR(f / 0.952381 - 1, 0, 0.01);
  EXPECT_NEAR(zeta / 0.133631 - 1, 0, 0.01);
  EXPECT_GE(r.starts.size(), 3u);  // case, tuned, space-filling
}

TEST(RobustDesign, SpeedRangeForceGrowsAsSpeedSquaredAndSpinFollows) {
  // speed_hz: the force given at the nominal speed scales as (Ω/Ω_nom)²; the untreated
  // response of the 1-DOF primary is F(Ω)/|K − MΩ²| at every grid point.
  const OptimiseRun r = optimise(read_text(
      sdof("    speed_hz: {nominal: 8, range_percent: 10, points: 5}\n    objective: rms\n"),
      "speed"));
  ASSERT_EQ(r.frequencies_hz.size(), 5u);
  EXPECT_NEAR(r.frequencies_hz.front(), 7.2, 1e-12);
  EXPECT_NEAR(r.frequencies_hz.back(), 8.8, 1e-12);
  ASSERT_EQ(r.channels.size(), 1u);
  for (std::size_t j = 0; j < 5; ++j) {
    const double f = r.frequencies_hz[j], w = kTwoPi * f;
    const double expected = (f / 8.0) * (f / 8.0) / std::abs(1e5 - 100 * w * w);
    EXPECT_NEAR(r.channels[0].before[j] / expected - 1, 0, 1e-9) << f;
  }
}

TEST(RobustDesign, NoAmplificationHoldsAtEveryPointOfTheRangeAndScenario) {
  // Above the primary's resonance (the range 8 ± 15 % Hz) an absorber tuned inside the range
  // amplifies the response near its upper coupled mode; with no_amplification the design
  // must not, at any point of the fine check grid, in any scenario (mounts ±20 %).
  const OptimiseRun r = optimise(read_text(
      sdof("    speed_hz: {nominal: 8, range_percent: 15, points: 7}\n    objective: peak\n"
           "    no_amplification: true\n    scenarios: {mount_stiffness_percent: 20}\n",
           "300"),
      "noamp"));
  ASSERT_TRUE(r.robustness.has_value());
  const RobustnessCheck& rc = *r.robustness;
  ASSERT_EQ(rc.scenarios.size(), 3u);
  std::printf("[ measured ] worst after/before %.6f at %.4f Hz (%s); worst |y| %.4e -> %.4e\n",
              rc.worst_ratio, rc.worst_ratio_hz, rc.worst_ratio_scenario.c_str(),
              rc.worst_before, rc.worst_after);
  EXPECT_TRUE(rc.never_amplifies);
  EXPECT_LE(rc.worst_ratio, 1.0 + 1e-6);
  EXPECT_LT(rc.worst_after, rc.worst_before);
  // The check's responses are the closed form (mounts scaled in the scenarios).
  const double k = value(r, "tmd.k_x"), c = value(r, "tmd.c_x");
  const double scale[] = {1.0, 0.8, 1.2};
  for (std::size_t s = 0; s < 3; ++s) {
    for (std::size_t j = 0; j < rc.frequencies_hz.size(); j += 40) {
      const double f = rc.frequencies_hz[j], w = kTwoPi * f, F = (f / 8) * (f / 8);
      const double after = primary(w, F, 1e5 * scale[s], 300, k, c);
      EXPECT_NEAR(rc.after[s](0, static_cast<Index>(j)) / after - 1, 0, 1e-8) << rc.scenarios[s];
    }
  }
}

TEST(RobustDesign, NeverWorseThanAGoodStart) {
  // Started at Den Hartog's design (k = m (ω₁/(1+μ))², c = 2 ζ_a m ω_a): the design may not
  // end worse than where it began.
  std::string text = sdof("    frequency_hz: {from: 3.5, to: 6.5, points: 61}\n    objective: peak\n");
  text.replace(text.find("k: [4.0e3], c: [30]"), 19, "k: [4535.1], c: [38.35]");
  const OptimiseRun r = optimise(read_text(text, "good"));
  EXPECT_LE(r.objective_after, r.objective_start * (1 + 1e-9));
  for (const OptimiseStart& s : r.starts)
    if (s.status == "solved") EXPECT_LE(s.objective, s.start_objective * (1 + 1e-9)) << s.label;
}

}  // namespace
}  // namespace tmdfe::study
