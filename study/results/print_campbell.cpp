/// \file `tmdfe run` summary of Campbell analyses.
#include "study/results/print_campbell.h"

#include <cstdio>

namespace tmdfe::study::detail {

namespace {

/// The whirl a curve has at the speeds where it is judged: one sense, "mixed", or "none".
const char* curve_whirl(const CampbellCurve& c) {
  int seen = 0;
  for (int w : c.whirl) {
    if (w == 0) continue;
    if (seen != 0 && w != seen) return "mixed";
    seen = w;
  }
  return whirl_name(seen);
}

}  // namespace

void print_campbell(const CampbellRun& r) {
  const double first = r.speeds_hz.front(), last = r.speeds_hz.back();
  std::printf(
      "  %s: Campbell diagram of rotor '%s' (J_p %.4g kg*m^2), %zu speeds %.6g-%.6g Hz, "
      "%d modes in the basis\n",
      r.name.c_str(), r.rotor_body.c_str(), r.polar_inertia, r.speeds_hz.size(), first, last,
      r.modes_used);
  char f_first[32], f_last[32], zeta_last[32];
  std::snprintf(f_first, sizeof f_first, "f(%.6g Hz)", first);
  std::snprintf(f_last, sizeof f_last, "f(%.6g Hz)", last);
  std::snprintf(zeta_last, sizeof zeta_last, "zeta(%.6g Hz)", last);
  std::printf("    mode  %13s  %13s  %14s  %-8s  %7s\n", f_first, f_last, zeta_last, "whirl",
              "min MAC");
  for (std::size_t i = 0; i < r.curves.size(); ++i) {
    const CampbellCurve& c = r.curves[i];
    std::printf("    %4zu  %13.5f  %13.5f  %14.5f  %-8s  %7.4f\n", i + 1, c.frequency_hz.front(),
                c.frequency_hz.back(), c.damping_ratio.back(), curve_whirl(c), c.min_tracking_mac);
  }
  if (r.critical_speeds.empty()) {
    std::printf("    no critical speeds of the excitation orders in the speed range\n");
  } else {
    std::printf("    critical speeds: order  mode     speed_hz        rpm   whirl      zeta\n");
    for (const CriticalSpeed& x : r.critical_speeds) {
      std::printf("                   %5.3g  %4d  %11.5f  %9.1f   %-8s  %8.5f%s\n", x.order,
                  x.mode + 1, x.speed_hz, 60.0 * x.speed_hz, whirl_name(x.whirl), x.damping_ratio,
                  x.refined ? "" : " (interpolated)");
    }
  }
  for (const auto& w : r.warnings) std::printf("    warning: %s\n", w.c_str());
}

}  // namespace tmdfe::study::detail
