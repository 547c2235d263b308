/// \file Amplitude spectra, Welch averaging, peak refinement, (iω)^k scaling.
#include "signal/spectrum.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "common/error.h"
#include "signal/fft.h"

namespace tmdfe::signal {

void detrend(Vector& x, Detrend kind) {
  const Index n = static_cast<Index>(x.size());
  if (kind == Detrend::none || n == 0) return;
  if (kind == Detrend::mean || n < 2) {
    x.array() -= x.mean();
    return;
  }
  // Least-squares line a + b·(i − ī): b = Σ(i − ī)x / Σ(i − ī)².
  const double ibar = 0.5 * (n - 1);
  double sxx = 0.0, sxy = 0.0;
  for (Index i = 0; i < n; ++i) {
    sxx += (i - ibar) * (i - ibar);
    sxy += (i - ibar) * x[i];
  }
  const double a = x.mean(), b = sxy / sxx;
  for (Index i = 0; i < n; ++i) x[i] -= a + b * (i - ibar);
}

namespace {

Vector line_frequencies(Index n, double fs) {
  Vector f(n / 2 + 1);
  for (Index k = 0; k <= n / 2; ++k) f[k] = k * fs / n;
  return f;
}

/// One-sided scale of line k: 1 at DC and (even n) Nyquist, 2 elsewhere.
double side_factor(Index k, Index n) { return (k == 0 || (n % 2 == 0 && k == n / 2)) ? 1.0 : 2.0; }

void require_channels(const TimeHistory& th) {
  TMDFE_ASSERT(th.sample_rate > 0.0);
  TMDFE_ASSERT(static_cast<Index>(th.names.size()) == th.n_channels());
}

}  // namespace

Spectrum amplitude_spectrum(const TimeHistory& th, WindowType window, Detrend detrend_kind) {
  require_channels(th);
  const Index n = th.n_samples();
  TMDFE_ASSERT(n >= 2);
  const Vector w = window_samples(window, n);
  const double sum_w = w.sum();
  Spectrum s;
  s.frequency = line_frequencies(n, th.sample_rate);
  s.names = th.names;
  s.window = window;
  s.n_samples = n;
  s.sample_rate = th.sample_rate;
  s.values.resize(n / 2 + 1, th.n_channels());
  for (Index c = 0; c < th.n_channels(); ++c) {
    Vector x = th.samples.col(c);
    detrend(x, detrend_kind);
    const ComplexVector X = real_fft(x.cwiseProduct(w));
    for (Index k = 0; k <= n / 2; ++k) s.values(k, c) = X[k] * (side_factor(k, n) / sum_w);
  }
  return s;
}

namespace {

/// Shared Welch loop: accumulates mean |X_k|² per channel over the segments.
PowerSpectrum welch_power(const TimeHistory& th, const WelchOptions& o, Vector& w) {
  require_channels(th);
  const Index L = o.segment_length, n = th.n_samples();
  if (L < 2 || !(o.overlap >= 0.0 && o.overlap < 1.0)) {
    throw InputError("Welch: segment_length " + std::to_string(L) + ", overlap " +
                     std::to_string(o.overlap) + "; expected length ≥ 2 and 0 ≤ overlap < 1");
  }
  if (n < L) {
    throw InputError("Welch: record of " + std::to_string(n) + " samples is shorter than one " +
                     "segment of " + std::to_string(L) + "; use a shorter segment_length");
  }
  const Index step = std::max<Index>(1, L - static_cast<Index>(std::lround(o.overlap * L)));
  const Index n_seg = 1 + (n - L) / step;
  w = window_samples(o.window, L);
  PowerSpectrum p;
  p.frequency = line_frequencies(L, th.sample_rate);
  p.names = th.names;
  p.n_averages = n_seg;
  p.enbw = enbw_bins(o.window) * th.sample_rate / L;
  p.values = Matrix::Zero(L / 2 + 1, th.n_channels());
  for (Index c = 0; c < th.n_channels(); ++c) {
    for (Index s = 0; s < n_seg; ++s) {
      Vector x = th.samples.col(c).segment(s * step, L);
      detrend(x, o.detrend);
      const ComplexVector X = real_fft(x.cwiseProduct(w));
      p.values.col(c) += X.cwiseAbs2();
    }
  }
  p.values /= static_cast<double>(n_seg);
  return p;
}

}  // namespace

PowerSpectrum welch_psd(const TimeHistory& th, const WelchOptions& options) {
  Vector w;
  PowerSpectrum p = welch_power(th, options, w);
  const Index L = options.segment_length;
  const double norm = th.sample_rate * w.squaredNorm();
  for (Index k = 0; k < p.n_lines(); ++k) p.values.row(k) *= side_factor(k, L) / norm;
  return p;
}

PowerSpectrum welch_amplitude(const TimeHistory& th, const WelchOptions& options) {
  Vector w;
  PowerSpectrum p = welch_power(th, options, w);
  const Index L = options.segment_length;
  const double sum_w = w.sum();
  for (Index k = 0; k < p.n_lines(); ++k) {
    p.values.row(k) = p.values.row(k).cwiseSqrt() * (side_factor(k, L) / sum_w);
  }
  return p;
}

Peak refine_peak(const Spectrum& spectrum, Index channel, Index line) {
  const Index n = spectrum.n_samples, last = spectrum.n_lines() - 1;
  TMDFE_ASSERT(line >= 0 && line <= last && channel >= 0 && channel < spectrum.values.cols());
  const auto col = spectrum.values.col(channel);
  Peak p;
  p.line = line;
  p.frequency = spectrum.frequency[line];
  p.amplitude = col[line];
  if (line == 0 || line == last || std::abs(col[line]) == 0.0) return p;
  const int side = std::abs(col[line + 1]) >= std::abs(col[line - 1]) ? 1 : -1;
  const double r = std::abs(col[line + side]) / std::abs(col[line]);
  const WindowType win = spectrum.window;
  // ratio(δ) = |W(1 − δ)|/|W(δ)| rises monotonically on [0, ½] to 1 (main lobe).
  auto ratio = [&](double d) { return std::abs(window_kernel(win, n, 1.0 - d)) /
                                      std::abs(window_kernel(win, n, d)); };
  double lo = 0.0, hi = 0.5;
  if (r <= ratio(lo)) {
    hi = 0.0;
  } else if (r >= ratio(hi)) {
    lo = 0.5;
  } else {
    for (int it = 0; it < 60; ++it) {
      const double mid = 0.5 * (lo + hi);
      (ratio(mid) < r ? lo : hi) = mid;
    }
  }
  const double delta = 0.5 * (lo + hi);
  p.frequency = (line + side * delta) * spectrum.sample_rate / n;
  // Line k reads A e^{iφ} W(k − f/Δf)/W(0) for a tone at f (its positive-frequency part).
  p.amplitude = col[line] * window_kernel(win, n, 0.0) / window_kernel(win, n, -side * delta);
  return p;
}

std::vector<Peak> find_peaks(const Spectrum& spectrum, Index channel, double min_amplitude,
                             Index max_peaks) {
  const auto mag = spectrum.values.col(channel).cwiseAbs();
  std::vector<Index> lines;
  for (Index k = 1; k + 1 < spectrum.n_lines(); ++k) {
    if (mag[k] >= min_amplitude && mag[k] > mag[k - 1] && mag[k] >= mag[k + 1]) {
      lines.push_back(k);
    }
  }
  std::sort(lines.begin(), lines.end(), [&](Index a, Index b) { return mag[a] > mag[b]; });
  if (static_cast<Index>(lines.size()) > max_peaks) lines.resize(max_peaks);
  std::vector<Peak> peaks;
  for (Index k : lines) peaks.push_back(refine_peak(spectrum, channel, k));
  return peaks;
}

void apply_omega_power(Spectrum& spectrum, int power, double low_cut) {
  const Index n = spectrum.n_samples;
  for (Index k = 0; k < spectrum.n_lines(); ++k) {
    const double f = spectrum.frequency[k];
    const bool nyquist = (n % 2 == 0 && k == n / 2 && power != 0);
    if (f < low_cut || (k == 0 && power < 0) || nyquist) {
      spectrum.values.row(k).setZero();
      continue;
    }
    const Complex iw(0.0, 2.0 * std::numbers::pi * f);
    spectrum.values.row(k) *= std::pow(iw, power);
  }
}

namespace {

TimeHistory omega_power(const TimeHistory& th, int power, double low_cut) {
  Spectrum s = amplitude_spectrum(th, WindowType::rectangular);
  apply_omega_power(s, power, low_cut);
  const Index n = th.n_samples();
  TimeHistory out = th;
  for (Index c = 0; c < th.n_channels(); ++c) {
    // Undo the one-sided amplitude scaling: X_k = Â_k·N/side(k); x = (1/N)·c2r(X).
    ComplexVector X = s.values.col(c);
    for (Index k = 0; k < X.size(); ++k) X[k] *= static_cast<double>(n) / side_factor(k, n);
    out.samples.col(c) = inverse_real_fft(X, n) / static_cast<double>(n);
  }
  return out;
}

}  // namespace

TimeHistory integrate(const TimeHistory& th, int times, double low_cut) {
  TMDFE_ASSERT(times >= 0);
  return omega_power(th, -times, low_cut);
}

TimeHistory differentiate(const TimeHistory& th, int times, double low_cut) {
  TMDFE_ASSERT(times >= 0);
  return omega_power(th, times, low_cut);
}

}  // namespace tmdfe::signal
