#pragma once
/// \file results.json sections of the optimise analysis' reduced design loop, placement and
/// rigid-frame comparison (docs/results.md, "optimise: reduction, placement, compare_rigid").
#include <nlohmann/json.hpp>

#include "study/analyses/optimise/run_optimise.h"

namespace tmdfe::study {

/// Adds "reduction", "placement" and "rigid_comparison" to an optimise analysis' object
/// when the run has them.
void add_optimise_variants_json(const OptimiseRun& run, nlohmann::json& out);

}  // namespace tmdfe::study
