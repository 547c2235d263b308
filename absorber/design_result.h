#pragma once
/// \file The outcome of a design optimisation (Ipopt or Nelder–Mead): a design only when the
/// optimiser succeeded; otherwise a status and a message naming the binding constraints.
#include <string>
#include <vector>

#include "common/error.h"
#include "common/types.h"

namespace tmdfe::absorber {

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
  double objective = 0;             ///< NLP objective (rms: m; peak, h2: m²)
  double constraint_violation = 0;  ///< Ipopt inf_pr (NM: 0)
};

struct DesignResult {
  DesignStatus status = DesignStatus::failed;
  std::string message;  ///< optimiser's own status text + named binding constraints
  /// The design p: filled only when status == solved (never a failed or infeasible point).
  Vector design;
  double objective = 0;  ///< objective at design (t eliminated): rms m, peak m², h2 m²
  Vector constraints;    ///< g at design (or at the last iterate when not solved)
  std::vector<std::string> active_constraints;  ///< within tolerance of a bound (or violated)
  std::vector<std::string> active_bounds;       ///< parameters at a bound ("<name>=lower")
  Vector last_iterate;                          ///< diagnostics only: where the optimiser stopped
  std::vector<IterationRecord> history;
  int iterations = 0;
  int n_objective_evaluations = 0;  ///< value-only response evaluations (NM: all calls)
  int n_gradient_evaluations = 0;   ///< evaluations with adjoint gradient (values included)
  double wall_seconds = 0;
  std::string log;  ///< captured optimiser output (IpoptOptions::capture_output)

  bool ok() const { return status == DesignStatus::solved; }
  /// The design, or throws NumericalError(message) when not solved.
  const Vector& require_design() const {
    if (!ok()) throw NumericalError(message);
    return design;
  }
};

class DesignProblem;

/// Fills result.constraints, active_constraints and active_bounds at x (variables of
/// problem): a constraint is active within tol·g_typical of a bound, or violated; a
/// parameter at a bound within tol·(typical) . Violations are named with their amount.
/// Returns the largest scaled violation (0 when feasible).
double describe_constraints(DesignProblem& problem, const Vector& x, double tol,
                            DesignResult& result);

}  // namespace tmdfe::absorber
