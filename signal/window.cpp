/// \file Cosine-sum windows and their closed-form kernels.
#include "signal/window.h"

#include <cmath>
#include <numbers>

#include "common/error.h"

namespace tmdfe::signal {

std::vector<double> window_coefficients(WindowType type) {
  switch (type) {
    case WindowType::rectangular:
      return {1.0};
    case WindowType::hann:
      return {0.5, -0.5};
    case WindowType::flat_top: {
      // FTSRS: 1 − 1.93 cos z + 1.29 cos 2z − 0.388 cos 3z + 0.028 cos 4z; peak Σ|c| = 4.636.
      const double p = 4.636;
      return {1.0 / p, -1.93 / p, 1.29 / p, -0.388 / p, 0.028 / p};
    }
  }
  TMDFE_ASSERT(false);
  return {};
}

std::string window_name(WindowType type) {
  switch (type) {
    case WindowType::rectangular: return "rectangular";
    case WindowType::hann: return "hann";
    case WindowType::flat_top: return "flat_top";
  }
  return "?";
}

Vector window_samples(WindowType type, Index n) {
  const std::vector<double> c = window_coefficients(type);
  Vector w = Vector::Zero(n);
  for (Index i = 0; i < n; ++i) {
    for (size_t k = 0; k < c.size(); ++k) {
      w[i] += c[k] * std::cos(2.0 * std::numbers::pi * static_cast<double>(k) * i / n);
    }
  }
  return w;
}

double coherent_gain(WindowType type) { return window_coefficients(type)[0]; }

double enbw_bins(WindowType type) {
  const std::vector<double> c = window_coefficients(type);
  double s = c[0] * c[0];
  for (size_t k = 1; k < c.size(); ++k) s += 0.5 * c[k] * c[k];
  return s / (c[0] * c[0]);
}

namespace {

/// \f$ D(\nu) = \sum_{n=0}^{N-1} e^{-2\pi i\nu n/N} = e^{-i\pi\nu(N-1)/N}
/// \sin(\pi\nu)/\sin(\pi\nu/N) \f$, with the limit N at ν ≡ 0 (mod N).
Complex dirichlet(Index n, double nu) {
  const double pi = std::numbers::pi;
  const double s = std::sin(pi * nu / n);
  const Complex phase = std::polar(1.0, -pi * nu * (n - 1) / n);
  // At ν = mN the sum is N (each term 1); the formula's 0/0 has that limit.
  if (std::abs(s) < 1e-14) return Complex(static_cast<double>(n), 0.0);
  return phase * (std::sin(pi * nu) / s);
}

}  // namespace

Complex window_kernel(WindowType type, Index n, double nu) {
  // cos(2πkn/N) = (e^{2πikn/N} + e^{−2πikn/N})/2 shifts the kernel by ∓k bins.
  const std::vector<double> c = window_coefficients(type);
  Complex w = c[0] * dirichlet(n, nu);
  for (size_t k = 1; k < c.size(); ++k) {
    const double kk = static_cast<double>(k);
    w += 0.5 * c[k] * (dirichlet(n, nu - kk) + dirichlet(n, nu + kk));
  }
  return w;
}

}  // namespace tmdfe::signal
