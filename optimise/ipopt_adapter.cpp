#include "optimise/ipopt_adapter.h"

#include <IpIpoptApplication.hpp>
#include <IpTNLP.hpp>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <exception>

#include "common/error.h"

namespace tmdfe::optimise {

namespace {

using Ipopt::Number;
using IpIndex = Ipopt::Index;

constexpr double kInf = 2e19;  // Ipopt treats |bound| ≥ 1e19 as none

double ipopt_bound(double b) { return std::max(-kInf, std::min(kInf, b)); }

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

class Adapter : public Ipopt::TNLP {
 public:
  Adapter(Problem& problem, const IpoptOptions& options, DesignResult& result)
      : problem_(problem), result_(result), exact_hessian_(options.hessian == IpoptHessian::exact) {
    TMDFE_ASSERT(!exact_hessian_ || problem.has_hessian());
    const bool scale = options.scaling != IpoptScaling::none;
    sx_ = scale ? problem.x_typical() : Vector(Vector::Ones(problem.n_variables()));
    sg_ = scale ? problem.g_typical() : Vector(Vector::Ones(problem.n_constraints()));
    sf_ = scale ? problem.f_typical() : 1.0;
  }

  std::exception_ptr error;
  Vector final_x;

  bool get_nlp_info(IpIndex& n, IpIndex& m, IpIndex& nnz_jac, IpIndex& nnz_h,
                    IndexStyleEnum& style) override {
    n = problem_.n_variables();
    m = problem_.n_constraints();
    nnz_jac = n * m;                               // dense Jacobian: few variables
    nnz_h = exact_hessian_ ? n * (n + 1) / 2 : 0;  // dense lower triangle
    style = C_STYLE;
    return true;
  }

  bool get_bounds_info(IpIndex n, Number* xl, Number* xu, IpIndex m, Number* gl,
                       Number* gu) override {
    for (IpIndex i = 0; i < n; ++i) {
      xl[i] = scaled_bound(problem_.x_lower()[i], sx_[i]);
      xu[i] = scaled_bound(problem_.x_upper()[i], sx_[i]);
    }
    for (IpIndex i = 0; i < m; ++i) {
      gl[i] = scaled_bound(problem_.g_lower()[i], sg_[i]);
      gu[i] = scaled_bound(problem_.g_upper()[i], sg_[i]);
    }
    return true;
  }

  bool get_starting_point(IpIndex n, bool init_x, Number* x, bool init_z, Number*, Number*, IpIndex,
                          bool init_lambda, Number*) override {
    if (!init_x || init_z || init_lambda) return false;
    for (IpIndex i = 0; i < n; ++i) x[i] = problem_.start()[i] / sx_[i];
    return true;
  }

