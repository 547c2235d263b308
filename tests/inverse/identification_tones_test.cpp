// Dominant tones of an identified spectrum: the study's 47 Hz unbalance among broadband
// 10–20 Hz unstable-flow forces, identified from four triaxial sensors; interpolation.
#include <gtest/gtest.h>

#include <numbers>
#include <random>

#include "identification_rig.h"

namespace tmdfe::inverse {
namespace {

TEST(IdentificationTones, UnbalanceTonesStandOutOfBroadbandFlowForces) {
  const test::Rig rig = test::make_rig(
      {{0.20, -0.10, 0.25}, {-0.15, 0.20, 0.30}, {0.05, 0.15, -0.10}, {-0.20, -0.20, 0.15}});
  const Matrix s = rig.triaxial(std::vector<Index>{0, 1, 2, 3});
  std::vector<double> lines;
  for (int k = 1; k <= 200; ++k) lines.push_back(0.5 * k);  // 0.5 … 100 Hz
  ComplexMatrix f = ComplexMatrix::Zero(6, 200);
  std::mt19937 gen(7);
  std::uniform_real_distribution<double> amp(0.2, 0.8), phase(-std::numbers::pi, std::numbers::pi);
  for (Index j = 0; j < 200; ++j) {
    const double hz = lines[static_cast<std::size_t>(j)];
    if (hz >= 10.0 && hz <= 20.0) {
      for (int c = 0; c < 3; ++c) f(c, j) = std::polar(amp(gen), phase(gen));
    }
    if (hz == 47.0) f.col(j) = test::unbalance();
  }
  const ComplexMatrix y0 = test::synthesise(rig, s, lines, f);
  // A noise floor of 0.5 % of the rms channel response at 47 Hz (line 93), on every line.
  const double rms47 = y0.col(93).norm() / std::sqrt(12.0);
  const ComplexMatrix y = y0 + test::complex_noise(y0.rows(), y0.cols(), 5e-3 * rms47, 11);
  const LoadSpectrum id = identify(lines, receptance(rig.sys, s, rig.inputs, lines), y);
  for (bool interpolate : {false, true}) {
    ToneOptions topt;
    topt.threshold = 1.0;
    topt.interpolate = interpolate;
    const std::vector<Tone> tones = dominant_tones(id, topt);
    ASSERT_EQ(tones.size(), 3u);
    for (int c = 0; c < 3; ++c) {
      const double ref = std::abs(test::unbalance()(c));
      EXPECT_EQ(tones[c].input, c);
      EXPECT_LE(std::abs(tones[c].frequency_hz - 47.0), 0.5) << interpolate;
      EXPECT_NEAR(tones[c].amplitude, ref, 0.02 * ref) << c << " " << interpolate;
      EXPECT_NEAR(tones[c].phase, std::arg(test::unbalance()(c)), 0.02);  // 2 % in quadrature
    }
  }
  // With the absolute threshold off, the broadband flow forces show up as peaks too.
  ToneOptions loose;
  loose.relative_threshold = 0.1;
  EXPECT_GT(dominant_tones(id, loose).size(), 10u);
}

/// A one-input spectrum with |f| = 2 − 0.8 (f − 47.2)² near 47 Hz (lines every 0.5 Hz).
LoadSpectrum parabolic_peak() {
  LoadSpectrum s;
  s.inputs = ComplexMatrix::Zero(1, 21);
  for (Index j = 0; j < 21; ++j) {
    const double hz = 42.0 + 0.5 * j;
    s.frequency_hz.push_back(hz);
    s.inputs(0, j) = std::polar(std::max(0.1, 2.0 - 0.8 * (hz - 47.2) * (hz - 47.2)), 0.3);
  }
  return s;
}

TEST(IdentificationTones, ParabolicInterpolationFindsTheVertex) {
  const LoadSpectrum s = parabolic_peak();
  ToneOptions opt;
  opt.interpolate = true;
  const std::vector<Tone> t = dominant_tones(s, opt);
  ASSERT_EQ(t.size(), 1u);
  EXPECT_EQ(t[0].line, 10);  // 47.0 Hz: |f| = 1.968 vs 1.928 at 47.5
  EXPECT_NEAR(t[0].frequency_hz, 47.2, 1e-12);
  EXPECT_NEAR(t[0].amplitude, 2.0, 1e-12);
  EXPECT_NEAR(t[0].phase, 0.3, 1e-14);
  opt.interpolate = false;
  const std::vector<Tone> raw = dominant_tones(s, opt);
  ASSERT_EQ(raw.size(), 1u);
  EXPECT_EQ(raw[0].frequency_hz, 47.0);
  EXPECT_NEAR(raw[0].amplitude, 2.0 - 0.8 * 0.04, 1e-12);
}

TEST(IdentificationTones, ThresholdsAndOrdering) {
  LoadSpectrum s;
  s.frequency_hz = {1, 2, 3, 4, 5, 6, 7};
  s.inputs = ComplexMatrix::Zero(2, 7);
  s.inputs.row(0) << 5.0, 1.0, 2.0, 1.0, 0.4, 0.5, 0.1;  // peaks at 1 (edge), 3 and 6 Hz
  ToneOptions opt;
  opt.relative_threshold = 0.0;
  opt.threshold = 0.45;
  std::vector<Tone> t = dominant_tones(s, opt);
  ASSERT_EQ(t.size(), 3u);  // input 1 is all zero: no tone
  EXPECT_EQ(t[0].frequency_hz, 1.0);
  EXPECT_EQ(t[1].frequency_hz, 3.0);
  EXPECT_EQ(t[2].frequency_hz, 6.0);
  opt.relative_threshold = 0.3;  // 1.5 N: only 1 and 3 Hz
  EXPECT_EQ(dominant_tones(s, opt).size(), 2u);
}

}  // namespace
}  // namespace tmdfe::inverse
