#pragma once
/// \file The Ipopt TNLP over a Problem (internal to the Ipopt adapter, ipopt_adapter.h):
/// transformed and scaled variables (variable_map.h), scaled f and g, chain-rule derivatives,
/// candidate recording for best-point tracking, the end point and its multipliers. Callbacks
/// never throw: an exception is stored in `error` (RejectedPoint: counted, the point rejected).
#include <IpTNLP.hpp>
#include <exception>
#include <optional>

#include "optimise/candidates.h"
#include "optimise/design_result.h"
#include "optimise/ipopt_adapter.h"
#include "optimise/problem.h"
#include "optimise/variable_map.h"

namespace tmdfe::optimise {

class IpoptTnlp : public Ipopt::TNLP {
 public:
  using Number = Ipopt::Number;
  using IpIndex = Ipopt::Index;

  /// start: the full x (problem units, inside the bounds). Throws InputError for a log
  /// variable without a positive lower bound.
  IpoptTnlp(Problem& problem, const IpoptOptions& options, const Vector& start,
            DesignResult& result);

  std::exception_ptr error;       ///< the first non-RejectedPoint exception of a callback
  CandidateSet candidates;        ///< feasible evaluated points
  std::optional<Vector> start_g;  ///< g at the start when Ipopt evaluated it there
  std::optional<double> start_f;  ///< f at the start when Ipopt evaluated it there
  Vector final_x;                 ///< Ipopt's end point (problem units); empty if none
  Multipliers final_multipliers;  ///< at final_x, problem units (ipopt_adapter.h)

  bool get_nlp_info(IpIndex& n, IpIndex& m, IpIndex& nnz_jac, IpIndex& nnz_h,
                    IndexStyleEnum& style) override;
  bool get_bounds_info(IpIndex n, Number* xl, Number* xu, IpIndex m, Number* gl,
                       Number* gu) override;
  bool get_starting_point(IpIndex n, bool init_x, Number* x, bool init_z, Number*, Number*, IpIndex,
                          bool init_lambda, Number*) override;
  bool eval_f(IpIndex n, const Number* x, bool, Number& f) override;
  bool eval_grad_f(IpIndex n, const Number* x, bool, Number* grad) override;
  bool eval_g(IpIndex n, const Number* x, bool, IpIndex m, Number* g) override;
  bool eval_jac_g(IpIndex n, const Number* x, bool, IpIndex m, IpIndex, IpIndex* irow,
                  IpIndex* jcol, Number* values) override;
  bool eval_h(IpIndex n, const Number* x, bool, Number obj_factor, IpIndex m, const Number* lambda,
              bool, IpIndex, IpIndex* irow, IpIndex* jcol, Number* values) override;
  bool intermediate_callback(Ipopt::AlgorithmMode, IpIndex iter, Number obj_value, Number inf_pr,
                             Number, Number, Number, Number, Number, Number, IpIndex,
                             const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override;
  void finalize_solution(Ipopt::SolverReturn, IpIndex n, const Number* x, const Number* z_l,
                         const Number* z_u, IpIndex m, const Number*, const Number* lambda, Number,
                         const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override;

 private:
  /// Records f or g at internal point z; offers the point as a candidate once both are known.
  void note(const Number* z, IpIndex n, const double* f, const Vector* g);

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
  VariableMap map_;
  Vector sg_;
  double sf_ = 1;
  std::function<void(int, double, double)> on_iteration_;
  Vector start_, start_z_;
  // The point being evaluated: f and g as far as known.
  Vector pending_z_;
  std::optional<double> pending_f_;
  std::optional<Vector> pending_g_;
  bool pending_offered_ = false;
};

}  // namespace tmdfe::optimise
