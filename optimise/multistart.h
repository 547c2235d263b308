#pragma once
/// \file Multi-start Ipopt: one solve per start point, the best feasible design kept, every
/// start's outcome reported; and deterministic space-filling start points in a box.
#include <string>
#include <vector>

#include "optimise/design_result.h"
#include "optimise/ipopt_adapter.h"
#include "optimise/problem.h"

namespace tmdfe::optimise {

/// A start of a multi-start run.
struct StartPoint {
  std::string label;  ///< e.g. "case", "den_hartog", "halton 3"
  Vector x;           ///< the solution variables (n_solution_variables), problem units
};

/// What one start gave.
struct StartOutcome {
  std::string label;
  DesignStatus status = DesignStatus::failed;
  double objective = 0;  ///< DesignResult::objective (at the design, or at the last iterate)
  int iterations = 0;
  int evaluations = 0;           ///< value_evaluations + gradient_evaluations
  int value_evaluations = 0;     ///< DesignResult::n_objective_evaluations
  int gradient_evaluations = 0;  ///< DesignResult::n_gradient_evaluations
  bool feasible_start = false;   ///< DesignResult::start_feasible
  double start_objective = 0;    ///< DesignResult::start_objective (NaN when not evaluated)
  bool ended_worse = false;      ///< DesignResult::ended_worse
  std::string message;           ///< DesignResult::message
  Vector design;                 ///< DesignResult::design (empty when not solved)
  double seconds = 0;
};

struct MultiStartResult {
  /// The lowest-objective solved result (ties: the earlier start); when none solved, the
  /// first start's result with its message prefixed by "multi-start: none of N starts gave a
  /// design; first start: ".
  DesignResult best;
  int best_index = -1;  ///< into starts; −1 when no start solved
  std::vector<StartOutcome> starts;
  int total_value_evaluations = 0;     ///< Σ value_evaluations
  int total_gradient_evaluations = 0;  ///< Σ gradient_evaluations
  double seconds = 0;                  ///< wall time of the whole run
  bool ok() const { return best.ok(); }
};

/// Solves from every start (each clipped into the bounds and completed by Problem::complete,
/// e.g. the epigraph bound t) with solve_ipopt(problem, options, start). Exceptions from the
/// problem other than RejectedPoint propagate (a model error is an error at any start).
MultiStartResult solve_multistart(Problem& problem, const std::vector<StartPoint>& starts,
                                  const IpoptOptions& options);

/// n points strictly inside the box [lower, upper] (finite bounds), deterministic for a seed:
/// the scrambled Halton sequence (index 1..n; bases the first primes; each digit position of
/// each dimension permuted by a seeded random permutation fixing 0, after Braaten & Weller,
/// J. Comput. Phys. 33 (1979) 249), hand-written since NLopt's Sobol generator is not public
/// API. The unit coordinate u ∈ (0, 1) maps linearly (x = l + u (h − l)) or, for a log
/// transform (transforms[i]; linear when transforms is empty), geometrically
/// (x = l (h/l)^u, needs l > 0). Throws InputError for an infinite or empty box, or a log
/// dimension with l ≤ 0.
std::vector<Vector> space_filling_points(const Vector& lower, const Vector& upper, int n,
                                         unsigned seed,
                                         const std::vector<VariableTransform>& transforms = {});

/// space_filling_points over the problem's solution variables (its bounds and transforms),
/// labelled "<prefix> 1" … "<prefix> n".
std::vector<StartPoint> space_filling_starts(const Problem& problem, int n, unsigned seed,
                                             const std::string& prefix = "space-filling");

}  // namespace tmdfe::optimise
