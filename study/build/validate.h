#pragma once
/// \file The one validation pass that `tmdfe check` and `tmdfe run` share (app/main.cpp calls
/// the same steps for both): what read_case cannot check alone, once the model exists, and
/// the size and work estimates that refuse what cannot fit in memory before it is built.
#include <string>
#include <vector>

#include "study/build/system.h"

namespace tmdfe::study {

/// Resource limits of a run (the --max-memory option of tmdfe).
struct Limits {
  double max_memory_bytes = 0;  ///< 0: the machine's memory (physical, or the cgroup limit)
  /// max_memory_bytes, or the machine's memory when it is 0.
  double memory_limit() const;
  /// "15.6 GB (the machine's memory; raise it with --max-memory)" or "2 GB (--max-memory)".
  std::string describe() const;
};

/// The memory a model or an analysis is estimated to need, and what it is made of.
struct SizeEstimate {
  std::string what;   ///< "the model" or the analysis name
  double bytes = 0;   ///< estimated peak memory (B); a lower estimate, so that it never
                      ///< refuses what fits
  std::string basis;  ///< "1e+09 beam elements, 6e+09 DOF", "200 points x 120 DOF", ...
};

/// The model's size from the case alone (members' elements, platforms' element sizes, bodies
/// and absorbers), before anything is meshed: InputError at the largest contributor when its
/// estimate exceeds limits.memory_limit(). Gmsh meshes count once read (check_analyses).
SizeEstimate check_model_size(const Case& c, const Limits& limits);

/// The checks that need the built model, for every part of the case whether an analysis
/// uses it or not: every load set resolved on the model (points, shells, absorber nodes),
/// every output point, `modes` at most the free DOF, the model parameters (check_parameters),
/// and each analysis's memory estimate against the limit (InputError at the analysis).
/// Returns the estimates (the model's first).
std::vector<SizeEstimate> validate_model(const Case& c, const BuiltModel& m, const System& s,
                                         const Limits& limits);

/// "1.5 GB", "320 MB", "12 kB".
std::string format_bytes(double bytes);

}  // namespace tmdfe::study
