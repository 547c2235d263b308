#pragma once
/// \file Detrending, single-sided complex amplitude spectra, Welch-averaged amplitude and PSD,
/// peak interpolation between lines, and integration/differentiation by (iω)^k.
#include <vector>

#include "signal/time_history.h"
#include "signal/window.h"

namespace tmdfe::signal {

enum class Detrend {
  none,
  mean,    ///< subtract the mean
  linear,  ///< subtract the least-squares straight line
};

/// Removes the trend from x in place.
void detrend(Vector& x, Detrend kind);

/// One-sided complex amplitude spectrum of a whole record: line k (f = k·fs/N, k = 0 … N/2)
/// holds \f$ \hat A_k = (2/\sum w)\sum_n w_n x_n e^{-2\pi i kn/N} \f$ (factor 1 instead of 2
/// at DC and, for even N, at Nyquist). A cosine A cos(2πf₀t + φ) with f₀ on line k reads
/// A e^{iφ} there; the convention is x(t) = Re(Â e^{iωt}) with t from the first sample.
struct Spectrum {
  Vector frequency;                ///< Hz
  std::vector<std::string> names;  ///< one per channel
  ComplexMatrix values;            ///< n_lines × n_channels, units of the samples
  WindowType window = WindowType::rectangular;
  Index n_samples = 0;             ///< N, record length the lines came from
  double sample_rate = 0.0;        ///< Hz
  Index n_lines() const { return static_cast<Index>(frequency.size()); }
};

/// Amplitude spectrum of every channel of th after detrending (Detrend::none keeps DC).
Spectrum amplitude_spectrum(const TimeHistory& th, WindowType window,
                            Detrend detrend_kind = Detrend::none);

/// Welch averaging: segments of segment_length samples, each shifted by
/// segment_length − round(overlap·segment_length), detrended and windowed.
struct WelchOptions {
  Index segment_length = 1024;
  double overlap = 0.5;  ///< fraction in [0, 1)
  WindowType window = WindowType::hann;
  Detrend detrend = Detrend::mean;
};

/// Real per-line result of Welch averaging.
struct PowerSpectrum {
  Vector frequency;                ///< Hz, k·fs/L
  std::vector<std::string> names;  ///< one per channel
  Matrix values;                   ///< n_lines × n_channels
  Index n_averages = 0;            ///< segments averaged
  double enbw = 0.0;               ///< Hz, equivalent noise bandwidth of one line
  Index n_lines() const { return static_cast<Index>(frequency.size()); }
};

/// One-sided PSD in units²/Hz: \f$ P_k = 2|X_k|^2/(f_s\sum w_n^2) \f$ averaged over segments
/// (factor 1 at DC and Nyquist), so \f$ \sum_k P_k\,\Delta f \f$ is the mean square of the
/// windowed segments (Parseval). Throws InputError if the record is shorter than a segment.
PowerSpectrum welch_psd(const TimeHistory& th, const WelchOptions& options);

/// RMS average over segments of |Â_k| (amplitude units, peak): a steady tone keeps its
/// amplitude while random content averages to its RMS per line.
PowerSpectrum welch_amplitude(const TimeHistory& th, const WelchOptions& options);

/// A spectral peak refined between lines.
struct Peak {
  double frequency = 0.0;  ///< Hz
  Complex amplitude;       ///< complex amplitude at t = first sample (units)
  Index line = 0;          ///< the local-maximum line it was refined from
};

/// Refines the tone near local-maximum line `line` of channel `channel`. Method (one for every
/// window): with the larger neighbour j = k ± 1, the offset δ ∈ [0, ½] solves
/// |W(1 − δ)|/|W(δ)| = |Â_j|/|Â_k| (bisection on the exact kernel window_kernel, which is
/// monotonic there); then f = (k ± δ)·fs/N and A e^{iφ} = Â_k W(0)/W(∓δ), which also corrects
/// the phase. Exact for one tone apart from the leakage of its negative-frequency image and of
/// other components. For large N it reduces to the closed two-line formulas: Jain's
/// δ = r/(1 + r) for rectangular, Grandke's δ = (2r − 1)/(1 + r) for Hann; the flat-top has
/// none, hence the one numerical method for all. Hand-written (no library refines peaks).
/// Lines 0 and N/2 are returned unrefined.
Peak refine_peak(const Spectrum& spectrum, Index channel, Index line);

/// Local maxima of |Â| on lines 1 … N/2−1 with |Â| ≥ min_amplitude, largest first, at most
/// max_peaks, each refined by refine_peak.
std::vector<Peak> find_peaks(const Spectrum& spectrum, Index channel, double min_amplitude,
                             Index max_peaks);

/// Multiplies line k by (iω_k)^power (power > 0 differentiates, < 0 integrates); lines with
/// f < low_cut (Hz) are zeroed, as are DC when power < 0 and, for even N, the Nyquist line
/// (its (iω)^k factor is imaginary for odd k and cannot be represented in a real record).
void apply_omega_power(Spectrum& spectrum, int power, double low_cut);

/// Whole-record frequency-domain change of quantity: FFT (rectangular, the record treated as
/// one period), apply_omega_power, inverse FFT. integrate(a, 2, f_c) turns acceleration into
/// displacement; lines below f_c are removed, so drift and offsets do not blow up.
TimeHistory integrate(const TimeHistory& th, int times, double low_cut);
/// Differentiation by (iω)^times; lines below low_cut removed (0 keeps all but Nyquist).
TimeHistory differentiate(const TimeHistory& th, int times, double low_cut = 0.0);

}  // namespace tmdfe::signal
