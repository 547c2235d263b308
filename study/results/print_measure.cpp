/// \file `tmdfe run` and `tmdfe simulate` summary lines of simulate, identify and evaluate
/// analyses.
#include "study/results/print_measure.h"

#include <algorithm>
#include <cstdio>
#include <numbers>

#include "study/analyses/run_harmonic.h"

namespace tmdfe::study::detail {

void print_simulate(const SimulateRun& sim) {
  std::printf("  %s: simulated %d samples × %d channels at %.6g Hz (%.6g s)\n", sim.name.c_str(),
              static_cast<int>(sim.record.n_samples()), static_cast<int>(sim.record.n_channels()),
              sim.record.sample_rate, sim.record.duration());
}

void print_identify(const IdentifyRun& id) {
  int exact = 0, ls = 0, reg = 0;
  double cmax = 0;
  for (const auto& l : id.spectrum.lines) {
    exact += l.solve == inverse::LineSolve::exact;
    ls += l.solve == inverse::LineSolve::least_squares;
    reg += l.solve == inverse::LineSolve::regularised;
    cmax = std::max(cmax, l.condition);
  }
  std::printf(
      "  %s: %d lines from %d channels, method %s (%d exact, %d least squares, %d "
      "regularised; max condition %.3g)\n",
      id.name.c_str(), static_cast<int>(id.spectrum.n_lines()), static_cast<int>(id.n_channels),
      id.method.c_str(), exact, ls, reg, cmax);
  std::printf("    component   frequency_hz    amplitude   phase_deg\n");
  for (const auto& t : id.tones) {
    std::printf("    %-10s %13.4f %12.5g %11.2f\n",
                direction_name(id.directions[static_cast<std::size_t>(t.input)]), t.frequency_hz,
                t.amplitude, t.phase * 180.0 / std::numbers::pi);
  }
}

void print_evaluate(const EvaluateRun& ev) {
  std::printf("  %s: %s → %s, band %.4g–%.4g Hz (Butterworth order %d, %s), running %.4g Hz\n",
              ev.name.c_str(), ev.before.c_str(), ev.after.c_str(), ev.f_low_hz, ev.f_high_hz,
              ev.order, ev.zero_phase ? "zero phase" : "forward", ev.running_hz);
  std::printf(
      "    channel                          band RMS before      after  reduction"
      "   at running before      after  reduction\n");
  for (std::size_t i = 0; i < ev.labels.size(); ++i) {
    const Index c = static_cast<Index>(i);
    std::printf("    %-30s %12.4e %10.4e %8.1f %%  %15.4e %10.4e %8.1f %%\n", ev.labels[i].c_str(),
                ev.rms_before(c), ev.rms_after(c), ev.rms_reduction_percent(c), ev.tone_before(c),
                ev.tone_after(c), ev.tone_reduction_percent(c));
  }
}

}  // namespace tmdfe::study::detail
