/// \file Frequency-domain synthesis of simulated measurements.
#include "signal/synthesis.h"

#include <cmath>
#include <map>
#include <numbers>
#include <random>

#include "common/error.h"
#include "signal/fft.h"

namespace tmdfe::signal {

namespace {

constexpr double kPi = std::numbers::pi;

/// Portable random numbers from a standard-specified engine.
class Rng {
 public:
  explicit Rng(std::uint64_t seed) : engine_(seed) {}
  /// Uniform in [0, 1) from the top 53 bits.
  double uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  /// Standard normal by Box–Muller (one value per call; the second is discarded for clarity).
  double normal() {
    const double u1 = 1.0 - uniform();  // (0, 1]
    const double u2 = uniform();
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * kPi * u2);
  }

 private:
  std::mt19937_64 engine_;
};

void fail(const std::string& key, const std::string& what) {
  throw InputError("synthesis: " + key + ": " + what);
}

ComplexMatrix checked_h(const TransferFunction& h, double f, Index n_ch, Index n_in) {
  ComplexMatrix m = h(f);
  if (m.rows() != n_ch || m.cols() != n_in) {
    fail("transfer function", "returned " + std::to_string(m.rows()) + "×" +
                                  std::to_string(m.cols()) + " at " + std::to_string(f) +
                                  " Hz; expected channels × inputs = " + std::to_string(n_ch) +
                                  "×" + std::to_string(n_in));
  }
  return m;
}

/// Record length and widths, from the checked options.
struct Sizes {
  Index n_samples = 0;
  Index n_channels = 0;
  Index n_inputs = 0;  ///< the same for every tone and random band
};

/// Checks the options (InputError naming the key) and returns the record's sizes.
Sizes check_options(const SynthesisOptions& o) {
  const double fs = o.sample_rate;
  if (!(fs > 0.0) || !std::isfinite(fs)) fail("sample_rate", "expected > 0 Hz");
  if (!(o.duration > 0.0) || !std::isfinite(o.duration)) fail("duration", "expected > 0 s");
  const Index n = static_cast<Index>(std::llround(o.duration * fs));
  if (n < 2) fail("duration", "gives " + std::to_string(n) + " samples; expected at least 2");
  const Index n_ch = static_cast<Index>(o.names.size());
  if (n_ch == 0) fail("names", "expected at least one channel");
  if (static_cast<Index>(o.quantities.size()) != n_ch) {
    fail("quantities", "expected one per channel (" + std::to_string(n_ch) + ")");
  }
  if (o.noise_rms.size() != 0 && o.noise_rms.size() != n_ch) {
    fail("noise_rms", "expected one per channel (" + std::to_string(n_ch) + ") or none");
  }
  if (!(o.transfer_step >= 0.0) || !std::isfinite(o.transfer_step)) {
    fail("transfer_step", "expected ≥ 0 Hz (0: every line)");
  }
  if (o.noise_rms.size() != 0 && !(o.noise_rms.array() >= 0.0).all()) {
    fail("noise_rms", "expected ≥ 0");
  }
  Index n_in = -1;
  auto check_inputs = [&](Index m, const std::string& key) {
    if (n_in < 0) n_in = m;
    if (m != n_in || m == 0) {
      fail(key, std::to_string(m) + " inputs; expected the same non-zero count everywhere");
    }
  };
  auto check_frequency = [&](double f, const std::string& key) {
    if (!(f >= 0.0 && f < 0.5 * fs)) {
      fail(key, std::to_string(f) + " Hz; expected 0 ≤ f < fs/2 = " + std::to_string(0.5 * fs));
    }
  };
  for (size_t t = 0; t < o.tones.size(); ++t) {
    const std::string key = "tones[" + std::to_string(t) + "]";
    check_inputs(static_cast<Index>(o.tones[t].amplitude.size()), key + ".amplitude");
    check_frequency(o.tones[t].frequency, key + ".frequency");
  }
  for (size_t b = 0; b < o.random.size(); ++b) {
    const RandomBand& r = o.random[b];
    const std::string key = "random[" + std::to_string(b) + "]";
    check_inputs(static_cast<Index>(r.psd.size()), key + ".psd");
    check_frequency(r.f_low, key + ".f_low");
    check_frequency(r.f_high, key + ".f_high");
    if (!(r.f_low <= r.f_high)) fail(key, "expected f_low ≤ f_high");
    if (!(r.psd.array() >= 0.0).all()) fail(key + ".psd", "expected ≥ 0 N²/Hz");
  }
  return {n, n_ch, n_in};
}

/// (iω)^q: the factor from displacement to the channel's quantity (q = 0, 1, 2 derivatives).
Complex omega_power(double f, Quantity q) {
  return std::pow(Complex(0.0, 2.0 * kPi * f), static_cast<int>(q));
}

/// Adds the tones, exactly at their frequency (or its nearest line when snapped):
/// y(t_i) = Re(Y e^{iωt_i}).
void add_tones(const TransferFunction& h, const SynthesisOptions& o, const Sizes& z,
               Matrix& samples) {
  const double fs = o.sample_rate;
  const double df = fs / z.n_samples;
  for (const Tone& tone : o.tones) {
    const double f = o.snap_tones_to_lines ? std::round(tone.frequency / df) * df
                                           : tone.frequency;
    const ComplexVector y = checked_h(h, f, z.n_channels, z.n_inputs) * tone.amplitude;
    for (Index c = 0; c < z.n_channels; ++c) {
      const Complex yc = omega_power(f, o.quantities[c]) * y[c];
      for (Index i = 0; i < z.n_samples; ++i) {
        samples(i, c) += (yc * std::polar(1.0, 2.0 * kPi * f * i / fs)).real();
      }
    }
  }
}

/// H at any frequency: evaluated there (step 0), or interpolated linearly between its values
/// at j·step, each computed once.
class SampledTransfer {
 public:
  SampledTransfer(const TransferFunction& h, double step, const Sizes& z)
      : h_(h), step_(step), z_(z) {}

