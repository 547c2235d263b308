#pragma once
/// \file Summary table of sensitivity analyses (internal to study/results/).
#include "study/analyses/run_sensitivity.h"

namespace tmdfe::study::detail {

/// The parameters P1, P2, ..., then per mode its frequency, dominant direction and effective
/// mass fraction and the normalised sensitivities (p/f)(∂f/∂p) per parameter.
void print_sensitivity(const SensitivityRun& r);

}  // namespace tmdfe::study::detail
