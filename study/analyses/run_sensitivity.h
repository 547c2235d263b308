#pragma once
/// \file The `sensitivity` analysis: ∂f/∂p of the case's lowest modes for each model
/// parameter (study/parameters.h), raw and normalised (p/f)(∂f/∂p), with repeated
/// eigenvalues detected and reported.
#include <string>
#include <vector>

#include "study/build/system.h"

namespace tmdfe::study {

struct SensitivityRun {
  std::string name;
  std::vector<std::string> parameters, units;  ///< per parameter
  Vector values;                               ///< p (SI) per parameter
  Vector frequencies_hz;                       ///< per mode
  Matrix effective_mass;                       ///< n_modes × 6 (x y z rx ry rz, about the CG)
  Vector free_mass;                            ///< the 6 rigid-body masses of the free DOFs
  std::vector<int> dominant;  ///< per mode: direction 0..5 of largest effective mass
  Matrix raw;                 ///< ∂f/∂p (Hz per unit p), n_modes × n_params
  Matrix normalised;          ///< (p/f)(∂f/∂p), dimensionless; 0 for a mode at f ≈ 0
  /// Repeated eigenvalues: 0-based mode indices of each cluster. Within a cluster a column of
  /// raw/normalised holds the sorted slopes of the branches that split off under that
  /// parameter alone (a subspace derivative), not values belonging to individual modes.
  std::vector<std::vector<int>> clusters;
  std::vector<std::string> warnings;  ///< one line per cluster
  double seconds = 0.0;
};

/// Resolves the analysis' parameters on the built model (InputError at a bad definition),
/// solves the lowest modes of `s` and their sensitivities. NumericalError when the modal
/// solve fails.
SensitivityRun run_sensitivity(const Case& c, const AnalysisDef& a, const BuiltModel& m,
                               const System& s, const Log& log);

}  // namespace tmdfe::study
