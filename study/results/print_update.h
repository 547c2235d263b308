#pragma once
/// \file Summary table of update analyses (internal to study/results/).
#include "study/analyses/run_update.h"

namespace tmdfe::study::detail {

/// Each parameter (start, updated, change, at a bound) and each target (measured, before and
/// after with their modes and errors, MAC), then whether every target matched.
void print_update(const UpdateRun& u);

}  // namespace tmdfe::study::detail
