#pragma once
/// \file report.html: one self-contained page (inline SVG, inline style, no script, no
/// network) with the study's story in tables and plots, and each plot as plots/NAME.svg
/// (docs/results.md). Written from the same result structs as results.json, into the
/// staging folder with the other files; byte-identical run to run (no times or dates).
#include <string>
#include <vector>

#include "common/atomic_output.h"
#include "study/analyses/run_case.h"
#include "study/results/report_page.h"

namespace tmdfe::study::detail {

/// Stages report.html and plots/*.svg in `out`; their names are appended to `names`.
void write_report(const Case& c, const BuiltModel& m, const System& s, const RunResults& r,
                  AtomicOutput& out, std::vector<std::string>& names);

/// The sections of the analyses other than modal, harmonic and static (report_sections.cpp).
void report_optimise(const RunResults& r, ReportPage& page);
void report_sensitivity(const RunResults& r, ReportPage& page);
void report_campbell(const RunResults& r, ReportPage& page);
void report_measure(const RunResults& r, ReportPage& page);
void report_update(const RunResults& r, ReportPage& page);

/// The frequency bands the optimise analyses design for ([first, last] of their grid), as
/// shaded bands of the frequency plots.
std::vector<svg::Band> design_bands(const RunResults& r);

}  // namespace tmdfe::study::detail
