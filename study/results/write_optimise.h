#pragma once
/// \file Result entries of optimise analyses and the bar absorbers (internal to
/// study/results/; docs/results.md, "optimise").
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "study/analyses/run_case.h"

namespace tmdfe::study::detail {

/// Adds each optimise run to results.json (`j[name]`, `list`), with its reduction, placement
/// and rigid-frame sections when it has them, and the bar absorbers' estimates against FE
/// (`j["bar_absorbers"]`) when the model has any.
void write_optimise_results(const RunResults& r, nlohmann::json& j, nlohmann::json& list);

/// Writes `<name>_robustness.csv` of each optimise run (before/after/ratio per scenario and
/// output on the check grid) at path(file name), records it in j[name]["files"], and returns
/// the file names.
std::vector<std::string> write_optimise_files(
    const RunResults& r, const std::function<std::filesystem::path(const std::string&)>& path,
    nlohmann::json& j);

}  // namespace tmdfe::study::detail
