#pragma once
/// \file `tmdfe run --dry-run`: what a run would do, after the same validation as a run, with
/// nothing solved and nothing written.
#include <string>
#include <vector>

#include "study/build/validate.h"
#include "study/case/case.h"

namespace tmdfe::cli {

/// Prints the case title, the model size (nodes, elements, DOF, free DOF), each analysis in
/// the order it would run with its type and size estimate, the memory limit, and the output
/// folder that would be written.
void print_dry_run(const study::Case& c, const study::BuiltModel& m, const study::System& s,
                   const std::vector<study::SizeEstimate>& estimates,
                   const study::Limits& limits, const std::string& out_dir);

/// Throws InputError "output folder <dir>: <reason>" unless `dir` is a writable folder or can
/// be created (its nearest existing ancestor is a writable folder): `tmdfe simulate -o`.
void check_record_folder(const std::string& dir);

}  // namespace tmdfe::cli
