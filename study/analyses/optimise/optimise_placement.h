#pragma once
/// \file Mounting-point choice of the optimise analysis (`placement:`): rank the candidate
/// points by the baseline response along each bar's working direction, or design every
/// combination and keep the best objective.
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "study/analyses/optimise/optimise_setup.h"

namespace tmdfe::study::detail {

using Placement = std::vector<std::pair<std::string, std::string>>;  ///< bar → point

/// A copy of the case with the bars mounted at the given points (their `at`).
Case placed_case(const Case& c, const Placement& at);

/// Unit vector of a bar's working direction: its tuned bending plane's tip motion (the
/// y_reference direction made normal to the axis, or axis × that for plane z).
Vec3 working_direction(const AbsorberDef& a);

/// rank: per placed bar, every candidate's baseline |u · working direction| per design
/// frequency on `setup`'s baseline; the largest RMS over the frequencies wins.
PlacementReport rank_placement(const Case& c, const OptimiseAnalysisDef& d,
                               const DesignSetup& setup);

/// enumerate: `design(case)` returns the objective of the design on that case (throws
/// NumericalError when the optimiser fails, which is recorded and skipped). Throws
/// NumericalError when every combination fails.
PlacementReport enumerate_placement(const Case& c, const OptimiseAnalysisDef& d,
                                    const std::function<double(const Case&)>& design,
                                    const Log& log, const std::string& name);

}  // namespace tmdfe::study::detail
