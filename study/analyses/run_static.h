#pragma once
/// \file Linear static analyses of a case: K u = f for force loads, shell pressures and
/// gravity; displacements, reactions at the supports and the equilibrium check.
#include <string>
#include <vector>

#include "solver/distributed_solver.h"
#include "study/build/system.h"

namespace tmdfe::study {

/// A reported displacement component.
struct StaticOutput {
  std::string point;
  int direction = 0;  ///< 0..5 = x y z rx ry rz
  double value = 0;   ///< m or rad
};

/// A reaction on the structure, global axes: of a supported node (its fixed DOFs), or of a
/// mount to ground (the mount's force and moment on its node).
struct NodeReaction {
  std::string node;
  std::string kind;  ///< "support" or "mount"
  Vec6 value = Vec6::Zero();  ///< Fx Fy Fz (N), Mx My Mz (N·m) about the node
};

struct StaticRun {
  std::string name;
  Vector u_full;                 ///< all 6·n_nodes DOFs (m, rad)
  std::vector<StaticOutput> outputs;
  std::vector<NodeReaction> reactions;
  Vec6 applied = Vec6::Zero();   ///< resultant of the applied loads about the origin
  Vec6 reaction_total = Vec6::Zero();  ///< resultant of the reactions about the origin
  double equilibrium_error = 0;  ///< |applied + reactions| / |applied| (forces and moments)
  double max_displacement = 0;   ///< largest translation magnitude (m)
  std::string max_displacement_node;
  double seconds = 0;
};

/// Runs one static analysis. Throws NumericalError if K cannot be factorised. With
/// `backend` the solve K u = f is made there.
StaticRun run_static(const Case& c, const AnalysisDef& a, const BuiltModel& m, const System& s,
                     const Log& log, solver::DistributedSolver* backend = nullptr);

}  // namespace tmdfe::study
