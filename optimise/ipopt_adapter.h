#pragma once
/// \file Ipopt adapter for a Problem: exact first derivatives, a limited-memory or the
/// problem's exact Hessian, scaling, warm start from the problem's start point, iteration
/// history, and no exception ever crossing Ipopt (callbacks catch, store, return false;
/// rethrown after the solve). The only place Ipopt is used; no physics inside.
#include <optional>

#include "optimise/design_result.h"
#include "optimise/problem.h"

namespace tmdfe::optimise {

/// Scaling. The adapter itself poses x̂ = x/x_typical, f̂ = f/f_typical, ĝ = g/g_typical
/// (the Problem's typical magnitudes, e.g. a design model's parameter typicals, f and g at
/// the start); Ipopt's gradient-based scaling (f̂, ĝ scaled down where a start gradient entry
/// exceeds 100) may act on top.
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
  /// Start from a design already near an optimum (e.g. one found on another model): a
  /// monotone barrier from mu_init = 1e-6 and the start pushed only 1e-6 into the bounds, so
  /// the first iterations do not pull the iterate towards the middle of wide bounds (Ipopt's
  /// default mu_init 0.1 and bound_push 0.01 do).
  bool warm_start = false;
};

/// Solves the problem with Ipopt (MUMPS). Never returns a design that is not a solution:
/// infeasible or failed runs come back with status and message (require_design() throws).
/// Rethrows an exception raised inside a callback (e.g. an InputError from the model),
/// except RejectedPoint, which only rejects the trial point.
DesignResult solve_ipopt(Problem& problem, const IpoptOptions& options = {});

}  // namespace tmdfe::optimise
