#pragma once
/// \file Derivative-free baseline: NLopt's Nelder–Mead simplex (LN_NELDERMEAD, the method of
/// MATLAB's fminsearch the study used) on the same Problem, over its solution variables
/// (auxiliary ones, e.g. an epigraph bound, eliminated). Bounds are NLopt's own (NLopt's
/// Nelder–Mead honours them); constraints enter by a quadratic exterior penalty
/// (Problem::penalised).
#include "optimise/design_result.h"
#include "optimise/problem.h"

namespace tmdfe::optimise {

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

/// Minimises problem.penalised(p, ρ) over the bounds from the solution part of
/// problem.start(). The result's objective is Problem::objective_at the design (unpenalised);
/// n_objective_evaluations counts NLopt's calls. Rethrows an exception raised in the
/// objective.
DesignResult solve_nelder_mead(Problem& problem, const NelderMeadOptions& options = {});

}  // namespace tmdfe::optimise
