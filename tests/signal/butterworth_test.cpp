/// \file Butterworth design against an independent reference and closed forms; filtering.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "common/error.h"
#include "signal/butterworth.h"

namespace tmdfe::signal {
namespace {

constexpr double kPi = std::numbers::pi;

/// Closed-form |H|² of the bilinear Butterworth: Ω = 2fs tan(πf/fs), and
/// LP 1/(1 + (Ω/Ωc)^{2n}), HP 1/(1 + (Ωc/Ω)^{2n}), BP 1/(1 + ((Ω² − Ω₀²)/(BΩ))^{2n}).
double closed_form(char kind, int n, double fa, double fb, double fs, double f) {
  auto warp = [&](double x) { return 2 * fs * std::tan(kPi * x / fs); };
  const double w = warp(f), wa = warp(fa);
  double r = 0.0;
  if (kind == 'l') r = w / wa;
  if (kind == 'h') r = wa / w;
  if (kind == 'b') {
    const double wb = warp(fb);
    r = (w * w - wa * wb) / ((wb - wa) * w);
  }
  return 1.0 / std::sqrt(1.0 + std::pow(r * r, n));
}

// Reference: tests/signal/butterworth_reference.py (polynomial substitution of the prototype
// 1/(s³+2s²+2s+1), not poles; `python3 tests/signal/butterworth_reference.py`). scipy is not
// installed on this machine; scipy.signal.butter(3, [25, 55], 'bandpass', fs=1000) designs the
// same filter (bilinear with prewarped edges) by its pole–zero route and could be used to
// cross-check these numbers elsewhere.
TEST(Butterworth, BandPassOrder3CoefficientsEqualReference) {
  const std::vector<double> b_ref = {0.00069934964990100545, 0, -0.0020980489497030162, 0,
                                     0.0020980489497030162, 0, -0.00069934964990100545};
  const std::vector<double> a_ref = {1, -5.471158781948783, 12.620664980931808,
                                     -15.7085628401276, 11.126485084827996,
                                     -4.2528326048756382, 0.68553597728466387};
  const SosFilter f = butterworth_band_pass(3, 25.0, 55.0, 1000.0);
  EXPECT_EQ(f.sections.size(), 3u);
  const TransferPolynomials p = to_polynomials(f);
  ASSERT_EQ(p.b.size(), 7u);
  ASSERT_EQ(p.a.size(), 7u);
  double worst = 0.0;
  for (int i = 0; i < 7; ++i) {
    EXPECT_NEAR(p.b[i], b_ref[i], 1e-12 * 7e-4) << "b" << i;
    EXPECT_NEAR(p.a[i], a_ref[i], 1e-12 * 16.0) << "a" << i;
    worst = std::max({worst, std::abs(p.b[i] - b_ref[i]) / 7e-4, std::abs(p.a[i] - a_ref[i]) / 16});
  }
  std::printf("order-3 band-pass coefficients: worst relative difference %.2e\n", worst);
}

TEST(Butterworth, LowPassOrder2EqualsHandDerivedBilinear) {
  // n = 2, Ωc = 2fs tan(πfc/fs) = K c with K = 2fs, c = tan(π/8) at fc = fs/8:
  // H(s) = Ωc²/(s² + √2 Ωc s + Ωc²), s = K(1 − z⁻¹)/(1 + z⁻¹):
  // b = c²(1, 2, 1)/D, a = (1 + √2c + c², 2(c² − 1), 1 − √2c + c²)/D, D = 1 + √2c + c².
  const double c = std::tan(kPi / 8), d = 1 + std::sqrt(2.0) * c + c * c;
  const TransferPolynomials p = to_polynomials(butterworth_low_pass(2, 100.0, 800.0));
  const double b[3] = {c * c / d, 2 * c * c / d, c * c / d};
  const double a[3] = {1.0, 2 * (c * c - 1) / d, (1 - std::sqrt(2.0) * c + c * c) / d};
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(p.b[i], b[i], 1e-15);
    EXPECT_NEAR(p.a[i], a[i], 1e-15);
  }
}

TEST(Butterworth, MinusThreeDecibelsAtTheEdges) {
  const double fs = 1000.0, h = 1.0 / std::sqrt(2.0);
  for (int n = 1; n <= 8; ++n) {
    EXPECT_NEAR(std::abs(frequency_response(butterworth_low_pass(n, 30.0, fs), 30.0)), h, 1e-12);
    EXPECT_NEAR(std::abs(frequency_response(butterworth_high_pass(n, 30.0, fs), 30.0)), h, 1e-12);
    const SosFilter bp = butterworth_band_pass(n, 25.0, 55.0, fs);
    EXPECT_NEAR(std::abs(frequency_response(bp, 25.0)), h, 1e-12) << n;
    EXPECT_NEAR(std::abs(frequency_response(bp, 55.0)), h, 1e-12) << n;
  }
}

TEST(Butterworth, MagnitudeEqualsClosedFormEverywhere) {
  const double fs = 1000.0;
  double worst = 0.0;
  for (int n = 1; n <= 6; ++n) {
    const SosFilter lp = butterworth_low_pass(n, 40.0, fs), hp = butterworth_high_pass(n, 40.0, fs);
    const SosFilter bp = butterworth_band_pass(n, 25.0, 55.0, fs);
    for (double f = 1.0; f < 500.0; f += 7.3) {
      worst = std::max(worst, std::abs(std::abs(frequency_response(lp, f)) -
                                       closed_form('l', n, 40, 0, fs, f)));
      worst = std::max(worst, std::abs(std::abs(frequency_response(hp, f)) -
                                       closed_form('h', n, 40, 0, fs, f)));
      worst = std::max(worst, std::abs(std::abs(frequency_response(bp, f)) -
                                       closed_form('b', n, 25, 55, fs, f)));
    }
  }
  std::printf("Butterworth |H| vs closed form, orders 1-6: worst %.2e\n", worst);
  EXPECT_LT(worst, 1e-12);
}

// Far below Nyquist the digital filter follows the analog asymptote −20n dB/decade.
TEST(Butterworth, RollOffIsTwentyNDecibelsPerDecade) {
  const double fs = 100000.0;
  for (int n = 1; n <= 5; ++n) {
    const SosFilter lp = butterworth_low_pass(n, 2.0, fs);
    const double slope = 20 * std::log10(std::abs(frequency_response(lp, 200.0)) /
                                         std::abs(frequency_response(lp, 2000.0)));
    EXPECT_NEAR(slope, 20.0 * n, 0.05 * n) << n;
    const SosFilter hp = butterworth_high_pass(n, 500.0, fs);
    const double hslope = 20 * std::log10(std::abs(frequency_response(hp, 5.0)) /
                                          std::abs(frequency_response(hp, 0.5)));
    EXPECT_NEAR(hslope, 20.0 * n, 1e-3 * n) << n;
  }
  // Band-pass of order n: n poles each side, so −20n dB/decade below f_low.
  const SosFilter bp = butterworth_band_pass(3, 25.0, 55.0, 1000.0);
  const double slope = 20 * std::log10(std::abs(frequency_response(bp, 0.5)) /
                                       std::abs(frequency_response(bp, 0.05)));
  EXPECT_NEAR(slope, 60.0, 0.01);
}

/// Least-squares complex amplitude Y of y ≈ Re(Y e^{iωt}) over samples [from, N).
Complex fit_tone(const Vector& y, double f, double fs, Index from) {
  Eigen::MatrixXd A(y.size() - from, 2);
  for (Index i = from; i < y.size(); ++i) {
    A(i - from, 0) = std::cos(2 * kPi * f * i / fs);
    A(i - from, 1) = -std::sin(2 * kPi * f * i / fs);
  }
  const Eigen::Vector2d c = A.colPivHouseholderQr().solve(y.tail(y.size() - from));
  return {c[0], c[1]};
}

// Two routes: filtering samples in the time domain vs evaluating H(e^{iωT}).
TEST(Butterworth, ForwardFilterPhaseEqualsDesignedResponse) {
  const double fs = 1000.0;
  const SosFilter bp = butterworth_band_pass(3, 25.0, 55.0, fs);
  for (double f : {20.0, 30.0, 47.0, 60.0}) {
    Vector x(6000);
    for (Index i = 0; i < x.size(); ++i) x[i] = std::cos(2 * kPi * f * i / fs);
    const Complex y = fit_tone(filter_forward(bp, x), f, fs, 3000);  // transient gone by 3 s
    const Complex h = frequency_response(bp, f);
    EXPECT_NEAR(std::abs(y - h), 0.0, 1e-9) << f;
    EXPECT_NEAR(std::arg(y / h), 0.0, 1e-8) << f;
  }
}

TEST(Butterworth, ZeroPhaseFilterKeepsPhaseOfAnInBandSine) {
  const double fs = 1000.0, f = 40.0;
  const SosFilter bp = butterworth_band_pass(3, 25.0, 55.0, fs);
  Vector x(5000);
  for (Index i = 0; i < x.size(); ++i) x[i] = std::sin(2 * kPi * f * i / fs + 0.3);
  const Vector y = filter_zero_phase(bp, x);
  const double g = std::norm(frequency_response(bp, f));  // |H|² of the two passes
  const Complex fit = fit_tone(y.head(4000), f, fs, 1000);  // interior: 1 s … 4 s
  EXPECT_NEAR(std::abs(fit), g, 1e-9);
  EXPECT_NEAR(std::arg(fit), 0.3 - kPi / 2, 1e-9);
  // Away from the edges the output is the input scaled by |H|², sample by sample.
  const double mid = (y.segment(1000, 3000) - g * x.segment(1000, 3000)).cwiseAbs().maxCoeff();
  // Edge padding keeps the start-up error small; measured and bounded, not zero.
  const double edge = (y.head(200) - g * x.head(200)).cwiseAbs().maxCoeff();
  std::printf("filtfilt in-band sine: interior error %.2e, first 0.2 s error %.2e\n", mid, edge);
  EXPECT_LT(mid, 1e-9);
  EXPECT_LT(edge, 0.5);
  // Causal filtering of the same sine does shift its phase.
  const Complex fwd = fit_tone(filter_forward(bp, x), f, fs, 1000);
  EXPECT_GT(std::abs(std::arg(fwd) - (0.3 - kPi / 2)), 0.1);
}

TEST(Butterworth, ZeroPhaseOfConstantIsExactWithSteadyStateStart) {
  // Low-pass passes DC with gain 1: steady-state initial conditions leave no transient.
  const SosFilter lp = butterworth_low_pass(4, 10.0, 1000.0);
  const Vector y = filter_zero_phase(lp, Vector::Constant(300, 2.5));
  EXPECT_LT((y.array() - 2.5).abs().maxCoeff(), 1e-12);
}

// A straight line is its own odd extension and passes a low-pass (unit DC gain, |H|² with
// zero group delay) unchanged: with the edge padding and steady-state start the output is
// the line up to the start-up transient, which has decayed within the padding.
TEST(Butterworth, ZeroPhaseKeepsARampUpToTheEdges) {
  const SosFilter lp = butterworth_low_pass(2, 200.0, 1000.0);
  Vector x(400);
  for (Index i = 0; i < x.size(); ++i) x[i] = 1.0 + 0.01 * i;
  const Vector y = filter_zero_phase(lp, x);
  const double err = (y - x).cwiseAbs().maxCoeff();
  std::printf("filtfilt ramp: max error %.2e (ramp range 4)\n", err);
  EXPECT_LT(err, 1e-4);
}

TEST(Butterworth, InvalidDesignIsInputError) {
  EXPECT_THROW(butterworth_low_pass(0, 10.0, 100.0), InputError);
  EXPECT_THROW(butterworth_low_pass(2, 50.0, 100.0), InputError);
  EXPECT_THROW(butterworth_band_pass(3, 55.0, 25.0, 1000.0), InputError);
  try {
    butterworth_band_pass(3, 25.0, 600.0, 1000.0);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("f_high = 600 Hz; expected 0 < f < fs/2 = 500 Hz"),
              std::string::npos) << e.what();
  }
  EXPECT_THROW(filter_zero_phase(butterworth_band_pass(3, 25, 55, 1000), Vector::Zero(21)),
               InputError);
}

}  // namespace
}  // namespace tmdfe::signal
