#pragma once
/// \file Summary table of Campbell analyses (internal to study/results/).
#include "study/analyses/run_campbell.h"

namespace tmdfe::study::detail {

/// The rotor and speed range, per tracked mode its frequency and damping at the first and
/// last speed and its whirl, then the critical speeds (order, mode, speed, whirl).
void print_campbell(const CampbellRun& r);

}  // namespace tmdfe::study::detail
