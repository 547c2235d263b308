#include "optimise/ipopt_tnlp.h"

#include <algorithm>
#include <cmath>

#include "common/error.h"

namespace tmdfe::optimise {

namespace {

constexpr double kInf = 2 * kNoBound;  // Ipopt treats |bound| ≥ 1e19 as none

double scaled_bound(double b, double s) {
  return std::abs(b) >= kNoBound ? std::clamp(b, -kInf, kInf) : std::clamp(b / s, -kInf, kInf);
}

}  // namespace

IpoptTnlp::IpoptTnlp(Problem& problem, const IpoptOptions& options, const Vector& start,
                     DesignResult& result)
    : candidates(problem, options.feasibility_tol),
      problem_(problem),
      result_(result),
      exact_hessian_(options.hessian == IpoptHessian::exact),
      map_(problem, options.scaling != IpoptScaling::none),
      on_iteration_(options.on_iteration),
      start_(start) {
  TMDFE_ASSERT(!exact_hessian_ || problem.has_hessian());
  TMDFE_ASSERT(start.size() == problem.n_variables());
  const bool scale = options.scaling != IpoptScaling::none;
  sg_ = scale ? problem.g_typical() : Vector(Vector::Ones(problem.n_constraints()));
  sf_ = scale ? problem.f_typical() : 1.0;
  start_z_ = map_.to_internal(start_);
}

bool IpoptTnlp::get_nlp_info(IpIndex& n, IpIndex& m, IpIndex& nnz_jac, IpIndex& nnz_h,
                             IndexStyleEnum& style) {
  n = problem_.n_variables();
  m = problem_.n_constraints();
  nnz_jac = n * m;                               // dense Jacobian: few variables
  nnz_h = exact_hessian_ ? n * (n + 1) / 2 : 0;  // dense lower triangle
  style = C_STYLE;
  return true;
}

bool IpoptTnlp::get_bounds_info(IpIndex n, Number* xl, Number* xu, IpIndex m, Number* gl,
                                Number* gu) {
  for (IpIndex i = 0; i < n; ++i) {
    xl[i] = map_.internal_bound(i, problem_.x_lower()[i]);
    xu[i] = map_.internal_bound(i, problem_.x_upper()[i]);
  }
  for (IpIndex i = 0; i < m; ++i) {
    gl[i] = scaled_bound(problem_.g_lower()[i], sg_[i]);
    gu[i] = scaled_bound(problem_.g_upper()[i], sg_[i]);
  }
  return true;
}

bool IpoptTnlp::get_starting_point(IpIndex n, bool init_x, Number* x, bool init_z, Number*, Number*,
                                   IpIndex, bool init_lambda, Number*) {
  if (!init_x || init_z || init_lambda) return false;
  for (IpIndex i = 0; i < n; ++i) x[i] = start_z_[i];
  return true;
}

// Ipopt sees x̂ = T(x), f̂ = f / f_typ, ĝ = g / g_typ: every quantity O(1), so that its
// tolerances and its derivative checker (which compares against max(1, |∂|)) work in SI
// units of any size (displacements of 1e-7 m, stiffnesses of 1e5 N/m).
bool IpoptTnlp::eval_f(IpIndex n, const Number* x, bool, Number& f) {
  return guarded([&] {
    const double v = problem_.f(map_.to_problem(x, n));
    f = v / sf_;
    note(x, n, &v, nullptr);
  });
}

bool IpoptTnlp::eval_grad_f(IpIndex n, const Number* x, bool, Number* grad) {
  return guarded([&] {
    const Vector p = map_.to_problem(x, n);
    Eigen::Map<Vector>(grad, n) = problem_.grad_f(p).cwiseProduct(map_.dx_dz(p)) / sf_;
  });
}

bool IpoptTnlp::eval_g(IpIndex n, const Number* x, bool, IpIndex m, Number* g) {
  return guarded([&] {
    const Vector v = problem_.g(map_.to_problem(x, n));
    Eigen::Map<Vector>(g, m) = v.cwiseQuotient(sg_);
    note(x, n, nullptr, &v);
  });
}

bool IpoptTnlp::eval_jac_g(IpIndex n, const Number* x, bool, IpIndex m, IpIndex, IpIndex* irow,
                           IpIndex* jcol, Number* values) {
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
    const Vector p = map_.to_problem(x, n);
    const Vector d = map_.dx_dz(p);
    const Matrix jac = problem_.jac_g(p);
    for (IpIndex r = 0, k = 0; r < m; ++r) {
      for (IpIndex c = 0; c < n; ++c, ++k) values[k] = jac(r, c) * d[c] / sg_[r];
    }
  });
}

