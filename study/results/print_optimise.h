#pragma once
/// \file Summary tables of optimise analyses and of the bar absorbers (internal to
/// study/results/).
#include <vector>

#include "study/analyses/optimise/run_optimise.h"

namespace tmdfe::study::detail {

/// Per method its status and design, the objective before and after, the design table, the
/// outputs' RMS before and after; then the placement, the reduction check (a loud warning at
/// an FRF error >= 1 %) and the rigid vs flexible table, when the run has them.
void print_optimise(const OptimiseRun& o);

/// Each bar absorber's length, tip mass and frequencies by formula, Rayleigh and FE (nothing
/// when there are none).
void print_bars(const std::vector<BarReport>& bars);

}  // namespace tmdfe::study::detail
