#pragma once
/// \file Ipopt adapter for a Problem: exact first derivatives, a limited-memory or the
/// problem's exact Hessian, scaling and per-variable transforms (linear or log), warm start
/// from the problem's or a given start point, iteration history, best-point tracking (never a
/// design worse than a feasible point Ipopt evaluated, the start included), multipliers in
/// problem units, and no exception ever crossing Ipopt (callbacks catch, store, return false;
/// rethrown after the solve). The only place Ipopt is used; no physics inside.
///
/// Posed problem: \f$ \hat x_i = x_i / s_i \f$ (linear) or \f$ \ln(x_i / s_i) \f$ (log,
/// Problem::transform), s = x_typical (1 with IpoptScaling::none); \f$ \hat f = f / f_{typ} \f$,
/// \f$ \hat g = g / g_{typ} \f$. Chain rule with \f$ d_i = dx_i/d\hat x_i \f$ (s_i or x_i):
/// \f$ \nabla_{\hat x} \hat f = D \nabla f / f_{typ} \f$, \f$ \hat J = G^{-1} J D \f$, and the
/// exact Hessian \f$ D \nabla^2 L D + \mathrm{diag}(d''_i \, \partial_i L) \f$ with
/// \f$ d''_i = d^2x_i/d\hat x_i^2 \f$ (0 or x_i; the first-derivative term of the chain rule,
/// for which eval_h also evaluates ∇f and J at the point).
/// Multipliers: Ipopt's KKT condition \f$ \nabla \hat f + \hat J^T \hat\lambda - \hat z_L +
/// \hat z_U = 0 \f$, multiplied by \f$ f_{typ} D^{-1} \f$, is the problem's
/// \f$ \nabla f + J^T \lambda - z_L + z_U = 0 \f$ with \f$ \lambda_i = \hat\lambda_i f_{typ} /
/// g_{typ,i} \f$ and \f$ z_i = \hat z_i f_{typ} / d_i \f$ (Ipopt's own gradient-based scaling is
/// undone by Ipopt before finalize_solution).
#include <functional>
#include <optional>

#include "optimise/design_result.h"
#include "optimise/problem.h"

