#include "study/analyses/run_update.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <sstream>

#include "common/format.h"
#include "study/build/parameters.h"

namespace tmdfe::study {

namespace {

std::string num(double v, const char* format = "%.9g") { return format_number(v, format); }

const char* target_word(ParameterDef::Target t) {
  switch (t) {
    case ParameterDef::Target::region: return "region";
    case ParameterDef::Target::section: return "section";
    case ParameterDef::Target::mounts: return "mounts";
    case ParameterDef::Target::body: return "body";
    case ParameterDef::Target::absorber: return "absorber";
  }
  return "?";
}

/// Where the value of a parameter lives in the case file (best effort for regions, whose
/// properties come from shell sections and materials).
std::string case_key(const Case& c, const ParameterDef& d) {
  switch (d.target) {
    case ParameterDef::Target::section: return "sections." + d.name + "." + d.property;
    case ParameterDef::Target::body:
      return d.property == "mass" ? "bodies." + d.name + ".mass"
                                  : "bodies." + d.name + ".inertia (" + d.property + ")";
    case ParameterDef::Target::mounts:
      return (d.name == "all" ? std::string("every mounts[i].k") : "mounts[" + d.name + "].k") +
             " (" + d.property + ")";
    case ParameterDef::Target::absorber: {
      static const std::map<std::string, std::string> keys = {{"width", "section.b"},
                                                              {"depth", "section.d"},
                                                              {"diameter", "section.diameter"},
                                                              {"length", "length"},
                                                              {"tip_mass", "tip.mass"}};
      const auto it = keys.find(d.property);
      return "absorbers." + d.name + "." + (it != keys.end() ? it->second : d.property);
    }
    case ParameterDef::Target::region: break;
  }
  // A platform's deck: its shell section's thickness / material.
  const std::string platform = d.name.substr(0, d.name.find('.'));
  for (const auto& [name, p] : c.platforms) {
    if (name != platform || (d.name != name && d.name != name + ".deck")) continue;
    const auto sec = c.shell_sections.find(p.shell);
    if (d.property == "thickness") return "shell_sections." + p.shell + ".thickness";
    if (sec != c.shell_sections.end() && d.name == name + ".deck") {
      return "materials." + sec->second.material + "." + d.property;
    }
  }
  return d.property + " of " + d.name + " (region)";
}

std::string target_label(const UpdateAnalysisDef::Target& t) {
  if (t.direction >= 0) return std::string(1, "xyz"[t.direction]) + " #" + std::to_string(t.order);
  return "shape (" + std::to_string(t.shape_values.size()) + " values)";
}

/// The pool mode that is the `order`-th (1-based) whose largest translational effective-mass
/// fraction is along `direction`; mode_data holds those fractions (pool × 3).
inverse::PairingRule direction_rule(int direction, int order) {
  return [direction, order](const inverse::UpdatingModes& m) {
    int seen = 0;
    for (Index i = 0; i < m.mode_data.rows(); ++i) {
      Index d = 0;
      m.mode_data.row(i).maxCoeff(&d);
      if (d == direction && ++seen == order) return i;
    }
    return Index(-1);
  };
}

/// Refuses two parameters writing the same property of the same elements (E of "platform"
/// and of "platform.cross_tip"): they cannot be fitted together, the later setter would win.
void check_disjoint(const UpdateAnalysisDef& def, const std::vector<CaseParameter>& params) {
  const auto overlap = [](const std::vector<Index>& x, const std::vector<Index>& y) {
    for (Index i : x) {
      if (std::find(y.begin(), y.end(), i) != y.end()) return true;
    }
    return false;
  };
  for (std::size_t j = 1; j < params.size(); ++j) {
    for (std::size_t i = 0; i < j; ++i) {
      const ParameterDef& di = def.parameters[i];
      const ParameterDef& dj = def.parameters[j];
      if (di.property != dj.property) continue;
      const fem::ModelParameter& pi = params[i];
      const fem::ModelParameter& pj = params[j];
      if (overlap(pi.beams, pj.beams) || overlap(pi.shells, pj.shells) ||
          overlap(pi.masses, pj.masses) || overlap(pi.springs, pj.springs)) {
        throw InputError(dj.where, dj.key_path,
                         pj.name + " sets " + dj.property + " of elements that " + pi.name +
                             " (parameters[" + std::to_string(i) +
                             "]) also sets; expected parameters on disjoint elements");
      }
    }
  }
}

/// The fitted parameters, starting at the model's values (which must lie in their bounds),
/// with the run's record of names, units, definitions, case keys and bounds.
std::vector<inverse::UpdatingParameter> fit_parameters(
    const Case& c, const UpdateAnalysisDef& def, const std::vector<CaseParameter>& params,
    UpdateRun& run) {
  const Vector start = parameter_values(params);
  std::vector<inverse::UpdatingParameter> fit_params;
  const Index np = static_cast<Index>(params.size());
  run.lower.resize(np);
  run.upper.resize(np);
  for (Index k = 0; k < np; ++k) {
    const ParameterDef& d = def.parameters[k];
    const double lo = *d.lower, hi = *d.upper;
    if (!(start[k] >= lo && start[k] <= hi)) {
      throw InputError(d.where, d.key_path,
                       params[k].name + " is " + num(start[k], "%.6g") + " " + params[k].unit +
                           " in the model, outside [lower, upper] = [" + num(lo, "%.6g") + ", " +
                           num(hi, "%.6g") + "]; expected bounds around the model's value");
    }
    fit_params.push_back({params[k].name, start[k], lo, hi});
    run.parameters.push_back(params[k].name);
    run.units.push_back(params[k].unit);
    run.definitions.push_back(std::string(target_word(d.target)) + ": " + d.name +
                              ", property: " + d.property);
    run.case_keys.push_back(case_key(c, d));
    run.lower[k] = lo;
    run.upper[k] = hi;
  }
  return fit_params;
}

/// The targets, with the run's record of labels, frequencies and weights. Measured points:
/// one row of UpdatingModes::shapes per distinct (node, direction) over all shapes, at the
/// DOFs appended to sensor_dofs.
std::vector<inverse::UpdatingTarget> fit_targets(const AnalysisDef& a, const BuiltModel& m,
                                                 std::vector<Index>& sensor_dofs, UpdateRun& run) {
  const UpdateAnalysisDef& def = a.as<UpdateAnalysisDef>();
  std::map<Index, Index> row_of;
  std::vector<inverse::UpdatingTarget> targets;
  const Index nt = static_cast<Index>(def.targets.size());
  run.measured_hz.resize(nt);
  run.weights.resize(nt);
  for (Index j = 0; j < nt; ++j) {
    const UpdateAnalysisDef::Target& t = def.targets[j];
    inverse::UpdatingTarget u;
    u.name = a.name + ".targets[" + std::to_string(j) + "] (" + num(t.frequency_hz, "%.6g") +
             " Hz, " + target_label(t) + ")";
    u.frequency_hz = t.frequency_hz;
    u.weight = t.weight;
    if (t.direction >= 0) {
      u.rule = direction_rule(t.direction, t.order);
    } else {
      u.shape.resize(static_cast<Index>(t.shape_values.size()));
      for (std::size_t i = 0; i < t.shape_points.size(); ++i) {
        const Index dof = resolve_node(m, t.shape_points[i].first) * fem::kDofsPerNode +
                          t.shape_points[i].second;
        const auto [it, fresh] = row_of.emplace(dof, static_cast<Index>(sensor_dofs.size()));
        if (fresh) sensor_dofs.push_back(dof);
        u.shape_rows.push_back(it->second);
        u.shape[static_cast<Index>(i)] = t.shape_values[i];
      }
    }
    targets.push_back(std::move(u));
    run.targets.push_back(target_label(t));
    run.measured_hz[j] = t.frequency_hz;
    run.weights[j] = t.weight;
  }
  return targets;
}

/// The model at p: the system rebuilt with the parameters set, its lowest `modes` modes and
/// their sensitivities, effective-mass fractions for the direction rules, and the mode shapes
/// at the sensor DOFs. Counts its calls in `calls`.
inverse::UpdatingModel updating_model(const Case& c, const BuiltModel& m, const System& s,
                                      const std::vector<CaseParameter>& params, int modes,
                                      const std::vector<Index>& sensor_dofs, int& calls) {
  return [&c, &m, &s, &params, modes, &sensor_dofs, &calls](const Vector& p) {
    const ParameterSystem ps = system_at(c, m, s, params, p);
    const ParameterModes pm = modes_and_sensitivities(ps.model, ps.system, params, p, modes);
    inverse::UpdatingModes u;
    u.frequencies_hz = pm.freq_hz;
    u.dfreq_hz = pm.dfreq_hz;
    u.tracking = pm.modes;
    const Index n_pool = pm.freq_hz.size();
    u.mode_data.resize(n_pool, 3);
    for (int d = 0; d < 3; ++d) {
      const double total = ps.system.mass.free_mass(d);
      u.mode_data.col(d) = pm.effective_mass.col(d) / (total > 0 ? total : 1.0);
    }
    if (!sensor_dofs.empty()) {
      const Matrix full = ps.system.constraints.expand(pm.modes);
      u.shapes.resize(static_cast<Index>(sensor_dofs.size()), n_pool);
      for (std::size_t r = 0; r < sensor_dofs.size(); ++r) {
        u.shapes.row(static_cast<Index>(r)) = full.row(sensor_dofs[r]);
      }
    }
    ++calls;
    return u;
  };
}

}  // namespace

UpdateRun run_update(const Case& c, const AnalysisDef& a, const BuiltModel& m, const System& s,
                     const Log& log) {
  const auto t0 = std::chrono::steady_clock::now();
  const UpdateAnalysisDef& def = a.as<UpdateAnalysisDef>();
  UpdateRun run;
  run.name = a.name;
  run.tolerance_percent = def.tolerance_percent;

  const std::vector<CaseParameter> params = resolve_parameters(c, m, def.parameters);
  check_disjoint(def, params);
  const std::vector<inverse::UpdatingParameter> fit_params = fit_parameters(c, def, params, run);
  std::vector<Index> sensor_dofs;
  const std::vector<inverse::UpdatingTarget> targets = fit_targets(a, m, sensor_dofs, run);
  int calls = 0;
  const inverse::UpdatingModel model =
      updating_model(c, m, s, params, def.modes, sensor_dofs, calls);

  inverse::UpdatingOptions opt;
  opt.max_iterations = def.max_iterations;
  opt.min_mac = def.min_mac;
  if (log) {
    log(a.name + ": fitting " + std::to_string(fit_params.size()) + " parameters to " +
        std::to_string(targets.size()) + " frequencies (" + std::to_string(def.modes) +
        " modes per evaluation)");
  }
  try {
    run.result = inverse::update_parameters(model, fit_params, targets, opt);
  } catch (const NumericalError& e) {
    throw NumericalError(a.name + ": " + e.what());
  }
  for (Index j = 0; j < static_cast<Index>(targets.size()); ++j) {
    if (!(std::abs(run.result.error_percent[j]) < def.tolerance_percent)) run.unmatched.push_back(j);
  }
  run.matched = run.unmatched.empty();
  run.snippet = update_snippet(run, c.file);
  run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (log) {
    std::ostringstream msg;
    msg << a.name << ": " << run.result.status << ", " << run.result.iterations << " iterations, "
        << calls << " model evaluations in " << run.seconds << " s; "
        << (run.matched ? "matched" : "not matched");
    log(msg.str());
  }
  return run;
}

std::string update_snippet(const UpdateRun& run, const std::string& case_file) {
  const inverse::UpdatingResult& r = run.result;
  std::ostringstream o;
  o << "# Updated parameters from analysis '" << run.name << "' of " << case_file << "\n";
  o << "# " << r.status << " after " << r.iterations << " iterations; ";
  if (run.matched) {
    o << "matched: every |frequency error| < " << run.tolerance_percent << " %\n";
  } else {
    o << "NOT matched within " << run.tolerance_percent << " %: targets";
    for (Index j : run.unmatched) o << " " << j << " (" << num(r.error_percent[j], "%+.3g") << " %)";
    o << "\n";
  }
  o << "# Paste each value at the case key named in its comment (SI units).\n";
  o << "updated:\n";
  for (std::size_t k = 0; k < run.parameters.size(); ++k) {
    const Index i = static_cast<Index>(k);
    o << "  - {" << run.definitions[k] << ", value: " << num(r.solution[i])
      << ", start: " << num(r.start[i]) << "}  # " << run.case_keys[k] << " ("
      << run.units[k] << ")\n";
  }
  return o.str();
}

}  // namespace tmdfe::study
