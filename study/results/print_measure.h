#pragma once
/// \file Summary lines of the measurement analyses (internal to study/results/).
#include "study/analyses/run_measure.h"

namespace tmdfe::study::detail {

/// "<name>: simulated N samples × C channels at fs Hz (T s)".
void print_simulate(const SimulateRun& sim);
/// The line solves and condition, then the identified tones (component, Hz, amplitude, phase).
void print_identify(const IdentifyRun& id);
/// The filter band, then band RMS and running-speed amplitude before/after per channel.
void print_evaluate(const EvaluateRun& ev);

}  // namespace tmdfe::study::detail
