#pragma once
/// \file Model updating: a weighted least-squares fit of model parameters to measured natural
/// frequencies by Ipopt, with the model's modes paired to the measurements at the start (by
/// MAC with a measured shape, or by the caller's rule) and tracked by MAC between iterates.
///
/// Objective (targets j, paired pool mode π(j), measured frequency f̂_j, weight w_j):
///   \f$ J(p) = \tfrac12 \sum_j w_j r_j^2,\quad r_j = (f_{\pi(j)}(p) - \hat f_j)/\hat f_j \f$,
///   \f$ \nabla J = \sum_j w_j r_j \,\partial f_{\pi(j)}/\partial p \,/\, \hat f_j \f$ (exact from
///   the caller's ∂f/∂p),
///   Hessian: the Gauss–Newton matrix \f$ \sum_j w_j g_j g_j^T \f$, \f$ g_j = \partial r_j/\partial p \f$,
///   passed to Ipopt as its "exact" Hessian (the usual choice for least squares: it is the
///   exact Hessian at a zero-residual solution, so convergence there is quadratic).
/// Variables: Ipopt sees x_k = p_k / s_k with s_k = |start_k| (or max(|lower|, |upper|) when
/// the start is 0), so every variable is O(1) whatever its unit.
///
/// Pairing: at the start point each target is paired once — with a measured shape, to the
/// pool mode of largest MAC over the measured rows; without, by its PairingRule. From then
/// on each paired mode is tracked: at every evaluation the pool is paired to the modes of the
/// last accepted iterate by MAC of the tracking vectors, so a mode swap in frequency order does
/// not change which mode a target follows. A trial point where a tracked MAC falls below
/// min_mac is rejected (Ipopt cuts its step back); a pairing that cannot be made at the start,
/// an Ipopt failure, or an accepted point with a lost pairing is a NumericalError — never a
/// silent wrong fit. The fit is an optimise::Problem solved by optimise::solve_ipopt; no
/// physics inside.
#include <functional>
#include <string>
#include <vector>

#include "common/types.h"

namespace tmdfe::inverse {

/// The model's modes at one parameter vector p.
struct UpdatingModes {
  Vector frequencies_hz;  ///< the pool (n_pool), ascending (Hz)
  Matrix dfreq_hz;        ///< ∂f/∂p (n_pool × n_p), Hz per SI unit of each parameter
  /// Mode shapes at the measured rows (n_rows × n_pool, any scale); may be empty (0 rows)
  /// when no target has a measured shape.
  Matrix shapes;
  /// Vectors by which modes are tracked between iterates (n × n_pool, e.g. the mode shapes
  /// on all DOFs); empty → `shapes` is used.
  Matrix tracking;
  /// Per-mode data for the caller's pairing rules (n_pool rows), e.g. effective-mass fractions.
  Matrix mode_data;
};

/// The model: p (SI) → modes. May throw (InputError, NumericalError); the exception ends
/// the fit and is rethrown by update_parameters.
using UpdatingModel = std::function<UpdatingModes(const Vector& p)>;
/// Pool index of the mode a target without a measured shape pairs with at the start, or -1
/// when none qualifies.
using PairingRule = std::function<Index(const UpdatingModes&)>;

struct UpdatingTarget {
  std::string name;           ///< for messages, e.g. "targets[0] (14.8 Hz, z #1)"
  double frequency_hz = 0;    ///< measured f̂ (> 0)
  double weight = 1;          ///< w (> 0)
  std::vector<Index> shape_rows;  ///< rows of UpdatingModes::shapes that were measured
  Vector shape;                   ///< the measured values there (any scale); empty = none
  PairingRule rule;               ///< used (and required) when there is no shape
};

struct UpdatingParameter {
  std::string name;  ///< for reports, e.g. "platform.deck.thickness"
  double start = 0, lower = 0, upper = 0;  ///< SI; lower < upper, lower ≤ start ≤ upper
};

struct UpdatingOptions {
  /// Smallest MAC accepted for pairing with a measured shape and for tracking a mode
  /// between iterates.
  double min_mac = 0.6;
  int max_iterations = 100;
  double tol = 1e-10;  ///< Ipopt tol (on the scaled problem: J and ∇J are dimensionless)
  /// Ipopt's acceptable_tol: a fit whose scaled gradient stays below it while J changes by
  /// less than 1e-10 (relative) for three iterations stops as "solved to acceptable level"
  /// (Gauss–Newton converges only linearly when the targets cannot all be met).
  double acceptable_tol = 1e-6;
  int print_level = 0;  ///< Ipopt's; 5 prints its iteration lines
  /// false: every target keeps the pool index it was paired with at the start (no tracking;
  /// only for showing what tracking prevents).
  bool track_modes = true;
  /// The start is refused (NumericalError) when σ_min/σ_max of the scaled Jacobian
  /// √w_j ∂r_j/∂x_k is below this: some parameter combination does not move the targets
  /// (e.g. E and ρ of one region, or a parameter no target mode depends on).
  double identifiability_tol = 1e-7;
  /// Ipopt's second-order derivative checker (gradient and Hessian) at the start.
  bool derivative_test = false;
};

struct UpdatingResult {
  std::vector<std::string> names;  ///< parameter names
  Vector start, solution;          ///< parameters (SI)
  std::vector<std::string> at_bounds;  ///< "<name>=lower" / "<name>=upper" at the solution
  Vector frequency_start_hz, frequency_hz;     ///< paired model frequencies per target
  Vector error_start_percent, error_percent;   ///< 100 (f − f̂)/f̂ per target
  std::vector<Index> mode_start, mode;         ///< pool index (0-based) of the paired mode
  Vector shape_mac_start, shape_mac;  ///< MAC with the measured shape (NaN without one)
  /// Smallest MAC with which each target's mode was tracked from one accepted iterate to the
  /// next (1 when it never moved).
  Vector tracking_mac;
  double objective_start = 0, objective = 0;  ///< J
  int iterations = 0;
  int n_evaluations = 0;      ///< model calls
  int n_rejected_trials = 0;  ///< trial points rejected for a lost pairing
  std::string status;         ///< Ipopt's status text
  std::string hessian = "Gauss-Newton (J^T W J as Ipopt's exact Hessian)";
};

/// Fits the parameters. Throws InputError for inconsistent arguments (bounds, a start outside
/// them, f̂ ≤ 0, w ≤ 0, more parameters than targets, a target with neither shape nor rule)
/// and NumericalError for a start pairing that fails, unidentifiable parameters, an Ipopt
/// failure, or a lost pairing at the solution. Rethrows the model's own exceptions.
UpdatingResult update_parameters(const UpdatingModel& model,
                                 const std::vector<UpdatingParameter>& parameters,
                                 const std::vector<UpdatingTarget>& targets,
                                 const UpdatingOptions& options = {});

}  // namespace tmdfe::inverse
