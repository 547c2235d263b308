#include "optimise/design_result.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "optimise/problem.h"

namespace tmdfe::optimise {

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

double describe_constraints(Problem& problem, const Vector& x, double tol, DesignResult& result) {
  result.active_constraints.clear();
  result.active_bounds.clear();
  const Vector g = problem.g(x);
  result.constraints = g;
  double worst = 0;
  const auto& names = problem.constraint_names();
  for (Index i = 0; i < problem.n_constraints(); ++i) {
    const double s = problem.g_typical()[i];
    const double over = (g[i] - problem.g_upper()[i]) / s;
    const double under = (problem.g_lower()[i] - g[i]) / s;
    const double v = std::max(over, under);
    worst = std::max(worst, v);
    if (v > tol) {
      char buf[64];
      std::snprintf(buf, sizeof buf, " (violated by %.3g)", v);
      result.active_constraints.push_back(names[static_cast<size_t>(i)] + buf);
    } else if (v > -tol) {
      result.active_constraints.push_back(names[static_cast<size_t>(i)]);
    }
  }
  const auto& xn = problem.variable_names();
  for (Index i = 0; i < problem.n_solution_variables(); ++i) {
    const double s = problem.x_typical()[i];
    if (std::abs(x[i] - problem.x_lower()[i]) <= tol * s) {
      result.active_bounds.push_back(xn[static_cast<size_t>(i)] + "=lower");
    } else if (std::abs(x[i] - problem.x_upper()[i]) <= tol * s) {
      result.active_bounds.push_back(xn[static_cast<size_t>(i)] + "=upper");
    }
  }
  return worst;
}

void conclude(DesignResult& result, DesignStatus status, const Vector& design, double violation) {
  result.status = status;
  result.message = result.optimiser_message;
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
