#pragma once
/// \file Evaluation of measurements the way the study reports them: band RMS after a
/// band-pass, amplitude at the running frequency, reduction before → after.
#include <filesystem>
#include <iosfwd>
#include <optional>
#include <vector>

#include "signal/butterworth.h"
#include "signal/spectrum.h"
#include "signal/time_history.h"

namespace tmdfe::signal {

/// RMS per channel (units of the samples) after optional filtering: forward (causal, as the
/// study) or zero-phase. The first skip_seconds of the filtered record are left out so the
/// filter's start-up transient does not count. Throws InputError if nothing is left.
Vector band_rms(const TimeHistory& th, const std::optional<SosFilter>& filter,
                bool zero_phase = false, double skip_seconds = 0.0);

/// Complex amplitude per channel of the tone near `frequency` (Hz): flat-top spectrum of the
/// mean-detrended record, the largest line within ±search_width (Hz, at least ±1 line) of
/// frequency, moved uphill to the local maximum if it lies on the edge of that range (at most
/// 5 lines, the flat-top's main-lobe half width), then refined by refine_peak (frequency,
/// amplitude and phase). The flat-top keeps the amplitude within 0.2 % even unrefined, so a
/// tone a little off the nominal running speed is still read correctly.
std::vector<Peak> amplitude_at(const TimeHistory& th, double frequency,
                               double search_width = 1.0);

/// Reduction 100·(1 − after/before) in % per entry. Throws InputError for mismatched sizes or
/// a before value that is not positive.
Vector reduction_percent(const Vector& before, const Vector& after);

/// Before/after spectra side by side: "frequency_hz" then per channel "<name>_before,
/// <name>_after". Both must share their lines and channel names (InputError otherwise).
void write_before_after_csv(std::ostream& out, const PowerSpectrum& before,
                            const PowerSpectrum& after);
void write_before_after_csv(const std::filesystem::path& file, const PowerSpectrum& before,
                            const PowerSpectrum& after);

}  // namespace tmdfe::signal
