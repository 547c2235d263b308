/// \file `tmdfe run` summary of optimise analyses (with their placement, reduction and
/// rigid-frame variants) and of the bar absorbers.
#include "study/results/print_optimise.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "common/format.h"
#include "study/analyses/run_harmonic.h"

namespace tmdfe::study::detail {

namespace {

void print_reduction(const ReductionReport& r) {
  std::printf(
      "    reduced model (Craig-Bampton): %d -> %d DOF (%d boundary + %d modes up to "
      "%.1f Hz), reduced in %.3f s\n",
      r.n_full_dofs, r.n_boundary + r.n_modes, r.n_boundary, r.n_modes, r.highest_interface_mode_hz,
      r.reduction_seconds);
  std::printf("      time per objective evaluation: reduced %.3e s, full %.3e s (x%.1f)\n",
              r.seconds_per_evaluation_reduced, r.seconds_per_evaluation_full, r.speedup);
  std::printf("      objective at the design: reduced %.6e, full %.6e\n", r.objective_reduced,
              r.objective_full);
  std::printf(
      "      FRF error reduced vs full, %.1f-%.1f Hz (%d points): %.3g %% (at %.2f Hz, "
      "%s)\n",
      r.check_band_hz[0], r.check_band_hz[1], r.check_points, r.frf_error_percent,
      r.frf_error_frequency_hz, r.frf_error_output.c_str());
  if (!r.frf_within_tolerance) {
    std::printf(
        "      WARNING: the reduced model's FRF error is %.3g %% (>= 1 %%): the design\n"
        "      may be off; raise reduction.cutoff_hz or modes\n",
        r.frf_error_percent);
  }
}

void print_placement(const PlacementReport& p) {
  std::printf("    placement (%s):", p.rule.c_str());
  for (const auto& [bar, point] : p.chosen) std::printf(" %s at %s;", bar.c_str(), point.c_str());
  std::printf("\n");
  if (!p.ranking.empty()) {
    if (p.rule == "objective") {
      std::printf("      absorber    candidate          objective at the classical tuning "
                  "(earlier bars at their choice)\n");
    } else {
      std::printf("      absorber    candidate          baseline |u| per frequency (m)     rms\n");
    }
    for (const auto& c : p.ranking) {
      std::printf("      %-11s %-18s", c.absorber.c_str(), c.point.c_str());
      for (double a : c.amplitude) std::printf(" %10.4e", a);
      std::printf("  %10.4e%s\n", c.rms, c.chosen ? "  <- chosen" : "");
    }
  }
  for (const auto& c : p.combinations) {
    const std::string points = join(c.points);
    if (std::isfinite(c.objective)) {
      std::printf("      [%s]  objective %.6e%s\n", points.c_str(), c.objective,
                  c.chosen ? "  <- chosen" : "");
    } else {
      std::printf("      [%s]  failed: %s\n", points.c_str(), c.message.c_str());
    }
  }
}

void print_rigid(const OptimiseRun& o, const RigidComparison& r) {
  std::printf(
      "    rigid-frame vs flexible-frame design (each the better of two starts: rigid %s, "
      "flexible %s)\n",
      r.rigid_started_from_flexible ? "from the flexible design" : "from the case's start",
      r.flexible_started_from_rigid ? "from the rigid design" : "from the case's start");
  std::printf("      %-28s %14s %14s\n", "variable", "rigid frame", "flexible frame");
  for (std::size_t i = 0; i < o.variables.size(); ++i) {
    const Index k = static_cast<Index>(i);
    std::printf("      %-28s %14.6g %14.6g %s\n", o.variables[i].c_str(), r.rigid_design(k),
                r.flexible_design(k), o.units[i].c_str());
  }
  std::printf("      reduction %%     rigid design   rigid design    flexible design\n");
  std::printf("      output          on rigid       on flexible     on flexible\n");
  for (const auto& row : r.rows) {
    std::printf("      %-14s %10.1f %15.1f %15.1f\n", row.output.c_str(), row.rigid_on_rigid,
                row.rigid_on_flexible, row.flexible_on_flexible);
  }
  std::printf("      objective      %12.4e %15.4e %15.4e\n", r.objective_rigid_on_rigid,
              r.objective_rigid_on_flexible, r.objective_flexible_on_flexible);
  if (!r.rigid_on_flexible_violated.empty()) {
    std::printf("      the rigid-frame design violates on the flexible model: %s\n",
                join(r.rigid_on_flexible_violated).c_str());
  }
}

void print_optimise_variants(const OptimiseRun& o) {
  if (o.placement) print_placement(*o.placement);
  if (o.reduction) print_reduction(*o.reduction);
  if (o.rigid) print_rigid(o, *o.rigid);
}

}  // namespace

void print_bars(const std::vector<BarReport>& bars) {
  if (bars.empty()) return;
  std::printf("  bar absorbers (clamped on a rigid base): formula 3EI/l^3, Rayleigh, FE\n");
  std::printf(
      "    bar            length mm  tip kg  formula Hz  Rayleigh Hz   FE Hz y / z"
      "       root stress MPa\n");
  for (const auto& b : bars) {
    std::printf("    %-14s %9.2f  %6.3f  %10.3f  %11.3f  %7.3f / %-7.3f", b.name.c_str(),
                1e3 * b.spec.length, b.estimates.tip_mass, b.estimates.formula_hz_y,
                b.estimates.rayleigh_hz_y, b.fe.bending_y, b.fe.bending_z);
    if (b.operating_amplitude > 0) {
      std::printf("  %.2f at %.3g mm", 1e-6 * std::max(b.root_stress_y, b.root_stress_z),
                  1e3 * b.operating_amplitude);
    }
    std::printf("\n");
    if (b.tuning) {
      std::printf(
          "      tuned to %.3f Hz: l by formula %.2f mm, by FE %.2f mm; the formula's bar "
          "is off by %+.2f %%\n",
          b.tuning->target_hz, 1e3 * b.tuning->length_formula, 1e3 * b.tuning->length_fe,
          b.tuning->tuning_error_percent);
    }
  }
}

/// Every bound and constraint that binds at the design (the optimiser's report), or the
/// names when no detail is known.
void print_binding(const optimise::DesignResult& r) {
  if (r.binding.empty()) {
    std::printf("      binding: none (every variable inside its bounds, no constraint active)\n");
    return;
  }
  std::printf("      binding (value, bound, multiplier = d objective / d bound):\n");
  for (const optimise::BindingEntry& b : r.binding) {
    std::printf("        %-40s %-5s %13.6g %13.6g %13s\n", b.name.c_str(), b.kind.c_str(), b.value,
                b.bound, std::isfinite(b.multiplier) ? format_number(b.multiplier).c_str() : "-");
  }
}

/// The design between the grid points: worst response and worst after/before ratio.
void print_robustness(const RobustnessCheck& rc) {
  std::printf("    check on %zu points over %.4g-%.4g Hz, %zu scenario(s): worst |y| untreated %.4e m, "
              "designed %.4e m (%s)\n",
              rc.frequencies_hz.size(), rc.frequencies_hz.front(), rc.frequencies_hz.back(),
              rc.scenarios.size(), rc.worst_before, rc.worst_after,
              rc.worst_after < rc.worst_before ? "better" : "NOT better");
  std::printf("      largest after/before %.4f at %.4g Hz (%s, %s): %s\n", rc.worst_ratio,
              rc.worst_ratio_hz, rc.worst_ratio_output.c_str(), rc.worst_ratio_scenario.c_str(),
              rc.never_amplifies ? "the design beats the untreated machine at every point"
                                 : "the design AMPLIFIES the untreated response there");
  std::printf("      largest after/before of one output %.4f at %.4g Hz (%s, %s)\n",
              rc.worst_output_ratio, rc.worst_output_ratio_hz, rc.worst_output.c_str(),
              rc.worst_output_scenario.c_str());
}

void print_optimise(const OptimiseRun& o) {
  if (o.nominal_speed_hz) {
    std::printf("  %s: optimise (%s objective) over the speed range %.4g-%.4g Hz (nominal %.4g "
                "Hz, %zu points%s), force ~ speed^2\n",
                o.name.c_str(), o.objective.c_str(), o.frequencies_hz.front(),
                o.frequencies_hz.back(), *o.nominal_speed_hz, o.frequencies_hz.size(),
                o.refinements > 0 ? (", " + std::to_string(o.refinements) + " added between grid points").c_str() : "");
  } else {
    std::printf("  %s: optimise (%s objective) over %zu frequencies\n", o.name.c_str(),
                o.objective.c_str(), o.frequencies_hz.size());
  }
  if (!o.scenario_names.empty())
    std::printf("    scenarios (worst case): nominal, %s\n", join(o.scenario_names).c_str());
  if (!o.starts.empty()) {
    std::printf("    starts (Ipopt)      status      start objective  end objective  iterations\n");
    for (const OptimiseStart& st : o.starts) {
      std::printf("      %-18s %-10s %15.6e %14.6e %11d%s\n", st.label.c_str(), st.status.c_str(),
                  st.start_objective, st.objective, st.iterations, st.chosen ? "  <- design" : "");
    }
  }
  for (const auto& r : o.runs) {
    std::printf("    %-12s %s, %d iterations, %d evaluations, objective %.6e (%.2f s)\n",
                r.method.c_str(), optimise::to_string(r.result.status), r.result.iterations,
                r.result.n_objective_evaluations + r.result.n_gradient_evaluations,
                r.result.objective, r.result.wall_seconds);
    print_binding(r.result);
    for (std::size_t i = 0; i < o.variables.size(); ++i) {
      std::printf("      %-28s %14.6g %s\n", o.variables[i].c_str(),
                  r.result.design(static_cast<Index>(i)), o.units[i].c_str());
    }
  }
  std::printf("    objective: no absorber %.4e, start %.4e, design %.4e\n", o.objective_before,
              o.objective_start, o.objective_after);
  std::printf(
      "    design: absorber  dir   mass kg      k N/m    c N s/m     f_a Hz    zeta_a"
      "  b x d mm     l formula / FE mm  tuning err %%  stroke mm  root MPa\n");
  for (const auto& t : o.table) {
    std::printf("      %-10s %-4s %8.4f %11.5g %10.4g %10.4f %9.2e", t.absorber.c_str(),
                t.direction.c_str(), t.mass, t.k, t.c, t.f_hz, t.zeta);
    if (t.length_fe > 0) {
      std::printf("  %4.1f x %-4.1f %9.2f / %-8.2f %11.2f", 1e3 * t.b, 1e3 * t.d,
                  1e3 * t.length_formula, 1e3 * t.length_fe, t.tuning_error_percent);
    } else {
      std::printf("  %-41s", "");
    }
    std::printf("  %9.4f  %8.2f\n", 1e3 * t.relative_amplitude, 1e-6 * t.root_stress);
  }
  const bool any_bar = std::any_of(o.table.begin(), o.table.end(),
                                   [](const auto& t) { return t.length_fe > 0; });
  if (any_bar) {
    std::printf(
        "      bars: mass = tip body; k = 3EI/l^3 at the FE length (tip body as a point); f_a = "
        "the clamped bar's FE\n      bending frequency with its tip body (not sqrt(k/m)); "
        "zeta_a = assumed material loss factor / 2;\n      tuning err = frequency error of a "
        "bar cut to the formula length instead of the FE length\n");
  }
  std::printf("    Table 4 form: response at the outputs (RMS over the frequencies)\n");
  std::printf("      output          before m      after m   reduction %%\n");
  for (const auto& ch : o.channels) {
    const std::string label = ch.point + " " + direction_name(ch.direction);
    std::printf("      %-14s %11.4e  %11.4e  %8.1f\n", label.c_str(), ch.before_rms, ch.after_rms,
                ch.reduction_percent);
  }
  std::printf("    added mass %.4g kg\n", o.added_mass);
  if (o.robustness) print_robustness(*o.robustness);
  print_optimise_variants(o);
  for (const std::string& w : o.warnings) std::printf("    WARNING: %s\n", w.c_str());
}

}  // namespace tmdfe::study::detail
