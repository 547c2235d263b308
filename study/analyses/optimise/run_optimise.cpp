#include "study/analyses/optimise/run_optimise.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <numbers>
#include <sstream>

#include "absorber/bar_absorber_design.h"
#include "absorber/objective.h"
#include "common/format.h"
#include "common/progress.h"
#include "study/analyses/optimise/optimise_placement.h"
#include "study/analyses/optimise/optimise_reduction.h"
#include "study/analyses/run_harmonic.h"

namespace tmdfe::study {

namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

using detail::amplitudes;
using detail::built;
using detail::t_row;

/// A bar of b × d with a steel-cylinder tip of the given mass (diameter = length), clamped
/// on the ground: the study's sizing bar.
absorber::BarAbsorberSpec sizing_bar(const fem::Material& material,
                                     const OptimiseAnalysisDef::BarSizing& z) {
  absorber::BarAbsorberSpec s;
  s.name = "sizing";
  s.b = z.b;
  s.d = z.d;
  s.material = material;
  s.tip.shape = absorber::TipShape::cylinder;
  s.tip.density = 7850;
  s.tip.diameter = std::cbrt(4.0 * z.tip_mass / (std::numbers::pi * s.tip.density));
  s.tip.length = s.tip.diameter;
  return s;
}

}  // namespace

std::vector<BarReport> bar_reports(const BuiltModel& m) {
  std::vector<BarReport> out;
  for (const BuiltAbsorber& b : m.absorbers) {
    if (b.def->kind != AbsorberDef::Kind::bar) continue;
    BarReport r;
    r.name = b.name;
    r.spec = b.spec;
    r.estimates = absorber::bar_estimates(b.spec);
    r.fe = absorber::clamped_bar_frequencies(b.spec);
    r.tuning = b.tuning;
    r.operating_amplitude = b.def->operating_amplitude;
    if (r.operating_amplitude > 0) {
      r.root_stress_y = absorber::static_root_stress(b.spec, 1, r.operating_amplitude);
      r.root_stress_z = absorber::static_root_stress(b.spec, 2, r.operating_amplitude);
    }
    out.push_back(r);
  }
  return out;
}

