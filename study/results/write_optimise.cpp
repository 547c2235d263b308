/// \file results.json entries of optimise analyses (with their reduction, placement and
/// rigid-frame variants) and of the bar absorbers (docs/results.md).
#include "study/results/write_optimise.h"

#include <cmath>
#include <fstream>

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

/// "reduction", "placement" and "rigid_comparison" of an optimise analysis, when the run has
/// them.
void add_optimise_variants_json(const OptimiseRun& run, json& out) {
  if (run.reduction) out["reduction"] = reduction_json(*run.reduction);
  if (run.placement) out["placement"] = placement_json(*run.placement);
  if (run.rigid) out["rigid_comparison"] = rigid_json(run, *run.rigid);
}

json design_result_json(const OptimiseMethodRun& r, const OptimiseRun& run) {
  const optimise::DesignResult& d = r.result;
  json history = json::array();
  for (const auto& h : d.history) {
    history.push_back({{"iteration", h.iteration},
                       {"objective", h.objective},
                       {"constraint_violation", h.constraint_violation}});
  }
  json design = json::object(), constraints = json::object();
  for (std::size_t i = 0; i < run.variables.size(); ++i) {
    design[run.variables[i]] = d.design(static_cast<Index>(i));
  }
  for (std::size_t i = 0; i < run.constraint_names.size() && i < std::size_t(d.constraints.size());
       ++i) {
    constraints[run.constraint_names[i]] = d.constraints(static_cast<Index>(i));
  }
  return {{"method", r.method},
          {"status", optimise::to_string(d.status)},
          {"message", d.message},
          {"iterations", d.iterations},
          {"objective", d.objective},
          {"objective_evaluations", d.n_objective_evaluations},
          {"gradient_evaluations", d.n_gradient_evaluations},
          {"seconds", d.wall_seconds},
          {"design", design},
          {"constraints", constraints},
          {"active_constraints", d.active_constraints},
          {"active_bounds", d.active_bounds},
          {"history", history}};
}

json optimise_json(const OptimiseRun& run) {
  json methods = json::array();
  for (const auto& r : run.runs) methods.push_back(design_result_json(r, run));
  json start = json::object();
  for (std::size_t i = 0; i < run.variables.size(); ++i) {
    start[run.variables[i]] = run.start(static_cast<Index>(i));
  }
  json channels = json::array();
  for (const auto& ch : run.channels) {
    channels.push_back({{"point", ch.point},
                        {"direction", direction_name(ch.direction)},
                        {"before", ch.before},
                        {"start", ch.start},
                        {"after", ch.after},
                        {"before_rms", ch.before_rms},
                        {"after_rms", ch.after_rms},
                        {"reduction_percent", ch.reduction_percent}});
  }
  json table = json::array();
  for (const auto& t : run.table) {
    table.push_back({{"absorber", t.absorber},
                     {"direction", t.direction},
                     {"mass", t.mass},
                     {"k", t.k},
                     {"c", t.c},
                     {"frequency_hz", t.f_hz},
                     {"damping_ratio", t.zeta},
                     {"b", t.b},
                     {"d", t.d},
                     {"length_formula", t.length_formula},
                     {"length_fe", t.length_fe},
                     {"tuning_error_percent", t.tuning_error_percent},
                     {"relative_amplitude", t.relative_amplitude},
                     {"root_stress", t.root_stress}});
  }
  json out = {{"type", "optimise"},
              {"objective", run.objective},
              {"frequencies_hz", run.frequencies_hz},
              {"variables", run.variables},
              {"units", run.units},
              {"start", start},
              {"constraint_names", run.constraint_names},
              {"objective_before", run.objective_before},
              {"objective_start", run.objective_start},
              {"objective_after", run.objective_after},
              {"methods", methods},
              {"outputs", channels},
              {"design_table", table},
              {"added_mass", run.added_mass},
              {"seconds", run.seconds}};
  add_optimise_variants_json(run, out);
  json starts = json::array();
  for (const OptimiseStart& st : run.starts) {
    starts.push_back({{"label", st.label},
                      {"status", st.status},
                      {"start_objective", st.start_objective},
                      {"objective", st.objective},
                      {"iterations", st.iterations},
                      {"evaluations", st.evaluations},
                      {"chosen", st.chosen}});
  }
  out["starts"] = starts;
  out["warnings"] = run.warnings;
  out["scenarios"] = run.scenario_names;
  out["grid_points_added"] = run.refinements;
  if (run.nominal_speed_hz) out["nominal_speed_hz"] = *run.nominal_speed_hz;
  if (run.robustness) {
    const RobustnessCheck& rc = *run.robustness;
    out["robustness"] = {{"points", rc.frequencies_hz.size()},
                         {"band_hz", {rc.frequencies_hz.front(), rc.frequencies_hz.back()}},
                         {"worst_before", rc.worst_before},
                         {"worst_after", rc.worst_after},
                         {"worst_ratio", rc.worst_ratio},
                         {"worst_ratio_hz", rc.worst_ratio_hz},
                         {"worst_ratio_output", rc.worst_ratio_output},
                         {"worst_ratio_scenario", rc.worst_ratio_scenario},
                         {"never_amplifies", rc.never_amplifies},
                         {"worst_output_ratio", rc.worst_output_ratio},
                         {"worst_output_ratio_hz", rc.worst_output_ratio_hz},
                         {"worst_output", rc.worst_output},
                         {"worst_output_scenario", rc.worst_output_scenario}};
  }
  return out;
}

