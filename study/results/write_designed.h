#pragma once
/// \file `<name>_designed.yaml`: the absorbers an optimise analysis designed, as a case
/// snippet (an `absorbers:` mapping) that another case includes (`include:`) to build them
/// at their design values (docs/results.md, "optimise"). Internal to study/results/.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "common/atomic_output.h"
#include "study/analyses/run_case.h"

namespace tmdfe::study::detail {

/// The snippet of one optimise run of case `c`: a header comment (case, analysis, objective
/// before, at the start and at the design; no date, so a rerun writes the same bytes) and
/// every designed absorber with its design values — bars: at (the placement's point, else
/// the case's), root when the case gave one, axis, y_reference, section, length, material,
/// loss factor when it is not the material's, elements, tip, damper when > 0; lumped: at,
/// form, mass, directions, k and c per direction. Numbers in their shortest form that reads
/// back to the same double, so the snippet rebuilds the design exactly.
std::string designed_snippet(const Case& c, const OptimiseRun& run);

/// File name of a run's snippet: "<name>_designed.yaml".
std::string designed_file_name(const std::string& analysis_name);

/// Writes the snippet of every optimise run, adds it to `names` and to
/// `j[name]["files"]["designed_yaml"]` (j[name] written before).
void write_designed_snippets(const Case& c, const RunResults& r, AtomicOutput& out,
                             nlohmann::json& j, std::vector<std::string>& names);

}  // namespace tmdfe::study::detail
