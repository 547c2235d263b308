#include "optimise/design_result.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "optimise/problem.h"
#include "optimise/variable_map.h"

namespace tmdfe::optimise {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double entry_of(const Vector& v, Index i) { return i < v.size() ? v[i] : kNaN; }

bool finite_bound(double b) { return std::abs(b) < kNoBound; }

/// Constraint i against its nearer bound (the one of an equality constraint): kind, bound,
/// slack and multiplier (λ sign-adjusted so that it is ≥ 0 at a KKT point).
BindingEntry constraint_entry(const Problem& problem, Index i, double g, const Vector& lambda) {
  BindingEntry e;
  e.name = problem.constraint_names()[static_cast<size_t>(i)];
  e.value = g;
  const double lo = problem.g_lower()[i], hi = problem.g_upper()[i];
  const double l = entry_of(lambda, i);
  if (lo == hi) {
    e.kind = "equal";
    e.bound = hi;
    e.slack = -std::abs(g - hi);
    e.multiplier = l;
  } else if (g - hi >= lo - g) {  // nearer the upper bound (scaled alike)
    e.kind = "upper";
    e.bound = hi;
    e.slack = hi - g;
    e.multiplier = l;
  } else {
    e.kind = "lower";
    e.bound = lo;
    e.slack = g - lo;
    e.multiplier = -l;
  }
  return e;
}

void describe_bounds(Problem& problem, const Vector& x, double bound_tol, const Multipliers* m,
                     DesignResult& result) {
  const auto& names = problem.variable_names();
  for (Index i = 0; i < problem.n_solution_variables(); ++i) {
    const double lo = problem.x_lower()[i], hi = problem.x_upper()[i];
    const double span = finite_bound(lo) && finite_bound(hi) ? hi - lo : problem.x_typical()[i];
    const double tol = bound_tol * span;
    BindingEntry e;
    e.name = names[static_cast<size_t>(i)];
    e.value = x[i];
    if (finite_bound(lo) && std::abs(x[i] - lo) <= tol) {
      e.kind = "lower";
      e.bound = lo;
      e.slack = x[i] - lo;
      if (m) e.multiplier = entry_of(m->z_lower, i);
    } else if (finite_bound(hi) && std::abs(x[i] - hi) <= tol) {
      e.kind = "upper";
      e.bound = hi;
      e.slack = hi - x[i];
      if (m) e.multiplier = entry_of(m->z_upper, i);
    } else {
      continue;
    }
    result.active_bounds.push_back(e.name + "=" + e.kind);
    result.binding.push_back(std::move(e));
  }
}

}  // namespace

const char* to_string(DesignStatus status) {
  switch (status) {
    case DesignStatus::solved:
      return "solved";
    case DesignStatus::infeasible:
      return "infeasible";
    case DesignStatus::failed:
      return "failed";
  }
  return "?";
}

double describe_constraints(Problem& problem, const Vector& x, const BindingOptions& options,
                            DesignResult& result, const Multipliers* multipliers) {
  result.active_constraints.clear();
  result.active_bounds.clear();
  result.binding.clear();
  result.constraint_slacks.clear();
  const Vector g = problem.g(x);
  result.constraints = g;
  const Vector none;
  const Vector& lambda = multipliers ? multipliers->lambda : none;
  double worst = 0;
  const auto& names = problem.constraint_names();
  const double tol = options.active_tol;
  for (Index i = 0; i < problem.n_constraints(); ++i) {
    const double s = problem.g_typical()[i];
    const double over = (g[i] - problem.g_upper()[i]) / s;
    const double under = (problem.g_lower()[i] - g[i]) / s;
    const double v = std::max(over, under);
    worst = std::max(worst, v);
    BindingEntry e = constraint_entry(problem, i, g[i], lambda);
    if (v > tol) {
      char buf[64];
      std::snprintf(buf, sizeof buf, " (violated by %.3g)", v);
      result.active_constraints.push_back(names[static_cast<size_t>(i)] + buf);
      result.binding.push_back(std::move(e));
    } else if (v > -tol) {
      result.active_constraints.push_back(names[static_cast<size_t>(i)]);
      result.binding.push_back(std::move(e));
    } else if (finite_bound(e.bound)) {
      result.constraint_slacks.push_back(std::move(e));
    }
  }
  describe_bounds(problem, x, options.bound_tol, multipliers, result);
  return worst;
}

double describe_constraints(Problem& problem, const Vector& x, double tol, DesignResult& result) {
  BindingOptions o;
  o.active_tol = tol;
  return describe_constraints(problem, x, o, result, nullptr);
}

void conclude(DesignResult& result, DesignStatus status, const Vector& design, double violation) {
  result.status = status;
  result.message = result.optimiser_message;
  for (const std::string& w : result.warnings) result.message += "; " + w;
  if (status == DesignStatus::solved) {
    result.design = design;
    return;
  }
  std::string names;
  for (const std::string& n : result.active_constraints) names += (names.empty() ? "" : ", ") + n;
  for (const std::string& n : result.active_bounds) names += (names.empty() ? "" : ", ") + n;
  char buf[64];
  std::snprintf(buf, sizeof buf, "; max scaled violation %.3g", violation);
  result.message += std::string(buf) + "; binding: " + (names.empty() ? "none" : names);
}

}  // namespace tmdfe::optimise