namespace tmdfe::optimise {

/// Scaling. The adapter itself poses x̂ = x/x_typical (ln(x/x_typical) for a log variable),
/// f̂ = f/f_typical, ĝ = g/g_typical (the Problem's typical magnitudes, e.g. a design model's
/// parameter typicals, f and g at the start); Ipopt's gradient-based scaling (f̂, ĝ scaled down
/// where a start gradient entry exceeds 100) may act on top.
enum class IpoptScaling {
  typical_and_gradient,  ///< typical magnitudes, then Ipopt's gradient-based scaling
  typical,               ///< typical magnitudes only
  none,  ///< values as they are (a problem already posed in O(1) variables; tests of scaling)
};

enum class IpoptHessian {
  limited_memory,  ///< L-BFGS from the gradients (limited_memory_max_history pairs)
  exact,           ///< Problem::hessian (e.g. Gauss–Newton for least squares)
};

/// Ipopt's derivative checker at the start point (output in the log when captured).
enum class IpoptDerivativeTest {
  none,
  first_order,   ///< gradient and constraint Jacobian
  second_order,  ///< also the Hessian
};

/// Ipopt's "acceptable" stop: the iterate is accepted once for `iterations` iterations in a
/// row the scaled optimality error stays below `tol` and the objective changes by less than
/// `objective_change_tol` (relative).
struct IpoptAcceptableStop {
  double tol = 1e-6;
  int iterations = 15;
  double objective_change_tol = 1e20;
};

struct IpoptOptions {
  int print_level = 0;  ///< 0 quiet; 5 Ipopt's progress lines on stdout
  double tol = 1e-9;    ///< Ipopt tol (on the scaled problem)
  int max_iter = 500;
  IpoptScaling scaling = IpoptScaling::typical_and_gradient;
  IpoptHessian hessian = IpoptHessian::limited_memory;
  int limited_memory_max_history = 10;
  /// Unset: Ipopt's own acceptable-stop options are left alone.
  std::optional<IpoptAcceptableStop> acceptable;
  IpoptDerivativeTest derivative_test = IpoptDerivativeTest::none;
  double derivative_test_tol = 1e-4;
  /// Capture Ipopt's output (at capture_level, Ipopt's J_* scale 0–12) into result.log.
  bool capture_output = false;
  int capture_level = 4;
  /// A constraint is reported active when within this of its bound (relative to g_typical).
  double active_tol = 1e-6;
  /// A variable is reported at a bound within bound_tol·(x_upper − x_lower) of it
  /// (BindingOptions::bound_tol).
  double bound_tol = 1e-4;
  /// Best-point tracking: an evaluated point is feasible when inside the bounds (up to
  /// rounding; Ipopt's own iterates may lie up to its bound_relax_factor outside) and every
  /// constraint violation is at most feasibility_tol·g_typical.
  double feasibility_tol = 1e-6;
  /// When Ipopt fails (iteration limit, restoration failed, locally infeasible, ...) but a
  /// feasible point was evaluated: true reports the best one as solved, with a warning naming
  /// Ipopt's status; false keeps the status failed / infeasible (no design).
  bool accept_best_feasible = true;
  /// Problems with auxiliary variables (epigraph): how many of the best evaluated points by f
  /// are valued by Problem::objective_at after the solve (one model evaluation each).
  int rescore_candidates = 5;
  /// Start from a design already near an optimum (e.g. one found on another model): a
  /// monotone barrier from mu_init = 1e-6 and the start pushed only 1e-6 into the bounds, so
  /// the first iterations do not pull the iterate towards the middle of wide bounds (Ipopt's
  /// default mu_init 0.1 and bound_push 0.01 do).
  bool warm_start = false;
  /// Ipopt's bound_push and bound_frac (how far the start is pushed into the bounds; Ipopt's
  /// default 0.01 each, warm_start 1e-6) and mu_init (default 0.1, warm_start 1e-6): set to
  /// start close to a good start while keeping the adaptive barrier (warm_start makes it
  /// monotone). Unset: Ipopt's default or warm_start's value.
  std::optional<double> bound_push;
  std::optional<double> bound_frac;
  std::optional<double> mu_init;
  /// Called after every Ipopt iteration with its number, the objective (problem units) and
  /// Ipopt's primal infeasibility inf_pr (of the problem as Ipopt sees it, scaled): progress
  /// reports (study passes a plain function; no Ipopt type crosses). An exception from it is
  /// stored like a callback's and rethrown after the solve.
  std::function<void(int iteration, double objective, double infeasibility)> on_iteration;
};

/// Solves the problem with Ipopt (MUMPS) from problem.start(). Never returns a design worse
/// than a feasible point Ipopt evaluated (the start included), nor a design from a failed or
/// infeasible run without a feasible evaluated point: such runs come back with status and
/// message (require_design() throws). A converged end point that violates the constraints by
/// more than feasibility_tol (Ipopt's own tolerances are looser) is kept, with a warning, when
/// no feasible point was evaluated.
///
/// Best point: every x at which Ipopt evaluated f and g is a candidate (candidates.h), and so
/// is the start (evaluated after the solve if Ipopt pushed it into the bounds). When Ipopt's
/// end point is infeasible, or worse than the best feasible candidate by a relative 1e-9
/// (violations within the tolerance priced at Ipopt's multipliers when it converged), the
/// design is that candidate: ended_worse, best_source "iterate" or "start", a warning, and
/// NaN multipliers in the binding report (they belong to the end point). For a problem with
/// auxiliaries the end point is judged at Problem::complete(solution) (the design is the
/// solution; an epigraph t lagging behind it does not make it infeasible). With Ipopt failed,
/// accept_best_feasible decides the status (above). objective_at is called last at the design
/// (a Problem may keep state from that call).
///
/// Throws InputError for a log-transformed variable without a positive lower bound. Rethrows
/// an exception raised inside a callback (e.g. an InputError from the model), except
/// RejectedPoint, which only rejects the trial point.
DesignResult solve_ipopt(Problem& problem, const IpoptOptions& options = {});

/// As above from `start` (all n_variables, auxiliaries included, e.g. from
/// Problem::complete), clipped into the bounds.
DesignResult solve_ipopt(Problem& problem, const IpoptOptions& options, const Vector& start);

}  // namespace tmdfe::optimise