  // Ipopt sees x̂ = x / x_typ, f̂ = f / f_typ, ĝ = g / g_typ: every quantity O(1), so that
  // its tolerances and its derivative checker (which compares against max(1, |∂|)) work in
  // SI units of any size (displacements of 1e-7 m, stiffnesses of 1e5 N/m).
  bool eval_f(IpIndex n, const Number* x, bool, Number& f) override {
    return guarded([&] { f = problem_.f(unscale(x, n)) / sf_; });
  }
  bool eval_grad_f(IpIndex n, const Number* x, bool, Number* grad) override {
    return guarded([&] {
      Eigen::Map<Vector>(grad, n) = problem_.grad_f(unscale(x, n)).cwiseProduct(sx_) / sf_;
    });
  }
  bool eval_g(IpIndex n, const Number* x, bool, IpIndex m, Number* g) override {
    return guarded(
        [&] { Eigen::Map<Vector>(g, m) = problem_.g(unscale(x, n)).cwiseQuotient(sg_); });
  }
  bool eval_jac_g(IpIndex n, const Number* x, bool, IpIndex m, IpIndex, IpIndex* irow,
                  IpIndex* jcol, Number* values) override {
    return guarded([&] {
      if (values == nullptr) {
        for (IpIndex r = 0, k = 0; r < m; ++r) {
          for (IpIndex c = 0; c < n; ++c, ++k) {
            irow[k] = r;
            jcol[k] = c;
          }
        }
        return;
      }
      const Matrix jac = problem_.jac_g(unscale(x, n));
      for (IpIndex r = 0, k = 0; r < m; ++r) {
        for (IpIndex c = 0; c < n; ++c, ++k) values[k] = jac(r, c) * sx_[c] / sg_[r];
      }
    });
  }
  // ∇²_x̂ L̂ = diag(x_typ) (σ/f_typ ∇²f + Σᵢ λᵢ/g_typ,ᵢ ∇²gᵢ) diag(x_typ), lower triangle row
  // by row.
  bool eval_h(IpIndex n, const Number* x, bool, Number obj_factor, IpIndex m, const Number* lambda,
              bool, IpIndex, IpIndex* irow, IpIndex* jcol, Number* values) override {
    if (values == nullptr) {
      for (IpIndex r = 0, k = 0; r < n; ++r) {
        for (IpIndex c = 0; c <= r; ++c, ++k) irow[k] = r, jcol[k] = c;
      }
      return true;
    }
    return guarded([&] {
      const Vector l =
          m > 0 ? Vector(Eigen::Map<const Vector>(lambda, m).cwiseQuotient(sg_)) : Vector();
      const Matrix h = problem_.hessian(unscale(x, n), obj_factor / sf_, l);
      for (IpIndex r = 0, k = 0; r < n; ++r) {
        for (IpIndex c = 0; c <= r; ++c, ++k) values[k] = h(r, c) * sx_[r] * sx_[c];
      }
    });
  }

  bool intermediate_callback(Ipopt::AlgorithmMode, IpIndex iter, Number obj_value, Number inf_pr,
                             Number, Number, Number, Number, Number, Number, IpIndex,
                             const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    result_.history.push_back({iter, obj_value * sf_, inf_pr});
    // Never a request to stop: an error stored here fails the next evaluation instead.
    guarded([&] { problem_.iterate_accepted(); });
    return true;
  }

  void finalize_solution(Ipopt::SolverReturn, IpIndex n, const Number* x, const Number*,
                         const Number*, IpIndex, const Number*, const Number*, Number,
                         const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    final_x = unscale(x, n);
  }

 private:
  Vector unscale(const Number* x, IpIndex n) const {
    return Eigen::Map<const Vector>(x, n).cwiseProduct(sx_);
  }
  static double scaled_bound(double b, double s) {
    return std::abs(b) >= 1e19 ? ipopt_bound(b) : ipopt_bound(b / s);
  }

  template <class F>
  bool guarded(F&& body) {
    if (error) return false;
    try {
      body();
      return true;
    } catch (const RejectedPoint& e) {
      ++result_.n_rejected_points;
      result_.last_rejection = e.what();
      return false;
    } catch (...) {
      error = std::current_exception();
      return false;
    }
  }

  Problem& problem_;
  DesignResult& result_;
  bool exact_hessian_;
  Vector sx_, sg_;
  double sf_ = 1;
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

}  // namespace

DesignResult solve_ipopt(Problem& problem, const IpoptOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  DesignResult result;
  const int values0 = problem.n_value_evaluations();
  const int grads0 = problem.n_gradient_evaluations();
  Ipopt::SmartPtr<Adapter> nlp = new Adapter(problem, options, result);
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
  result.n_objective_evaluations = problem.n_value_evaluations() - values0;
  result.n_gradient_evaluations = problem.n_gradient_evaluations() - grads0;
  result.optimiser_message = status_text(status);
  result.last_iterate = nlp->final_x.size() ? nlp->final_x : problem.start();
  const Vector& x = result.last_iterate;
  const double violation = describe_constraints(problem, x, options.active_tol, result);
  result.objective = problem.objective_at(problem.solution(x));
  const DesignStatus verdict =
      status == Ipopt::Solve_Succeeded || status == Ipopt::Solved_To_Acceptable_Level
          ? DesignStatus::solved
          : (status == Ipopt::Infeasible_Problem_Detected ? DesignStatus::infeasible
                                                          : DesignStatus::failed);
  conclude(result, verdict, problem.solution(x), violation);
  result.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return result;
}

}  // namespace tmdfe::optimise