// ∇²_x̂ L̂ = D (σ/f_typ ∇²f + Σᵢ λᵢ/g_typ,ᵢ ∇²gᵢ) D + diag(d''ᵢ ∂L̂/∂xᵢ), lower triangle row
// by row (D = diag(dx/dx̂), d'' = d²x/dx̂²: the second term only for log variables).
bool IpoptTnlp::eval_h(IpIndex n, const Number* x, bool, Number obj_factor, IpIndex m,
                       const Number* lambda, bool, IpIndex, IpIndex* irow, IpIndex* jcol,
                       Number* values) {
  if (values == nullptr) {
    for (IpIndex r = 0, k = 0; r < n; ++r) {
      for (IpIndex c = 0; c <= r; ++c, ++k) irow[k] = r, jcol[k] = c;
    }
    return true;
  }
  return guarded([&] {
    const Vector p = map_.to_problem(x, n);
    const Vector l =
        m > 0 ? Vector(Eigen::Map<const Vector>(lambda, m).cwiseQuotient(sg_)) : Vector();
    const double sigma = obj_factor / sf_;
    const Matrix h = problem_.hessian(p, sigma, l);
    const Vector d = map_.dx_dz(p);
    Vector diagonal = Vector::Zero(n);
    if (map_.any_log()) {
      Vector grad_l = sigma * problem_.grad_f(p);
      if (m > 0) grad_l += problem_.jac_g(p).transpose() * l;
      diagonal = map_.d2x_dz2(p).cwiseProduct(grad_l);
    }
    for (IpIndex r = 0, k = 0; r < n; ++r) {
      for (IpIndex c = 0; c <= r; ++c, ++k) {
        values[k] = h(r, c) * d[r] * d[c] + (r == c ? diagonal[r] : 0.0);
      }
    }
  });
}

bool IpoptTnlp::intermediate_callback(Ipopt::AlgorithmMode, IpIndex iter, Number obj_value,
                                      Number inf_pr, Number, Number, Number, Number, Number, Number,
                                      IpIndex, const Ipopt::IpoptData*,
                                      Ipopt::IpoptCalculatedQuantities*) {
  result_.history.push_back({iter, obj_value * sf_, inf_pr});
  // Never a request to stop: an error stored here fails the next evaluation instead.
  guarded([&] { problem_.iterate_accepted(); });
  if (on_iteration_) {
    guarded([&] { on_iteration_(static_cast<int>(iter), obj_value * sf_, inf_pr); });
  }
  return true;
}

void IpoptTnlp::finalize_solution(Ipopt::SolverReturn, IpIndex n, const Number* x,
                                  const Number* z_l, const Number* z_u, IpIndex m, const Number*,
                                  const Number* lambda, Number, const Ipopt::IpoptData*,
                                  Ipopt::IpoptCalculatedQuantities*) {
  if (x == nullptr) return;
  final_x = map_.to_problem(x, n);
  // λ = λ̂ f_typ / g_typ, z = ẑ f_typ / (dx/dx̂) (ipopt_adapter.h).
  if (lambda != nullptr && m > 0) {
    final_multipliers.lambda = Eigen::Map<const Vector>(lambda, m).cwiseQuotient(sg_) * sf_;
  } else {
    final_multipliers.lambda = Vector::Zero(m);
  }
  const Vector d = map_.dx_dz(final_x);
  if (z_l != nullptr && z_u != nullptr) {
    final_multipliers.z_lower = Eigen::Map<const Vector>(z_l, n).cwiseQuotient(d) * sf_;
    final_multipliers.z_upper = Eigen::Map<const Vector>(z_u, n).cwiseQuotient(d) * sf_;
  }
}

void IpoptTnlp::note(const Number* z, IpIndex n, const double* f, const Vector* g) {
  const Eigen::Map<const Vector> zv(z, n);
  if (pending_z_.size() != n || pending_z_ != zv) {
    pending_z_ = zv;
    pending_f_.reset();
    pending_g_.reset();
    pending_offered_ = false;
  }
  if (f) pending_f_ = *f;
  if (g) pending_g_ = *g;
  const bool have_g = pending_g_.has_value() || problem_.n_constraints() == 0;
  if (pending_offered_ || !pending_f_ || !have_g) return;
  pending_offered_ = true;
  const Vector gv = pending_g_ ? *pending_g_ : Vector();
  const bool is_start = pending_z_ == start_z_;
  if (is_start) {
    start_f = *pending_f_;
    start_g = gv;
  }
  candidates.offer(map_.to_problem(z, n), *pending_f_, gv, is_start);
}

}  // namespace tmdfe::optimise
