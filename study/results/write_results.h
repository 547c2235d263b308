#pragma once
/// \file Result files: results.json (docs/results.md), <analysis>_modes.csv (modes.csv for
/// the analysis named "modal"), <analysis>.vtu with the mode shapes for ParaView and the
/// <analysis>.pvd series of them (write_vtu.h).
/// Everything is staged and moved into the output folder only when all files are written.
#include <filesystem>
#include <string>
#include <vector>

#include "mesh/vtu_writer.h"
#include "study/analyses/run_case.h"

namespace tmdfe::study {

/// How result files are written (options of `tmdfe run`).
struct ResultOptions {
  mesh::VtuOptions vtu;  ///< the .vtu files' format (--vtu ascii|binary|zlib)
};

/// Writes all result files into `dir`; returns the paths written.
std::vector<std::filesystem::path> write_results(const Case& c, const BuiltModel& m,
                                                 const System& s, const RunResults& r,
                                                 const std::filesystem::path& dir,
                                                 const ResultOptions& options = {});

/// Output file stem of an analysis ("modal" → "modes.csv"; others "<name>_modes.csv").
std::string modes_csv_name(const std::string& analysis_name);

}  // namespace tmdfe::study
