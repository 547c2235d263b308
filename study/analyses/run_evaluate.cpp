/// \file `type: evaluate`: before/after records as the study evaluates them — Butterworth
/// band-pass (forward, or zero phase), band RMS, amplitude at the running speed, reductions.
#include <chrono>
#include <sstream>

#include "signal/butterworth.h"
#include "signal/evaluation.h"
#include "study/analyses/run_harmonic.h"
#include "study/analyses/run_measure.h"

namespace tmdfe::study {

namespace {

const char* quantity_word(OutputDef::Quantity q) {
  switch (q) {
    case OutputDef::Quantity::displacement:
      return "displacement";
    case OutputDef::Quantity::velocity:
      return "velocity";
    case OutputDef::Quantity::acceleration:
      return "acceleration";
  }
  return "?";
}

const char* unit_of(OutputDef::Quantity q, int direction) {
  const bool rot = direction >= 3;
  switch (q) {
    case OutputDef::Quantity::displacement:
      return rot ? "rad" : "m";
    case OutputDef::Quantity::velocity:
      return rot ? "rad/s" : "m/s";
    case OutputDef::Quantity::acceleration:
      return rot ? "rad/s^2" : "m/s^2";
  }
  return "?";
}

}  // namespace

EvaluateRun run_evaluate(const Case& c, const AnalysisDef& a, const MeasurementRecords& records,
                         const Log& log) {
  const auto t0 = std::chrono::steady_clock::now();
  const EvaluateAnalysisDef& d = a.as<EvaluateAnalysisDef>();
  EvaluateRun run;
  run.name = a.name;
  run.before = d.before;
  run.after = d.after;
  run.f_low_hz = d.f_low_hz;
  run.f_high_hz = d.f_high_hz;
  run.running_hz = d.running_hz;
  run.order = d.order;
  run.zero_phase = d.zero_phase;
  for (const SensorDef& ch : c.measurements.at(d.before).channels) {
    run.labels.push_back(ch.at.name + "." + direction_name(ch.direction) + "." +
                         quantity_word(ch.quantity));
    run.units.push_back(unit_of(ch.quantity, ch.direction));
  }
  signal::TimeHistory before = measurement_record(records, d.before);
  signal::TimeHistory after = measurement_record(records, d.after);
  before.names = run.labels;
  after.names = run.labels;

  const signal::SosFilter filter =
      signal::butterworth_band_pass(d.order, d.f_low_hz, d.f_high_hz, before.sample_rate);
  run.rms_before = signal::band_rms(before, filter, d.zero_phase, d.skip_s);
  run.rms_after = signal::band_rms(after, filter, d.zero_phase, d.skip_s);
  run.rms_reduction_percent = signal::reduction_percent(run.rms_before, run.rms_after);

  // The running-speed tone of the unfiltered records: the band-pass has the same gain in
  // both, so the reduction is unchanged and the amplitudes stay physical.
  const auto tone = [&](const signal::TimeHistory& th, Vector& amp, Vector& hz) {
    const std::vector<signal::Peak> peaks = signal::amplitude_at(th, d.running_hz);
    amp.resize(static_cast<Index>(peaks.size()));
    hz.resize(static_cast<Index>(peaks.size()));
    for (std::size_t i = 0; i < peaks.size(); ++i) {
      amp(static_cast<Index>(i)) = std::abs(peaks[i].amplitude);
      hz(static_cast<Index>(i)) = peaks[i].frequency;
    }
  };
  tone(before, run.tone_before, run.tone_hz_before);
  tone(after, run.tone_after, run.tone_hz_after);
  run.tone_reduction_percent = signal::reduction_percent(run.tone_before, run.tone_after);

  signal::WelchOptions w;
  w.segment_length = d.segment_length;
  w.window = signal::WindowType::hann;
  run.spectrum_before =
      signal::welch_amplitude(signal::apply_filter(filter, before, d.zero_phase), w);
  run.spectrum_after =
      signal::welch_amplitude(signal::apply_filter(filter, after, d.zero_phase), w);
  run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (log) {
    std::ostringstream msg;
    msg << a.name << ": " << run.labels.size() << " channels, band " << d.f_low_hz << "–"
        << d.f_high_hz << " Hz (order " << d.order << (d.zero_phase ? ", zero phase" : ", forward")
        << "), running speed " << d.running_hz << " Hz";
    log(msg.str());
  }
  return run;
}

}  // namespace tmdfe::study
