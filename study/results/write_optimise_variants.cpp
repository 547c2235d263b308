/// \file results.json sections of the optimise variants (see write_optimise_variants.h).
#include "study/results/write_optimise_variants.h"

#include <cmath>

namespace tmdfe::study {

using nlohmann::json;

namespace {

json reduction_json(const ReductionReport& r) {
  return {{"method", r.method},
          {"cutoff_hz", r.cutoff_hz},
          {"requested_modes", r.requested_modes},
          {"full_dofs", r.n_full_dofs},
          {"boundary_dofs", r.n_boundary},
          {"modes", r.n_modes},
          {"highest_interface_mode_hz", r.highest_interface_mode_hz},
          {"reduction_seconds", r.reduction_seconds},
          {"seconds_per_evaluation_reduced", r.seconds_per_evaluation_reduced},
          {"seconds_per_evaluation_full", r.seconds_per_evaluation_full},
          {"speedup", r.speedup},
          {"frf_error_percent", r.frf_error_percent},
          {"frf_error_frequency_hz", r.frf_error_frequency_hz},
          {"frf_error_output", r.frf_error_output},
          {"frf_within_tolerance", r.frf_within_tolerance},
          {"check_band_hz", {r.check_band_hz[0], r.check_band_hz[1]}},
          {"check_points", r.check_points},
          {"objective_reduced", r.objective_reduced},
          {"objective_full", r.objective_full}};
}

json placement_json(const PlacementReport& p) {
  json chosen = json::object();
  for (const auto& [bar, point] : p.chosen) chosen[bar] = point;
  json ranking = json::array();
  for (const PlacementCandidate& c : p.ranking) {
    ranking.push_back({{"absorber", c.absorber},
                       {"point", c.point},
                       {"amplitude", c.amplitude},
                       {"rms", c.rms},
                       {"chosen", c.chosen}});
  }
  json combos = json::array();
  for (const PlacementCombination& c : p.combinations) {
    json o = {{"points", c.points}, {"chosen", c.chosen}};
    o["objective"] = std::isfinite(c.objective) ? json(c.objective) : json(nullptr);
    if (!c.message.empty()) o["message"] = c.message;
    combos.push_back(o);
  }
  return {{"rule", p.rule}, {"chosen", chosen}, {"ranking", ranking}, {"combinations", combos}};
}

json rigid_json(const OptimiseRun& run, const RigidComparison& r) {
  json design = json::array();
  for (std::size_t i = 0; i < run.variables.size(); ++i) {
    const Index k = static_cast<Index>(i);
    design.push_back({{"variable", run.variables[i]},
                      {"unit", run.units[i]},
                      {"rigid_frame", r.rigid_design(k)},
                      {"flexible_frame", r.flexible_design(k)}});
  }
  json rows = json::array();
  for (const RigidComparisonRow& row : r.rows) {
    rows.push_back({{"output", row.output},
                    {"rigid_design_on_rigid_percent", row.rigid_on_rigid},
                    {"rigid_design_on_flexible_percent", row.rigid_on_flexible},
                    {"flexible_design_on_flexible_percent", row.flexible_on_flexible}});
  }
  return {{"design", design},
          {"flexible_started_from_rigid", r.flexible_started_from_rigid},
          {"rigid_started_from_flexible", r.rigid_started_from_flexible},
          {"reductions", rows},
          {"objective_rigid_design_on_rigid", r.objective_rigid_on_rigid},
          {"objective_rigid_design_on_flexible", r.objective_rigid_on_flexible},
          {"objective_flexible_design_on_flexible", r.objective_flexible_on_flexible},
          {"rigid_design_on_flexible_violation", r.rigid_on_flexible_violation},
          {"rigid_design_on_flexible_violated", r.rigid_on_flexible_violated}};
}

}  // namespace

void add_optimise_variants_json(const OptimiseRun& run, json& out) {
  if (run.reduction) out["reduction"] = reduction_json(*run.reduction);
  if (run.placement) out["placement"] = placement_json(*run.placement);
  if (run.rigid) out["rigid_comparison"] = rigid_json(run, *run.rigid);
}

}  // namespace tmdfe::study
