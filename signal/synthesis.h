#pragma once
/// \file Simulated measurements: the response of a linear model to tones and band-limited
/// random forces, seen as displacement, velocity or acceleration, plus sensor noise.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "signal/time_history.h"

namespace tmdfe::signal {

/// H(f): channels × inputs complex matrix of displacement per unit force (m/N) at f (Hz),
/// computed by the caller from a model (e.g. solver::DirectHarmonicSolver at the sensor DOFs).
using TransferFunction = std::function<ComplexMatrix(double frequency)>;

/// A harmonic excitation: input j is Re(amplitude[j] e^{2πi f t}) (N).
struct Tone {
  double frequency = 0.0;  ///< Hz
  ComplexVector amplitude;  ///< one per input
};

/// Band-limited random excitation: input j has the one-sided force PSD psd[j] (N²/Hz) flat on
/// [f_low, f_high]; inputs are mutually independent.
struct RandomBand {
  double f_low = 0.0, f_high = 0.0;  ///< Hz
  Vector psd;                        ///< one per input
};

/// What each channel measures: the displacement response times (iω)^k.
enum class Quantity { displacement = 0, velocity = 1, acceleration = 2 };

struct SynthesisOptions {
  double sample_rate = 0.0;  ///< Hz
  double duration = 0.0;     ///< s; N = round(duration·fs) samples
  std::vector<std::string> names;    ///< one per channel
  std::vector<Quantity> quantities;  ///< one per channel
  std::vector<Tone> tones;
  std::vector<RandomBand> random;
  Vector noise_rms;  ///< per channel (units of its quantity), white Gaussian; empty: none
  std::uint64_t seed = 1;
  /// Move each tone to the nearest line k·fs/N (a record-periodic tone); off by default.
  bool snap_tones_to_lines = false;
  /// Random part only: 0 evaluates H on every line in a band (one model solve per line, e.g.
  /// 11 520 for 20–200 Hz over 64 s). A positive step (Hz) evaluates H on the grid j·step and
  /// interpolates each entry linearly in between: choose step well below the half-power
  /// bandwidth ζ·f of the sharpest resonance in the band. Tones always use the exact H(f).
  double transfer_step = 0.0;
};

/// Frequency-domain synthesis. Tones: evaluated exactly at their frequency in the time domain
/// (H called once per tone),
/// \f$ y_c(t) = \mathrm{Re}[(i\omega)^{k_c} (H(f)F)_c e^{i\omega t}] \f$. Random part: on each
/// line f_m = m·fs/N inside a band (0 < m < N/2: DC and Nyquist carry no random part; PSDs
/// of overlapping bands add), input j gets the deterministic amplitude
/// \f$ \sqrt{2 S_j \Delta f} \f$ (Δf = fs/N) and a uniform random phase (a random-phase
/// multisine: its whole-record spectrum has exactly the requested level on every line, without
/// χ² scatter, and its samples are Gaussian by the central limit theorem); the outputs
/// (iω)^k H(f_m)U_m are brought to time by one inverse FFT per channel (FFTW). Sensor noise:
/// independent Gaussian samples of the given RMS. Random numbers come from std::mt19937_64
/// (fully specified by the C++ standard) turned into uniform and Gaussian values by hand
/// (53-bit mantissa, Box–Muller), so the same seed gives the same record on every platform.
/// Throws InputError for inconsistent sizes, non-positive rate or duration, fewer than 2
/// samples, a frequency outside [0, fs/2), or a negative PSD or noise level.
TimeHistory synthesize(const TransferFunction& h, const SynthesisOptions& options);

}  // namespace tmdfe::signal
