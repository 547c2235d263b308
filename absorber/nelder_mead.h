#pragma once
/// \file Derivative-free baseline: NLopt's Nelder–Mead simplex (LN_NELDERMEAD, the method of
/// MATLAB's fminsearch the study used) on the same DesignProblem. Bounds are NLopt's own
/// (NLopt's Nelder–Mead honours them); constraints enter by a quadratic exterior penalty
/// (DesignProblem::penalised); the peak objective is used with t eliminated (max |y|²).
#include "absorber/design_result.h"
#include "absorber/objective.h"

namespace tmdfe::absorber {

struct NelderMeadOptions {
  double xtol_rel = 1e-9;  ///< on the scaled variables p / typical
  double ftol_rel = 1e-12;
  int max_evaluations = 20000;
  double penalty = 1e4;  ///< ρ of the quadratic penalty
  /// Initial simplex step, relative to each start value (scaled variables).
  double initial_step = 0.1;
  /// A final point whose scaled constraint violation exceeds this is reported infeasible.
  double feasibility_tol = 1e-4;
};

/// Minimises problem.penalised(p, ρ) over the bounds from problem.start(). The result's
/// objective is the unpenalised objective at the design; n_objective_evaluations counts
/// NLopt's calls. Rethrows an exception raised in the objective.
DesignResult optimise_nelder_mead(DesignProblem& problem, const NelderMeadOptions& options = {});

}  // namespace tmdfe::absorber
