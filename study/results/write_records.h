#pragma once
/// \file Simulated records as measurement CSV files: in the results folder (simulate
/// analyses) and where the case's measurements expect them (`tmdfe simulate`).
#include <filesystem>
#include <vector>

#include "signal/time_history.h"
#include "study/analyses/run_measure.h"

namespace tmdfe::study {

/// Writes "time_s,<columns…>" with 8 significant digits (a 24-bit recorder's resolution; keeps
/// the shipped records small — signal::write_time_history_csv writes 17).
void write_record_csv(const std::filesystem::path& p, const signal::TimeHistory& th);

/// Writes each simulated record as its measurement's CSV: to the measurement's file, or with
/// that file name into `dir` when dir is not empty. All records are written to temporary
/// files first and renamed at the end. Returns the paths written.
std::vector<std::filesystem::path> write_records(const std::vector<SimulateRun>& runs,
                                                 const std::filesystem::path& dir);

}  // namespace tmdfe::study
