#pragma once
/// \file The outcome of an optimisation (Ipopt, Nelder–Mead, NLopt's global methods): a design
/// only when the optimiser succeeded (or, by default, when it failed but evaluated a feasible
/// point, which is then reported with a warning); otherwise a status and a message naming the
/// binding constraints. The binding report lists every active constraint and every variable
/// at a bound with its multiplier.
#include <limits>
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

/// A constraint or a solution variable near one of its bounds (or, in
/// DesignResult::constraint_slacks, an inactive constraint and its nearer finite bound).
struct BindingEntry {
  std::string name;  ///< constraint or variable name
  /// "lower" or "upper": which bound; "equal" for an equality constraint (g_L = g_U).
  std::string kind;
  double value = 0;  ///< g_i or x_i at the design (problem units)
  double bound = 0;  ///< the bound's value (problem units)
  /// The Lagrange multiplier in problem units (objective units per unit of the constraint or
  /// variable): relaxing the bound by δ lowers the optimal objective by ≈ multiplier·δ, so at
  /// a KKT point it is ≥ 0 for "lower" and "upper" ("equal": the signed Ipopt multiplier λ of
  /// \f$ L = f + \lambda g \f$, i.e. raising the value by δ changes the objective by ≈ −λδ).
  /// NaN where no multiplier is known: Nelder–Mead and NLopt results, and an Ipopt result whose
  /// design is not Ipopt's end point (the best point evaluated, DesignResult::ended_worse).
  double multiplier = std::numeric_limits<double>::quiet_NaN();
  /// Distance to the bound in problem units, ≥ 0 when satisfied (upper: bound − value,
  /// lower: value − bound), < 0 when violated.
  double slack = 0;
};

/// Tolerances of the binding report (describe_constraints).
struct BindingOptions {
  /// A constraint is active within active_tol·g_typical of a bound (or violated beyond it).
  double active_tol = 1e-6;
  /// A solution variable is at a bound when |x − bound| ≤ bound_tol·(x_upper − x_lower); for an
  /// infinite span (a bound ≥ 1e19 in magnitude), bound_tol·x_typical.
  double bound_tol = 1e-4;
};

/// Multipliers in problem units and Ipopt's sign convention (the Lagrangian
/// \f$ f + \lambda^T g - z_L^T (x - x_L) + z_U^T (x - x_U) \f$; z_L, z_U ≥ 0), as the Ipopt
/// adapter unscales them: \f$ \lambda_i = \hat\lambda_i f_{typ} / g_{typ,i} \f$ and
/// \f$ z_i = \hat z_i f_{typ} / (dx_i/d\hat x_i) \f$ (see ipopt_adapter.h).
struct Multipliers {
  Vector lambda;   ///< per constraint (n_constraints)
  Vector z_lower;  ///< per variable (n_variables)
  Vector z_upper;  ///< per variable
};

struct DesignResult {
  DesignStatus status = DesignStatus::failed;
  std::string optimiser_message;  ///< the optimiser's own status text
  /// optimiser_message, then the warnings ("; "-separated), then (when not solved) the named
  /// binding constraints.
  std::string message;
  /// Sentences a user must read beside the design: e.g. "Ipopt ended at 3.97e-07, worse than
  /// the best feasible point it evaluated (2.73e-07); the best point is reported", or the
  /// Ipopt failure under which a feasible best point was accepted.
  std::vector<std::string> warnings;
  /// The solution part of x (Problem::solution): filled only when status == solved (never a
  /// failed or infeasible point).
  Vector design;
  double objective = 0;  ///< Problem::objective_at the design (or at the last iterate)
  Vector constraints;    ///< g at design (or at the last iterate when not solved)
  std::vector<std::string> active_constraints;  ///< within tolerance of a bound (or violated)
  std::vector<std::string> active_bounds;       ///< variables at a bound ("<name>=lower")
  /// Every active constraint (in order), then every solution variable at a bound: the same
  /// names as active_constraints and active_bounds, with values, bounds, multipliers, slacks.
  std::vector<BindingEntry> binding;
  /// Every inactive constraint with a finite bound, against its nearer bound (slack > 0).
  std::vector<BindingEntry> constraint_slacks;
  /// Multipliers at Ipopt's end point (problem units; empty for other optimisers).
  Multipliers multipliers;
  Vector last_iterate;  ///< diagnostics only: where the optimiser stopped
  /// Problem::objective_at the optimiser's own end point (last_iterate); NaN when unknown.
  double final_objective = std::numeric_limits<double>::quiet_NaN();
  /// The design is not the optimiser's end point but a better (or, the end point being
  /// infeasible, the best) feasible point it evaluated; see best_source and warnings.
  bool ended_worse = false;
  /// Where the design comes from: "final" (the optimiser's end point), "iterate" (another point
  /// it evaluated) or "start" (the start point); empty without a design.
  std::string best_source;
  /// The objective at the start (Problem::objective_at its solution part) and whether the start
  /// is feasible (Ipopt: within IpoptOptions::feasibility_tol); NaN / false when not evaluated.
  double start_objective = std::numeric_limits<double>::quiet_NaN();
  bool start_feasible = false;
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

/// Fills result.constraints, active_constraints, active_bounds, binding and
/// constraint_slacks at x (variables of problem) by the rules of BindingOptions; violations
/// are named with their amount. Multipliers come from `multipliers` (NaN when null or empty).
/// Returns the largest scaled violation of the constraints (0 when feasible).
double describe_constraints(Problem& problem, const Vector& x, const BindingOptions& options,
                            DesignResult& result, const Multipliers* multipliers = nullptr);
/// describe_constraints with active_tol = tol and the default bound_tol, no multipliers.
double describe_constraints(Problem& problem, const Vector& x, double tol, DesignResult& result);

/// Ends a result after describe_constraints: status and message = optimiser_message and the
/// warnings; the design when solved, otherwise the message names the largest scaled violation
/// and the binding constraints and bounds.
void conclude(DesignResult& result, DesignStatus status, const Vector& design, double violation);

}  // namespace tmdfe::optimise
