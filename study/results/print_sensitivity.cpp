/// \file `tmdfe run` summary of sensitivity analyses.
#include "study/results/print_sensitivity.h"

#include <cstdio>
#include <string>

#include "study/analyses/run_harmonic.h"

namespace tmdfe::study::detail {

void print_sensitivity(const SensitivityRun& r) {
  std::printf("  %s: normalised sensitivities (p/f)(df/dp) of %d modes\n", r.name.c_str(),
              static_cast<int>(r.frequencies_hz.size()));
  for (std::size_t j = 0; j < r.parameters.size(); ++j) {
    std::printf("    P%-3zu %-36s = %.6g %s\n", j + 1, r.parameters[j].c_str(),
                r.values(static_cast<Index>(j)), r.units[j].c_str());
  }
  std::printf("    mode  frequency_hz  dir  eff.mass ");
  for (std::size_t j = 0; j < r.parameters.size(); ++j) {
    char label[24];  // "P<j>"; "P" + std::to_string trips GCC 12 -Wrestrict
    std::snprintf(label, sizeof label, "P%zu", j + 1);
    std::printf("  %8s", label);
  }
  std::printf("\n");
  for (Index i = 0; i < r.frequencies_hz.size(); ++i) {
    bool repeated = false;
    for (const auto& cl : r.clusters) {
      for (int k : cl) repeated |= k == i;
    }
    const int d = r.dominant[static_cast<std::size_t>(i)];
    const double frac = r.free_mass(d) > 0 ? r.effective_mass(i, d) / r.free_mass(d) : 0.0;
    std::printf("    %4d  %12.5f  %-3s  %5.3f%s   ", static_cast<int>(i + 1), r.frequencies_hz(i),
                direction_name(d), frac, repeated ? "*" : " ");
    for (Index j = 0; j < r.normalised.cols(); ++j) std::printf("  %8.4f", r.normalised(i, j));
    std::printf("\n");
  }
  std::printf(
      "    (dir: direction of the largest effective mass, eff.mass: its fraction of the "
      "free mass; *: repeated eigenvalue)\n");
  for (const auto& w : r.warnings) std::printf("    %s\n", w.c_str());
}

}  // namespace tmdfe::study::detail
