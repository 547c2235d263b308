/// \file `tmdfe run` summary of update analyses.
#include "study/results/print_update.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "common/format.h"

namespace tmdfe::study::detail {

void print_update(const UpdateRun& u) {
  const inverse::UpdatingResult& r = u.result;
  std::printf("  %s: model updating, %s, %d iterations, %d model evaluations (%.2f s)\n",
              u.name.c_str(), r.status.c_str(), r.iterations, r.n_evaluations, u.seconds);
  std::printf("    parameter                        start       updated   change %%  unit\n");
  for (std::size_t k = 0; k < u.parameters.size(); ++k) {
    const Index i = static_cast<Index>(k);
    std::printf("    %-28s %11.5g  %12.6g  %8.2f  %s%s\n", u.parameters[k].c_str(), r.start[i],
                r.solution[i], 100.0 * (r.solution[i] - r.start[i]) / r.start[i],
                u.units[k].c_str(),
                std::find_if(r.at_bounds.begin(), r.at_bounds.end(),
                             [&](const std::string& b) {
                               return b.rfind(u.parameters[k] + "=", 0) == 0;
                             }) != r.at_bounds.end()
                    ? "  (at a bound)"
                    : "");
  }
  std::printf(
      "    target               measured Hz   mode  before Hz  error %%   mode   after Hz"
      "  error %%   MAC\n");
  for (std::size_t j = 0; j < u.targets.size(); ++j) {
    const Index i = static_cast<Index>(j);
    std::printf("    %-20s %11.4f  %5d %10.4f %8.3f  %5d %10.4f %8.3f", u.targets[j].c_str(),
                u.measured_hz[i], static_cast<int>(r.mode_start[j] + 1), r.frequency_start_hz[i],
                r.error_start_percent[i], static_cast<int>(r.mode[j] + 1), r.frequency_hz[i],
                r.error_percent[i]);
    if (std::isfinite(r.shape_mac[i])) std::printf("  %5.3f", r.shape_mac[i]);
    std::printf("\n");
  }
  if (u.matched) {
    std::printf("    matched: every |error| < %g %%\n", u.tolerance_percent);
  } else {
    std::vector<std::string> which;
    for (Index j : u.unmatched) which.push_back(u.targets[j]);
    std::printf("    NOT matched within %g %%: %s\n", u.tolerance_percent, join(which).c_str());
  }
}

}  // namespace tmdfe::study::detail
