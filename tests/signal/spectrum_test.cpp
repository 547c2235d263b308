/// \file Windows, amplitude spectra, peak refinement, Welch PSD, (iω)^k integration.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "common/error.h"
#include "signal/spectrum.h"

namespace tmdfe::signal {
namespace {

constexpr double kPi = std::numbers::pi;

TimeHistory cosine(double fs, Index n, double f, double amplitude, double phase) {
  TimeHistory th;
  th.sample_rate = fs;
  th.names = {"x"};
  th.samples.resize(n, 1);
  for (Index i = 0; i < n; ++i) th.samples(i, 0) = amplitude * std::cos(2 * kPi * f * i / fs + phase);
  return th;
}

TEST(Window, CoherentGainAndEnbwMatchSamplesAndPublishedValues) {
  const Index n = 1000;
  for (WindowType t : {WindowType::rectangular, WindowType::hann, WindowType::flat_top}) {
    const Vector w = window_samples(t, n);
    EXPECT_NEAR(w.maxCoeff(), 1.0, 1e-12) << window_name(t);
    EXPECT_NEAR(w.mean(), coherent_gain(t), 1e-12) << window_name(t);
    EXPECT_NEAR(n * w.squaredNorm() / (w.sum() * w.sum()), enbw_bins(t), 1e-12) << window_name(t);
  }
  // Heinzel, Rüdiger & Schilling (2002), Table: Hann NENBW 1.5, FTSRS 3.7702 bins.
  EXPECT_NEAR(enbw_bins(WindowType::hann), 1.5, 1e-12);
  EXPECT_NEAR(enbw_bins(WindowType::flat_top), 3.7702, 5e-5);
  EXPECT_NEAR(coherent_gain(WindowType::hann), 0.5, 1e-15);
}

TEST(Window, KernelEqualsDirectSum) {
  const Index n = 257;
  for (WindowType t : {WindowType::rectangular, WindowType::hann, WindowType::flat_top}) {
    const Vector w = window_samples(t, n);
    for (double nu : {0.0, 0.3, -0.5, 1.0, 2.7, -4.0, 11.25, 256.0, 300.5}) {
      Complex direct = 0.0;
      for (Index i = 0; i < n; ++i) direct += w[i] * std::polar(1.0, -2 * kPi * nu * i / n);
      EXPECT_LT(std::abs(window_kernel(t, n, nu) - direct), 1e-10 * n)
          << window_name(t) << " nu=" << nu;
    }
  }
}

// A tone between lines k and k+1, δ from 0 to 0.5 lines: the flat-top's largest line reads the
// amplitude within 0.5 % unrefined (FTSRS: 0.2 % worst case), refine_peak recovers it exactly
// up to the image's leakage.
TEST(Spectrum, FlatTopAmplitudeWithinHalfPercentAtAnyOffset) {
  const double fs = 1024.0, amplitude = 2.5;
  const Index n = 4096;
  double worst_raw = 0.0, worst_refined = 0.0, worst_f = 0.0;
  for (int step = 0; step <= 10; ++step) {
    const double delta = 0.05 * step, f = (300.0 + delta) * fs / n;
    const Spectrum s = amplitude_spectrum(cosine(fs, n, f, amplitude, 0.3), WindowType::flat_top);
    Index k = 0;
    s.values.col(0).cwiseAbs().maxCoeff(&k);
    worst_raw = std::max(worst_raw, std::abs(std::abs(s.values(k, 0)) / amplitude - 1.0));
    const Peak p = refine_peak(s, 0, k);
    worst_refined = std::max(worst_refined, std::abs(std::abs(p.amplitude) / amplitude - 1.0));
    worst_f = std::max(worst_f, std::abs(p.frequency - f) / (fs / n));
  }
  std::printf("flat-top worst raw amplitude error %.3e, refined %.3e, frequency %.3e lines\n",
              worst_raw, worst_refined, worst_f);
  EXPECT_LT(worst_raw, 0.005);
  EXPECT_LT(worst_refined, 1e-7);  // measured 1.8e-10
  EXPECT_LT(worst_f, 1e-6);
}

TEST(Spectrum, HannRefinedAmplitudeFrequencyAndPhase) {
  const double fs = 1000.0, amplitude = 0.7, phase = -1.1;
  const Index n = 2000;
  double worst_amp = 0.0, worst_f = 0.0, worst_phase = 0.0, raw_at_half = 0.0;
  for (int step = -10; step <= 10; ++step) {
    const double delta = 0.05 * step, f = (123.0 + delta) * fs / n;
    const Spectrum s = amplitude_spectrum(cosine(fs, n, f, amplitude, phase), WindowType::hann);
    const std::vector<Peak> peaks = find_peaks(s, 0, 0.01, 1);
    ASSERT_EQ(peaks.size(), 1u);
    const Peak& p = peaks[0];
    if (step == 10) raw_at_half = std::abs(s.values(p.line, 0)) / amplitude;
    worst_amp = std::max(worst_amp, std::abs(std::abs(p.amplitude) / amplitude - 1.0));
    worst_f = std::max(worst_f, std::abs(p.frequency - f) / (fs / n));
    worst_phase = std::max(worst_phase, std::abs(std::arg(p.amplitude * std::polar(1.0, -phase))));
  }
  std::printf("hann refined: amplitude %.3e, frequency %.3e lines, phase %.3e rad; raw at 0.5 "
              "line %.4f\n", worst_amp, worst_f, worst_phase, raw_at_half);
  EXPECT_NEAR(raw_at_half, 0.8488, 1e-3);  // Hann scalloping loss 1.42 dB: refinement matters
  EXPECT_LT(worst_amp, 1e-6);  // measured 6.5e-9 (image leakage)
  EXPECT_LT(worst_f, 1e-6);
  EXPECT_LT(worst_phase, 1e-5);
}

TEST(Spectrum, FindPeaksLargestFirstWithThreshold) {
  TimeHistory th = cosine(1000.0, 5000, 47.13, 0.5, 0.0);
  th.samples.col(0) += cosine(1000.0, 5000, 94.26, 1.5, 1.0).samples.col(0);
  th.samples.col(0) += cosine(1000.0, 5000, 141.39, 0.05, 2.0).samples.col(0);
  const Spectrum s = amplitude_spectrum(th, WindowType::hann);
  const std::vector<Peak> all = find_peaks(s, 0, 0.01, 10);
  ASSERT_EQ(all.size(), 3u);  // Hann side lobes stay below 0.01 here
  EXPECT_NEAR(all[0].frequency, 94.26, 1e-5);
  EXPECT_NEAR(std::abs(all[0].amplitude), 1.5, 1e-5);
  EXPECT_NEAR(all[1].frequency, 47.13, 1e-5);
  EXPECT_NEAR(all[2].frequency, 141.39, 1e-4);
  EXPECT_NEAR(std::abs(all[2].amplitude), 0.05, 1e-5);
  EXPECT_EQ(find_peaks(s, 0, 0.1, 10).size(), 2u);
  EXPECT_EQ(find_peaks(s, 0, 0.01, 1).size(), 1u);
}

TEST(Spectrum, CosineOnALineReadsAmplitudeAndPhase) {
  for (WindowType t : {WindowType::rectangular, WindowType::hann, WindowType::flat_top}) {
    for (double phase : {0.0, 0.8, -2.5, kPi / 2}) {
      const Spectrum s = amplitude_spectrum(cosine(512.0, 1024, 64.0, 1.7, phase), t);
      const Complex a = s.values(128, 0);
      EXPECT_NEAR(std::abs(a), 1.7, 1e-12) << window_name(t);
      EXPECT_NEAR(std::arg(a * std::polar(1.0, -phase)), 0.0, 1e-12) << window_name(t);
    }
  }
}

TEST(Spectrum, DetrendRemovesMeanAndLine) {
  Vector x(50), y(50);
  for (Index i = 0; i < 50; ++i) x[i] = y[i] = 3.0 - 0.2 * i;
  detrend(x, Detrend::linear);
  EXPECT_LT(x.cwiseAbs().maxCoeff(), 1e-12);
  detrend(y, Detrend::mean);
  EXPECT_NEAR(y.mean(), 0.0, 1e-12);
  EXPECT_NEAR(y[0], 0.2 * 24.5, 1e-12);
}

TimeHistory white_noise(double sigma, Index n, double fs, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> g(0.0, sigma);
  TimeHistory th;
  th.sample_rate = fs;
  th.names = {"w"};
  th.samples.resize(n, 1);
  for (Index i = 0; i < n; ++i) th.samples(i, 0) = g(rng);
  return th;
}

// Parseval: with a rectangular window and no overlap Σ P_k Δf is exactly the mean square.
TEST(Welch, ParsevalExactForRectangularSegments) {
  const TimeHistory th = white_noise(1.3, 8192, 200.0, 7);
  const PowerSpectrum p = welch_psd(th, {512, 0.0, WindowType::rectangular, Detrend::none});
  EXPECT_EQ(p.n_averages, 16);
  const double df = 200.0 / 512;
  EXPECT_NEAR(p.values.sum() * df, th.samples.squaredNorm() / 8192, 1e-12);
}

// White noise of variance σ² has the one-sided PSD 2σ²/fs. The line average over 511 lines
// estimates the variance of 65 536 samples (relative standard deviation √(2/N) = 0.55 %):
// tolerance 3 % is more than 5σ. Each line averages K = 127 Hann segments at 50 % overlap:
// relative scatter √((1 + 2ρ²)/K) = 0.0912 with ρ² = 0.0278 (Welch 1967; Heinzel et al. 2002
// §10); the measured line-to-line scatter must match within ±20 %.
TEST(Welch, WhiteNoisePsdLevelAndScatter) {
  const double sigma = 0.3, fs = 1000.0;
  const TimeHistory th = white_noise(sigma, 65536, fs, 42);
  const PowerSpectrum p = welch_psd(th, {1024, 0.5, WindowType::hann, Detrend::mean});
  EXPECT_EQ(p.n_averages, 127);
  EXPECT_NEAR(p.enbw, 1.5 * fs / 1024, 1e-12);
  const double level = 2 * sigma * sigma / fs;
  const Vector lines = p.values.col(0).segment(1, 511) / level;
  const double mean = lines.mean();
  const double scatter = std::sqrt((lines.array() - mean).square().sum() / (lines.size() - 1));
  std::printf("white noise PSD: level ratio %.4f, line scatter %.4f (expected 0.0912)\n", mean,
              scatter);
  EXPECT_NEAR(mean, 1.0, 0.03);
  EXPECT_NEAR(scatter, 0.0912, 0.2 * 0.0912);
}

TEST(Welch, AveragedAmplitudeKeepsTone) {
  const TimeHistory th = cosine(1024.0, 16384, 100.0, 0.4, 0.2);
  const PowerSpectrum a = welch_amplitude(th, {1024, 0.5, WindowType::flat_top, Detrend::mean});
  EXPECT_NEAR(a.values.col(0).maxCoeff(), 0.4, 0.4 * 0.002);
}

TEST(Welch, RecordShorterThanSegmentIsInputError) {
  EXPECT_THROW(welch_psd(cosine(100.0, 100, 10.0, 1.0, 0.0), {}), InputError);
}

// a = A cos(ωt + φ) is the second derivative of x = −A/ω² cos(ωt + φ).
TEST(Integration, AccelerationToDisplacementOfARecordPeriodicSine) {
  const double fs = 1024.0, f = 47.0, A = 3.0, phase = 0.4, w = 2 * kPi * f;
  const Index n = 8192;
  const TimeHistory a = cosine(fs, n, f, A, phase);
  const TimeHistory x = integrate(a, 2, 2.0);
  const TimeHistory expected = cosine(fs, n, f, A / (w * w), phase + kPi);
  const double err = (x.samples - expected.samples).cwiseAbs().maxCoeff() / (A / (w * w));
  std::printf("acc->disp periodic sine: max error %.2e of amplitude\n", err);
  EXPECT_LT(err, 1e-9);
  // Once: velocity A/ω sin(ωt + φ) = A/ω cos(ωt + φ − π/2) (odd powers fix the sign of iω).
  const TimeHistory v = integrate(a, 1, 2.0);
  const TimeHistory v_expected = cosine(fs, n, f, A / w, phase - kPi / 2);
  EXPECT_LT((v.samples - v_expected.samples).cwiseAbs().maxCoeff(), 1e-9 * A / w);
  const TimeHistory back = differentiate(x, 2);
  EXPECT_LT((back.samples - a.samples).cwiseAbs().maxCoeff(), 1e-9 * A);
}

// The study's case: a tone not periodic in the record. Flat-top peak of the acceleration,
// refined, then divided by (iω)² at the refined frequency: displacement within 0.5 %.
TEST(Integration, AccelerationToDisplacementOfAnOffLineSineBySpectrum) {
  const double fs = 1000.0, f = 47.37, A = 0.8, phase = -0.9, w = 2 * kPi * f;
  const TimeHistory a = cosine(fs, 8000, f, A, phase);
  const Spectrum s = amplitude_spectrum(a, WindowType::flat_top);
  const std::vector<Peak> peaks = find_peaks(s, 0, 1e-6, 1);
  ASSERT_EQ(peaks.size(), 1u);
  const Complex iw(0.0, 2 * kPi * peaks[0].frequency);
  const Complex x = peaks[0].amplitude / (iw * iw);
  const Complex expected = std::polar(A / (w * w), phase + kPi);
  const double rel = std::abs(x - expected) / std::abs(expected);
  std::printf("acc->disp off-line sine: complex error %.2e\n", rel);
  EXPECT_LT(rel, 0.005);  // the brief's requirement
  EXPECT_LT(rel, 1e-6);   // what the exact-kernel refinement achieves (measured 4e-10)
  EXPECT_NEAR(peaks[0].frequency, f, 1e-6);
}

TEST(Integration, LinesBelowCutoffAreRemoved) {
  TimeHistory a = cosine(256.0, 2048, 1.0, 1.0, 0.0);  // 1 Hz drift-like component
  a.samples.col(0) += cosine(256.0, 2048, 40.0, 1.0, 0.0).samples.col(0);
  const TimeHistory x = integrate(a, 2, 5.0);
  const Spectrum s = amplitude_spectrum(x, WindowType::rectangular);
  EXPECT_LT(std::abs(s.values(8, 0)), 1e-15);  // 1 Hz line (Δf = 0.125 Hz)
  EXPECT_NEAR(std::abs(s.values(320, 0)), 1.0 / std::pow(2 * kPi * 40.0, 2), 1e-12);
}

}  // namespace
}  // namespace tmdfe::signal
