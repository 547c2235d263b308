#include "optimise/ipopt_adapter.h"

#include <IpIpoptApplication.hpp>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <exception>

#include "common/error.h"
#include "optimise/candidates.h"
#include "optimise/ipopt_tnlp.h"

namespace tmdfe::optimise {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// Collects Ipopt output in a string (derivative checker, progress) instead of the console.
class StringJournal : public Ipopt::Journal {
 public:
  StringJournal(Ipopt::EJournalLevel level, std::string& sink)
      : Ipopt::Journal("tmdfe_capture", level), sink_(sink) {}

 protected:
  void PrintImpl(Ipopt::EJournalCategory, Ipopt::EJournalLevel, const char* str) override {
    sink_ += str;
  }
  void PrintfImpl(Ipopt::EJournalCategory, Ipopt::EJournalLevel, const char* pformat,
                  va_list ap) override {
    char buf[4096];
    std::vsnprintf(buf, sizeof buf, pformat, ap);
    sink_ += buf;
  }
  void FlushBufferImpl() override {}

 private:
  std::string& sink_;
};

const char* status_text(Ipopt::ApplicationReturnStatus s) {
  switch (s) {
    case Ipopt::Solve_Succeeded:
      return "Ipopt: optimal solution found";
    case Ipopt::Solved_To_Acceptable_Level:
      return "Ipopt: solved to acceptable level";
    case Ipopt::Infeasible_Problem_Detected:
      return "Ipopt: converged to a locally infeasible point";
    case Ipopt::Search_Direction_Becomes_Too_Small:
      return "Ipopt: search direction too small";
    case Ipopt::Diverging_Iterates:
      return "Ipopt: iterates diverging";
    case Ipopt::User_Requested_Stop:
      return "Ipopt: stopped by callback";
    case Ipopt::Feasible_Point_Found:
      return "Ipopt: feasible point found";
    case Ipopt::Maximum_Iterations_Exceeded:
      return "Ipopt: maximum number of iterations exceeded";
    case Ipopt::Restoration_Failed:
      return "Ipopt: restoration phase failed";
    case Ipopt::Error_In_Step_Computation:
      return "Ipopt: error in step computation";
    case Ipopt::Maximum_CpuTime_Exceeded:
      return "Ipopt: maximum CPU time exceeded";
    case Ipopt::Not_Enough_Degrees_Of_Freedom:
      return "Ipopt: not enough degrees of freedom";
    case Ipopt::Invalid_Problem_Definition:
      return "Ipopt: invalid problem definition";
    case Ipopt::Invalid_Option:
      return "Ipopt: invalid option";
    case Ipopt::Invalid_Number_Detected:
      return "Ipopt: invalid number (NaN/Inf) in a callback";
    default:
      return "Ipopt: failed";
  }
}

void set_options(Ipopt::OptionsList& o, const IpoptOptions& options) {
  o.SetIntegerValue("print_level", options.print_level);
  o.SetStringValue("sb", "yes");
  if (options.hessian == IpoptHessian::exact) {
    o.SetStringValue("hessian_approximation", "exact");
  } else {
    o.SetStringValue("hessian_approximation", "limited-memory");
    o.SetIntegerValue("limited_memory_max_history", options.limited_memory_max_history);
  }
  o.SetNumericValue("tol", options.tol);
  o.SetIntegerValue("max_iter", options.max_iter);
  o.SetStringValue("nlp_scaling_method", options.scaling == IpoptScaling::typical_and_gradient
                                             ? "gradient-based"
                                             : "none");
  if (options.warm_start) {
    o.SetStringValue("mu_strategy", "monotone");
    o.SetNumericValue("mu_init", 1e-6);
    o.SetNumericValue("bound_push", 1e-6);
    o.SetNumericValue("bound_frac", 1e-6);
  } else {
    o.SetStringValue("mu_strategy", "adaptive");
  }
  if (options.bound_push) o.SetNumericValue("bound_push", *options.bound_push);
  if (options.bound_frac) o.SetNumericValue("bound_frac", *options.bound_frac);
  if (options.mu_init) o.SetNumericValue("mu_init", *options.mu_init);
  if (options.acceptable) {
    o.SetNumericValue("acceptable_tol", options.acceptable->tol);
    o.SetIntegerValue("acceptable_iter", options.acceptable->iterations);
    o.SetNumericValue("acceptable_obj_change_tol", options.acceptable->objective_change_tol);
  }
  if (options.derivative_test != IpoptDerivativeTest::none) {
    o.SetStringValue("derivative_test", options.derivative_test == IpoptDerivativeTest::first_order
                                            ? "first-order"
                                            : "second-order");
    o.SetNumericValue("derivative_test_tol", options.derivative_test_tol);
    o.SetNumericValue("derivative_test_perturbation", 1e-7);
  }
}

std::string format(const char* fmt, double a, double b = 0) {
  char buf[256];
  std::snprintf(buf, sizeof buf, fmt, a, b);
  return buf;
}

/// a and b with 3 significant digits, or as many more (up to 12) as tell them apart.
std::pair<std::string, std::string> distinct(double a, double b) {
  char sa[32], sb[32];
  for (int digits = 3; digits <= 12; ++digits) {
    std::snprintf(sa, sizeof sa, "%.*g", digits, a);
    std::snprintf(sb, sizeof sb, "%.*g", digits, b);
    if (std::string(sa) != sb) break;
  }
  return {sa, sb};
}

/// f and g at x, or nullopt when the point is rejected.
std::optional<std::pair<double, Vector>> evaluate(Problem& problem, const Vector& x) {
  try {
    const double f = problem.f(x);
    return std::make_pair(f, problem.g(x));
  } catch (const RejectedPoint&) {
    return std::nullopt;
  }
}

/// The start as a candidate (evaluated here when Ipopt pushed it into the bounds), and
/// result.start_objective / start_feasible.
void record_start(Problem& problem, IpoptTnlp& nlp, const Vector& start, DesignResult& result) {
  std::optional<double> f = nlp.start_f;
  Vector g = nlp.start_g ? *nlp.start_g : Vector();
  if (!f) {
    const auto fg = evaluate(problem, start);
    if (!fg) return;
    f = fg->first;
    g = fg->second;
    nlp.candidates.offer(start, *f, g, true);
  }
  result.start_feasible = nlp.candidates.feasible(start, g);
  try {
    result.start_objective = value_of(problem, start, *f);
  } catch (const RejectedPoint&) {
    result.start_objective = kNaN;
  }
}

/// Ipopt's end point: f, g (from the candidates or evaluated here) and feasibility.
struct EndPoint {
  Vector x;
  double f = kNaN;
  Vector g;
  bool feasible = false;
};

/// Ipopt's end point (for a problem with auxiliaries its solution part completed by
/// Problem::complete: the design is p, the auxiliaries are eliminated), with f and g (from the
/// candidates or evaluated here) and its feasibility.
EndPoint end_point(Problem& problem, IpoptTnlp& nlp, const Vector& start) {
  EndPoint e;
  e.x = nlp.final_x.size() ? nlp.final_x : start;
  if (problem.n_solution_variables() < problem.n_variables()) {
    try {
      e.x = problem.complete(problem.solution(e.x));
    } catch (const RejectedPoint&) {
      return e;
    }
  }
  const Index k = nlp.candidates.find(e.x);
  if (k >= 0) {
    e.f = nlp.candidates.all()[static_cast<size_t>(k)].f;
    e.g = nlp.candidates.all()[static_cast<size_t>(k)].g;
    e.feasible = true;
    return e;
  }
  if (const auto fg = evaluate(problem, e.x)) {
    e.f = fg->first;
    e.g = fg->second;
    e.feasible = nlp.candidates.offer(e.x, e.f, e.g, false);
  }
  return e;
}

DesignStatus verdict_of(Ipopt::ApplicationReturnStatus status) {
  if (status == Ipopt::Solve_Succeeded || status == Ipopt::Solved_To_Acceptable_Level)
    return DesignStatus::solved;
  return status == Ipopt::Infeasible_Problem_Detected ? DesignStatus::infeasible
                                                      : DesignStatus::failed;
}

/// Ipopt's end point against the best feasible candidate (see solve_ipopt).
struct Choice {
  EndPoint end;
  double end_value = kNaN;  ///< objective at the end point
  bool end_ok = false;      ///< end point feasible with a finite objective
  BestCandidate best;
  const Candidate* chosen = nullptr;  ///< the best candidate when it replaces the end point
};

Choice choose(Problem& problem, const IpoptOptions& options, IpoptTnlp& nlp, const Vector& start,
              bool converged) {
  Choice c;
  c.end = end_point(problem, nlp, start);
  // At the end point f = objective_at (for auxiliaries: f at complete(p), by contract).
  c.end_value = c.end.f;
  c.end_ok = c.end.feasible && std::isfinite(c.end_value);
  // Converged: price the violations within tolerance at Ipopt's multipliers, so that using
  // the tolerance on an active constraint is no gain.
  const bool have_multipliers = nlp.final_multipliers.z_lower.size() == problem.n_variables();
  const Multipliers* prices = converged && have_multipliers ? &nlp.final_multipliers : nullptr;
  const double end_merit = c.end_value + violation_price(problem, c.end.x, c.end.g, prices);
  c.best = best_candidate(problem, nlp.candidates, prices, options.rescore_candidates);
  const bool use_best =
      c.best.found && (!c.end_ok || c.best.merit < end_merit - 1e-9 * std::abs(end_merit));
  if (use_best) c.chosen = &nlp.candidates.all()[static_cast<size_t>(c.best.index)];
  return c;
}

/// The warning of a solved result whose design is not Ipopt's converged end point (none
/// otherwise).
std::optional<std::string> warning(const Choice& c, const IpoptTnlp& nlp, bool converged,
                                   const std::string& ipopt_status, double feasibility_tol) {
  const std::string head = converged ? "Ipopt ended"
                                     : "Ipopt did not converge (" +
                                           ipopt_status.substr(ipopt_status.find(": ") + 2) + ")";
  const std::string at = converged ? " at" : " and ended at";
  const double v = nlp.candidates.violation(c.end.x, c.end.g);
  if (!c.chosen && !c.end_ok) {
    return format(
        "Ipopt's end point violates a bound or constraint by %.3g (scaled), more than "
        "the feasibility tolerance %.3g",
        v, feasibility_tol);
  }
  if (!c.chosen) {
    if (converged) return std::nullopt;
    return head + "; its end point is the best feasible point it evaluated and is reported";
  }
  if (!c.end_ok) {
    return head + at +
           format(
               " an infeasible point (max scaled violation %.3g); the best feasible point it "
               "evaluated (%.3g) is reported",
               v, c.best.value);
  }
  const auto [e, b] = distinct(c.end_value, c.best.value);
  return head + at + " " + e +
         (c.chosen->is_start ? ", worse than its feasible start (" + b + "); the start is reported"
                             : ", worse than the best feasible point it evaluated (" + b +
                                   "); the best point is reported");
}

/// Chooses between Ipopt's end point and the best feasible candidate, describes the design
/// and concludes the result (see solve_ipopt).
void conclude_ipopt(Problem& problem, const IpoptOptions& options, IpoptTnlp& nlp,
                    Ipopt::ApplicationReturnStatus status, const Vector& start,
                    DesignResult& result) {
  record_start(problem, nlp, start, result);
  DesignStatus verdict = verdict_of(status);
  const bool converged = verdict == DesignStatus::solved;
  const Choice c = choose(problem, options, nlp, start, converged);
  result.final_objective = c.end_value;
  if (!converged && c.best.found && options.accept_best_feasible) verdict = DesignStatus::solved;
  const bool solved = verdict == DesignStatus::solved;
  if (solved) {
    result.ended_worse = c.chosen != nullptr;
    result.best_source = !c.chosen ? "final" : (c.chosen->is_start ? "start" : "iterate");
    const auto w = warning(c, nlp, converged, result.optimiser_message, options.feasibility_tol);
    if (w) result.warnings.push_back(*w);
  }
  // The design (or, not solved, the end point for diagnostics); multipliers belong to the end.
  const Vector& x = solved && c.chosen ? c.chosen->x : c.end.x;
  const bool have_multipliers = nlp.final_multipliers.z_lower.size() == problem.n_variables();
  if (have_multipliers) result.multipliers = nlp.final_multipliers;
  const BindingOptions binding{options.active_tol, options.bound_tol};
  const double violation =
      describe_constraints(problem, x, binding, result,
                           have_multipliers && !c.chosen ? &nlp.final_multipliers : nullptr);
  result.objective = problem.objective_at(problem.solution(x));
  conclude(result, verdict, problem.solution(x), violation);
}

}  // namespace

