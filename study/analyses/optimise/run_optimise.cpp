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

/// The optimiser runs on one design setup, on its full model or (flexible frame with
/// `reduction:`) on its reduction.
struct Designed {
  std::shared_ptr<detail::ReducedSetup> reduced;
  std::unique_ptr<absorber::DesignProblem> problem;  ///< on the model designed on
  std::vector<OptimiseMethodRun> runs;
  const Vector& design() const { return runs.front().result.design; }
  double objective() const { return runs.front().result.objective; }
};

/// `start`: a design found elsewhere (default: the setup's start); `reuse`: the reduction of
/// an earlier design on the same setup.
Designed design_on(const detail::OptimiseInputs& in, const detail::DesignSetup& st,
                   const std::string& name, const Log& log, const Vector* start = nullptr,
                   std::shared_ptr<detail::ReducedSetup> reuse = nullptr) {
  Designed out;
  const Vector& x0 = start ? *start : st.start;
  if (in.def->reduction && !st.rigid) {
    out.reduced =
        reuse ? reuse : std::make_shared<detail::ReducedSetup>(detail::reduce_setup(in, st));
    const absorber::ReducedDesign& r = *out.reduced->model;
    if (log && !reuse) {
      std::ostringstream msg;
      msg << name << ": Craig-Bampton " << st.model->n_dofs() << " -> " << r.n_dofs() << " DOF ("
          << r.n_boundary() << " boundary + " << r.n_modes() << " modes) in " << r.seconds()
          << " s";
      log(msg.str());
    }
    out.problem = std::make_unique<absorber::DesignProblem>(r, out.reduced->objective,
                                                            out.reduced->constraints, x0);
  } else {
    out.problem =
        std::make_unique<absorber::DesignProblem>(*st.model, st.objective, st.constraints, x0);
  }
  out.runs = detail::run_methods(*out.problem, *in.def, name, log, start != nullptr);
  return out;
}

/// The designed bars' specs where the placement rule mounts them (run.placement), or as
/// built when the analysis places none.
std::vector<absorber::BarAbsorberSpec> place_bars(const detail::OptimiseInputs& in,
                                                  const std::string& name, const Log& log,
                                                  OptimiseRun& run) {
  const OptimiseAnalysisDef& d = *in.def;
  if (d.placement.empty()) return in.specs;
  if (d.placement_rule == OptimiseAnalysisDef::PlacementRule::rank) {
    run.placement = detail::rank_placement(in);
  } else {
    run.placement = detail::enumerate_placement(
        in,
        [&](const std::vector<absorber::BarAbsorberSpec>& specs) {
          return design_on(in, detail::make_setup(in, in.flexible, specs), name, {}).objective();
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
/// the better of two starts, the case's values and the other frame's design (a local
/// optimiser: the comparison is then not one local optimum against another).
struct Designs {
  Designed flexible;
  std::optional<Designed> rigid;
  bool flexible_from_rigid = false, rigid_from_flexible = false;
};

Designs design_frames(const detail::OptimiseInputs& in, const detail::DesignSetup& flex,
                      const detail::DesignSetup* rig, const std::string& name, const Log& log) {
  Designs out{design_on(in, flex, name, log), std::nullopt};
  if (!rig) return out;
  Designed& rd = out.rigid.emplace(design_on(in, *rig, name + " (rigid frame)", log));
  try {
    Designed second = design_on(in, flex, name + " (from the rigid design)", log, &rd.design(),
                                out.flexible.reduced);
    if (second.objective() < out.flexible.objective()) {
      out.flexible = std::move(second);
      out.flexible_from_rigid = true;
    }
  } catch (const NumericalError&) {
    // the first start's design stands
  }
  try {
    Designed second = design_on(in, *rig, name + " (rigid frame, from the flexible design)", log,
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
  if (problem.epigraph()) x(pr.size()) = problem.objective_at(pr);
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

}  // namespace

OptimiseRun run_optimise(const Case& c, const AnalysisDef& a, const BuiltModel& m, const System& s,
                         const Log& log) {
  const auto t0 = std::chrono::steady_clock::now();
  const OptimiseAnalysisDef& d = a.as<OptimiseAnalysisDef>();
  const detail::OptimiseInputs in = detail::optimise_inputs(c, d, m, s);
  OptimiseRun run;
  run.name = a.name;
  run.objective = objective_name(d.objective);
  run.frequencies_hz = d.frequencies_hz;

  const std::vector<absorber::BarAbsorberSpec> specs = place_bars(in, a.name, log, run);
  const detail::DesignSetup flex = detail::make_setup(in, in.flexible, specs);
  for (const auto& p : flex.model->parameters()) {
    run.variables.push_back(p.name);
    run.units.push_back(p.unit);
  }
  run.start = flex.start;
  std::optional<detail::DesignSetup> rig;
  if (in.rigid) rig.emplace(detail::make_setup(in, *in.rigid, specs));
  const Designs designs = design_frames(in, flex, rig ? &*rig : nullptr, a.name, log);
  const Designed& fd = designs.flexible;
  run.runs = fd.runs;
  run.constraint_names = fd.problem->constraint_names();
  // The final check is on the full model: its own problem when the loop ran reduced.
  std::unique_ptr<absorber::DesignProblem> full_own;
  if (fd.reduced) {
    full_own = std::make_unique<absorber::DesignProblem>(*flex.model, flex.objective,
                                                         flex.constraints, flex.start);
  }
  absorber::DesignProblem& problem = full_own ? *full_own : *fd.problem;
  const Vector& p = fd.design();
  check_lumped_mass_budget(in, a.name);

  // Responses before (baseline system), at the start and at the design, on the full model.
  const auto& pts = flex.objective.response.points;
  const auto& outs = flex.objective.response.outputs;
  const Matrix y_before = detail::baseline_amplitudes(in, in.flexible, &run.objective_before);
  const Matrix y_start = amplitudes(*flex.model, flex.start, pts, outs);
  const Matrix y_after = amplitudes(*flex.model, p, pts, outs);
  run.objective_start = problem.objective_at(flex.start);
  run.objective_after = problem.objective_at(p);
  run.channels = detail::channels_of(d, y_before, y_start, y_after);
  if (fd.reduced) {
    run.reduction = detail::check_reduction(in, flex, *fd.reduced, p, problem, *fd.problem);
    log_reduction(*run.reduction, a.name, log);
  }
  if (rig) run.rigid = compare_rigid(in, flex, *rig, designs, problem, y_before, run);

  if (in.bars) {
    bar_table(flex, p, run);
    for (Index j = 0; j < flex.bar_design->n_bars(); ++j) {
      const std::string& bar = in.designed[static_cast<std::size_t>(j)];
      DesignedBar& out = run.designed_bars.emplace_back(
          DesignedBar{flex.bar_design->spec_at(p, j), built(*in.flexible.with, bar).def->at.name});
      if (!run.placement) continue;
      for (const auto& [b, point] : run.placement->chosen) {
        if (b == bar) out.at = point;
      }
    }
  } else {
    lumped_table(in, flex, p, run);
  }
  run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (log) {
    std::ostringstream msg;
    msg << a.name << ": objective " << run.objective_before << " (no absorber) → "
        << run.objective_after << " in " << run.seconds << " s";
    log(msg.str());
  }
  return run;
}

}  // namespace tmdfe::study
