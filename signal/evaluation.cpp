/// \file Band RMS, amplitude at a frequency, reductions, before/after spectra.
#include "signal/evaluation.h"

#include <cmath>
#include <fstream>
#include <iomanip>

#include "common/error.h"

namespace tmdfe::signal {

Vector band_rms(const TimeHistory& th, const std::optional<SosFilter>& filter, bool zero_phase,
                double skip_seconds) {
  const TimeHistory y = filter ? apply_filter(*filter, th, zero_phase) : th;
  const Index skip = static_cast<Index>(std::ceil(skip_seconds * th.sample_rate - 1e-9));
  if (skip < 0 || skip >= y.n_samples()) {
    throw InputError("band RMS: skip of " + std::to_string(skip_seconds) + " s leaves no " +
                     "samples of a " + std::to_string(th.duration()) + " s record");
  }
  const Index m = y.n_samples() - skip;
  Vector rms(y.n_channels());
  for (Index c = 0; c < y.n_channels(); ++c) {
    rms[c] = std::sqrt(y.samples.col(c).tail(m).squaredNorm() / m);
  }
  return rms;
}

std::vector<Peak> amplitude_at(const TimeHistory& th, double frequency, double search_width) {
  const Spectrum s = amplitude_spectrum(th, WindowType::flat_top, Detrend::mean);
  const double df = th.sample_rate / th.n_samples();
  const Index last = s.n_lines() - 1;
  if (!(frequency > 0.0) || frequency > 0.5 * th.sample_rate) {
    throw InputError("amplitude_at: " + std::to_string(frequency) +
                     " Hz; expected 0 < f ≤ fs/2 = " + std::to_string(0.5 * th.sample_rate));
  }
  const Index centre = std::min(last, static_cast<Index>(std::lround(frequency / df)));
  const Index half = std::max<Index>(1, static_cast<Index>(std::lround(search_width / df)));
  const Index lo = std::max<Index>(0, centre - half), hi = std::min(last, centre + half);
  std::vector<Peak> out;
  for (Index c = 0; c < th.n_channels(); ++c) {
    auto mag = [&](Index k) { return std::abs(s.values(k, c)); };
    Index best = lo;
    for (Index k = lo; k <= hi; ++k) {
      if (mag(k) > mag(best)) best = k;
    }
    const bool at_hi = (best == hi && hi > lo), at_lo = (best == lo && hi > lo);
    for (int step = 0; at_hi && step < 5 && best < last && mag(best + 1) > mag(best); ++step) {
      ++best;
    }
    for (int step = 0; at_lo && step < 5 && best > 0 && mag(best - 1) > mag(best); ++step) {
      --best;
    }
    out.push_back(refine_peak(s, c, best));
  }
  return out;
}

Vector reduction_percent(const Vector& before, const Vector& after) {
  if (before.size() != after.size()) {
    throw InputError("reduction: " + std::to_string(before.size()) + " values before, " +
                     std::to_string(after.size()) + " after; expected the same channels");
  }
  Vector r(before.size());
  for (Index i = 0; i < before.size(); ++i) {
    if (!(before[i] > 0.0)) {
      throw InputError("reduction: channel " + std::to_string(i) + " before = " +
                       std::to_string(before[i]) + "; expected > 0");
    }
    r[i] = 100.0 * (1.0 - after[i] / before[i]);
  }
  return r;
}

void write_before_after_csv(std::ostream& out, const PowerSpectrum& before,
                            const PowerSpectrum& after) {
  if (before.names != after.names || before.n_lines() != after.n_lines() ||
      !before.frequency.isApprox(after.frequency)) {
    throw InputError("before/after spectra: different channels or lines; expected the same "
                     "channel names, sample rate and segment length");
  }
  out << "frequency_hz";
  for (const std::string& n : before.names) out << ',' << n << "_before," << n << "_after";
  out << '\n' << std::setprecision(17);
  for (Index k = 0; k < before.n_lines(); ++k) {
    out << before.frequency[k];
    for (Index c = 0; c < before.values.cols(); ++c) {
      out << ',' << before.values(k, c) << ',' << after.values(k, c);
    }
    out << '\n';
  }
}

void write_before_after_csv(const std::filesystem::path& file, const PowerSpectrum& before,
                            const PowerSpectrum& after) {
  std::ofstream out(file);
  if (!out) throw InputError(SourceLocation{file.string()}, "file", "cannot open for writing");
  write_before_after_csv(out, before, after);
  if (!out) throw InputError(SourceLocation{file.string()}, "file", "write failed");
}

}  // namespace tmdfe::signal
