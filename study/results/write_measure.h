#pragma once
/// \file Result entries and files of the measurement analyses (internal to study/).
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "common/atomic_output.h"
#include "study/analyses/run_case.h"

namespace tmdfe::study::detail {

/// Adds each simulate, identify and evaluate run to results.json (`j[name]`, `list`) and
/// stages its files in `out` (names appended to `names`).
void write_measure_results(const RunResults& r, AtomicOutput& out, nlohmann::json& j,
                           nlohmann::json& list, std::vector<std::string>& names);

}  // namespace tmdfe::study::detail
