/// \file results.json entries and CSV files of simulate, identify and evaluate analyses.
#include "study/results/write_measure.h"

#include <numbers>
#include <unistd.h>

#include <cstdio>
#include <fstream>

#include "signal/csv_reader.h"
#include "signal/evaluation.h"
#include "study/analyses/run_harmonic.h"
#include "study/results/write_results.h"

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

void check(const std::ofstream& f, const std::filesystem::path& p) {
  if (!f) throw std::runtime_error("error writing " + p.string());
}

/// "time_s,<columns…>" with 8 significant digits (a 24-bit recorder's resolution; keeps the
/// shipped records small — signal::write_time_history_csv writes 17).
void write_record_csv(const std::filesystem::path& p, const signal::TimeHistory& th) {
  std::FILE* f = std::fopen(p.c_str(), "w");
  if (!f) throw std::runtime_error("cannot create " + p.string());
  std::fputs("time_s", f);
  for (const std::string& n : th.names) std::fprintf(f, ",%s", n.c_str());
  std::fputc('\n', f);
  for (Index i = 0; i < th.n_samples(); ++i) {
    std::fprintf(f, "%.8g", th.start_time + static_cast<double>(i) / th.sample_rate);
    for (Index c = 0; c < th.n_channels(); ++c) std::fprintf(f, ",%.8g", th.samples(i, c));
    std::fputc('\n', f);
  }
  const bool ok = std::ferror(f) == 0;
  if (std::fclose(f) != 0 || !ok) throw std::runtime_error("error writing " + p.string());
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

std::vector<std::filesystem::path> write_records(const std::vector<SimulateRun>& runs,
                                                 const std::filesystem::path& dir) {
  namespace fs = std::filesystem;
  // Every record to a temporary file next to its target, then all renamed: no partial set.
  std::vector<std::pair<fs::path, fs::path>> staged;
  try {
    for (const SimulateRun& run : runs) {
      const fs::path target =
          dir.empty() ? fs::path(run.file) : dir / fs::path(run.file).filename();
      if (!target.parent_path().empty()) fs::create_directories(target.parent_path());
      const fs::path tmp = target.string() + ".tmp" + std::to_string(::getpid());
      staged.emplace_back(tmp, target);
      write_record_csv(tmp, run.record);
    }
  } catch (...) {
    for (const auto& [tmp, target] : staged) {
      std::error_code ec;
      fs::remove(tmp, ec);
    }
    throw;
  }
  std::vector<fs::path> written;
  for (const auto& [tmp, target] : staged) {
    fs::rename(tmp, target);
    written.push_back(target);
  }
  return written;
}

}  // namespace tmdfe::study
