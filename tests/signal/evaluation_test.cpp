/// \file Band RMS, amplitude at a frequency, reductions, before/after CSV.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <sstream>

#include "common/error.h"
#include "signal/evaluation.h"

namespace tmdfe::signal {
namespace {

constexpr double kPi = std::numbers::pi;

TimeHistory two_tones(double fs, Index n, double f1, double a1, double f2, double a2) {
  TimeHistory th;
  th.sample_rate = fs;
  th.names = {"x"};
  th.samples.resize(n, 1);
  for (Index i = 0; i < n; ++i) {
    const double t = i / fs;
    th.samples(i, 0) = a1 * std::sin(2 * kPi * f1 * t) + a2 * std::cos(2 * kPi * f2 * t + 1.0);
  }
  return th;
}

// A 47 Hz tone plus a strong 12 Hz component (the study's low-frequency content): after the
// 25–55 Hz band-pass the steady-state RMS is √((a₁|H(47)|)² + (a₂|H(12)|)²)/√2 exactly.
TEST(Evaluation, BandRmsAfterBandPassEqualsResponseClosedForm) {
  const double fs = 1000.0;
  const TimeHistory th = two_tones(fs, 20000, 47.0, 1.0, 12.0, 5.0);
  const SosFilter bp = butterworth_band_pass(3, 25.0, 55.0, fs);
  const double h47 = std::abs(frequency_response(bp, 47.0));
  const double h12 = std::abs(frequency_response(bp, 12.0));
  const double expected = std::sqrt(std::pow(h47, 2) + std::pow(5.0 * h12, 2)) / std::sqrt(2.0);
  const Vector forward = band_rms(th, bp, false, 2.0);
  const Vector zero_phase = band_rms(th, bp, true, 2.0);
  std::printf("band RMS: forward %.6f, zero-phase %.6f, expected %.6f (unfiltered %.4f)\n",
              forward[0], zero_phase[0], expected, band_rms(th, std::nullopt)[0]);
  EXPECT_NEAR(forward[0] / expected, 1.0, 1e-3);
  // Zero-phase applies |H|² and keeps the end transient, so its own closed form:
  const double expected2 = std::sqrt(std::pow(h47, 4) + std::pow(5.0 * h12 * h12, 2)) /
                           std::sqrt(2.0);
  EXPECT_NEAR(zero_phase[0] / expected2, 1.0, 5e-3);
  EXPECT_NEAR(band_rms(th, std::nullopt)[0], std::sqrt((1.0 + 25.0) / 2), 1e-3);
  EXPECT_THROW(band_rms(th, bp, false, 30.0), InputError);
}

TEST(Evaluation, AmplitudeAtFindsAToneOffTheNominalFrequency) {
  const TimeHistory th = two_tones(1024.0, 10240, 47.43, 0.6, 20.0, 0.1);
  const std::vector<Peak> p = amplitude_at(th, 47.0, 0.25);  // tone 0.43 Hz = 4.3 lines off
  ASSERT_EQ(p.size(), 1u);
  EXPECT_NEAR(p[0].frequency, 47.43, 1e-6);
  EXPECT_NEAR(std::abs(p[0].amplitude), 0.6, 1e-6);
  EXPECT_NEAR(std::arg(p[0].amplitude), -kPi / 2, 1e-6);  // sine = cos(ωt − π/2)
}

TEST(Evaluation, ReductionPercent) {
  const Vector r = reduction_percent(Eigen::Vector3d(1.0, 2.0, 0.5), Eigen::Vector3d(0.22, 0.88, 0.25));
  EXPECT_NEAR(r[0], 78.0, 1e-12);  // the study's 78, 56 and 50 %
  EXPECT_NEAR(r[1], 56.0, 1e-12);
  EXPECT_NEAR(r[2], 50.0, 1e-12);
  EXPECT_THROW(reduction_percent(Eigen::Vector2d(1.0, 0.0), Eigen::Vector2d(1.0, 1.0)), InputError);
  EXPECT_THROW(reduction_percent(Eigen::Vector2d(1.0, 1.0), Eigen::Vector3d(1, 1, 1)), InputError);
}

TEST(Evaluation, BeforeAfterCsvHasBothColumns) {
  PowerSpectrum before;
  before.frequency = Eigen::Vector2d(0.0, 1.0);
  before.names = {"x"};
  before.values = Eigen::Vector2d(4.0, 2.0);
  PowerSpectrum after = before;
  after.values = Eigen::Vector2d(1.0, 0.5);
  std::ostringstream out;
  write_before_after_csv(out, before, after);
  EXPECT_EQ(out.str(), "frequency_hz,x_before,x_after\n0,4,1\n1,2,0.5\n");
  after.names = {"y"};
  EXPECT_THROW(write_before_after_csv(out, before, after), InputError);
}

}  // namespace
}  // namespace tmdfe::signal
