#pragma once
/// \file Case (validated structs) → fem::Model: nodes, subdivided members, bodies with
/// their attachment points as rigidly tied nodes, point masses, mounts and supports.
#include <string>
#include <vector>

#include "common/error.h"
#include "fem/model.h"
#include "study/case.h"

namespace tmdfe::study {

/// Where a model node came from in the case file (for error messages about it).
struct NodeOrigin {
  SourceLocation where;
  std::string key_path;  ///< e.g. "nodes.B", "members[2]", "bodies.pump.points.m1"
};

struct BuiltModel {
  fem::Model model;
  std::vector<NodeOrigin> origins;  ///< per mesh node
  /// Beam element index ranges per case member, [first, last).
  std::vector<std::pair<Index, Index>> member_elements;
};

/// Builds the model. Throws InputError for problems only visible once geometry is
/// resolved (e.g. a support on a rigid-body point, a mount between coincident DOFs of
/// one body).
BuiltModel build_model(const Case& c);

/// Resolves a node reference ("A", "pump", "pump.m1") to a mesh node (throws InputError
/// at the reference when unknown).
Index resolve_node(const BuiltModel& m, const PointRef& ref);

}  // namespace tmdfe::study
