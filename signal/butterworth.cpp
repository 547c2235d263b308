/// \file Butterworth design by the bilinear transform and second-order-section filtering.
#include "signal/butterworth.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "common/error.h"
#include "common/format.h"

namespace tmdfe::signal {

namespace {

constexpr double kPi = std::numbers::pi;

enum class Kind { low, high, band };

void check_order(int order) {
  if (order < 1 || order > 32) {
    throw InputError("butterworth: order = " + std::to_string(order) +
                     "; expected an integer 1 … 32");
  }
}

void check_frequency(const char* what, double f, double fs) {
  if (!(fs > 0.0) || !std::isfinite(fs)) {
    throw InputError("butterworth: sample_rate = " + format_number(fs, 10) + " Hz; expected > 0");
  }
  if (!(f > 0.0 && f < 0.5 * fs)) {
    throw InputError(std::string("butterworth: ") + what + " = " + format_number(f, 10) +
                     " Hz; expected 0 < f < fs/2 = " + format_number(0.5 * fs, 10) + " Hz");
  }
}

/// Prewarped analog frequency (rad/s) that the bilinear transform maps onto f (Hz).
double prewarp(double f, double fs) { return 2.0 * fs * std::tan(kPi * f / fs); }

Complex bilinear(Complex s, double fs) { return (2.0 * fs + s) / (2.0 * fs - s); }

/// |H| of one section at z = e^{iθ}.
Complex section_response(const Biquad& q, double theta) {
  const Complex z1 = std::polar(1.0, -theta), z2 = z1 * z1;
  return (q.b0 + q.b1 * z1 + q.b2 * z2) / (1.0 + q.a1 * z1 + q.a2 * z2);
}

/// Section with digital poles z1, z2 (a conjugate pair or two reals) and the zeros of `kind`.
Biquad make_section(Kind kind, Complex z1, Complex z2, bool first_order) {
  Biquad q;
  if (first_order) {
    q.a1 = -z1.real();
    q.b0 = 1.0;
    q.b1 = (kind == Kind::low) ? 1.0 : -1.0;
    return q;
  }
  q.a1 = -(z1 + z2).real();
  q.a2 = (z1 * z2).real();
  if (kind == Kind::low) {
    q.b1 = 2.0, q.b2 = 1.0;  // (1 + z⁻¹)²
  } else if (kind == Kind::high) {
    q.b1 = -2.0, q.b2 = 1.0;  // (1 − z⁻¹)²
  } else {
    q.b1 = 0.0, q.b2 = -1.0;  // (1 − z⁻¹)(1 + z⁻¹)
  }
  return q;
}

SosFilter design(Kind kind, int n, double w_a, double w_b, double fs, double theta_ref) {
  // Analog prototype poles in the upper half plane (and −1 for odd n); conjugates implied.
  std::vector<Biquad> sections;
  for (int k = 1; k <= (n + 1) / 2; ++k) {
    const Complex p = std::polar(1.0, kPi * (2.0 * k + n - 1) / (2.0 * n));
    const bool real_pole = (2 * k == n + 1);
    if (kind == Kind::band) {
      // s² − pB s + Ω₀² = 0 for each prototype pole p (s → (s² + Ω₀²)/(Bs)).
      const double B = w_b - w_a, w0sq = w_a * w_b;
      const Complex pb = real_pole ? Complex(-B, 0.0) : p * B;
      const Complex root = std::sqrt(pb * pb - 4.0 * w0sq);
      const Complex s1 = 0.5 * (pb + root), s2 = 0.5 * (pb - root);
      if (real_pole) {
        sections.push_back(make_section(kind, bilinear(s1, fs), bilinear(s2, fs), false));
      } else {
        const Complex z1 = bilinear(s1, fs), z2 = bilinear(s2, fs);
        sections.push_back(make_section(kind, z1, std::conj(z1), false));
        sections.push_back(make_section(kind, z2, std::conj(z2), false));
      }
      continue;
    }
    const Complex pp = real_pole ? Complex(-1.0, 0.0) : p;
    const Complex s = (kind == Kind::low) ? pp * w_a : w_a / pp;
    const Complex z = bilinear(s, fs);
    sections.push_back(make_section(kind, z, std::conj(z), real_pole));
  }
  // Unit gain of every section at the reference frequency (DC, Nyquist or band centre).
  for (Biquad& q : sections) {
    const double g = std::abs(section_response(q, theta_ref));
    q.b0 /= g, q.b1 /= g, q.b2 /= g;
  }
  // Poles farthest from the unit circle first (scipy's zpk2sos ordering): |z|² = a₂ (or a₁²).
  std::stable_sort(sections.begin(), sections.end(), [](const Biquad& x, const Biquad& y) {
    const double rx = x.a2 != 0.0 ? std::abs(x.a2) : x.a1 * x.a1;
    const double ry = y.a2 != 0.0 ? std::abs(y.a2) : y.a1 * y.a1;
    return rx < ry;
  });
  return SosFilter{sections, fs};
}

}  // namespace

SosFilter butterworth_low_pass(int order, double cutoff, double sample_rate) {
  check_order(order);
  check_frequency("cutoff", cutoff, sample_rate);
  return design(Kind::low, order, prewarp(cutoff, sample_rate), 0.0, sample_rate, 0.0);
}

SosFilter butterworth_high_pass(int order, double cutoff, double sample_rate) {
  check_order(order);
  check_frequency("cutoff", cutoff, sample_rate);
  return design(Kind::high, order, prewarp(cutoff, sample_rate), 0.0, sample_rate, kPi);
}

SosFilter butterworth_band_pass(int order, double f_low, double f_high, double sample_rate) {
  check_order(order);
  check_frequency("f_low", f_low, sample_rate);
  check_frequency("f_high", f_high, sample_rate);
  if (!(f_low < f_high)) {
    throw InputError("butterworth: f_low = " + format_number(f_low, 10) +
                     " Hz, f_high = " + format_number(f_high, 10) + " Hz; expected f_low < f_high");
  }
  const double wa = prewarp(f_low, sample_rate), wb = prewarp(f_high, sample_rate);
  const double theta0 = 2.0 * std::atan(std::sqrt(wa * wb) / (2.0 * sample_rate));
  return design(Kind::band, order, wa, wb, sample_rate, theta0);
}

TransferPolynomials to_polynomials(const SosFilter& filter) {
  TransferPolynomials p{{1.0}, {1.0}};
  auto convolve = [](const std::vector<double>& u, const std::vector<double>& v) {
    std::vector<double> w(u.size() + v.size() - 1, 0.0);
    for (size_t i = 0; i < u.size(); ++i) {
      for (size_t j = 0; j < v.size(); ++j) w[i + j] += u[i] * v[j];
    }
    return w;
  };
  for (const Biquad& q : filter.sections) {
    const bool first = (q.b2 == 0.0 && q.a2 == 0.0);
    p.b = convolve(p.b, first ? std::vector<double>{q.b0, q.b1}
                              : std::vector<double>{q.b0, q.b1, q.b2});
    p.a = convolve(p.a, first ? std::vector<double>{1.0, q.a1}
                              : std::vector<double>{1.0, q.a1, q.a2});
  }
  return p;
}

Complex frequency_response(const SosFilter& filter, double frequency) {
  const double theta = 2.0 * kPi * frequency / filter.sample_rate;
  Complex h(1.0, 0.0);
  for (const Biquad& q : filter.sections) h *= section_response(q, theta);
  return h;
}

namespace {

/// Transposed direct form II through every section; z holds 2 states per section.
Vector run(const SosFilter& filter, const Vector& x, std::vector<double> z) {
  Vector y = x;
  for (size_t s = 0; s < filter.sections.size(); ++s) {
    const Biquad& q = filter.sections[s];
    double z1 = z[2 * s], z2 = z[2 * s + 1];
    for (Index i = 0; i < y.size(); ++i) {
      const double in = y[i];
      const double out = q.b0 * in + z1;
      z1 = q.b1 * in - q.a1 * out + z2;
      z2 = q.b2 * in - q.a2 * out;
      y[i] = out;
    }
  }
  return y;
}

/// States of every section in steady state under a unit step (scipy's sosfilt_zi): with DC
/// gain G, z₂ = b₂ − a₂G and z₁ = b₁ + b₂ − (a₁ + a₂)G, the step into section i scaled by the
/// DC gains of the sections before it.
std::vector<double> step_states(const SosFilter& filter) {
  std::vector<double> z;
  double u = 1.0;
  for (const Biquad& q : filter.sections) {
    const double g = (q.b0 + q.b1 + q.b2) / (1.0 + q.a1 + q.a2);
    z.push_back(u * (q.b1 + q.b2 - (q.a1 + q.a2) * g));
    z.push_back(u * (q.b2 - q.a2 * g));
    u *= g;
  }
  return z;
}

}  // namespace

Vector filter_forward(const SosFilter& filter, const Vector& x) {
  return run(filter, x, std::vector<double>(2 * filter.sections.size(), 0.0));
}

Vector filter_zero_phase(const SosFilter& filter, const Vector& x) {
  const Index n = static_cast<Index>(x.size());
  const Index pad = 3 * (2 * static_cast<Index>(filter.sections.size()) + 1);
  if (n <= pad) {
    throw InputError("zero-phase filter: record of " + std::to_string(n) +
                     " samples; expected more than the edge padding of " + std::to_string(pad));
  }
  // Odd extension: 2x₀ − x_{pad…1} before, 2x_{N−1} − x_{N−2…N−1−pad} after.
  Vector e(n + 2 * pad);
  for (Index i = 0; i < pad; ++i) {
    e[i] = 2.0 * x[0] - x[pad - i];
    e[n + pad + i] = 2.0 * x[n - 1] - x[n - 2 - i];
  }
  e.segment(pad, n) = x;
  const std::vector<double> zi = step_states(filter);
  auto scaled = [&](double v) {
    std::vector<double> z = zi;
    for (double& s : z) s *= v;
    return z;
  };
  Vector y = run(filter, e, scaled(e[0]));
  y.reverseInPlace();
  y = run(filter, y, scaled(y[0]));
  y.reverseInPlace();
  return y.segment(pad, n);
}

TimeHistory apply_filter(const SosFilter& filter, const TimeHistory& th, bool zero_phase) {
  if (std::abs(filter.sample_rate - th.sample_rate) > 1e-9 * th.sample_rate) {
    throw InputError("filter: designed for " + format_number(filter.sample_rate, 10) +
                     " Hz; expected the record's sample rate " + format_number(th.sample_rate, 10) +
                     " Hz");
  }
  TimeHistory out = th;
  for (Index c = 0; c < th.n_channels(); ++c) {
    const Vector x = th.samples.col(c);
    out.samples.col(c) = zero_phase ? filter_zero_phase(filter, x) : filter_forward(filter, x);
  }
  return out;
}

}  // namespace tmdfe::signal
