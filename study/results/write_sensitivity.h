#pragma once
/// \file Result entries and files of sensitivity analyses (internal to study/results/).
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "common/atomic_output.h"
#include "study/analyses/run_sensitivity.h"

namespace tmdfe::study::detail {

/// Adds each sensitivity run to results.json (`j[name]`, `list`) and stages its
/// `<name>_sensitivity.csv` in `out` (names appended to `names`).
void write_sensitivity_results(const std::vector<SensitivityRun>& runs, AtomicOutput& out,
                               nlohmann::json& j, nlohmann::json& list,
                               std::vector<std::string>& names);

}  // namespace tmdfe::study::detail