  ComplexMatrix operator()(double f) {
    if (!(step_ > 0.0)) return checked_h(h_, f, z_.n_channels, z_.n_inputs);
    const double g = f / step_;
    const long long j = static_cast<long long>(std::floor(g));
    const double t = g - static_cast<double>(j);
    if (t < 1e-12) return at(j);
    return (1.0 - t) * at(j) + t * at(j + 1);
  }

 private:
  const ComplexMatrix& at(long long i) {
    auto it = grid_.find(i);
    if (it == grid_.end()) {
      it = grid_.emplace(i, checked_h(h_, static_cast<double>(i) * step_, z_.n_channels,
                                      z_.n_inputs))
               .first;
    }
    return it->second;
  }

  const TransferFunction& h_;
  double step_;
  Sizes z_;
  std::map<long long, ComplexMatrix> grid_;
};

/// Adds the random-phase multisine on the record's lines, one inverse FFT per channel. A line's
/// contribution Re(Y e^{iωt}) is X_m = Y/2 in the unnormalised c2r sum over ±m.
void add_random(const TransferFunction& h, const SynthesisOptions& o, const Sizes& z, Rng& rng,
                Matrix& samples) {
  const Index n = z.n_samples;
  const double df = o.sample_rate / n;
  SampledTransfer random_h(h, o.transfer_step, z);
  ComplexMatrix X = ComplexMatrix::Zero(n / 2 + 1, z.n_channels);
  for (Index m = 1; m <= (n - 1) / 2; ++m) {  // below Nyquist: no real-valued-line issues
    const double f = m * df;
    Vector psd = Vector::Zero(z.n_inputs);
    for (const RandomBand& r : o.random) {
      if (f >= r.f_low && f <= r.f_high) psd += r.psd;
    }
    if (!(psd.array() > 0.0).any()) continue;
    ComplexVector u(z.n_inputs);
    for (Index j = 0; j < z.n_inputs; ++j) {
      u[j] = std::polar(std::sqrt(2.0 * psd[j] * df), 2.0 * kPi * rng.uniform());
    }
    const ComplexVector y = random_h(f) * u;
    for (Index c = 0; c < z.n_channels; ++c) {
      X(m, c) = 0.5 * omega_power(f, o.quantities[c]) * y[c];
    }
  }
  for (Index c = 0; c < z.n_channels; ++c) samples.col(c) += inverse_real_fft(X.col(c), n);
}

}  // namespace

TimeHistory synthesize(const TransferFunction& h, const SynthesisOptions& o) {
  const Sizes z = check_options(o);
  TimeHistory th;
  th.sample_rate = o.sample_rate;
  th.names = o.names;
  th.samples = Matrix::Zero(z.n_samples, z.n_channels);
  add_tones(h, o, z, th.samples);
  Rng rng(o.seed);
  if (!o.random.empty()) add_random(h, o, z, rng, th.samples);
  if (o.noise_rms.size() != 0) {
    for (Index c = 0; c < z.n_channels; ++c) {
      for (Index i = 0; i < z.n_samples; ++i) th.samples(i, c) += o.noise_rms[c] * rng.normal();
    }
  }
  return th;
}

}  // namespace tmdfe::signal
