#include "absorber/design_result.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "absorber/objective.h"

namespace tmdfe::absorber {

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

double describe_constraints(DesignProblem& problem, const Vector& x, double tol,
                            DesignResult& result) {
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
  for (Index i = 0; i < problem.n_parameters(); ++i) {
    const double s = problem.x_typical()[i];
    if (std::abs(x[i] - problem.x_lower()[i]) <= tol * s) {
      result.active_bounds.push_back(xn[static_cast<size_t>(i)] + "=lower");
    } else if (std::abs(x[i] - problem.x_upper()[i]) <= tol * s) {
      result.active_bounds.push_back(xn[static_cast<size_t>(i)] + "=upper");
    }
  }
  return worst;
}

}  // namespace tmdfe::absorber
