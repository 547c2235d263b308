#pragma once
/// \file Whole-document passes over results.json before it is written: the wall-clock timings
/// moved out into timings.json (so that results.json is byte-identical run to run), and the
/// check that no number in it is a NaN or an infinity.
#include <nlohmann/json.hpp>

namespace tmdfe::study::detail {

/// Whether a results.json key holds a wall-clock timing: any key containing "seconds"
/// ("seconds", "assembly_seconds", "seconds_per_evaluation_full", ...) and "speedup".
bool is_timing_key(const std::string& key);

/// Removes every timing (is_timing_key) from `results` and returns them in a document of the
/// same shape: the same object keys leading to each timing, arrays kept at their length with
/// null where an element holds no timing. Objects without timings are left out.
nlohmann::json split_timings(nlohmann::json& results);

/// Throws NumericalError naming the first number of `results` that is a NaN or an infinity
/// ("results.json: modal.modes[0].relative_residual is nan"). Values meant to be absent are
/// written as null by the writers, never as NaN.
void check_finite(const nlohmann::json& results);

}  // namespace tmdfe::study::detail
