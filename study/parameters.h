#pragma once
/// \file Case parameters (ParameterDef) resolved on a built model to fem::ModelParameters,
/// and the eigen problem of a case at a parameter vector (sensitivity and update analyses).
#include <vector>

#include "fem/parameters.h"
#include "study/build_model.h"
#include "study/case.h"

namespace tmdfe::study {

/// One fem::ModelParameter per definition, in order. Throws InputError at the definition
/// for a target with no elements, a property that does not apply to it (e.g. thickness of a
/// beam region, depth of a round bar), or a parameter whose value is 0.
std::vector<fem::ModelParameter> resolve_parameters(const Case& c, const BuiltModel& m,
                                                    const std::vector<ParameterDef>& defs);

}  // namespace tmdfe::study
