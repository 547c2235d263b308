#pragma once
/// \file Analyses on measurements: `simulate` (a seeded test record of the model's response),
/// `identify` (forces from a record through the model's receptance) and `evaluate`
/// (before/after records → band RMS and running-speed reductions). No file output here.
#include <map>
#include <string>
#include <vector>

#include "inverse/identification.h"
#include "signal/spectrum.h"
#include "signal/time_history.h"
#include "study/build/system.h"

namespace tmdfe::study {

/// A simulated record, ready to be written as its measurement's CSV.
struct SimulateRun {
  std::string name;
  std::string measurement;
  std::string file;            ///< the measurement's file (resolved against the case folder)
  signal::TimeHistory record;  ///< in the file's units (SI / scale), columns = channels
  Vector rms;                  ///< per channel, SI
  double seconds = 0;
};

struct IdentifyRun {
  std::string name;
  std::string measurement;
  std::string point;            ///< where the identified loads act
  std::vector<int> directions;  ///< 0..5 = Fx Fy Fz Mx My Mz, one per input
  std::string method;           ///< gcv | l_curve | none | fixed
  Index n_channels = 0;
  double line_spacing_hz = 0;       ///< fs/N of the record
  inverse::LoadSpectrum spectrum;   ///< inputs × lines, flat-top amplitude spectra (N, N·m)
  /// Dominant tones per input, refined between lines with the flat-top kernel on the
  /// strongest response channel (signal::refine_peak): frequency (Hz), amplitude (N or N·m),
  /// phase (rad).
  std::vector<inverse::Tone> tones;
  double seconds = 0;
};

struct EvaluateRun {
  std::string name;
  std::string before, after;
  std::vector<std::string> labels;  ///< per channel "<point>.<direction>.<quantity>"
  std::vector<std::string> units;   ///< per channel SI unit
  double f_low_hz = 0, f_high_hz = 0, running_hz = 0;
  int order = 0;
  bool zero_phase = false;
  Vector rms_before, rms_after, rms_reduction_percent;     ///< band RMS after the band-pass
  Vector tone_before, tone_after, tone_reduction_percent;  ///< amplitude at the running speed
  Vector tone_hz_before, tone_hz_after;  ///< where the running-speed tone was found
  signal::PowerSpectrum spectrum_before, spectrum_after;  ///< Welch amplitude, band-passed
  double seconds = 0;
};

/// Sensor rows: n_channels × n_reduced, row c the displacement (m or rad) of channel c's
/// point in its direction, in reduced coordinates.
Matrix sensor_rows(const std::vector<SensorDef>& channels, const BuiltModel& m, const System& s);

/// Unit load shapes: n_reduced × n_inputs, column j a unit force/moment at `node` in
/// component directions[j] (0..5), in reduced coordinates.
Matrix unit_load_shapes(Index node, const std::vector<int>& directions, const BuiltModel& m,
                        const System& s);

/// The samples (SI) of the measurements that identify and evaluate analyses read, by name.
using MeasurementRecords = std::map<std::string, signal::TimeHistory>;

/// The load step of the measurement analyses: reads the CSV file of every measurement that an
/// identify or evaluate analysis uses, and checks what depends on its samples (bands below
/// half the sample rate, segment length within the record, ...). Throws InputError at the
/// CSV's file:line:col or the case position. Here, not in study/case (reading keeps to what
/// the case file says) nor study/build (no model depends on a measurement): the records are
/// inputs of these analyses only. `tmdfe check` and `run` call it once the model is built,
/// before it is assembled, so a bad record stops the run before any solve.
MeasurementRecords load_measurements(const Case& c);

/// The record of measurement `name` (InternalError if it was not loaded).
const signal::TimeHistory& measurement_record(const MeasurementRecords& records,
                                              const std::string& name);

SimulateRun run_simulate(const Case& c, const AnalysisDef& a, const BuiltModel& m, const System& s,
                         const Log& log);
IdentifyRun run_identify(const Case& c, const AnalysisDef& a, const MeasurementRecords& records,
                         const BuiltModel& m, const System& s, const Log& log);
EvaluateRun run_evaluate(const Case& c, const AnalysisDef& a, const MeasurementRecords& records,
                         const Log& log);

}  // namespace tmdfe::study