namespace {

/// The optimiser runs on the design setups (the nominal flexible one and its scenarios, or
/// the rigid frame's), on their full models or (flexible frame with `reduction:`) on their
/// reductions, from several starts.
struct Designed {
  std::vector<std::shared_ptr<detail::ReducedSetup>> reduced;  ///< per setup, when reduced
  std::unique_ptr<absorber::DesignProblem> problem;            ///< on the models designed on
  std::vector<OptimiseMethodRun> runs;
  std::vector<OptimiseStart> starts;  ///< every start's outcome (Ipopt)
  std::vector<std::string> warnings;
  const Vector& design() const { return runs.front().result.design; }
  double objective() const { return runs.front().result.objective; }
};

/// The problem over the setups, on their reductions when `reduced` holds them.
std::unique_ptr<absorber::DesignProblem> problem_on(
    const std::vector<const detail::DesignSetup*>& setups,
    const std::vector<std::shared_ptr<detail::ReducedSetup>>& reduced, const Vector& x0) {
  std::vector<absorber::DesignScenario> sc = detail::scenarios_of(setups);
  for (std::size_t i = 0; i < reduced.size(); ++i) {
    sc[i].model = reduced[i]->model.get();
    sc[i].objective = reduced[i]->objective;
    sc[i].constraints = reduced[i]->constraints;
  }
  return std::make_unique<absorber::DesignProblem>(std::move(sc), x0);
}

/// The starts of a design: the case's values, the classical tuning and space-filling points.
std::vector<optimise::StartPoint> design_starts(const detail::OptimiseInputs& in,
                                                const detail::DesignSetup& st,
                                                const absorber::DesignProblem& problem) {
  const OptimiseAnalysisDef::Starts& s = in.def->starts;
  std::vector<optimise::StartPoint> out;
  if (s.case_values) out.push_back({"case", st.start});
  if (s.tuned) out.push_back({"tuned", detail::tuned_start(in, st)});
  const Index np = problem.n_parameters();
  const std::vector<Vector> pts = optimise::space_filling_points(
      problem.x_lower().head(np), problem.x_upper().head(np), s.space_filling, s.seed);
  for (std::size_t i = 0; i < pts.size(); ++i)
    out.push_back({"space-filling " + std::to_string(i + 1), pts[i]});
  return out;
}

/// `start`: a design found elsewhere (one warm start instead of the analysis' starts);
/// `reuse`: the reductions of an earlier design on the same setups.
Designed design_on(const detail::OptimiseInputs& in,
                   const std::vector<const detail::DesignSetup*>& setups, const std::string& name,
                   const Log& log, const Vector* start = nullptr,
                   const std::vector<std::shared_ptr<detail::ReducedSetup>>* reuse = nullptr) {
  Designed out;
  const detail::DesignSetup& st = *setups.front();
  const Vector& x0 = start ? *start : st.start;
  if (in.def->reduction && !st.rigid) {
    if (reuse) {
      out.reduced = *reuse;
    } else {
      for (const detail::DesignSetup* s : setups) {
        out.reduced.push_back(std::make_shared<detail::ReducedSetup>(detail::reduce_setup(in, *s)));
        if (!log) continue;
        const absorber::ReducedDesign& r = *out.reduced.back()->model;
        std::ostringstream msg;
        msg << name << (s->scenario.empty() ? "" : " [" + s->scenario + "]") << ": Craig-Bampton "
            << s->model->n_dofs() << " -> " << r.n_dofs() << " DOF (" << r.n_boundary()
            << " boundary + " << r.n_modes() << " modes) in " << r.seconds() << " s";
        log(msg.str());
      }
    }
  }
  out.problem = problem_on(setups, out.reduced, x0);
  std::vector<optimise::StartPoint> starts;
  if (start) {
    starts.push_back({"warm", *start});
  } else if (in.def->method != OptimiseAnalysisDef::Method::nelder_mead) {
    starts = design_starts(in, st, *out.problem);
  }
  out.runs = detail::run_methods(*out.problem, *in.def, name, log, starts, out.starts,
                                 start != nullptr);
  for (const OptimiseMethodRun& r : out.runs)
    for (const std::string& w : r.result.warnings) out.warnings.push_back(name + ": " + w);
  return out;
}

/// The designed bars' specs where the placement rule mounts them (run.placement), or as
/// built when the analysis places none.
std::vector<absorber::BarAbsorberSpec> place_bars(const detail::OptimiseInputs& in,
                                                  const std::string& name, const Log& log,
                                                  OptimiseRun& run) {
  const OptimiseAnalysisDef& d = *in.def;
  if (d.placement.empty()) return in.specs;
  using Rule = OptimiseAnalysisDef::PlacementRule;
  if (d.placement_rule == Rule::rank) {
    run.placement = detail::rank_placement(in);
  } else if (d.placement_rule == Rule::objective) {
    // the objective at the classical tuning, on the nominal full model (no reduction, no
    // optimisation: one forward evaluation per candidate)
    run.placement = detail::objective_placement(
        in,
        [&](const std::vector<absorber::BarAbsorberSpec>& specs) {
          const detail::DesignSetup st = detail::make_setup(in, in.flexible, specs);
          // at most 5 grid points (both ends, the middle and the quarters): a ranking, cheap
          // on the full model
          const auto& all = st.objective.response.points;
          std::vector<absorber::ResponsePoint> pts;
          const std::size_t n = all.size();
          for (std::size_t q = 0; q < 5 && n > 0; ++q) {
            const std::size_t j = n <= 5 ? q : (q * (n - 1)) / 4;
            if (j < n && (pts.empty() || pts.back().omega != all[j].omega)) pts.push_back(all[j]);
          }
          const Matrix y = amplitudes(*st.model, detail::tuned_start(in, st), pts,
                                      st.objective.response.outputs);
          return detail::objective_value(d.objective, y, st.objective.response.outputs);
        },
        log, name);
  } else {
    run.placement = detail::enumerate_placement(
        in,
        [&](const std::vector<absorber::BarAbsorberSpec>& specs) {
          const std::vector<detail::DesignSetup> setups = detail::make_flexible_setups(in, specs);
          std::vector<const detail::DesignSetup*> ptrs;
          for (const detail::DesignSetup& s : setups) ptrs.push_back(&s);
          return design_on(in, ptrs, name, {}).objective();
        },
        log, name);
  }
  if (log) {
    std::string where;
    for (const auto& [bar, point] : run.placement->chosen)
      where += (where.empty() ? "" : ", ") + bar + " at " + point;
    log(name + ": placement (" + run.placement->rule + "): " + where);
  }
  return detail::placed_specs(in, run.placement->chosen);
}

/// The flexible-frame design and, for compare_rigid, the rigid-frame one. With both, each is
/// the better of its own starts and the other frame's design (warm).
struct Designs {
  Designed flexible;
  std::optional<Designed> rigid;
  bool flexible_from_rigid = false, rigid_from_flexible = false;
};

Designs design_frames(const detail::OptimiseInputs& in,
                      const std::vector<const detail::DesignSetup*>& flex,
                      const detail::DesignSetup* rig, const std::string& name, const Log& log,
                      const Vector* start = nullptr) {
  Designs out{design_on(in, flex, name, log, start), std::nullopt};
  if (!rig) return out;
  Designed& rd = out.rigid.emplace(design_on(in, {rig}, name + " (rigid frame)", log));
  try {
    Designed second = design_on(in, flex, name + " (from the rigid design)", log, &rd.design(),
                                &out.flexible.reduced);
    if (second.objective() < out.flexible.objective()) {
      second.starts = out.flexible.starts;
      out.flexible = std::move(second);
      out.flexible_from_rigid = true;
    }
  } catch (const NumericalError&) {
    // the first start's design stands
  }
  try {
    Designed second = design_on(in, {rig}, name + " (rigid frame, from the flexible design)", log,
                                &out.flexible.design());
    if (second.objective() < rd.objective()) {
      rd = std::move(second);
      out.rigid_from_flexible = true;
    }
  } catch (const NumericalError&) {
    // the rigid frame's first design stands
  }
  return out;
}

/// Lumped masses are not design variables: the budget is a check of the given masses.
void check_lumped_mass_budget(const detail::OptimiseInputs& in, const std::string& name) {
  const OptimiseAnalysisDef& d = *in.def;
  if (in.bars || !d.mass_budget) return;
  double mass = 0;
  for (const std::string& absorber : in.designed) {
    const BuiltAbsorber& b = built(*in.flexible.with, absorber);
    const bool shared = b.def->form == AbsorberDef::Form::shared;
    mass += b.def->mass * (shared ? 1.0 : static_cast<double>(b.def->directions.size()));
  }
  if (mass > *d.mass_budget) {
    throw NumericalError(name + ": infeasible: added_mass <= budget (" + std::to_string(mass) +
                         " kg of absorbers > budget " + std::to_string(*d.mass_budget) +
                         " kg); the lumped masses are given, not designed");
  }
}

void log_reduction(const ReductionReport& r, const std::string& name, const Log& log) {
  if (!log) return;
  std::ostringstream msg;
  msg << name << ": reduced vs full FRF error " << r.frf_error_percent << " % (at "
      << r.frf_error_frequency_hz << " Hz, " << r.frf_error_output << "); "
      << r.seconds_per_evaluation_reduced << " s vs " << r.seconds_per_evaluation_full
      << " s per evaluation";
  log(msg.str());
  if (!r.frf_within_tolerance) {
    log("WARNING: " + name + ": the reduced model's FRF error " +
        std::to_string(r.frf_error_percent) +
        " % is not below 1 %; raise reduction.cutoff_hz (or modes) and rerun");
  }
}

/// The rigid-frame design next to the flexible one: channel reductions of each design on
/// each model, objectives, and the rigid design's constraint violation on the flexible model
/// (`problem`: the flexible one on the full model).
RigidComparison compare_rigid(const detail::OptimiseInputs& in, const detail::DesignSetup& flex,
                              const detail::DesignSetup& rig, const Designs& designs,
                              absorber::DesignProblem& problem, const Matrix& y_before,
                              const OptimiseRun& run) {
  const OptimiseAnalysisDef& d = *in.def;
  const Vector& pr = designs.rigid->design();
  RigidComparison cmp;
  cmp.rigid_design = pr;
  cmp.flexible_design = designs.flexible.design();
  cmp.flexible_started_from_rigid = designs.flexible_from_rigid;
  cmp.rigid_started_from_flexible = designs.rigid_from_flexible;
  const Matrix yb_rigid = detail::baseline_amplitudes(in, *in.rigid);
  const Matrix y_rr =
      amplitudes(*rig.model, pr, rig.objective.response.points, rig.objective.response.outputs);
  const Matrix y_rf =
      amplitudes(*flex.model, pr, flex.objective.response.points, flex.objective.response.outputs);
  const auto ch_rr = detail::channels_of(d, yb_rigid, Matrix(), y_rr);
  const auto ch_rf = detail::channels_of(d, y_before, Matrix(), y_rf);
  for (std::size_t k = 0; k < ch_rr.size(); ++k) {
    cmp.rows.push_back({ch_rr[k].point + "." + direction_name(ch_rr[k].direction),
                        ch_rr[k].reduction_percent, ch_rf[k].reduction_percent,
                        run.channels[k].reduction_percent});
  }
  cmp.objective_rigid_on_rigid = designs.rigid->problem->objective_at(pr);
  cmp.objective_rigid_on_flexible = problem.objective_at(pr);
  cmp.objective_flexible_on_flexible = run.objective_after;
  Vector x(problem.n_variables());
  x.head(pr.size()) = pr;
  x = problem.complete(pr);
  optimise::DesignResult check;
  cmp.rigid_on_flexible_violation = optimise::describe_constraints(problem, x, 1e-6, check);
  if (cmp.rigid_on_flexible_violation > 1e-6) {  // rounding-level excess is not a violation
    cmp.rigid_on_flexible_violated = check.active_constraints;
  }
  return cmp;
}

/// Design table rows of the lumped absorbers: one per direction, with the stroke and (when
/// size_bars is given) the study's bar sizing of each.
void lumped_table(const detail::OptimiseInputs& in, const detail::DesignSetup& flex,
                  const Vector& p, OptimiseRun& run) {
  const OptimiseAnalysisDef& d = *in.def;
  for (const std::string& name : in.designed) {
    const BuiltAbsorber& b = built(*in.flexible.with, name);
    const AbsorberDef& def = *b.def;
    for (std::size_t i = 0; i < def.directions.size(); ++i) {
      const int dir = def.directions[i];
      DesignTableRow row;
      row.absorber = name;
      row.direction = direction_name(dir);
      row.mass = def.mass;
      row.k = def.k[i];
      row.c = def.c[i];
      for (std::size_t v = 0; v < d.variables.size(); ++v) {
        const DesignVariableDef& var = d.variables[v];
        if (var.absorber != name || var.direction != dir) continue;
        (var.stiffness ? row.k : row.c) = p(static_cast<Index>(v));
      }
      row.f_hz = std::sqrt(row.k / row.mass) / kTwoPi;
      row.zeta = row.c / (2.0 * std::sqrt(row.k * row.mass));
      // stroke: absorber DOF minus the attachment point, largest over the frequencies
      const Vector ell = t_row(flex.T, fem::dof_index(b.nodes[i], dir)) -
                         t_row(flex.T, fem::dof_index(b.attachment, dir));
      const absorber::Output stroke{"stroke", ell, -1, 1.0};
      row.relative_amplitude =
          amplitudes(*flex.model, p, flex.objective.response.points, {stroke}).maxCoeff();
      if (d.size_bars) {
        absorber::BarAbsorberSpec bar = sizing_bar(in.sizing_material, *d.size_bars);
        const absorber::BarTuningReport t = absorber::tune_bar_length(bar, row.f_hz, 2);
        row.b = bar.b;
        row.d = bar.d;
        row.length_formula = t.length_formula;
        row.length_fe = t.length_fe;
        row.tuning_error_percent = t.tuning_error_percent;
        bar.length = t.length_fe;
        row.root_stress = absorber::static_root_stress(bar, 2, row.relative_amplitude);
      }
      run.added_mass += def.form == AbsorberDef::Form::per_direction || i == 0 ? def.mass : 0.0;
      run.table.push_back(row);
    }
  }
}

/// Design table rows of the bars: one per bar at the design, with its clamped FE frequency,
/// the formula length for it, and the largest root stress and tip deflection.
void bar_table(const detail::DesignSetup& flex, const Vector& p, OptimiseRun& run) {
  const absorber::BarAbsorberDesign& design = *flex.bar_design;
  const auto outs = design.outputs(p);
  std::vector<absorber::Output> fo;
  for (std::size_t j = 0; j < outs.size(); ++j)
    fo.push_back({outs[j].name, Vector(), static_cast<Index>(j), 1.0});
  const Matrix y = amplitudes(design, p, flex.objective.response.points, fo);
  for (Index j = 0; j < design.n_bars(); ++j) {
    const absorber::BarAbsorberSpec spec = design.spec_at(p, j);
    const absorber::BarFrequencies fe = absorber::clamped_bar_frequencies(spec);
    const absorber::BarEstimates est = absorber::bar_estimates(spec);
    DesignTableRow row;
    row.absorber = spec.name;
    row.direction = "bar";
    row.mass = est.tip_mass;
    row.k = est.k_y;
    row.f_hz = fe.bending_y;
    row.zeta = spec.loss_factor / 2.0;
    row.b = spec.section == absorber::BarSectionShape::round ? spec.diameter : spec.b;
    row.d = spec.section == absorber::BarSectionShape::round ? spec.diameter : spec.d;
    row.length_fe = spec.length;
    row.length_formula = std::cbrt(3.0 * spec.material.E * bar_section(spec).Iz /
                                   (est.tip_mass * std::pow(kTwoPi * fe.bending_y, 2)));
    absorber::BarAbsorberSpec by_formula = spec;
    by_formula.length = row.length_formula;
    const double f_formula = absorber::clamped_bar_frequencies(by_formula).bending_y;
    row.tuning_error_percent = (f_formula - fe.bending_y) / fe.bending_y * 100.0;
    row.root_stress = std::max(y.row(4 * j).maxCoeff(), y.row(4 * j + 1).maxCoeff());
    row.relative_amplitude = std::max(y.row(4 * j + 2).maxCoeff(), y.row(4 * j + 3).maxCoeff());
    run.table.push_back(row);
  }
  run.added_mass = design.added_mass(p);
}

const char* objective_name(OptimiseAnalysisDef::Objective o) {
  switch (o) {
    case OptimiseAnalysisDef::Objective::rms: return "rms";
    case OptimiseAnalysisDef::Objective::peak: return "peak";
    case OptimiseAnalysisDef::Objective::h2: return "h2";
  }
  return "?";
}

/// The fine grid of the robustness check: 241 points over the design grid's span (a single
/// tone: ±2 % around it).
std::vector<double> fine_grid(const detail::OptimiseInputs& in) {
  const auto [lo, hi] = std::minmax_element(in.def->frequencies_hz.begin(),
                                            in.def->frequencies_hz.end());
  double f1 = *lo, f2 = *hi;
  if (f2 - f1 < 1e-9 * f2) f1 *= 0.98, f2 *= 1.02;
  constexpr int kFine = 241;
  std::vector<double> f;
  for (int j = 0; j < kFine; ++j) f.push_back(f1 + (f2 - f1) * j / (kFine - 1));
  return f;
}

/// The design's response on the fine grid in every scenario, on the models designed on, and
/// the untreated response there (each variant's baseline on its full model).
RobustnessCheck check_robustness(const detail::OptimiseInputs& in,
                                 const std::vector<detail::DesignSetup>& setups,
                                 const Designed& fd, const std::vector<Matrix>& before) {
  RobustnessCheck rc;
  rc.frequencies_hz = fine_grid(in);
  for (const absorber::Output& o : setups.front().objective.response.outputs)
    rc.outputs.push_back(o.name);
  const Vector& p = fd.design();
  rc.worst_ratio = -1;
  for (std::size_t s = 0; s < setups.size(); ++s) {
    const detail::DesignSetup& st = setups[s];
    rc.scenarios.push_back(st.scenario.empty() ? "nominal" : st.scenario);
    auto pts = detail::setup_points(in, st, rc.frequencies_hz);
    const absorber::DesignModel* model = st.model.get();
    const std::vector<absorber::Output>* outs = &st.objective.response.outputs;
    if (!fd.reduced.empty()) {
      model = fd.reduced[s]->model.get();
      pts = detail::reduce_points(*fd.reduced[s]->model, pts);
      outs = &fd.reduced[s]->objective.response.outputs;
    }
    const Matrix after = amplitudes(*model, p, pts, *outs);
    rc.before.push_back(before[s]);
    rc.after.push_back(after);
    rc.worst_before = std::max(rc.worst_before, before[s].maxCoeff());
    rc.worst_after = std::max(rc.worst_after, after.maxCoeff());
    const bool per_output = in.def->no_amplification_per_output;
    for (Index j = 0; j < after.cols(); ++j) {
      const double hz = rc.frequencies_hz[static_cast<std::size_t>(j)];
      double ms_after = 0, ms_before = 0;
      for (Index k = 0; k < after.rows(); ++k) {
        const double w = (*outs)[static_cast<std::size_t>(k)].weight;
        ms_after += w * after(k, j) * after(k, j);
        ms_before += w * before[s](k, j) * before[s](k, j);
        const double r = after(k, j) / before[s](k, j);
        if (r > rc.worst_output_ratio) {
          rc.worst_output_ratio = r;
          rc.worst_output_ratio_hz = hz;
          rc.worst_output = rc.outputs[static_cast<std::size_t>(k)];
          rc.worst_output_scenario = rc.scenarios.back();
        }
      }
      const double r = std::sqrt(ms_after / ms_before);
      if (!per_output && r > rc.worst_ratio) {
        rc.worst_ratio = r;
        rc.worst_ratio_hz = hz;
        rc.worst_ratio_output = "combined";
        rc.worst_ratio_scenario = rc.scenarios.back();
      }
    }
  }
  if (in.def->no_amplification_per_output) {
    rc.worst_ratio = rc.worst_output_ratio;
    rc.worst_ratio_hz = rc.worst_output_ratio_hz;
    rc.worst_ratio_output = rc.worst_output;
    rc.worst_ratio_scenario = rc.worst_output_scenario;
  }
  // (to the constraints' tolerance: an active no-amplification constraint sits at 1 ± 1e-8)
  rc.never_amplifies = rc.worst_ratio <= 1.0 + 1e-6;
  return rc;
}

/// Grid points to add for a worst-case (peak) design: the fine grid's local maxima of the
/// largest |y|² (or, with no_amplification, of the largest after/before ratio above 1) that
/// exceed what the grid sees by 0.1 %; at most 6 per round, the largest first.
std::vector<double> points_between(const detail::OptimiseInputs& in, const RobustnessCheck& rc,
                                   double grid_worst) {
  const std::size_t n = rc.frequencies_hz.size();
  std::vector<double> top(n, 0.0), ratio(n, 0.0);
  for (std::size_t s = 0; s < rc.after.size(); ++s) {
    for (std::size_t j = 0; j < n; ++j) {
      const Index jj = static_cast<Index>(j);
      top[j] = std::max(top[j], rc.after[s].col(jj).cwiseAbs2().maxCoeff());
      ratio[j] = std::max(ratio[j], in.def->no_amplification_per_output
                                        ? rc.after[s].col(jj).cwiseQuotient(rc.before[s].col(jj)).maxCoeff()
                                        : std::sqrt(rc.after[s].col(jj).squaredNorm() /
                                                    rc.before[s].col(jj).squaredNorm()));
    }
  }
  std::vector<std::pair<double, double>> found;  // (excess, f)
  for (std::size_t j = 0; j < n; ++j) {
    const bool peak = (j == 0 || top[j] >= top[j - 1]) && (j + 1 == n || top[j] >= top[j + 1]);
    if (peak && top[j] > grid_worst * 1.001) found.emplace_back(top[j] / grid_worst, rc.frequencies_hz[j]);
    const bool rpeak =
        (j == 0 || ratio[j] >= ratio[j - 1]) && (j + 1 == n || ratio[j] >= ratio[j + 1]);
    if (in.def->no_amplification && rpeak && ratio[j] > 1.001)
      found.emplace_back(ratio[j], rc.frequencies_hz[j]);
  }
  std::sort(found.rbegin(), found.rend());
  std::vector<double> out;
  for (const auto& [excess, f] : found) {
    const bool near = std::any_of(in.frequencies_hz.begin(), in.frequencies_hz.end(),
                                  [&](double g) { return std::abs(g - f) < 1e-9 * f; }) ||
                      std::any_of(out.begin(), out.end(), [&](double g) { return g == f; });
    if (!near && out.size() < 6) out.push_back(f);
  }
  return out;
}

/// A variant's untreated response on the fine grid. With `reduction:` on a Craig–Bampton
/// reduction of the baseline (boundary: the bodies' DOFs and the load and output nodes; the
/// analysis' cut-off), as the design is checked on its reduction; else on the full model.
Matrix fine_baseline(const detail::OptimiseInputs& in, const detail::DesignModels& v,
                     const std::vector<double>& f) {
  const OptimiseAnalysisDef& d = *in.def;
  if (!d.reduction) return detail::baseline_amplitudes_at(in, v, f);
  const absorber::LumpedAbsorberDesign base = detail::fixed_system(*v.base_sys);
  const fem::Constraints& con = v.base_sys->constraints;
  const std::vector<char> structural = detail::structural_nodes(*v.base);
  std::vector<char> keep(structural.size(), 0);
  for (const OutputDef& o : d.outputs) keep[static_cast<std::size_t>(resolve_node(*v.base, o.at))] = 1;
  for (Index n : in.load_nodes) keep[static_cast<std::size_t>(n)] = 1;
  std::vector<Index> boundary;
  for (Index r = 0; r < con.n_reduced(); ++r) {
    const auto node = static_cast<std::size_t>(con.full_dof(r) / fem::kDofsPerNode);
    if (node >= structural.size() || !structural[node] || keep[node]) boundary.push_back(r);
  }
  solver::CraigBamptonOptions opt;
  opt.cutoff_hz = d.reduction->cutoff_hz;
  opt.n_modes = d.reduction->modes;
  const absorber::ReducedDesign red(base, Vector(), boundary, opt);
  std::vector<absorber::ResponsePoint> pts =
      detail::reduce_points(red, detail::baseline_points_at(in, v, f));
  std::vector<absorber::Output> outs = detail::baseline_outputs(in, v);
  for (absorber::Output& o : outs) o.ell = red.reduce(o.ell);
  return amplitudes(red, Vector(), pts, outs);
}

/// Each variant's untreated response on the fine grid (computed once).
std::vector<Matrix> fine_baselines(const detail::OptimiseInputs& in) {
  const std::vector<double> f = fine_grid(in);
  std::vector<Matrix> out{fine_baseline(in, in.flexible, f)};
  for (const detail::DesignModels& v : in.scenarios) out.push_back(fine_baseline(in, v, f));
  return out;
}

std::vector<const detail::DesignSetup*> pointers(const std::vector<detail::DesignSetup>& v) {
  std::vector<const detail::DesignSetup*> out;
  for (const detail::DesignSetup& s : v) out.push_back(&s);
  return out;
}

/// The final figures on the full models (nominal and scenarios): objectives before (the worst
/// variant's untreated objective), at the start and at the design, channels, reduction check.
void full_model_figures(const detail::OptimiseInputs& in,
                        const std::vector<detail::DesignSetup>& flex, const Designs& designs,
                        const std::string& name, const Log& log, OptimiseRun& run) {
  const OptimiseAnalysisDef& d = *in.def;
  const Designed& fd = designs.flexible;
  const detail::DesignSetup& nominal = flex.front();
  absorber::DesignProblem full(detail::scenarios_of(pointers(flex)), nominal.start);
  const Vector& p = fd.design();
  const auto& pts = nominal.objective.response.points;
  const auto& outs = nominal.objective.response.outputs;
  const Matrix y_before = detail::baseline_amplitudes(in, in.flexible, &run.objective_before);
  for (const detail::DesignModels& v : in.scenarios) {
    double o = 0;
    detail::baseline_amplitudes(in, v, &o);
    run.objective_before = std::max(run.objective_before, o);
  }
  const Matrix y_start = amplitudes(*nominal.model, nominal.start, pts, outs);
  const Matrix y_after = amplitudes(*nominal.model, p, pts, outs);
  run.objective_start = full.objective_at(nominal.start);
  run.objective_after = full.objective_at(p);
  run.channels = detail::channels_of(d, y_before, y_start, y_after);
  if (!fd.reduced.empty()) {
    absorber::DesignProblem nominal_full(*nominal.model, nominal.objective, nominal.constraints,
                                         nominal.start);
    absorber::DesignProblem nominal_red(*fd.reduced.front()->model,
                                        fd.reduced.front()->objective,
                                        fd.reduced.front()->constraints, nominal.start);
    run.reduction = detail::check_reduction(in, nominal, *fd.reduced.front(), p, nominal_full,
                                            nominal_red);
    log_reduction(*run.reduction, name, log);
  }
}

}  // namespace

