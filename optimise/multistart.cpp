#include "optimise/multistart.h"

#include <chrono>
#include <cmath>
#include <cstdint>
#include <random>

#include "common/error.h"
#include "optimise/variable_map.h"

namespace tmdfe::optimise {

namespace {

StartOutcome outcome_of(const std::string& label, const DesignResult& r) {
  StartOutcome o;
  o.label = label;
  o.status = r.status;
  o.objective = r.objective;
  o.iterations = r.iterations;
  o.value_evaluations = r.n_objective_evaluations;
  o.gradient_evaluations = r.n_gradient_evaluations;
  o.evaluations = o.value_evaluations + o.gradient_evaluations;
  o.feasible_start = r.start_feasible;
  o.start_objective = r.start_objective;
  o.ended_worse = r.ended_worse;
  o.message = r.message;
  o.design = r.design;
  o.seconds = r.wall_seconds;
  return o;
}

/// The first n primes.
std::vector<int> first_primes(Index n) {
  std::vector<int> p;
  for (int c = 2; static_cast<Index>(p.size()) < n; ++c) {
    bool prime = true;
    for (int q : p) {
      if (q * q > c) break;
      if (c % q == 0) prime = false;
    }
    if (prime) p.push_back(c);
  }
  return p;
}

/// A permutation of 0..b−1 fixing 0 (Fisher–Yates on 1..b−1, written out so that the points
/// do not depend on the standard library's shuffle).
std::vector<int> permutation_fixing_zero(int b, std::mt19937& rng) {
  std::vector<int> p(static_cast<size_t>(b));
  for (int i = 0; i < b; ++i) p[static_cast<size_t>(i)] = i;
  for (int i = b - 1; i > 1; --i) {
    const int j = 1 + static_cast<int>(rng() % static_cast<std::uint32_t>(i));  // j ∈ [1, i]
    std::swap(p[static_cast<size_t>(i)], p[static_cast<size_t>(j)]);
  }
  return p;
}

void check_box(const Vector& lower, const Vector& upper,
               const std::vector<VariableTransform>& transforms) {
  if (lower.size() != upper.size() ||
      (!transforms.empty() && static_cast<Index>(transforms.size()) != lower.size())) {
    throw InternalError("space_filling_points: lower, upper and transforms differ in size");
  }
  for (Index i = 0; i < lower.size(); ++i) {
    const std::string where = "space-filling starts: variable " + std::to_string(i) + ": ";
    if (!(std::abs(lower[i]) < kNoBound && std::abs(upper[i]) < kNoBound && lower[i] < upper[i])) {
      throw InputError(where + "bounds [" + std::to_string(lower[i]) + ", " +
                       std::to_string(upper[i]) + "]; expected finite lower < upper");
    }
    if (!transforms.empty() && transforms[static_cast<size_t>(i)] == VariableTransform::log &&
        !(lower[i] > 0)) {
      throw InputError(where + "lower bound " + std::to_string(lower[i]) +
                       "; a log-spaced variable needs a lower bound > 0");
    }
  }
}

}  // namespace

MultiStartResult solve_multistart(Problem& problem, const std::vector<StartPoint>& starts,
                                  const IpoptOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  const Index np = problem.n_solution_variables();
  MultiStartResult out;
  DesignResult first;
  for (size_t k = 0; k < starts.size(); ++k) {
    TMDFE_ASSERT(starts[k].x.size() == np);
    const Vector p =
        starts[k].x.cwiseMax(problem.x_lower().head(np)).cwiseMin(problem.x_upper().head(np));
    DesignResult r = solve_ipopt(problem, options, problem.complete(p));
    out.starts.push_back(outcome_of(starts[k].label, r));
    out.total_value_evaluations += r.n_objective_evaluations;
    out.total_gradient_evaluations += r.n_gradient_evaluations;
    if (r.ok() && (out.best_index < 0 || r.objective < out.best.objective)) {
      out.best = std::move(r);
      out.best_index = static_cast<int>(k);
    } else if (k == 0) {
      first = std::move(r);
    }
  }
  if (out.best_index < 0) {
    out.best = std::move(first);
    out.best.message = "multi-start: none of " + std::to_string(starts.size()) +
                       " starts gave a design; first start: " + out.best.message;
  }
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

std::vector<Vector> space_filling_points(const Vector& lower, const Vector& upper, int n,
                                         unsigned seed,
                                         const std::vector<VariableTransform>& transforms) {
  check_box(lower, upper, transforms);
  const Index d = lower.size();
  const std::vector<int> bases = first_primes(d);
  std::mt19937 rng(seed);
  // perms[i][k]: the permutation of digit position k in dimension i.
  std::vector<std::vector<std::vector<int>>> perms(static_cast<size_t>(d));
  for (Index i = 0; i < d; ++i) {
    const int b = bases[static_cast<size_t>(i)];
    int digits = 1;
    for (long long reach = b; reach <= n; reach *= b) ++digits;
    for (int k = 0; k < digits; ++k)
      perms[static_cast<size_t>(i)].push_back(permutation_fixing_zero(b, rng));
  }
  std::vector<Vector> points;
  for (int j = 1; j <= n; ++j) {
    Vector x(d);
    for (Index i = 0; i < d; ++i) {
      const int b = bases[static_cast<size_t>(i)];
      // u = Σ_k π_k(a_k) b^−(k+1) over the base-b digits a_k of j (radical inverse).
      double u = 0, w = 1.0 / b;
      int k = 0;
      for (int rest = j; rest > 0; rest /= b, w /= b, ++k) {
        u += w *
             perms[static_cast<size_t>(i)][static_cast<size_t>(k)][static_cast<size_t>(rest % b)];
      }
      const bool log =
          !transforms.empty() && transforms[static_cast<size_t>(i)] == VariableTransform::log;
      x[i] =
          log ? lower[i] * std::pow(upper[i] / lower[i], u) : lower[i] + u * (upper[i] - lower[i]);
    }
    points.push_back(std::move(x));
  }
  return points;
}

std::vector<StartPoint> space_filling_starts(const Problem& problem, int n, unsigned seed,
                                             const std::string& prefix) {
  const Index np = problem.n_solution_variables();
  std::vector<VariableTransform> t = transforms_of(problem);
  t.resize(static_cast<size_t>(np));
  std::vector<StartPoint> starts;
  int k = 0;
  for (Vector& x :
       space_filling_points(problem.x_lower().head(np), problem.x_upper().head(np), n, seed, t)) {
    starts.push_back({prefix + " " + std::to_string(++k), std::move(x)});
  }
  return starts;
}

}  // namespace tmdfe::optimise
