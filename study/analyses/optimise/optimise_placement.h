#pragma once
/// \file Mounting-point choice of the optimise analysis (`placement:`): rank the candidate
/// points by the baseline response along each bar's working direction, or design every
/// combination and keep the best objective. A placement moves the bars' specs (their mount
/// and root); the design is then posed again on the same baseline.
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "study/analyses/optimise/optimise_setup.h"

namespace tmdfe::study::detail {

using Placement = std::vector<std::pair<std::string, std::string>>;  ///< bar → point

/// The designed bars' specs (OptimiseInputs::specs) with the mounts of `at`: the mount node
/// of each point in the baseline, the root at that point (or where the case put the bar's
/// root). Bars not in `at` keep their mounts.
std::vector<absorber::BarAbsorberSpec> placed_specs(const OptimiseInputs& in, const Placement& at);

/// rank: per placed bar, every candidate's baseline |u · working direction| per design
/// frequency on the flexible baseline; the largest RMS over the frequencies wins. The working
/// direction is the tuned bending plane's tip motion (bar y, or bar z for plane 2).
PlacementReport rank_placement(const OptimiseInputs& in);

/// enumerate: `design(specs)` returns the objective of the design with the bars at `specs`
/// (throws NumericalError when the optimiser fails, which is recorded and skipped). Throws
/// NumericalError when every combination fails.
PlacementReport enumerate_placement(
    const OptimiseInputs& in,
    const std::function<double(const std::vector<absorber::BarAbsorberSpec>&)>& design,
    const Log& log, const std::string& name);

}  // namespace tmdfe::study::detail
