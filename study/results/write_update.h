#pragma once
/// \file Result entries and files of update analyses (internal to study/).
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "common/atomic_output.h"
#include "study/analyses/run_case.h"

namespace tmdfe::study::detail {

/// Adds each update run to results.json (`j[name]`, `list`) and stages its
/// `<name>_updated.yaml` snippet in `out` (names appended to `names`).
void write_update_results(const RunResults& r, AtomicOutput& out, nlohmann::json& j,
                          nlohmann::json& list, std::vector<std::string>& names);

}  // namespace tmdfe::study::detail
