#pragma once
/// \file Result entries and files of Campbell analyses (internal to study/results/).
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "common/atomic_output.h"
#include "study/analyses/run_campbell.h"

namespace tmdfe::study::detail {

/// Adds each Campbell run to results.json (`j[name]`, `list`) and stages its
/// `<name>_campbell.csv` in `out` (names appended to `names`).
void write_campbell_results(const std::vector<CampbellRun>& runs, AtomicOutput& out,
                            nlohmann::json& j, nlohmann::json& list,
                            std::vector<std::string>& names);

}  // namespace tmdfe::study::detail
