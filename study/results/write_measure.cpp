/// \file results.json entries and CSV files of simulate, identify and evaluate analyses.
#include "study/results/write_measure.h"

#include <algorithm>
#include <fstream>
#include <map>
#include <numbers>

#include "signal/evaluation.h"
#include "study/analyses/run_harmonic.h"
#include "study/results/write_records.h"

namespace tmdfe::study {

namespace {

using nlohmann::json;

const char* solve_name(inverse::LineSolve s) {
  switch (s) {
    case inverse::LineSolve::exact:
      return "exact";
    case inverse::LineSolve::least_squares:
      return "least_squares";
    case inverse::LineSolve::regularised:
      return "regularised";
  }
  return "?";
}

/// Closes `f` (writing its last buffer) and throws if any write failed.
void check(std::ofstream& f, const std::filesystem::path& p) {
  f.close();
  if (!f) throw std::runtime_error("error writing " + p.string());
}

json simulate_json(const SimulateRun& run) {
  json channels = json::array();
  for (std::size_t i = 0; i < run.record.names.size(); ++i) {
    channels.push_back(
        {{"column", run.record.names[i]}, {"rms_si", run.rms(static_cast<Index>(i))}});
  }
  return {{"type", "simulate"},
          {"measurement", run.measurement},
          {"samples", run.record.n_samples()},
          {"sample_rate_hz", run.record.sample_rate},
          {"duration_s", run.record.duration()},
          {"channels", channels},
          {"seconds", run.seconds}};
}

json identify_json(const IdentifyRun& run) {
  json tones = json::array();
  for (const inverse::Tone& t : run.tones) {
    tones.push_back(
        {{"component", direction_name(run.directions[static_cast<std::size_t>(t.input)])},
         {"frequency_hz", t.frequency_hz},
         {"amplitude", t.amplitude},
         {"phase_deg", t.phase * 180.0 / std::numbers::pi}});
  }
  std::vector<double> cond, lambda;
  std::map<std::string, int> counts;
  for (const inverse::LineReport& l : run.spectrum.lines) {
    cond.push_back(l.condition);
    lambda.push_back(l.lambda);
    ++counts[solve_name(l.solve)];
  }
  std::vector<std::string> comps;
  for (int d : run.directions) comps.push_back(direction_name(d));
  return {{"type", "identify"},
          {"measurement", run.measurement},
          {"at", run.point},
          {"components", comps},
          {"method", run.method},
          {"channels", run.n_channels},
          {"lines", run.spectrum.n_lines()},
          {"line_spacing_hz", run.line_spacing_hz},
          {"line_solves", counts},
          {"condition_max", cond.empty() ? 0.0 : *std::max_element(cond.begin(), cond.end())},
          {"lambda_max", lambda.empty() ? 0.0 : *std::max_element(lambda.begin(), lambda.end())},
          {"tones", tones},
          {"seconds", run.seconds}};
}

/// The `type: spectrum` load format (study/read_case_spectrum.cpp): f_hz, then re/im of the
/// force components (and the moments when any was identified), zero where not identified.
void write_load_spectrum_csv(const std::filesystem::path& p, const IdentifyRun& run) {
  std::ofstream out(p);
  out.precision(17);
  const bool moments =
      std::any_of(run.directions.begin(), run.directions.end(), [](int d) { return d >= 3; });
  const int n = moments ? 6 : 3;
  static const char* kNames[6] = {"Fx", "Fy", "Fz", "Mx", "My", "Mz"};
  out << "f_hz";
  for (int k = 0; k < n; ++k) out << ',' << kNames[k] << "_re," << kNames[k] << "_im";
  out << '\n';
  for (Index j = 0; j < run.spectrum.n_lines(); ++j) {
    out << run.spectrum.frequency_hz[static_cast<std::size_t>(j)];
    for (int k = 0; k < n; ++k) {
      Complex v = 0;
      for (std::size_t i = 0; i < run.directions.size(); ++i) {
        if (run.directions[i] == k) v = run.spectrum.inputs(static_cast<Index>(i), j);
      }
      out << ',' << v.real() << ',' << v.imag();
    }
    out << '\n';
  }
  check(out, p);
}

void write_lines_csv(const std::filesystem::path& p, const IdentifyRun& run) {
  std::ofstream out(p);
  out.precision(10);
  out << "f_hz,solve,rank,condition,lambda,residual_norm,response_norm\n";
  for (const inverse::LineReport& l : run.spectrum.lines) {
    out << l.frequency_hz << ',' << solve_name(l.solve) << ',' << l.rank << ',' << l.condition
        << ',' << l.lambda << ',' << l.residual_norm << ',' << l.response_norm << '\n';
  }
  check(out, p);
}

json evaluate_json(const EvaluateRun& run) {
  json channels = json::array();
  for (std::size_t i = 0; i < run.labels.size(); ++i) {
    const Index c = static_cast<Index>(i);
    channels.push_back({{"channel", run.labels[i]},
                        {"unit", run.units[i]},
                        {"band_rms_before", run.rms_before(c)},
                        {"band_rms_after", run.rms_after(c)},
                        {"band_rms_reduction_percent", run.rms_reduction_percent(c)},
                        {"running_amplitude_before", run.tone_before(c)},
                        {"running_amplitude_after", run.tone_after(c)},
                        {"running_frequency_before_hz", run.tone_hz_before(c)},
                        {"running_frequency_after_hz", run.tone_hz_after(c)},
                        {"running_reduction_percent", run.tone_reduction_percent(c)}});
  }
  return {{"type", "evaluate"},
          {"before", run.before},
          {"after", run.after},
          {"filter",
           {{"kind", "butterworth_band_pass"},
            {"order", run.order},
            {"band_hz", {run.f_low_hz, run.f_high_hz}},
            {"application", run.zero_phase ? "zero_phase" : "forward"}}},
          {"running_hz", run.running_hz},
          {"channels", channels},
          {"seconds", run.seconds}};
}

}  // namespace

namespace detail {

void write_measure_results(const RunResults& r, AtomicOutput& out, json& j, json& list,
                           std::vector<std::string>& names) {
  for (const SimulateRun& run : r.simulations) {
    j[run.name] = simulate_json(run);
    const std::string csv = run.name + ".csv";
    write_record_csv(out.path(csv), run.record);
    names.push_back(csv);
    j[run.name]["files"] = {{"record_csv", csv}};
    list.push_back({{"name", run.name}, {"type", "simulate"}});
  }
  for (const IdentifyRun& run : r.identifications) {
    j[run.name] = identify_json(run);
    const std::string loads = run.name + "_loads.csv", lines = run.name + "_lines.csv";
    write_load_spectrum_csv(out.path(loads), run);
    write_lines_csv(out.path(lines), run);
    names.push_back(loads);
    names.push_back(lines);
    j[run.name]["files"] = {{"load_spectrum_csv", loads}, {"lines_csv", lines}};
    list.push_back({{"name", run.name}, {"type", "identify"}});
  }
  for (const EvaluateRun& run : r.evaluations) {
    j[run.name] = evaluate_json(run);
    const std::string csv = run.name + "_spectra.csv";
    signal::write_before_after_csv(out.path(csv), run.spectrum_before, run.spectrum_after);
    names.push_back(csv);
    j[run.name]["files"] = {{"spectra_csv", csv}};
    list.push_back({{"name", run.name}, {"type", "evaluate"}});
  }
}

}  // namespace detail

}  // namespace tmdfe::study
