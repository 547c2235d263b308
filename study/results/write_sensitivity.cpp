/// \file results.json entries and CSV files of sensitivity analyses (docs/results.md).
#include "study/results/write_sensitivity.h"

#include <fstream>

#include "study/analyses/run_harmonic.h"

namespace tmdfe::study::detail {

namespace {

using nlohmann::json;

json rows_json(const Matrix& a) {
  json out = json::array();
  for (Index i = 0; i < a.rows(); ++i) {
    json row = json::array();
    for (Index j = 0; j < a.cols(); ++j) row.push_back(a(i, j));
    out.push_back(row);
  }
  return out;
}

double fraction(const SensitivityRun& r, Index mode) {
  const int d = r.dominant[static_cast<std::size_t>(mode)];
  return r.free_mass(d) > 0 ? r.effective_mass(mode, d) / r.free_mass(d) : 0.0;
}

int cluster_of(const SensitivityRun& r, int mode) {
  for (std::size_t k = 0; k < r.clusters.size(); ++k) {
    for (int i : r.clusters[k]) {
      if (i == mode) return static_cast<int>(k);
    }
  }
  return -1;
}

json sensitivity_json(const SensitivityRun& r) {
  json params = json::array();
  for (std::size_t j = 0; j < r.parameters.size(); ++j) {
    params.push_back({{"name", r.parameters[j]},
                      {"unit", r.units[j]},
                      {"value", r.values(static_cast<Index>(j))}});
  }
  json modes = json::array();
  for (Index i = 0; i < r.frequencies_hz.size(); ++i) {
    modes.push_back(
        {{"index", i + 1},
         {"frequency_hz", r.frequencies_hz(i)},
         {"dominant_direction", direction_name(r.dominant[static_cast<std::size_t>(i)])},
         {"dominant_effective_mass_fraction", fraction(r, i)},
         {"cluster", cluster_of(r, static_cast<int>(i))}});
  }
  json clusters = json::array();
  for (const auto& cl : r.clusters) {
    json m = json::array();
    for (int i : cl) m.push_back(i + 1);
    clusters.push_back(
        {{"modes", m},
         {"frequencies_hz", {r.frequencies_hz(cl.front()), r.frequencies_hz(cl.back())}}});
  }
  return {{"type", "sensitivity"},
          {"parameters", params},
          {"modes", modes},
          {"normalised", rows_json(r.normalised)},
          {"raw_hz_per_unit", rows_json(r.raw)},
          {"clusters", clusters},
          {"warnings", r.warnings},
          {"seconds", r.seconds}};
}

void write_csv(const std::string& path, const SensitivityRun& r) {
  std::ofstream out(path);
  out.precision(10);
  out << "mode,frequency_hz,dominant_direction,dominant_effective_mass_fraction,cluster";
  for (const std::string& p : r.parameters) out << ",normalised:" << p;
  for (std::size_t j = 0; j < r.parameters.size(); ++j) {
    out << ",df/dp:" << r.parameters[j] << " [Hz/" << r.units[j] << "]";
  }
  out << '\n';
  for (Index i = 0; i < r.frequencies_hz.size(); ++i) {
    out << i + 1 << ',' << r.frequencies_hz(i) << ','
        << direction_name(r.dominant[static_cast<std::size_t>(i)]) << ',' << fraction(r, i) << ','
        << cluster_of(r, static_cast<int>(i));
    for (Index j = 0; j < r.normalised.cols(); ++j) out << ',' << r.normalised(i, j);
    for (Index j = 0; j < r.raw.cols(); ++j) out << ',' << r.raw(i, j);
    out << '\n';
  }
  out.close();
  if (!out) throw std::runtime_error("error writing " + path);
}

}  // namespace

void write_sensitivity_results(const std::vector<SensitivityRun>& runs, AtomicOutput& out,
                               nlohmann::json& j, nlohmann::json& list,
                               std::vector<std::string>& names) {
  for (const SensitivityRun& r : runs) {
    const std::string csv = r.name + "_sensitivity.csv";
    j[r.name] = sensitivity_json(r);
    j[r.name]["files"] = {{"sensitivity_csv", csv}};
    write_csv(out.path(csv).string(), r);
    names.push_back(csv);
    list.push_back({{"name", r.name}, {"type", "sensitivity"}});
  }
}

}  // namespace tmdfe::study::detail
