#pragma once
/// \file Periodic (DFT-even) cosine-sum windows for spectral analysis, with coherent gain,
/// equivalent noise bandwidth and the window's exact DTFT kernel used for peak interpolation.
#include <string>
#include <vector>

#include "signal/time_history.h"

namespace tmdfe::signal {

/// \f$ w_n = \sum_k c_k \cos(2\pi k n / N) \f$, n = 0 … N−1, peak value 1 at n = N/2.
enum class WindowType {
  rectangular,  ///< c = {1}
  hann,         ///< c = {1/2, −1/2}
  /// Stanford Research Systems flat-top (Heinzel, Rüdiger & Schilling 2002, "Spectrum and
  /// spectral density estimation by the DFT", §D.1.4 "FTSRS"):
  /// c = {1, −1.93, 1.29, −0.388, 0.028}/4.636. NENBW 3.7702 bins, amplitude error of a
  /// tone between bins below 0.2 % (−0.016 dB).
  flat_top,
};

/// Cosine coefficients c_k of the window (peak-normalised, signs included).
std::vector<double> window_coefficients(WindowType type);
/// "rectangular", "hann", "flat_top".
std::string window_name(WindowType type);

/// The N window samples w_0 … w_{N−1}.
Vector window_samples(WindowType type, Index n);

/// Coherent gain \f$ \sum w_n / N = c_0 \f$ (exact for the periodic window, N > 2·order).
double coherent_gain(WindowType type);

/// Normalised equivalent noise bandwidth in bins, \f$ N\sum w_n^2/(\sum w_n)^2 =
/// (c_0^2 + \tfrac12\sum_{k\ge1} c_k^2)/c_0^2 \f$ (rectangular 1, Hann 1.5, flat-top 3.7702).
double enbw_bins(WindowType type);

/// The window's DTFT \f$ W(\nu) = \sum_{n=0}^{N-1} w_n e^{-2\pi i \nu n/N} \f$ at ν bins
/// (any real ν), in closed form from Dirichlet kernels (no approximation in N).
Complex window_kernel(WindowType type, Index n, double nu);

}  // namespace tmdfe::signal
