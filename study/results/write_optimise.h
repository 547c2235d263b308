#pragma once
/// \file Result entries of optimise analyses and the bar absorbers (internal to
/// study/results/; docs/results.md, "optimise").
#include <nlohmann/json.hpp>

#include "study/analyses/run_case.h"

namespace tmdfe::study::detail {

/// Adds each optimise run to results.json (`j[name]`, `list`), with its reduction, placement
/// and rigid-frame sections when it has them, and the bar absorbers' estimates against FE
/// (`j["bar_absorbers"]`) when the model has any.
void write_optimise_results(const RunResults& r, nlohmann::json& j, nlohmann::json& list);

}  // namespace tmdfe::study::detail
