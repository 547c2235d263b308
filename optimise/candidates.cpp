#include "optimise/candidates.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "optimise/variable_map.h"

namespace tmdfe::optimise {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kBoundRounding = 1e-12;

bool has_auxiliaries(const Problem& problem) {
  return problem.n_solution_variables() < problem.n_variables();
}

double positive(double v) { return v > 0 ? v : 0.0; }

}  // namespace

CandidateSet::CandidateSet(const Problem& problem, double feasibility_tol)
    : problem_(problem), feasibility_tol_(feasibility_tol) {}

double CandidateSet::violation(const Vector& x, const Vector& g) const {
  if (!x.allFinite() || !g.allFinite() || g.size() != problem_.n_constraints()) return kInf;
  // Inside the bounds up to rounding (Ipopt evaluates points up to its bound_relax_factor,
  // 1e-8, outside: such a point is no design).
  for (Index i = 0; i < x.size(); ++i) {
    const double lo = problem_.x_lower()[i], hi = problem_.x_upper()[i];
    const double t = problem_.x_typical()[i];
    if (lo > -kNoBound && lo - x[i] > kBoundRounding * std::max(t, std::abs(lo))) return kInf;
    if (hi < kNoBound && x[i] - hi > kBoundRounding * std::max(t, std::abs(hi))) return kInf;
  }
  double worst = 0;
  for (Index i = 0; i < g.size(); ++i) {
    const double v = std::max(g[i] - problem_.g_upper()[i], problem_.g_lower()[i] - g[i]);
    worst = std::max(worst, v / problem_.g_typical()[i]);
  }
  return worst;
}

bool CandidateSet::offer(const Vector& x, double f, const Vector& g, bool is_start) {
  if (!std::isfinite(f) || !feasible(x, g)) return false;
  kept_.push_back({x, f, g, is_start});
  return true;
}

Index CandidateSet::find(const Vector& x) const {
  for (size_t k = 0; k < kept_.size(); ++k) {
    if (kept_[k].x.size() == x.size() && kept_[k].x == x) return static_cast<Index>(k);
  }
  return -1;
}

double violation_price(const Problem& problem, const Vector& x, const Vector& g,
                       const Multipliers* prices) {
  if (prices == nullptr) return 0;
  double p = 0;
  if (prices->lambda.size() == g.size()) {
    for (Index i = 0; i < g.size(); ++i) {
      const double v = std::max(g[i] - problem.g_upper()[i], problem.g_lower()[i] - g[i]);
      p += std::abs(prices->lambda[i]) * positive(v);
    }
  }
  if (prices->z_lower.size() == x.size() && prices->z_upper.size() == x.size()) {
    for (Index i = 0; i < x.size(); ++i) {
      p += std::abs(prices->z_lower[i]) * positive(problem.x_lower()[i] - x[i]);
      p += std::abs(prices->z_upper[i]) * positive(x[i] - problem.x_upper()[i]);
    }
  }
  return p;
}

double value_of(Problem& problem, const Vector& x, double f) {
  return has_auxiliaries(problem) ? problem.objective_at(problem.solution(x)) : f;
}

BestCandidate best_candidate(Problem& problem, const CandidateSet& set, const Multipliers* prices,
                             int rescore) {
  const auto& all = set.all();
  std::vector<double> price(all.size());
  std::vector<size_t> order(all.size());
  for (size_t k = 0; k < all.size(); ++k) {
    price[k] = violation_price(problem, all[k].x, all[k].g, prices);
    order[k] = k;
  }
  // Rank by f + price (stable: ties keep the earlier candidate first).
  std::stable_sort(order.begin(), order.end(),
                   [&](size_t a, size_t b) { return all[a].f + price[a] < all[b].f + price[b]; });
  const bool aux = has_auxiliaries(problem) && rescore > 0;
  const size_t n = aux ? std::min(order.size(), static_cast<size_t>(std::max(rescore, 1)))
                       : std::min<size_t>(order.size(), 1);
  BestCandidate best;
  for (size_t r = 0; r < order.size(); ++r) {
    const size_t k = order[r];
    if (r >= n && !(aux && all[k].is_start)) continue;  // the start is always valued
    double value = all[k].f;
    if (aux) {
      try {
        value = problem.objective_at(problem.solution(all[k].x));
      } catch (const RejectedPoint&) {
        continue;
      }
      if (!std::isfinite(value)) continue;
    }
    const double merit = value + price[k];
    if (!best.found || merit < best.merit ||
        (merit == best.merit && static_cast<Index>(k) < best.index)) {
      best = {true, static_cast<Index>(k), value, merit};
    }
  }
  return best;
}

}  // namespace tmdfe::optimise
