#pragma once
/// \file `type: update` analyses: model parameters fitted by Ipopt least squares
/// (inverse/model_updating.h) so that the case's modes match measured frequencies. Each
/// evaluation rebuilds the system at p (study/parameters.h: the case's model with the
/// parameters set, assembled, reduced with the case's constraints), solves the lowest `modes`
/// modes and their sensitivities. Targets pair by dominant direction and order, or by MAC with
/// a measured shape; modes are tracked by MAC (plain, on the reduced DOFs) between iterates.
#include <string>
#include <vector>

#include "inverse/model_updating.h"
#include "study/build/system.h"

namespace tmdfe::study {

struct UpdateRun {
  std::string name;
  std::vector<std::string> parameters;  ///< fem::ModelParameter names
  std::vector<std::string> units;       ///< SI units
  /// The parameter as the analysis names it ("section: edge, property: h") and where its
  /// value lives in a case file ("sections.edge.h"), for the snippet file.
  std::vector<std::string> definitions, case_keys;
  Vector lower, upper;
  std::vector<std::string> targets;  ///< "z #1", "x #2", "shape (4 values)"
  Vector measured_hz, weights;
  inverse::UpdatingResult result;
  double tolerance_percent = 1;
  bool matched = false;          ///< every |error| < tolerance_percent
  std::vector<Index> unmatched;  ///< targets at or above the tolerance
  std::string snippet;           ///< the text of <name>_updated.yaml
  double seconds = 0;
};

/// Runs one update analysis. Throws InputError at a parameter whose value in the case lies
/// outside its bounds (before any solve), NumericalError (prefixed with the analysis name)
/// when the fit fails (inverse::update_parameters). Not matching within the tolerance is a
/// result (matched = false, unmatched listed), not an error.
UpdateRun run_update(const Case& c, const AnalysisDef& a, const BuiltModel& m, const System& s,
                     const Log& log);

/// The snippet file's text: each parameter's definition, updated value and case key.
std::string update_snippet(const UpdateRun& run, const std::string& case_file);

}  // namespace tmdfe::study
