/// \file Readers for measurements (time-history CSV files and their channels) and for the
/// analyses that use them: identify, evaluate, simulate. The CSV files themselves are read
/// by study::load_measurements (study/analyses/run_measure.h).
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>

#include "study/case/case_keys.h"
#include "study/case/read_case_parts.h"

namespace tmdfe::study::detail {

namespace {

namespace fs = std::filesystem;

const std::vector<std::string>& directions() {
  static const std::vector<std::string> d = {"x", "y", "z", "rx", "ry", "rz"};
  return d;
}

/// [f1, f2] with 0 <= f1 < f2 (Hz).
std::array<double, 2> band(const Field& f) {
  const std::vector<double> b = numbers(f, {2}, "a band [f1, f2]", "Hz");
  const std::vector<Field> bi = f.items("");
  if (!(b[0] >= 0)) bi[0].fail_expected("f1 >= 0 (Hz)");
  if (!(b[1] > b[0])) bi[1].fail_expected("f2 > f1 = " + fmt(b[0]) + " (Hz)");
  return {b[0], b[1]};
}

SensorDef read_channel(const Field& item, const CaseReader& r) {
  const MapField m(item,
                   "a channel {column: NAME, at: POINT, direction: x, quantity: acceleration, "
                   "scale: 1}");
  m.allow_only(keys::names("channel"));
  SensorDef s;
  s.where = item.where();
  s.column = text(m.require("column"), "a CSV column name");
  if (s.column.empty()) m.require("column").fail_expected("a non-empty CSV column name");
  r.names.resolve(m.require("at"), RefUse::output, s.at);
  s.direction = static_cast<int>(choice(m.require("direction"), directions(), "a direction"));
  s.quantity = static_cast<OutputDef::Quantity>(
      choice(m.require("quantity"), keys::words("channel", "quantity"), "a response quantity"));
  if (auto sf = m.find("scale")) {
    s.scale = number(*sf, "");
    if (!(s.scale != 0)) sf->fail_expected("a non-zero factor from file units to SI");
  }
  return s;
}

std::vector<std::string> measurement_names(const CaseReader& r) {
  std::vector<std::string> names;
  for (const auto& [name, d] : r.c.measurements) names.push_back(name);
  return names;
}

/// Per-channel values: one number for all channels, or one per channel.
std::vector<double> per_channel(const Field& f, std::size_t n, std::string_view unit) {
  std::vector<double> v;
  if (f.is_scalar()) {
    v.assign(n, non_negative(f, "noise", unit));
    return v;
  }
  for (const Field& item : f.items("a number or a list with one number per channel")) {
    v.push_back(non_negative(item, "noise", unit));
  }
  if (v.size() != n) {
    f.fail("a list of " + std::to_string(v.size()) + " values; expected one per channel of the " +
           "measurement (" + std::to_string(n) + ") or a single number");
  }
  return v;
}

/// A measurement the analysis names, as a field error when unknown.
const MeasurementDef& measurement(const Field& f, const CaseReader& r, std::string& name) {
  name = reference(f, measurement_names(r), "measurement");
  return r.c.measurements.at(name);
}

}  // namespace

void read_measurements(const Field& f, CaseReader& r) {
  const MapField top(f,
                     "a mapping of measurement names to {file, sample_rate | time_column, "
                     "channels}");
  for (const MapField::Entry& e : top.entries()) {
    check_name(top.key(e), e.key, "measurement");
    const MapField m(e.value, "a measurement {file, time_column | sample_rate, channels}");
    m.allow_only(keys::names("measurement"));
    MeasurementDef d;
    d.where = e.value.where();
    const Field ff = m.require("file");
    d.file_as_given = text(ff, "a CSV file path");
    if (d.file_as_given.empty()) ff.fail_expected("a CSV file path");
    fs::path p(d.file_as_given);
    if (p.is_relative()) p = fs::path(f.file()).parent_path() / p;
    d.file = p.string();
    d.file_where = ff.where();
    const auto tf = m.find("time_column");
    const auto rf = m.find("sample_rate");
    if (tf && rf) {
      rf->fail(
          "given together with time_column; expected either time_column (the sample "
          "rate follows from the times) or sample_rate, not both");
    }
    if (tf) d.time_column = text(*tf, "a CSV column name");
    if (rf) d.sample_rate = positive(*rf, "sample_rate", "Hz");
    if (!tf && !rf) {
      m.field().fail("no time_column and no sample_rate; expected one of them");
    }
    const Field cf = m.require("channels");
    const std::vector<Field> items =
        cf.items("a list of channels [{column, at, direction, quantity, scale}]");
    if (items.empty()) cf.fail("an empty list; expected at least one channel");
    std::set<std::string> columns;
    for (const Field& item : items) {
      SensorDef s = read_channel(item, r);
      const Field col = MapField(item, "").require("column");
      if (s.column == d.time_column) col.fail("'" + s.column + "' is the time column");
      if (!columns.insert(s.column).second) {
        col.fail("'" + s.column + "' is listed twice; expected each column once");
      }
      d.channels.push_back(s);
    }
    r.c.measurements.emplace(e.key, std::move(d));
  }
}

void read_identify(const MapField& m, IdentifyAnalysisDef& d, const CaseReader& r) {
  const MeasurementDef& meas = measurement(m.require("measurement"), r, d.measurement);
  r.names.resolve(m.require("at"), RefUse::load, d.at);
  if (auto df = m.find("directions")) {
    for (const Field& item : df->items("a list of x, y, z, rx, ry, rz")) {
      const int k = static_cast<int>(choice(item, directions(), "a load component"));
      if (std::find(d.directions.begin(), d.directions.end(), k) != d.directions.end()) {
        item.fail("'" + directions()[k] + "' is listed twice; expected each direction once");
      }
      d.directions.push_back(k);
    }
    if (d.directions.empty()) df->fail("an empty list; expected at least one direction");
  } else {
    d.directions = {0, 1, 2};
  }
  if (d.directions.size() > meas.channels.size()) {
    m.require("measurement")
        .fail(std::to_string(meas.channels.size()) + " channels for " +
              std::to_string(d.directions.size()) +
              " unknown load components; expected at least as many channels as components");
  }
  const auto b = band(m.require("band_hz"));
  d.band_where = m.require("band_hz").where();
  d.f_min_hz = b[0];
  d.f_max_hz = b[1];
  if (auto mf = m.find("method")) {
    const std::vector<std::string> methods = {"gcv", "l_curve", "none", "fixed"};
    d.method = methods[choice(*mf, methods, "a regularisation method")];
  }
  const auto lf = m.find("lambda");
  if (d.method == "fixed") {
    if (!lf) m.field().fail("method: fixed without lambda; expected lambda: VALUE (>= 0)");
    d.lambda = non_negative(*lf, "lambda", "");
  } else if (lf) {
    lf->fail("given with method: " + d.method + "; expected lambda only with method: fixed");
  }
  if (auto nf = m.find("noise")) d.noise = per_channel(*nf, meas.channels.size(), "SI");
  if (auto tf = m.find("tone_threshold"))
    d.tone_threshold = non_negative(*tf, "tone_threshold", "N");
  if (auto tf = m.find("tone_relative_threshold")) {
    d.tone_relative_threshold = number(*tf, "");
    if (!(d.tone_relative_threshold >= 0 && d.tone_relative_threshold <= 1)) {
      tf->fail_expected("0 <= tone_relative_threshold <= 1");
    }
  }
}

void read_evaluate(const MapField& m, EvaluateAnalysisDef& d, const CaseReader& r) {
  const MeasurementDef& before = measurement(m.require("before"), r, d.before);
  const MeasurementDef& after = measurement(m.require("after"), r, d.after);
  const Field af = m.require("after");
  d.after_where = af.where();
  if (d.before == d.after) af.fail("'" + d.after + "' is also the before measurement");
  if (before.channels.size() != after.channels.size()) {
    af.fail("'" + d.after + "' has " + std::to_string(after.channels.size()) + " channels; " +
            "expected the " + std::to_string(before.channels.size()) + " of '" + d.before + "'");
  }
  for (std::size_t i = 0; i < before.channels.size(); ++i) {
    const SensorDef &x = before.channels[i], &y = after.channels[i];
    if (x.at.name != y.at.name || x.direction != y.direction || x.quantity != y.quantity) {
      af.fail("'" + d.after + "' channel " + std::to_string(i + 1) + " (" + y.column +
              ") is not the same sensor as channel " + std::to_string(i + 1) + " (" + x.column +
              ") of '" + d.before + "'; expected the same at, direction and quantity in order");
    }
  }
  if (auto bf = m.find("band_hz")) {
    const auto b = band(*bf);
    if (!(b[0] > 0)) bf->items("")[0].fail_expected("f1 > 0 (Hz) for a band-pass");
    d.f_low_hz = b[0];
    d.f_high_hz = b[1];
  }
  if (auto of = m.find("order")) {
    d.order = integer(*of);
    if (d.order < 1 || d.order > 10) of->fail_expected("an integer in 1 … 10");
  }
  if (auto zf = m.find("zero_phase")) d.zero_phase = boolean(*zf);
  if (auto rf = m.find("running_hz")) d.running_hz = positive(*rf, "running_hz", "Hz");
  if (auto sf = m.find("skip_s")) d.skip_s = non_negative(*sf, "skip_s", "s");
  if (auto lf = m.find("segment_length")) {
    d.segment_length = integer(*lf);
    if (d.segment_length < 16) lf->fail_expected("an integer >= 16 (samples)");
  }
}

void read_simulate(const MapField& m, SimulateAnalysisDef& d, const CaseReader& r) {
  const Field mf = m.require("measurement");
  const MeasurementDef& meas = measurement(mf, r, d.measurement);
  if (meas.sample_rate <= 0) {
    mf.fail("'" + d.measurement + "' has a time_column; expected a measurement with " +
            "sample_rate for a simulated record (it is written with a time_s column)");
  }
  const double nyquist = meas.sample_rate / 2;
  d.duration = positive(m.require("duration"), "duration", "s");
  if (d.duration * meas.sample_rate < 16) {
    m.require("duration").fail_expected("at least 16 samples at the measurement's sample_rate");
  }
  if (auto tf = m.find("tones")) {
    for (const Field& item : tf->items("a list of tones [{loads: [SET], frequency_hz: 47}]")) {
      const MapField t(item, "a tone {loads: [SET, ...], frequency_hz}");
      t.allow_only(keys::names("tone"));
      SimulateAnalysisDef::ToneDef tone;
      for (const Field& s : t.require("loads").items("a list of load set names")) {
        tone.loads.push_back(reference(s, r.load_set_names, "load set"));
        for (const LoadDef& l : r.c.loads.at(tone.loads.back())) {
          if (l.kind == LoadDef::Kind::base_motion) {
            s.fail("'" + tone.loads.back() + "' holds a base_motion load; expected force, "
                   "unbalance, spectrum or pressure loads (a simulated record has no base "
                   "motion)");
          }
        }
      }
      if (tone.loads.empty()) t.require("loads").fail("an empty list; expected a load set");
      const Field ff = t.require("frequency_hz");
      tone.frequency_hz = positive(ff, "frequency_hz", "Hz");
      if (!(tone.frequency_hz < nyquist)) {
        ff.fail_expected("below half the sample rate, " + fmt(nyquist) + " Hz");
      }
      d.tones.push_back(tone);
    }
  }
  if (auto rf = m.find("random")) {
    for (const Field& item : rf->items("a list [{at: POINT, band_hz: [f1, f2], psd: [x, y, z]}]")) {
      const MapField t(item, "a random force {at: POINT, band_hz: [f1, f2], psd: [Sx, Sy, Sz]}");
      t.allow_only(keys::names("random_force"));
      SimulateAnalysisDef::RandomDef rd;
      r.names.resolve(t.require("at"), RefUse::load, rd.at);
      const auto b = band(t.require("band_hz"));
      if (!(b[1] < nyquist)) {
        t.require("band_hz").items("")[1].fail_expected("below half the sample rate, " +
                                                        fmt(nyquist) + " Hz");
      }
      rd.f_low_hz = b[0];
      rd.f_high_hz = b[1];
      const Field pf = t.require("psd");
      rd.psd = vec3(pf, "force PSDs [Sx, Sy, Sz]", "N^2/Hz");
      if ((rd.psd.array() < 0).any()) pf.fail_expected("PSDs >= 0 (N^2/Hz)");
      d.random.push_back(rd);
    }
  }
  if (d.tones.empty() && d.random.empty()) {
    m.field().fail("a simulation without excitation; expected tones and/or random");
  }
  if (auto nf = m.find("noise")) d.noise = per_channel(*nf, meas.channels.size(), "SI");
  if (auto sf = m.find("seed")) {
    const int seed = integer(*sf);
    if (seed < 0) sf->fail_expected("an integer >= 0");
    d.seed = static_cast<std::uint64_t>(seed);
  }
}

}  // namespace tmdfe::study::detail
