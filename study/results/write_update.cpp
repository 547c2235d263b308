/// \file results.json entries and the `<name>_updated.yaml` snippet of update analyses.
#include "study/results/write_update.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <stdexcept>

namespace tmdfe::study::detail {

namespace {

using nlohmann::json;

/// NaN (no measured shape) → null.
json number_or_null(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

json update_json(const UpdateRun& run) {
  const inverse::UpdatingResult& r = run.result;
  json params = json::array();
  for (std::size_t k = 0; k < run.parameters.size(); ++k) {
    const Index i = static_cast<Index>(k);
    json bound = nullptr;
    for (const std::string& b : r.at_bounds) {
      if (b == run.parameters[k] + "=lower") bound = "lower";
      if (b == run.parameters[k] + "=upper") bound = "upper";
    }
    params.push_back({{"name", run.parameters[k]},
                      {"unit", run.units[k]},
                      {"definition", run.definitions[k]},
                      {"case_key", run.case_keys[k]},
                      {"lower", run.lower[i]},
                      {"upper", run.upper[i]},
                      {"start", r.start[i]},
                      {"updated", r.solution[i]},
                      {"change_percent", 100.0 * (r.solution[i] - r.start[i]) / r.start[i]},
                      {"at_bound", bound}});
  }
  json targets = json::array();
  for (std::size_t j = 0; j < run.targets.size(); ++j) {
    const Index i = static_cast<Index>(j);
    const bool ok = std::find(run.unmatched.begin(), run.unmatched.end(), i) == run.unmatched.end();
    targets.push_back({{"pairing", run.targets[j]},
                       {"measured_hz", run.measured_hz[i]},
                       {"weight", run.weights[i]},
                       {"mode_start", r.mode_start[j] + 1},
                       {"mode", r.mode[j] + 1},
                       {"frequency_start_hz", r.frequency_start_hz[i]},
                       {"frequency_hz", r.frequency_hz[i]},
                       {"error_start_percent", r.error_start_percent[i]},
                       {"error_percent", r.error_percent[i]},
                       {"matched", ok},
                       {"shape_mac_start", number_or_null(r.shape_mac_start[i])},
                       {"shape_mac", number_or_null(r.shape_mac[i])},
                       {"tracking_mac", r.tracking_mac[i]}});
  }
  std::vector<Index> unmatched(run.unmatched.begin(), run.unmatched.end());
  return {{"type", "update"},
          {"status", r.status},
          {"hessian", r.hessian},
          {"iterations", r.iterations},
          {"model_evaluations", r.n_evaluations},
          {"rejected_trial_points", r.n_rejected_trials},
          {"objective_start", r.objective_start},
          {"objective", r.objective},
          {"tolerance_percent", run.tolerance_percent},
          {"matched", run.matched},
          {"unmatched_targets", unmatched},
          {"parameters", params},
          {"targets", targets},
          {"seconds", run.seconds}};
}

}  // namespace

void write_update_results(const RunResults& r, AtomicOutput& out, json& j, json& list,
                          std::vector<std::string>& names) {
  for (const UpdateRun& run : r.updates) {
    j[run.name] = update_json(run);
    const std::string yaml = run.name + "_updated.yaml";
    {
      std::ofstream f(out.path(yaml));
      f << run.snippet;
      f.close();
      if (!f) throw std::runtime_error("error writing " + yaml);
    }
    names.push_back(yaml);
    j[run.name]["files"] = {{"updated_yaml", yaml}};
    list.push_back({{"name", run.name}, {"type", "update"}});
  }
}

}  // namespace tmdfe::study::detail