DesignResult solve_ipopt(Problem& problem, const IpoptOptions& options) {
  return solve_ipopt(problem, options, problem.start());
}

DesignResult solve_ipopt(Problem& problem, const IpoptOptions& options, const Vector& start) {
  const auto t0 = std::chrono::steady_clock::now();
  TMDFE_ASSERT(start.size() == problem.n_variables());
  DesignResult result;
  const int values0 = problem.n_value_evaluations();
  const int grads0 = problem.n_gradient_evaluations();
  const Vector x0 = start.cwiseMax(problem.x_lower()).cwiseMin(problem.x_upper());
  Ipopt::SmartPtr<IpoptTnlp> nlp = new IpoptTnlp(problem, options, x0, result);
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  if (options.capture_output) {
    Ipopt::SmartPtr<Ipopt::Journal> j =
        new StringJournal(static_cast<Ipopt::EJournalLevel>(options.capture_level), result.log);
    app->Jnlst()->AddJournal(j);
  }
  set_options(*app->Options(), options);
  Ipopt::ApplicationReturnStatus status = app->Initialize();
  if (status == Ipopt::Solve_Succeeded) status = app->OptimizeTNLP(nlp);
  if (nlp->error) std::rethrow_exception(nlp->error);

  result.iterations = result.history.empty() ? 0 : result.history.back().iteration;
  result.optimiser_message = status_text(status);
  result.last_iterate = nlp->final_x.size() ? nlp->final_x : x0;
  conclude_ipopt(problem, options, *nlp, status, x0, result);
  result.n_objective_evaluations = problem.n_value_evaluations() - values0;
  result.n_gradient_evaluations = problem.n_gradient_evaluations() - grads0;
  result.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return result;
}

}  // namespace tmdfe::optimise
