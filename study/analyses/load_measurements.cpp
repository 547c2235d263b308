/// \file study::load_measurements: the records of the measurement analyses, read and checked
/// after read_case and before any model is built.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <set>

#include "common/format.h"
#include "signal/csv_reader.h"
#include "study/analyses/run_measure.h"

namespace tmdfe::study {

namespace {

/// "%.6g", the number format of read_case's messages.
std::string fmt(double v) { return format_number(v, 6); }

signal::TimeHistory read_record(const std::string& name, const MeasurementDef& d) {
  signal::CsvReadOptions opt;
  opt.time_column = d.time_column;
  opt.sample_rate = d.sample_rate;
  for (const SensorDef& s : d.channels) opt.channels.push_back({s.column, s.scale});
  const std::string key = "measurements." + name + ".file";
  std::error_code ec;
  if (std::filesystem::is_directory(d.file, ec)) {
    throw input_error(d.file_where, key,
                      "'" + d.file_as_given + "': " + d.file + " is a directory; expected a CSV file");
  }
  if (std::filesystem::exists(d.file, ec) && !std::filesystem::is_regular_file(d.file, ec)) {
    throw input_error(d.file_where, key,
                      "'" + d.file_as_given + "': " + d.file +
                          " is not a regular file (a device or pipe); expected a CSV file");
  }
  if (!std::filesystem::exists(d.file, ec)) {
    throw input_error(d.file_where, key,
                      "'" + d.file_as_given + "': no such file (looked for " + d.file +
                          "); expected a CSV file, relative to the case file's folder");
  }
  try {
    return signal::read_time_history_csv(d.file, opt);
  } catch (const InputError& e) {
    throw InputError(std::string(e.what()) + "; file of " + key + " at " +
                     (d.file_where.line > 0 ? d.file_where : d.where).str());
  }
}

/// The identify band against the record: below half the sample rate, at least one FFT line.
void check_identify(const IdentifyAnalysisDef& d, const std::string& key,
                    const signal::TimeHistory& rec) {
  const std::string at = d.band_where.str() + ": " + key + ".band_hz: ";
  const double df = rec.sample_rate / static_cast<double>(rec.samples.rows());
  if (!(d.f_max_hz < rec.sample_rate / 2)) {
    throw InputError(at + "top " + fmt(d.f_max_hz) +
                     " Hz; expected below half the sample rate of '" + d.measurement + "', " +
                     fmt(rec.sample_rate / 2) + " Hz");
  }
  if (std::floor(d.f_max_hz / df) < std::ceil(d.f_min_hz / df) || d.f_max_hz < df) {
    throw InputError(at + "[" + fmt(d.f_min_hz) + ", " + fmt(d.f_max_hz) +
                     "] holds no FFT line above 0 Hz; expected " +
                     "a band at least one line spacing (" + fmt(df) + " Hz) wide");
  }
}

/// The evaluate settings against the two records: one sample rate, the band and running
/// speed below half of it, segments and start-up skip within the records.
void check_evaluate(const AnalysisDef& a, const EvaluateAnalysisDef& d, const std::string& key,
                    const signal::TimeHistory& b, const signal::TimeHistory& f) {
  const std::string at = a.where.str() + ": " + key + ": ";
  if (std::abs(b.sample_rate - f.sample_rate) > 1e-9 * b.sample_rate) {
    throw InputError(d.after_where.str() + ": " + key + ".after: sample rate " +
                     fmt(f.sample_rate) + " Hz; expected that of before, " + fmt(b.sample_rate) +
                     " Hz");
  }
  const double nyquist = b.sample_rate / 2;
  if (!(d.f_high_hz < nyquist) || !(d.running_hz < nyquist)) {
    throw InputError(at + "band_hz and running_hz must lie below half the sample rate, " +
                     fmt(nyquist) + " Hz");
  }
  const Index n = std::min(b.samples.rows(), f.samples.rows());
  if (d.segment_length > n) {
    throw InputError(at + "segment_length: " + std::to_string(d.segment_length) +
                     "; expected at most the record length, " + std::to_string(n) + " samples");
  }
  if (d.skip_s * b.sample_rate >= static_cast<double>(n)) {
    throw InputError(at + "skip_s: " + fmt(d.skip_s) +
                     " s; expected less than the record duration");
  }
}

}  // namespace

MeasurementRecords load_measurements(const Case& c) {
  std::set<std::string> needed;
  for (const AnalysisDef& a : c.analyses) {
    if (const auto* d = a.get_if<IdentifyAnalysisDef>()) needed.insert(d->measurement);
    if (const auto* d = a.get_if<EvaluateAnalysisDef>()) {
      needed.insert(d->before);
      needed.insert(d->after);
    }
  }
  MeasurementRecords out;
  for (const std::string& name : needed)
    out.emplace(name, read_record(name, c.measurements.at(name)));
  for (std::size_t i = 0; i < c.analyses.size(); ++i) {
    const AnalysisDef& a = c.analyses[i];
    const std::string key = "analyses[" + std::to_string(i) + "]";
    if (const auto* d = a.get_if<IdentifyAnalysisDef>()) {
      check_identify(*d, key, out.at(d->measurement));
    }
    if (const auto* d = a.get_if<EvaluateAnalysisDef>()) {
      check_evaluate(a, *d, key, out.at(d->before), out.at(d->after));
    }
  }
  return out;
}

const signal::TimeHistory& measurement_record(const MeasurementRecords& records,
                                              const std::string& name) {
  const auto it = records.find(name);
  if (it == records.end()) {
    throw InternalError("measurement '" + name + "' was not loaded by load_measurements");
  }
  return it->second;
}

}  // namespace tmdfe::study
