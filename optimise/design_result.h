#pragma once
/// \file The outcome of an optimisation (Ipopt or Nelder–Mead): a design only when the
/// optimiser succeeded; otherwise a status and a message naming the binding constraints.
#include <string>
#include <vector>

#include "common/error.h"
#include "common/types.h"

namespace tmdfe::optimise {

class Problem;

enum class DesignStatus {
  solved,      ///< converged (Ipopt: optimal or acceptable; NLopt: tolerance reached)
  infeasible,  ///< the constraints and bounds contradict each other (locally)
  failed,      ///< iteration/evaluation limit, numerical trouble, or a callback error
};

/// "solved", "infeasible", "failed".
const char* to_string(DesignStatus status);

/// One line of the optimiser's history (Ipopt: as its iteration output reports it).
struct IterationRecord {
  int iteration = 0;
  double objective = 0;             ///< NLP objective (absorber design: rms m; peak, h2 m²)
  double constraint_violation = 0;  ///< Ipopt inf_pr (NM: 0)
};

struct DesignResult {
  DesignStatus status = DesignStatus::failed;
  std::string optimiser_message;  ///< the optimiser's own status text
  std::string message;  ///< optimiser_message + (when not solved) the named binding constraints
  /// The solution part of x (Problem::solution): filled only when status == solved (never a
  /// failed or infeasible point).
  Vector design;
  double objective = 0;  ///< Problem::objective_at the design (or at the last iterate)
  Vector constraints;    ///< g at design (or at the last iterate when not solved)
  std::vector<std::string> active_constraints;  ///< within tolerance of a bound (or violated)
  std::vector<std::string> active_bounds;       ///< variables at a bound ("<name>=lower")
  Vector last_iterate;                          ///< diagnostics only: where the optimiser stopped
  std::vector<IterationRecord> history;
  int iterations = 0;
  int n_objective_evaluations = 0;  ///< value-only evaluations (Problem's count; NM: all calls)
  int n_gradient_evaluations = 0;   ///< evaluations with gradient (values included)
  int n_rejected_points = 0;        ///< trial points whose evaluation threw RejectedPoint
  std::string last_rejection;       ///< the last RejectedPoint's message
  double wall_seconds = 0;
  std::string log;  ///< captured optimiser output (IpoptOptions::capture_output)

  bool ok() const { return status == DesignStatus::solved; }
  /// The design, or throws NumericalError(message) when not solved.
  const Vector& require_design() const {
    if (!ok()) throw NumericalError(message);
    return design;
  }
};

/// Fills result.constraints, active_constraints and active_bounds at x (variables of
/// problem): a constraint is active within tol·g_typical of a bound, or violated; a solution
/// variable at a bound within tol·(typical). Violations are named with their amount.
/// Returns the largest scaled violation (0 when feasible).
double describe_constraints(Problem& problem, const Vector& x, double tol, DesignResult& result);

/// Ends a result after describe_constraints: status and message = optimiser_message; the
/// design when solved, otherwise the message names the largest scaled violation and the
/// binding constraints and bounds.
void conclude(DesignResult& result, DesignStatus status, const Vector& design, double violation);

}  // namespace tmdfe::optimise
