#pragma once
/// \file The summaries `tmdfe` prints on stdout: the CLI tests and users read them, so the text
/// is part of the interface. One table per analysis, in the order of RunResults' lists.
#include <filesystem>
#include <string>
#include <vector>

#include "study/analyses/run_case.h"

namespace tmdfe::study {

/// `tmdfe run`: the title, the model's size and mass, then each analysis' table.
void print_summary(const Case& c, const BuiltModel& m, const System& s, const RunResults& r);

/// `tmdfe run`'s last line: the wall time (s), the output folder and the files written there.
void print_files_written(double seconds, const std::string& dir,
                         const std::vector<std::filesystem::path>& files);

/// `tmdfe simulate`: the title, a line per simulated record and the record files written.
void print_simulate_summary(const Case& c, const std::vector<SimulateRun>& runs,
                            const std::vector<std::filesystem::path>& files);

/// `tmdfe check`: "<case>: ok (nodes, free DOF, analyses)".
void print_check_summary(const std::string& case_path, const Case& c, const BuiltModel& m,
                         const System& s);

}  // namespace tmdfe::study
