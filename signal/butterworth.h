#pragma once
/// \file Digital Butterworth filters: analog prototype → low/high/band-pass → bilinear
/// transform with prewarping, in second-order sections; causal or zero-phase application.
#include <vector>

#include "signal/time_history.h"

namespace tmdfe::signal {

/// \f$ H(z) = (b_0 + b_1 z^{-1} + b_2 z^{-2})/(1 + a_1 z^{-1} + a_2 z^{-2}) \f$; a first-order
/// section has b_2 = a_2 = 0.
struct Biquad {
  double b0 = 1.0, b1 = 0.0, b2 = 0.0, a1 = 0.0, a2 = 0.0;
};

/// A cascade of sections at one sample rate.
struct SosFilter {
  std::vector<Biquad> sections;
  double sample_rate = 0.0;  ///< Hz
};

/// Transfer polynomials b(z⁻¹)/a(z⁻¹), a[0] = 1 (scipy.signal.butter(..., output='ba') form).
struct TransferPolynomials {
  std::vector<double> b, a;
};

/// Low-pass of `order` with |H| = 1/√2 at cutoff (Hz); 0 < cutoff < fs/2, order ≥ 1.
/// Design: prototype poles \f$ p_k = e^{i\pi(2k+n-1)/(2n)} \f$, k = 1 … n, scaled by the
/// prewarped \f$ \Omega_c = 2f_s\tan(\pi f_c/f_s) \f$, bilinear \f$ z = (2f_s+s)/(2f_s-s) \f$,
/// zeros at z = −1; each section scaled to unit gain at DC. The digital magnitude is exactly
/// \f$ |H| = [1 + (\tan(\pi f/f_s)/\tan(\pi f_c/f_s))^{2n}]^{-1/2} \f$.
/// Throws InputError (naming the value and rule) for an invalid order or frequency.
SosFilter butterworth_low_pass(int order, double cutoff, double sample_rate);

/// High-pass (s → Ω_c/s, zeros at z = 1, unit gain at Nyquist); as butterworth_low_pass.
SosFilter butterworth_high_pass(int order, double cutoff, double sample_rate);

/// Band-pass with -3 dB at f_low and f_high (Hz): s → (s² + Ω₀²)/(B s), Ω₀² = Ω₁Ω₂, B = Ω₂ − Ω₁
/// (prewarped edges), so the digital filter has order 2n and n sections, each with zeros at
/// z = ±1 and unit gain at the centre \f$ f_0 = (f_s/\pi)\arctan(\Omega_0/2f_s) \f$.
/// \f$ |H|^2 = 1/(1 + ((\Omega^2-\Omega_0^2)/(B\Omega))^{2n}) \f$, Ω = 2fs tan(πf/fs).
/// The study: butterworth_band_pass(3, 25, 55, fs) applied with filter_forward.
SosFilter butterworth_band_pass(int order, double f_low, double f_high, double sample_rate);

/// Multiplies the sections out (for comparison with published (b, a) coefficients; prefer the
/// sections for filtering — high orders lose precision in polynomial form).
TransferPolynomials to_polynomials(const SosFilter& filter);

/// H(e^{2πif/fs}) of the cascade at f (Hz).
Complex frequency_response(const SosFilter& filter, double frequency);

/// Causal filtering, zero initial state (what a recorder's forward filter does, and the study's
/// processing): each section in transposed direct form II.
Vector filter_forward(const SosFilter& filter, const Vector& x);

/// Zero-phase forward–backward filtering (|H|² magnitude, no phase shift), as
/// scipy.signal.sosfiltfilt with its defaults: the record is extended at both ends by an odd
/// (point-symmetric) reflection of padlen = 3(2·n_sections + 1) samples, each pass starts from
/// the sections' steady-state step response scaled to its first input sample, and the
/// extension is removed afterwards. Throws InputError if the record has ≤ padlen samples.
Vector filter_zero_phase(const SosFilter& filter, const Vector& x);

/// Every channel of th filtered (forward, or zero-phase when zero_phase is true). The filter's
/// sample rate must equal th.sample_rate.
TimeHistory apply_filter(const SosFilter& filter, const TimeHistory& th, bool zero_phase);

}  // namespace tmdfe::signal
