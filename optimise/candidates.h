#pragma once
/// \file Best-point tracking: every point at which an optimiser evaluated both f and g is a
/// candidate; the feasible ones are kept, and after the solve the best of them is compared
/// with the optimiser's end point, so that no optimiser reports a design worse than a
/// feasible point it has seen (the start included). Used by the Ipopt adapter and the NLopt
/// global methods.
///
/// Value of a candidate: for a problem without auxiliary variables f(x) (= objective_at); for
/// one with auxiliaries (an epigraph bound t, f = t ≥ the eliminated objective at a feasible
/// point) the candidates are ranked by f and only the best `rescore` of them are valued by
/// Problem::objective_at(solution(x)) after the solve (one model evaluation each): cheap, and
/// exact for the points that can matter.
///
/// Merit: value + Σ_i |λ_i| v_i + Σ_j (z_L,j v_L,j + z_U,j v_U,j), the violations v (≤ the
/// feasibility tolerance) priced at the end point's multipliers when those are trustworthy
/// (Ipopt converged), else 0. A candidate that is "better" only because it uses the
/// tolerance on an active constraint does not displace a converged end point.
#include <vector>

#include "optimise/design_result.h"
#include "optimise/problem.h"

namespace tmdfe::optimise {

/// A feasible evaluated point.
struct Candidate {
  Vector x;               ///< all variables, problem units
  double f = 0;           ///< Problem::f(x)
  Vector g;               ///< Problem::g(x)
  bool is_start = false;  ///< the optimiser's start point
};

class CandidateSet {
 public:
  /// Feasible: inside the bounds up to rounding (1e-12·max(x_typ, |bound|)) and every
  /// constraint within feasibility_tol·g_typ.
  CandidateSet(const Problem& problem, double feasibility_tol);

  /// Largest scaled constraint violation at (x, g) (0 when none is violated); +∞ outside the
  /// bounds or for a non-finite x or g.
  double violation(const Vector& x, const Vector& g) const;
  bool feasible(const Vector& x, const Vector& g) const {
    return violation(x, g) <= feasibility_tol_;
  }
  /// Keeps the point when f is finite and it is feasible; returns whether it was kept.
  bool offer(const Vector& x, double f, const Vector& g, bool is_start);
  /// The index of the kept candidate at exactly x, or −1.
  Index find(const Vector& x) const;
  const std::vector<Candidate>& all() const { return kept_; }
  double feasibility_tol() const { return feasibility_tol_; }

 private:
  const Problem& problem_;
  double feasibility_tol_;
  std::vector<Candidate> kept_;
};

/// The first-order price of the violations at (x, g) (problem units; 0 without prices).
double violation_price(const Problem& problem, const Vector& x, const Vector& g,
                       const Multipliers* prices);

struct BestCandidate {
  bool found = false;
  Index index = -1;  ///< in CandidateSet::all()
  double value = 0;  ///< objective_at its solution part
  double merit = 0;  ///< value + violation_price
};

/// The lowest-merit candidate (ties: the earlier). When the problem has auxiliary variables,
/// calls objective_at for the best `rescore` candidates by f + price and for the start (a
/// RejectedPoint or NaN there drops the candidate). rescore ≤ 0: the candidates' f already
/// are objective_at values (evaluated at complete(p)), none is re-valued.
BestCandidate best_candidate(Problem& problem, const CandidateSet& set, const Multipliers* prices,
                             int rescore);

/// Problem::objective_at(solution(x)) for a problem with auxiliaries, else f (given): the value
/// of a point by the rule above.
double value_of(Problem& problem, const Vector& x, double f);

}  // namespace tmdfe::optimise
