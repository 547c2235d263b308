#pragma once
/// \file The nonlinear program every optimiser of the tree solves (Ipopt: ipopt_adapter.h,
/// NLopt's Nelder–Mead: nelder_mead.h):
///   \f$ \min f(x) \;\text{s.t.}\; g_L \le g(x) \le g_U,\; x_L \le x \le x_U \f$,
/// with typical magnitudes for scaling and names for reports. A coarse plug point (one call
/// per evaluation), hence a virtual base class (STYLE.md §4): the absorber design problem
/// (absorber/objective.h) and the least-squares fit of model updating
/// (inverse/model_updating.cpp) implement it; the optimisers know nothing else of them.
#include <stdexcept>
#include <string>
#include <vector>

#include "common/types.h"

namespace tmdfe::optimise {

/// Thrown by an evaluation that cannot be made at a trial point (e.g. a mode that can no
/// longer be tracked there): the optimiser counts the point as failed and cuts its step
/// back, and the solve goes on (DesignResult::n_rejected_points). Any other exception ends
/// the solve and is rethrown after it.
class RejectedPoint : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// How an optimiser poses a variable internally (Ipopt adapter, NLopt global methods, the
/// space-filling starts): linear \f$ \hat x = x / x_{typ} \f$, or logarithmic
/// \f$ \hat x = \ln(x / x_{typ}) \f$ for a variable that spans decades (a damper, a
/// stiffness), so that a relative change is the same step everywhere and a barrier's push from
/// a bound moves it by a factor, not across the box. log needs a lower bound > 0.
enum class VariableTransform {
  linear,
  log,
};

class Problem {
 public:
  virtual ~Problem() = default;

  virtual Index n_variables() const = 0;
  virtual Index n_constraints() const = 0;
  virtual const Vector& x_lower() const = 0;
  virtual const Vector& x_upper() const = 0;
  virtual const Vector& g_lower() const = 0;
  virtual const Vector& g_upper() const = 0;
  /// The start point, inside the bounds.
  virtual const Vector& start() const = 0;
  /// Typical magnitudes (> 0): the optimisers pose x̂ = x/x_typ, f̂ = f/f_typ, ĝ = g/g_typ.
  virtual const Vector& x_typical() const = 0;
  virtual double f_typical() const = 0;
  virtual const Vector& g_typical() const = 0;
  virtual const std::vector<std::string>& variable_names() const = 0;
  virtual const std::vector<std::string>& constraint_names() const = 0;
  /// How variable i is posed internally (default linear). A log variable needs
  /// x_lower()[i] > 0: the optimisers throw InputError naming it otherwise.
  virtual VariableTransform transform(Index) const { return VariableTransform::linear; }

  virtual double f(const Vector& x) = 0;
  virtual Vector grad_f(const Vector& x) = 0;
  virtual Vector g(const Vector& x) = 0;
  /// Dense Jacobian (n_constraints × n_variables).
  virtual Matrix jac_g(const Vector& x) = 0;
  /// Whether hessian() is implemented (IpoptHessian::exact needs it).
  virtual bool has_hessian() const { return false; }
  /// The Hessian of the Lagrangian \f$ \sigma \nabla^2 f + \sum_i \lambda_i \nabla^2 g_i \f$
  /// (dense, n_variables²; its lower triangle is read). The default has none (throws
  /// InternalError).
  virtual Matrix hessian(const Vector& x, double sigma, const Vector& lambda);
  /// Called once per accepted iterate, after the optimiser has evaluated the gradient there
  /// (e.g. to move a reference that trial points are compared with).
  virtual void iterate_accepted() {}

  /// The first n_solution_variables() of x are the solution; the rest are auxiliary (e.g. the
  /// epigraph bound t of a min–max objective), which derivative-free methods eliminate.
  virtual Index n_solution_variables() const { return n_variables(); }
  Vector solution(const Vector& x) const { return x.head(n_solution_variables()); }
  /// x for a solution: the auxiliary variables at their optimal value for it.
  virtual Vector complete(const Vector& solution) { return solution; }
  /// The objective reported for a solution (auxiliaries eliminated), called after the solve
  /// at the last iterate (by the Ipopt adapter exactly once).
  virtual double objective_at(const Vector& solution) { return f(complete(solution)); }
  /// Penalty form for derivative-free search on the solution alone: objective_at plus
  /// \f$ f_{typ}\,\rho \sum_i (v_i / g_{typ,i})^2 \f$ over the constraint violations v_i
  /// (quadratic exterior penalty; feasible points are not penalised).
  virtual double penalised(const Vector& solution, double rho);

  /// Evaluations the problem counts: without gradient, and with (values included); 0 when
  /// it counts none.
  virtual int n_value_evaluations() const { return 0; }
  virtual int n_gradient_evaluations() const { return 0; }
};

/// Σᵢ (vᵢ / g_typ,ᵢ)² over the rows [first, n_constraints) of g: the penalty of
/// Problem::penalised without f_typ·ρ.
double squared_violation(const Problem& problem, const Vector& g, Index first = 0);

}  // namespace tmdfe::optimise
