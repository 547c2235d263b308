#include "optimise/problem.h"

#include <algorithm>

#include "common/error.h"

namespace tmdfe::optimise {

Matrix Problem::hessian(const Vector&, double, const Vector&) {
  throw InternalError("optimise::Problem::hessian called on a problem without one");
}

double Problem::penalised(const Vector& solution, double rho) {
  const double j = objective_at(solution);
  return j + f_typical() * rho * squared_violation(*this, g(complete(solution)));
}

double squared_violation(const Problem& problem, const Vector& g, Index first) {
  double pen = 0;
  for (Index i = first; i < problem.n_constraints(); ++i) {
    const double v = std::max({g[i] - problem.g_upper()[i], problem.g_lower()[i] - g[i], 0.0}) /
                     problem.g_typical()[i];
    pen += v * v;
  }
  return pen;
}

}  // namespace tmdfe::optimise
