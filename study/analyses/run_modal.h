#pragma once
/// \file The modal analysis: lowest n modes or all modes in a band, with the Sturm proof,
/// participation factors and effective masses.
#include <string>

#include "solver/modal_solver.h"
#include "study/build/system.h"

namespace tmdfe::study {

struct ModalRun {
  std::string name;
  solver::ModalResult result;
  Matrix modes_full;         ///< n_full × n_modes, expanded through the constraints
  Matrix participation;      ///< n_modes × 6 (x y z rx ry rz about the centre of mass)
  Matrix effective_mass;     ///< participation², n_modes × 6 (kg, kg·m²)
  double seconds = 0.0;
};

/// Runs one modal analysis. Throws NumericalError (eigen not converged, missed modes) or
/// InputError (a mechanism found while solving, named at its case position).
ModalRun run_modal(const AnalysisDef& a, const BuiltModel& m, const System& s, const Log& log);

}  // namespace tmdfe::study
