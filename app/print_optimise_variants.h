#pragma once
// `tmdfe run` summary lines of the optimise analysis' reduced design loop, placement and
// rigid-frame comparison.
#include "study/analyses/optimise/run_optimise.h"

namespace tmdfe {

/// Prints the reduction check (FRF error, times; a loud warning at >= 1 %), the placement
/// table and the rigid vs flexible table, when the run has them.
void print_optimise_variants(const study::OptimiseRun& o);

}  // namespace tmdfe
