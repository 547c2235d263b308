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

using detail::built;
using detail::t_row;

using detail::amplitudes;

/// A bar of b × d with a steel-cylinder tip of the given mass (diameter = length), clamped
/// on the ground: the study's sizing bar.
absorber::BarAbsorberSpec sizing_bar(const Case& c, const OptimiseAnalysisDef::BarSizing& z) {
  absorber::BarAbsorberSpec s;
  s.name = "sizing";
  s.b = z.b;
  s.d = z.d;
  const MaterialDef& mat = c.materials.at(z.material);
  s.material = fem::Material{mat.E, mat.nu, mat.rho};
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

/// The optimiser runs on one design setup, on its full model or on its reduction.
struct Designed {
  std::shared_ptr<detail::ReducedSetup> reduced;
  std::unique_ptr<absorber::DesignProblem> problem;  ///< on the model designed on
  std::vector<OptimiseMethodRun> runs;
  const Vector& design() const { return runs.front().result.design; }
};

Designed design_on(const Case& c, const OptimiseAnalysisDef& d, const detail::DesignSetup& st,
                   bool reduce, const std::string& name, const Log& log,
                   const Vector* start = nullptr,
                   std::shared_ptr<detail::ReducedSetup> reuse = nullptr) {
  Designed out;
  const Vector& x0 = start ? *start : st.start;
  if (reduce) {
    out.reduced =
        reuse ? reuse : std::make_shared<detail::ReducedSetup>(detail::reduce_setup(c, d, st));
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
  out.runs = detail::run_methods(*out.problem, d, name, log, start != nullptr);
  return out;
}

}  // namespace

OptimiseRun run_optimise(const Case& c, const AnalysisDef& a, const BuiltModel& m, const System& s,
                         const Log& log) {
  const auto t0 = std::chrono::steady_clock::now();
  const OptimiseAnalysisDef& d = a.as<OptimiseAnalysisDef>();
  OptimiseRun run;
  run.name = a.name;
  run.objective = d.objective == OptimiseAnalysisDef::Objective::rms    ? "rms"
                  : d.objective == OptimiseAnalysisDef::Objective::peak ? "peak"
                                                                        : "h2";
  run.frequencies_hz = d.frequencies_hz;
  const std::vector<std::string> designed = detail::designed_absorbers(d);
  const bool reduce = d.reduction.has_value();

  // Mounting points: the case with the bars where the placement rule puts them.
  Case placed;
  const Case* cc = &c;
  if (!d.placement.empty()) {
    if (d.placement_rule == OptimiseAnalysisDef::PlacementRule::rank) {
      const detail::DesignSetup probe = detail::make_setup(c, d, false, &m, &s);
      run.placement = detail::rank_placement(c, d, probe);
    } else {
      run.placement = detail::enumerate_placement(
          c, d,
          [&](const Case& pc) {
            const detail::DesignSetup st = detail::make_setup(pc, d, false);
            const Designed r = design_on(pc, d, st, reduce, a.name, {});
            return r.runs.front().result.objective;
          },
          log, a.name);
    }
    placed = detail::placed_case(c, run.placement->chosen);
    cc = &placed;
    if (log) {
      std::string where;
      for (const auto& [bar, point] : run.placement->chosen)
        where += (where.empty() ? "" : ", ") + bar + " at " + point;
      log(a.name + ": placement (" + run.placement->rule + "): " + where);
    }
  }

  const detail::DesignSetup flex =
      cc == &c ? detail::make_setup(c, d, false, &m, &s) : detail::make_setup(*cc, d, false);
  const absorber::DesignModel* model = flex.model.get();
  const absorber::BarAbsorberDesign* bar_design = flex.bar_design;
  const bool bars = flex.bars;
  const Vector& start = flex.start;
  const SparseMatrix& T = flex.T;
  const absorber::Objective& objective = flex.objective;
  for (const auto& p : model->parameters()) {
    run.variables.push_back(p.name);
    run.units.push_back(p.unit);
  }
  run.start = start;

  Designed fd = design_on(*cc, d, flex, reduce, a.name, log);
  // compare_rigid: the rigid-frame design, and a second flexible-frame run started from it
  // (a local optimiser keeps the better of the two starts).
  std::optional<detail::DesignSetup> rig;
  std::optional<Designed> rd;
  bool from_rigid = false, rigid_from_flexible = false;
  if (d.compare_rigid) {
    rig.emplace(detail::make_setup(*cc, d, true));
    rd.emplace(design_on(*cc, d, *rig, false, a.name + " (rigid frame)", log));
    try {
      Designed second = design_on(*cc, d, flex, reduce, a.name + " (from the rigid design)", log,
                                  &rd->design(), fd.reduced);
      if (second.runs.front().result.objective < fd.runs.front().result.objective) {
        fd = std::move(second);
        from_rigid = true;
      }
    } catch (const NumericalError&) {
      // the first start's design stands
    }
    // And the rigid-frame design from the flexible one: both designs are then the better of
    // the same two starts, so the comparison is not one local optimum against another.
    try {
      Designed second =
          design_on(*cc, d, *rig, false, a.name + " (rigid frame, from the flexible design)", log,
                    &fd.design());
      if (second.runs.front().result.objective < rd->runs.front().result.objective) {
        rd = std::move(second);
        rigid_from_flexible = true;
      }
    } catch (const NumericalError&) {
      // the rigid frame's first design stands
    }
  }
  run.runs = fd.runs;
  run.constraint_names = fd.problem->constraint_names();
  // The final check is on the full model: its own problem when the loop ran reduced.
  std::unique_ptr<absorber::DesignProblem> full_own;
  if (reduce) {
    full_own = std::make_unique<absorber::DesignProblem>(*flex.model, flex.objective,
                                                         flex.constraints, start);
  }
  absorber::DesignProblem& problem = reduce ? *full_own : *fd.problem;
  const Vector& p = fd.design();
  if (!bars && d.mass_budget) {
    // lumped masses are not design variables: the budget is a check of the given masses
    double mass = 0;
    for (const std::string& name : designed) {
      const BuiltAbsorber& b = built(m, name);
      const bool shared = b.def->form == AbsorberDef::Form::shared;
      mass += b.def->mass * (shared ? 1.0 : static_cast<double>(b.def->directions.size()));
    }
    if (mass > *d.mass_budget) {
      throw NumericalError(a.name + ": infeasible: added_mass <= budget (" + std::to_string(mass) +
                           " kg of absorbers > budget " + std::to_string(*d.mass_budget) +
                           " kg); the lumped masses are given, not designed");
    }
  }

  // Responses before (baseline system), at the start and at the design, on the full model.
  const Matrix y_before = detail::baseline_amplitudes(*cc, d, flex, &run.objective_before);
  const Matrix y_start =
      amplitudes(*model, start, objective.response.points, objective.response.outputs);
  const Matrix y_after = amplitudes(*model, p, objective.response.points, objective.response.outputs);
  run.objective_start = problem.objective_at(start);
  run.objective_after = problem.objective_at(p);
  run.channels = detail::channels_of(d, y_before, y_start, y_after);
  if (reduce) {
    run.reduction = detail::check_reduction(*cc, d, flex, *fd.reduced, p, problem, *fd.problem);
    if (log) {
      const ReductionReport& r = *run.reduction;
      std::ostringstream msg;
      msg << a.name << ": reduced vs full FRF error " << r.frf_error_percent << " % (at "
          << r.frf_error_frequency_hz << " Hz, " << r.frf_error_output << "); "
          << r.seconds_per_evaluation_reduced << " s vs " << r.seconds_per_evaluation_full
          << " s per evaluation";
      log(msg.str());
      if (!r.frf_within_tolerance) {
        log("WARNING: " + a.name + ": the reduced model's FRF error " +
            std::to_string(r.frf_error_percent) +
            " % is not below 1 %; raise reduction.cutoff_hz (or modes) and rerun");
      }
    }
  }


  if (d.compare_rigid) {
    const Vector& pr = rd->design();
    RigidComparison cmp;
    cmp.rigid_design = pr;
    cmp.flexible_design = p;
    cmp.flexible_started_from_rigid = from_rigid;
    cmp.rigid_started_from_flexible = rigid_from_flexible;
    const Matrix yb_rigid = detail::baseline_amplitudes(*cc, d, *rig);
    const Matrix y_rr = amplitudes(*rig->model, pr, rig->objective.response.points,
                                   rig->objective.response.outputs);
    const Matrix y_rf = amplitudes(*model, pr, objective.response.points, objective.response.outputs);
    const auto ch_rr = detail::channels_of(d, yb_rigid, Matrix(), y_rr);
    const auto ch_rf = detail::channels_of(d, y_before, Matrix(), y_rf);
    for (std::size_t k = 0; k < ch_rr.size(); ++k) {
      cmp.rows.push_back({ch_rr[k].point + "." + direction_name(ch_rr[k].direction),
                          ch_rr[k].reduction_percent, ch_rf[k].reduction_percent,
                          run.channels[k].reduction_percent});
    }
    cmp.objective_rigid_on_rigid = rd->problem->objective_at(pr);
    cmp.objective_rigid_on_flexible = problem.objective_at(pr);
    cmp.objective_flexible_on_flexible = run.objective_after;
    {
      Vector x(problem.n_variables());
      x.head(pr.size()) = pr;
      if (problem.epigraph()) x(pr.size()) = problem.objective_at(pr);
      absorber::DesignResult check;
      cmp.rigid_on_flexible_violation = absorber::describe_constraints(problem, x, 1e-6, check);
      if (cmp.rigid_on_flexible_violation > 1e-6) {  // rounding-level excess is not a violation
        cmp.rigid_on_flexible_violated = check.active_constraints;
      }
    }
    run.rigid = cmp;
  }

  // Design table.
  if (!bars) {
    for (const std::string& name : designed) {
      const BuiltAbsorber& b = built(m, name);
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
        const Vector ell =
            t_row(T, fem::dof_index(b.nodes[i], dir)) - t_row(T, fem::dof_index(b.attachment, dir));
        const absorber::Output stroke{"stroke", ell, -1, 1.0};
        row.relative_amplitude =
            amplitudes(*model, p, objective.response.points, {stroke}).maxCoeff();
        if (d.size_bars) {
          absorber::BarAbsorberSpec bar = sizing_bar(c, *d.size_bars);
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
  } else {
    const auto outs = model->outputs(p);
    std::vector<absorber::Output> fo;
    for (std::size_t j = 0; j < outs.size(); ++j)
      fo.push_back({outs[j].name, Vector(), static_cast<Index>(j), 1.0});
    const Matrix y = amplitudes(*model, p, objective.response.points, fo);
    for (Index j = 0; j < bar_design->n_bars(); ++j) {
      const absorber::BarAbsorberSpec spec = bar_design->spec_at(p, j);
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
    run.added_mass = bar_design->added_mass(p);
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
