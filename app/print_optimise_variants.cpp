// `tmdfe run` summary of the optimise variants (see print_optimise_variants.h).
#include "print_optimise_variants.h"

#include <cmath>
#include <cstdio>
#include <string>

namespace tmdfe {

namespace {

void print_reduction(const study::ReductionReport& r) {
  std::printf("    reduced model (Craig-Bampton): %d -> %d DOF (%d boundary + %d modes up to "
              "%.1f Hz), reduced in %.3f s\n",
              r.n_full_dofs, r.n_boundary + r.n_modes, r.n_boundary, r.n_modes,
              r.highest_interface_mode_hz, r.reduction_seconds);
  std::printf("      time per objective evaluation: reduced %.3e s, full %.3e s (x%.1f)\n",
              r.seconds_per_evaluation_reduced, r.seconds_per_evaluation_full, r.speedup);
  std::printf("      objective at the design: reduced %.6e, full %.6e\n", r.objective_reduced,
              r.objective_full);
  std::printf("      FRF error reduced vs full, %.1f-%.1f Hz (%d points): %.3g %% (at %.2f Hz, "
              "%s)\n",
              r.check_band_hz[0], r.check_band_hz[1], r.check_points, r.frf_error_percent,
              r.frf_error_frequency_hz, r.frf_error_output.c_str());
  if (!r.frf_within_tolerance) {
    std::printf("      WARNING: the reduced model's FRF error is %.3g %% (>= 1 %%): the design\n"
                "      may be off; raise reduction.cutoff_hz or modes\n",
                r.frf_error_percent);
  }
}

void print_placement(const study::PlacementReport& p) {
  std::printf("    placement (%s):", p.rule.c_str());
  for (const auto& [bar, point] : p.chosen) std::printf(" %s at %s;", bar.c_str(), point.c_str());
  std::printf("\n");
  if (!p.ranking.empty()) {
    std::printf("      absorber    candidate          baseline |u| per frequency (m)     rms\n");
    for (const auto& c : p.ranking) {
      std::printf("      %-11s %-18s", c.absorber.c_str(), c.point.c_str());
      for (double a : c.amplitude) std::printf(" %10.4e", a);
      std::printf("  %10.4e%s\n", c.rms, c.chosen ? "  <- chosen" : "");
    }
  }
  for (const auto& c : p.combinations) {
    std::string points;
    for (const auto& s : c.points) points += (points.empty() ? "" : ", ") + s;
    if (std::isfinite(c.objective)) {
      std::printf("      [%s]  objective %.6e%s\n", points.c_str(), c.objective,
                  c.chosen ? "  <- chosen" : "");
    } else {
      std::printf("      [%s]  failed: %s\n", points.c_str(), c.message.c_str());
    }
  }
}

void print_rigid(const study::OptimiseRun& o, const study::RigidComparison& r) {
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
    std::string names;
    for (const auto& n : r.rigid_on_flexible_violated) names += (names.empty() ? "" : ", ") + n;
    std::printf("      the rigid-frame design violates on the flexible model: %s\n",
                names.c_str());
  }
}

}  // namespace

void print_optimise_variants(const study::OptimiseRun& o) {
  if (o.placement) print_placement(*o.placement);
  if (o.reduction) print_reduction(*o.reduction);
  if (o.rigid) print_rigid(o, *o.rigid);
}

}  // namespace tmdfe
