/// \file Simulated measurements: tones, random band, noise, seeds.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "common/error.h"
#include "signal/evaluation.h"
#include "signal/spectrum.h"
#include "signal/synthesis.h"

namespace tmdfe::signal {
namespace {

constexpr double kPi = std::numbers::pi;

/// Receptance of a single-DOF oscillator 1/(k − mω² + icω), m/N.
Complex sdof(double f, double m, double k, double c) {
  const double w = 2 * kPi * f;
  return 1.0 / Complex(k - m * w * w, c * w);
}

/// Two channels, two inputs: two oscillators with cross coupling.
ComplexMatrix two_by_two(double f) {
  ComplexMatrix h(2, 2);
  const Complex h1 = sdof(f, 65.0, 5.2e6, 900.0), h2 = sdof(f, 40.0, 9.5e5, 725.0);
  h << h1, 0.3 * h1, 0.5 * h2, h2;
  return h;
}

SynthesisOptions base_options() {
  SynthesisOptions o;
  o.sample_rate = 2048.0;
  o.duration = 8.0;
  o.names = {"x_disp", "y_acc"};
  o.quantities = {Quantity::displacement, Quantity::acceleration};
  return o;
}

TEST(Synthesis, ToneAmplitudesAndPhasesRecoveredBySpectrum) {
  SynthesisOptions o = base_options();
  o.tones.push_back({47.0, ComplexVector::Zero(2)});
  o.tones[0].amplitude << Complex(3.0, 0.0), Complex(0.0, 1.8);  // the study's forces (N)
  o.tones.push_back({94.37, ComplexVector::Zero(2)});
  o.tones[1].amplitude << Complex(0.4, 0.2), Complex(-0.3, 0.0);
  const TimeHistory th = synthesize(two_by_two, o);
  ASSERT_EQ(th.n_samples(), 16384);
  double worst_amp = 0.0, worst_phase = 0.0;
  for (const Tone& tone : o.tones) {
    const ComplexVector x = two_by_two(tone.frequency) * tone.amplitude;
    const Complex iw(0.0, 2 * kPi * tone.frequency);
    const Complex expected[2] = {x[0], iw * iw * x[1]};
    const std::vector<Peak> peaks = amplitude_at(th, tone.frequency);
    for (int c = 0; c < 2; ++c) {
      worst_amp = std::max(worst_amp, std::abs(std::abs(peaks[c].amplitude) /
                                               std::abs(expected[c]) - 1.0));
      worst_phase = std::max(worst_phase, std::abs(std::arg(peaks[c].amplitude / expected[c])));
    }
  }
  std::printf("synthesis tones: worst amplitude error %.2e, phase %.2e rad\n", worst_amp,
              worst_phase);
  EXPECT_LT(worst_amp, 0.005);  // the brief's requirement
  EXPECT_LT(worst_phase, 0.005);
  EXPECT_LT(worst_amp, 1e-8);  // measured 1.5e-12: flat-top side lobes and refinement
  EXPECT_LT(worst_phase, 1e-8);
}

// A tone is synthesised exactly at its frequency (not on a line): sample i is the formula.
TEST(Synthesis, ToneSamplesAreExactAtTheirFrequency) {
  SynthesisOptions o = base_options();
  o.tones.push_back({47.123, ComplexVector::Zero(2)});
  o.tones[0].amplitude << Complex(1.0, -0.5), Complex(0.2, 0.0);
  const TimeHistory th = synthesize(two_by_two, o);
  const ComplexVector x = two_by_two(47.123) * o.tones[0].amplitude;
  for (Index i : {0, 1, 777, 16383}) {
    const double t = i / o.sample_rate;
    EXPECT_NEAR(th.samples(i, 0), (x[0] * std::polar(1.0, 2 * kPi * 47.123 * t)).real(),
                1e-12 * std::abs(x[0]));
  }
  // Snapped: the tone moves to line round(47.123·8) = 377 (47.125 Hz) and reads exactly there.
  o.snap_tones_to_lines = true;
  const Spectrum s = amplitude_spectrum(synthesize(two_by_two, o), WindowType::rectangular);
  const ComplexVector xs = two_by_two(47.125) * o.tones[0].amplitude;
  EXPECT_NEAR(std::abs(s.values(377, 0) - xs[0]), 0.0, 1e-9 * std::abs(xs[0]));
}

// Random band only, H = constant 1e-3 m/N: the output PSD is |H|²S in the band. Welch with
// K = 127 Hann segments: line scatter 9 % (see spectrum_test), the mean over the ≈ 90 lines
// inside the band is then within ≈ 1 % (1σ); tolerance 5 %. Out of band: Hann leakage only.
TEST(Synthesis, RandomBandPsdLevelAndVariance) {
  SynthesisOptions o;
  o.sample_rate = 1024.0;
  o.duration = 64.0;
  o.names = {"d"};
  o.quantities = {Quantity::displacement};
  o.random.push_back({20.0, 200.0, Vector::Constant(1, 0.01)});
  o.seed = 11;
  auto h = [](double) { return ComplexMatrix::Constant(1, 1, Complex(1e-3, 0.0)); };
  const TimeHistory th = synthesize(h, o);
  const double level = 1e-6 * 0.01;
  // Exact by construction (deterministic line amplitudes): variance = S|H|²·(lines·Δf).
  const double df = 1.0 / 64.0;
  const double n_lines = std::floor(200.0 / df) - std::ceil(20.0 / df) + 1;
  EXPECT_NEAR(th.samples.squaredNorm() / th.n_samples(), level * n_lines * df, 1e-9 * level * n_lines * df);
  const PowerSpectrum p = welch_psd(th, {1024, 0.5, WindowType::hann, Detrend::mean});
  double in_band = 0.0, out_band = 0.0;
  int n_in = 0, n_out = 0;
  for (Index k = 0; k < p.n_lines(); ++k) {
    const double f = p.frequency[k];
    if (f >= 30.0 && f <= 190.0) in_band += p.values(k, 0), ++n_in;
    if (f >= 300.0 && f <= 500.0) out_band += p.values(k, 0), ++n_out;
  }
  in_band /= n_in * level;
  out_band /= n_out * level;
  std::printf("synthesis random band: in-band PSD ratio %.4f, out-of-band %.2e\n", in_band,
              out_band);
  EXPECT_NEAR(in_band, 1.0, 0.05);
  EXPECT_LT(out_band, 1e-6);
}

// Interpolated H (transfer_step) against H on every line, for an oscillator with ζ = 2 % at
// 45 Hz (half-power bandwidth 1.8 Hz): step 0.1 Hz. Linear interpolation of a resonance with
// step h and bandwidth b errs by about (h/b)²/8 ≈ 0.04 % at the peak: tolerance 1 % of the
// record's RMS, and the same seed gives the same phases in both.
TEST(Synthesis, InterpolatedTransferFunctionAgreesWithEveryLine) {
  SynthesisOptions o;
  o.sample_rate = 512.0;
  o.duration = 16.0;
  o.names = {"a"};
  o.quantities = {Quantity::acceleration};
  o.random.push_back({20.0, 80.0, Vector::Constant(1, 4.0)});
  int calls = 0;
  auto h = [&](double f) {
    ++calls;
    const double m = 10.0, k = m * std::pow(2 * kPi * 45.0, 2), c = 2 * 0.02 * std::sqrt(k * m);
    return ComplexMatrix::Constant(1, 1, sdof(f, m, k, c));
  };
  const TimeHistory exact = synthesize(h, o);
  const int exact_calls = calls;
  calls = 0;
  o.transfer_step = 0.1;
  const TimeHistory interp = synthesize(h, o);
  std::printf("interpolated H: %d calls instead of %d, relative difference %.2e\n", calls,
              exact_calls, (interp.samples - exact.samples).norm() / exact.samples.norm());
  EXPECT_EQ(exact_calls, 961);  // lines 320 … 1280 at Δf = 1/16 Hz
  EXPECT_EQ(calls, 601);        // grid points 200 … 800
  EXPECT_LT((interp.samples - exact.samples).norm(), 0.01 * exact.samples.norm());
  EXPECT_GT((interp.samples - exact.samples).norm(), 0.0);
}

// Sample RMS of N Gaussian samples has relative standard deviation 1/√(2N) = 0.22 % for
// N = 102 400; tolerance 1.5 % (≈ 7σ).
TEST(Synthesis, SensorNoiseRms) {
  SynthesisOptions o = base_options();
  o.duration = 50.0;
  o.noise_rms = Eigen::Vector2d(0.02, 3.0);
  const TimeHistory th = synthesize(two_by_two, o);
  for (int c = 0; c < 2; ++c) {
    const double rms = std::sqrt(th.samples.col(c).squaredNorm() / th.n_samples());
    EXPECT_NEAR(rms / o.noise_rms[c], 1.0, 0.015) << c;
    EXPECT_NEAR(th.samples.col(c).mean() / o.noise_rms[c], 0.0, 0.015) << c;
  }
  // Channels are independent.
  const double corr = th.samples.col(0).dot(th.samples.col(1)) /
                      (th.samples.col(0).norm() * th.samples.col(1).norm());
  EXPECT_LT(std::abs(corr), 0.015);
}

TEST(Synthesis, SameSeedSameRecordOtherSeedDifferent) {
  SynthesisOptions o = base_options();
  o.duration = 2.0;
  o.random.push_back({10.0, 100.0, Eigen::Vector2d(1.0, 0.5)});
  o.noise_rms = Eigen::Vector2d(1e-7, 1e-3);
  o.seed = 5;
  const TimeHistory a = synthesize(two_by_two, o), b = synthesize(two_by_two, o);
  EXPECT_TRUE((a.samples.array() == b.samples.array()).all());
  o.seed = 6;
  const TimeHistory c = synthesize(two_by_two, o);
  for (int ch = 0; ch < 2; ++ch) {
    const double rms = a.samples.col(ch).norm();
    EXPECT_GT((a.samples.col(ch) - c.samples.col(ch)).norm(), 0.5 * rms) << ch;
  }
}

TEST(Synthesis, InconsistentSizesAreInputErrors) {
  SynthesisOptions o = base_options();
  o.tones.push_back({47.0, ComplexVector::Ones(2)});
  o.quantities.pop_back();
  EXPECT_THROW(synthesize(two_by_two, o), InputError);
  o = base_options();
  o.tones.push_back({47.0, ComplexVector::Ones(3)});
  EXPECT_THROW(synthesize(two_by_two, o), InputError);  // H is 2×2
  o = base_options();
  o.tones.push_back({1500.0, ComplexVector::Ones(2)});
  EXPECT_THROW(synthesize(two_by_two, o), InputError);  // above fs/2
  o = base_options();
  o.random.push_back({10.0, 100.0, Eigen::Vector2d(-1.0, 0.5)});
  EXPECT_THROW(synthesize(two_by_two, o), InputError);
}

}  // namespace
}  // namespace tmdfe::signal
