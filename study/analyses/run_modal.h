#pragma once
/// \file The modal analysis: lowest n modes or all modes in a band, with the Sturm proof,
/// participation factors and effective masses.
#include <string>
#include <vector>

#include "solver/distributed_solver.h"
#include "solver/modal_solver.h"
#include "study/build/system.h"

namespace tmdfe::study {

struct ModalRun {
  std::string name;
  solver::ModalResult result;
  Matrix modes_full;         ///< n_full × n_modes, expanded through the constraints
  Matrix participation;      ///< n_modes × 6 (x y z rx ry rz about the centre of mass)
  Matrix effective_mass;     ///< participation², n_modes × 6 (kg, kg·m²)
  /// Per mode: a rigid-body mode (|f| below 1e-4 Hz, allowed by allow_rigid_modes), whose
  /// frequency is reported as exactly 0 (the solver's ±1e-5 Hz is rounding).
  std::vector<bool> rigid_body;
  /// Self-checks: max |φᵢᵀMφⱼ − δᵢⱼ| and the warnings of every check above its tolerance
  /// (residual, M-orthonormality, Sturm count).
  double orthogonality_error = 0.0;
  std::vector<std::string> warnings;
  double seconds = 0.0;
};

/// Relative residuals above this get a warning line (self-checks).
inline constexpr double kResidualTolerance = 1e-6;

/// Runs one modal analysis. Throws NumericalError (eigen not converged, missed modes) or
/// InputError (a mechanism found while solving, named at its case position). With `backend`
/// (tmdfe run --backend petsc) the eigenproblem is solved there; the checks and the results
/// are the same.
ModalRun run_modal(const AnalysisDef& a, const BuiltModel& m, const System& s, const Log& log,
                   solver::DistributedSolver* backend = nullptr);

}  // namespace tmdfe::study