OptimiseRun run_optimise(const Case& c, const AnalysisDef& a, const BuiltModel& m, const System& s,
                         const Log& log) {
  const auto t0 = std::chrono::steady_clock::now();
  const OptimiseAnalysisDef& d = a.as<OptimiseAnalysisDef>();
  detail::OptimiseInputs in = [&] {
    progress::Task task("setting up the design models");
    return detail::optimise_inputs(c, d, m, s);
  }();
  OptimiseRun run;
  run.name = a.name;
  run.objective = objective_name(d.objective);
  if (d.speed) run.nominal_speed_hz = d.speed->nominal_hz;
  run.scenario_names = in.scenario_names;

  const std::vector<absorber::BarAbsorberSpec> specs = [&] {
    progress::Task task("placing the absorbers");
    return place_bars(in, a.name, log, run);
  }();
  const std::vector<Matrix> before_fine = [&] {
    progress::Task task("untreated response on the fine grid");
    return fine_baselines(in);
  }();
  std::vector<detail::DesignSetup> flex;
  std::optional<detail::DesignSetup> rig;
  std::optional<Designs> designs;
  Vector previous;
  for (int round = 0;; ++round) {
    progress::Task task("design round", d.refine_rounds + 1);
    task.update(round + 1);
    flex = detail::make_flexible_setups(in, specs);
    if (in.rigid) rig.emplace(detail::make_setup(in, *in.rigid, specs));
    designs.emplace(design_frames(in, pointers(flex), rig ? &*rig : nullptr, a.name, log,
                                  round > 0 ? &previous : nullptr));
    if (round == 0) run.starts = designs->flexible.starts;
    {
      progress::Task check("robustness check on the fine grid");
      run.robustness = check_robustness(in, flex, designs->flexible, before_fine);
    }
    if (d.objective != OptimiseAnalysisDef::Objective::peak || round >= d.refine_rounds) break;
    const std::vector<double> added =
        points_between(in, *run.robustness, designs->flexible.objective());
    if (added.empty()) break;
    std::string list;
    for (double f : added) list += (list.empty() ? "" : ", ") + format_number(f, 6);
    if (log) log(a.name + ": worst case between grid points; adding " + list + " Hz and redesigning");
    in.frequencies_hz.insert(in.frequencies_hz.end(), added.begin(), added.end());
    std::sort(in.frequencies_hz.begin(), in.frequencies_hz.end());
    run.refinements += static_cast<int>(added.size());
    previous = designs->flexible.design();
  }
  run.frequencies_hz = in.frequencies_hz;
  const Designed& fd = designs->flexible;
  run.runs = fd.runs;
  run.warnings = fd.warnings;
  run.constraint_names = fd.problem->constraint_names();
  for (const auto& p : flex.front().model->parameters()) {
    run.variables.push_back(p.name);
    run.units.push_back(p.unit);
  }
  run.start = flex.front().start;
  check_lumped_mass_budget(in, a.name);
  {
    progress::Task task("full-model figures");
    full_model_figures(in, flex, *designs, a.name, log, run);
  }
  const RobustnessCheck& rc = *run.robustness;
  if (!rc.never_amplifies) {
    run.warnings.push_back(a.name + ": the design amplifies the untreated response by " +
                           format_number(rc.worst_ratio, 4) + "x at " +
                           format_number(rc.worst_ratio_hz, 5) + " Hz (" + rc.worst_ratio_output +
                           ", " + rc.worst_ratio_scenario + ")");
  }
  if (run.objective_after > run.objective_start * (1 + 1e-9)) {
    run.warnings.push_back(a.name + ": the design's objective " +
                           format_number(run.objective_after) + " is worse than its start " +
                           format_number(run.objective_start) + " on the full model");
  }
  const detail::DesignSetup& nominal = flex.front();
  if (rig) {
    absorber::DesignProblem full(detail::scenarios_of(pointers(flex)), nominal.start);
    const Matrix y_before = detail::baseline_amplitudes(in, in.flexible);
    run.rigid = compare_rigid(in, nominal, *rig, *designs, full, y_before, run);
  }
  if (in.bars) {
    bar_table(nominal, fd.design(), run);
    for (Index j = 0; j < nominal.bar_design->n_bars(); ++j) {
      const std::string& bar = in.designed[static_cast<std::size_t>(j)];
      DesignedBar& out = run.designed_bars.emplace_back(DesignedBar{
          nominal.bar_design->spec_at(fd.design(), j), built(*in.flexible.with, bar).def->at.name});
      if (!run.placement) continue;
      for (const auto& [b, point] : run.placement->chosen) {
        if (b == bar) out.at = point;
      }
    }
  } else {
    lumped_table(in, nominal, fd.design(), run);
  }
  run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (log) {
    std::ostringstream msg;
    msg << a.name << ": objective " << run.objective_before << " (no absorber) → "
        << run.objective_after << " in " << run.seconds << " s";
    log(msg.str());
    for (const std::string& w : run.warnings) log("WARNING: " + w);
  }
  return run;
}

}  // namespace tmdfe::study