json bars_json(const std::vector<BarReport>& bars) {
  json out = json::object();
  for (const BarReport& b : bars) {
    json j = {{"length", b.spec.length},
              {"bar_mass", b.estimates.bar_mass},
              {"tip_mass", b.estimates.tip_mass},
              {"k_y", b.estimates.k_y},
              {"k_z", b.estimates.k_z},
              {"formula_hz_y", b.estimates.formula_hz_y},
              {"formula_hz_z", b.estimates.formula_hz_z},
              {"rayleigh_hz_y", b.estimates.rayleigh_hz_y},
              {"rayleigh_hz_z", b.estimates.rayleigh_hz_z},
              {"fe_hz_y", b.fe.bending_y},
              {"fe_hz_z", b.fe.bending_z},
              {"fe_torsion_hz", b.fe.torsion},
              {"fe_axial_hz", b.fe.axial}};
    if (b.tuning) {
      j["tuning"] = {{"target_hz", b.tuning->target_hz},
                     {"plane", b.tuning->plane == 1 ? "y" : "z"},
                     {"length_formula", b.tuning->length_formula},
                     {"length_fe", b.tuning->length_fe},
                     {"tuning_error_percent", b.tuning->tuning_error_percent},
                     {"length_error_percent", b.tuning->length_error_percent}};
    }
    if (b.operating_amplitude > 0) {
      j["operating_amplitude"] = b.operating_amplitude;
      j["root_stress_y"] = b.root_stress_y;
      j["root_stress_z"] = b.root_stress_z;
    }
    out[b.name] = j;
  }
  return out;
}

}  // namespace

namespace detail {

void write_optimise_results(const RunResults& r, json& j, json& list) {
  for (const OptimiseRun& run : r.optimise) {
    j[run.name] = optimise_json(run);
    list.push_back({{"name", run.name}, {"type", "optimise"}});
  }
  if (!r.bars.empty()) j["bar_absorbers"] = bars_json(r.bars);
}

std::vector<std::string> write_optimise_files(
    const RunResults& r, const std::function<std::filesystem::path(const std::string&)>& path,
    json& j) {
  std::vector<std::string> names;
  for (const OptimiseRun& run : r.optimise) {
    if (!run.robustness) continue;
    const RobustnessCheck& rc = *run.robustness;
    const std::string csv = run.name + "_robustness.csv";
    std::ofstream f(path(csv));
    f << "# before/after |y| (m) over the design band, per scenario and output; ratio = after/before\n";
    f << "frequency_hz";
    for (const std::string& sc : rc.scenarios)
      for (const std::string& o : rc.outputs)
        f << "," << sc << ":" << o << ":before," << sc << ":" << o << ":after," << sc << ":" << o << ":ratio";
    f << "\n";
    f.precision(10);
    for (std::size_t jj = 0; jj < rc.frequencies_hz.size(); ++jj) {
      f << rc.frequencies_hz[jj];
      for (std::size_t s = 0; s < rc.scenarios.size(); ++s) {
        for (std::size_t k = 0; k < rc.outputs.size(); ++k) {
          const double b = rc.before[s](static_cast<Index>(k), static_cast<Index>(jj));
          const double a = rc.after[s](static_cast<Index>(k), static_cast<Index>(jj));
          f << "," << b << "," << a << "," << a / b;
        }
      }
      f << "\n";
    }
    if (!f) throw std::runtime_error("error writing " + path(csv).string());
    j[run.name]["files"]["robustness_csv"] = csv;
    names.push_back(csv);
  }
  return names;
}

}  // namespace detail

}  // namespace tmdfe::study
