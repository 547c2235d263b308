#include "absorber/objective.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <utility>

#include "common/error.h"
#include "common/format.h"

namespace tmdfe::absorber {

namespace {

constexpr double kTwoPi = 2 * std::numbers::pi;

std::string hz_label(double omega) { return format_number(omega / kTwoPi); }

void check_set(const ResponseSet& set, const std::string& key) {
  if (set.points.empty() || set.outputs.empty()) {
    throw InputError(SourceLocation{}, key,
                     std::to_string(set.points.size()) + " points, " +
                         std::to_string(set.outputs.size()) +
                         " outputs; expected at least one of each");
  }
}

}  // namespace

std::vector<ResponsePoint> band_points(const std::vector<double>& frequencies_hz,
                                       const ComplexVector& force) {
  std::vector<ResponsePoint> pts;
  const double w = 1.0 / static_cast<double>(std::max<size_t>(frequencies_hz.size(), 1));
  for (double f : frequencies_hz) pts.push_back({kTwoPi * f, 0.0, force, w});
  return pts;
}

std::vector<ResponsePoint> speed_range_points(const std::vector<double>& speeds_hz,
                                              const ComplexVector& unbalance, bool spin_follows) {
  std::vector<ResponsePoint> pts;
  const double w = 1.0 / static_cast<double>(std::max<size_t>(speeds_hz.size(), 1));
  for (double f : speeds_hz) {
    const double omega = kTwoPi * f;
    pts.push_back({omega, spin_follows ? omega : 0.0, (omega * omega) * unbalance, w});
  }
  return pts;
}

std::vector<ResponsePoint> spectrum_points(const std::vector<double>& frequencies_hz,
                                           const ComplexMatrix& forces) {
  TMDFE_ASSERT(static_cast<Index>(frequencies_hz.size()) == forces.cols());
  std::vector<ResponsePoint> pts;
  const double w = 1.0 / static_cast<double>(std::max<size_t>(frequencies_hz.size(), 1));
  for (size_t j = 0; j < frequencies_hz.size(); ++j) {
    pts.push_back({kTwoPi * frequencies_hz[j], 0.0, forces.col(static_cast<Index>(j)), w});
  }
  return pts;
}

double rms_response(const DesignModel& model, const Vector& p, const ResponseSet& set, Vector* grad,
                    LinearAlgebra algebra) {
  const HarmonicOutputs h =
      harmonic_outputs(model, p, set.points, set.outputs, grad != nullptr, algebra);
  // MS = Σ_j v_j Σ_k w_k |y|²; d|y|²/dp = 2 Re(conj(y) dy/dp); dJ/dp = dMS/dp / (2J).
  double ms = 0;
  Vector dms = Vector::Zero(model.n_parameters());
  for (size_t j = 0; j < set.points.size(); ++j) {
    const double v = set.points[j].weight;
    for (size_t k = 0; k < set.outputs.size(); ++k) {
      const double w = v * set.outputs[k].weight;
      const Complex y = h.y(static_cast<Index>(k), static_cast<Index>(j));
      ms += w * std::norm(y);
      if (grad)
        dms += 2.0 * w * (std::conj(y) * h.dy[j].row(static_cast<Index>(k))).real().transpose();
    }
  }
  const double J = std::sqrt(ms);
  if (grad) *grad = J > 0 ? Vector(dms / (2.0 * J)) : Vector(Vector::Zero(dms.size()));
  return J;
}

Vector squared_amplitudes(const DesignModel& model, const Vector& p, const ResponseSet& set,
                          Matrix* jac, LinearAlgebra algebra) {
  const HarmonicOutputs h =
      harmonic_outputs(model, p, set.points, set.outputs, jac != nullptr, algebra);
  const Index no = static_cast<Index>(set.outputs.size());
  const Index m = no * static_cast<Index>(set.points.size());
  Vector a(m);
  if (jac) jac->resize(m, model.n_parameters());
  for (Index j = 0; j < static_cast<Index>(set.points.size()); ++j) {
    for (Index k = 0; k < no; ++k) {
      const Complex y = h.y(k, j);
      a[j * no + k] = std::norm(y);
      if (jac)
        jac->row(j * no + k) = 2.0 * (std::conj(y) * h.dy[static_cast<size_t>(j)].row(k)).real();
    }
  }
  return a;
}

DesignProblem::DesignProblem(const DesignModel& model, Objective objective,
                             std::vector<AmplitudeConstraint> constraints, const Vector& start,
                             LinearAlgebra algebra)
    : model_(model),
      objective_(std::move(objective)),
      constraints_(std::move(constraints)),
      algebra_(algebra) {
  TMDFE_ASSERT(start.size() == model_.n_parameters());
  if (objective_.kind != ObjectiveKind::h2) check_set(objective_.response, "objective.response");
  set_variables(start);
  set_constraint_layout();
  set_typical_magnitudes();
}

/// Bounds, typical magnitudes, names and the start of p from the model's parameters (the
/// epigraph variable's slot is filled by set_typical_magnitudes).
void DesignProblem::set_variables(const Vector& start) {
  const auto& params = model_.parameters();
  const Index nx = n_variables();
  x_lower_.resize(nx);
  x_upper_.resize(nx);
  x_typical_.resize(nx);
  start_.resize(nx);
  for (Index i = 0; i < n_parameters(); ++i) {
    const ParameterInfo& pi = params[static_cast<size_t>(i)];
    x_lower_[i] = pi.lower;
    x_upper_[i] = pi.upper;
    x_typical_[i] = pi.typical > 0 ? pi.typical : 1.0;
    x_names_.push_back(pi.name);
    start_[i] = std::clamp(start[i], pi.lower, pi.upper);
  }
}

/// Constraint rows in order (epigraph, amplitude, explicit), their names and bounds.
void DesignProblem::set_constraint_layout() {
  if (epigraph()) {
    n_epigraph_ =
        static_cast<Index>(objective_.response.points.size() * objective_.response.outputs.size());
    for (const ResponsePoint& pt : objective_.response.points) {
      for (const Output& o : objective_.response.outputs) {
        g_names_.push_back("peak[" + o.name + "@" + hz_label(pt.omega) + " Hz]");
      }
    }
  }
  for (const AmplitudeConstraint& c : constraints_) {
    check_set(c.set, "constraints." + c.name);
    if (!(c.limit > 0)) {
      throw InputError(SourceLocation{}, "constraints." + c.name + ".limit",
                       std::to_string(c.limit) + "; expected a positive amplitude limit");
    }
    for (const ResponsePoint& pt : c.set.points) {
      for (const Output& o : c.set.outputs) {
        g_names_.push_back(c.name + "[" + o.name + "@" + hz_label(pt.omega) + " Hz]");
        ++n_amplitude_;
      }
    }
  }
  const std::vector<ExplicitConstraint> ex = model_.explicit_constraints();
  n_explicit_ = static_cast<Index>(ex.size());
  for (const ExplicitConstraint& e : ex) g_names_.push_back(e.name);

  const Index m = n_constraints();
  g_lower_.resize(m);
  g_upper_.resize(m);
  g_lower_.head(n_epigraph_).setConstant(-1e300);
  g_upper_.head(n_epigraph_).setZero();
  g_lower_.segment(n_epigraph_, n_amplitude_).setConstant(-1e300);
  g_upper_.segment(n_epigraph_, n_amplitude_).setOnes();
  for (Index e = 0; e < n_explicit_; ++e) {
    g_lower_[n_epigraph_ + n_amplitude_ + e] = ex[static_cast<size_t>(e)].lower;
    g_upper_[n_epigraph_ + n_amplitude_ + e] = ex[static_cast<size_t>(e)].upper;
  }
}

/// Typical magnitudes at the start (see x_typical()); the epigraph t starts at the start peak
/// (feasible).
void DesignProblem::set_typical_magnitudes() {
  const Index np = n_parameters();
  if (epigraph()) {
    start_[np] = 0.0;
    evaluate(start_, false);
    const double peak = g_.head(n_epigraph_).maxCoeff();
    start_[np] = peak;
    x_lower_[np] = 0.0;
    x_upper_[np] = 1e300;
    x_typical_[np] = peak > 0 ? peak : 1.0;
    x_names_.push_back("peak_squared");
    have_values_ = false;
  }
  // f_typ: for the epigraph form the start peak; otherwise the change of f when every
  // variable moves by its typical magnitude, ‖∇f(x₀) ∘ x_typ‖∞ (gradient-based: a flat
  // objective, e.g. a band RMS the absorbers change by 1 %, otherwise leaves L-BFGS creeping
  // with tiny steps), falling back to |f(x₀)|.
  evaluate(start_, !epigraph());
  if (epigraph()) {
    f_typical_ = x_typical_[np];
  } else {
    const double slope = dj_.cwiseProduct(x_typical_.head(np)).lpNorm<Eigen::Infinity>();
    f_typical_ = slope > 1e-8 * std::abs(j_) ? slope : (j_ != 0 ? std::abs(j_) : 1.0);
  }
  const Index m = n_constraints();
  g_typical_.resize(m);
  for (Index i = 0; i < m; ++i) {
    if (i < n_epigraph_) {
      g_typical_[i] = x_typical_[np];
    } else if (i < n_epigraph_ + n_amplitude_) {
      g_typical_[i] = 1.0;
    } else {
      const double mag = std::max(std::abs(g_lower_[i]) < 1e299 ? std::abs(g_lower_[i]) : 0.0,
                                  std::abs(g_upper_[i]) < 1e299 ? std::abs(g_upper_[i]) : 0.0);
      g_typical_[i] = std::max({mag, std::abs(g_[i]), 1e-300});
    }
  }
}

void DesignProblem::evaluate(const Vector& x, bool gradient) {
  if (gradient ? (have_gradients_ && cached_grad_x_ == x) : (have_values_ && cached_x_ == x)) {
    return;
  }
  const Index np = n_parameters();
  const Vector p = x.head(np);
  const Index nx = n_variables();
  g_.resize(n_constraints());
  if (gradient) dg_ = Matrix::Zero(n_constraints(), nx);

  // Objective part.
  if (objective_.kind == ObjectiveKind::rms) {
    j_ = rms_response(model_, p, objective_.response, gradient ? &dj_ : nullptr, algebra_);
  } else if (objective_.kind == ObjectiveKind::h2) {
    j_ = h2_response(model_, p, objective_.noise, objective_.h2_outputs, gradient ? &dj_ : nullptr);
  } else {
    // Epigraph rows |y_kj|² − t.
    Matrix jac;
    const Vector a =
        squared_amplitudes(model_, p, objective_.response, gradient ? &jac : nullptr, algebra_);
    j_ = a.maxCoeff();
    g_.head(n_epigraph_) = a.array() - x[np];
    if (gradient) {
      dg_.block(0, 0, n_epigraph_, np) = jac;
      dg_.col(np).head(n_epigraph_).setConstant(-1.0);
      dj_ = Vector::Zero(np);
    }
  }
  // Amplitude constraints |y|²/limit².
  Index row = n_epigraph_;
  for (const AmplitudeConstraint& c : constraints_) {
    Matrix jac;
    const Vector a = squared_amplitudes(model_, p, c.set, gradient ? &jac : nullptr, algebra_);
    const double s = 1.0 / (c.limit * c.limit);
    g_.segment(row, a.size()) = s * a;
    if (gradient) dg_.block(row, 0, a.size(), np) = s * jac;
    row += static_cast<Index>(a.size());
  }
  // Explicit constraints.
  if (n_explicit_ > 0) {
    Vector ge;
    Matrix je;
    model_.explicit_constraint_values(p, ge, je);
    TMDFE_ASSERT(ge.size() == n_explicit_ && je.rows() == n_explicit_ && je.cols() == np);
    g_.segment(row, n_explicit_) = ge;
    if (gradient) dg_.block(row, 0, n_explicit_, np) = je;
  }
  cached_x_ = x;
  have_values_ = true;
  if (!gradient) ++n_values_;
  if (gradient) {
    cached_grad_x_ = x;
    have_gradients_ = true;
    ++n_gradients_;
  }
}

double DesignProblem::f(const Vector& x) {
  if (epigraph()) return x[n_parameters()];
  evaluate(x, false);
  return j_;
}

Vector DesignProblem::grad_f(const Vector& x) {
  Vector gr = Vector::Zero(n_variables());
  if (epigraph()) {
    gr[n_parameters()] = 1.0;
    return gr;
  }
  evaluate(x, true);
  gr.head(n_parameters()) = dj_;
  return gr;
}

Vector DesignProblem::g(const Vector& x) {
  evaluate(x, false);
  return g_;
}

Matrix DesignProblem::jac_g(const Vector& x) {
  evaluate(x, true);
  return dg_;
}

Vector DesignProblem::complete(const Vector& p) {
  Vector x = Vector::Zero(n_variables());
  x.head(n_parameters()) = p;
  if (epigraph()) x[n_parameters()] = objective_at(p);
  return x;
}

double DesignProblem::objective_at(const Vector& p) {
  Vector x = Vector::Zero(n_variables());
  x.head(n_parameters()) = p;
  evaluate(x, false);
  return j_;
}

double DesignProblem::penalised(const Vector& p, double rho) {
  const double j = objective_at(p);
  // The epigraph rows are eliminated with t; the others are cached at p.
  return j + f_typical_ * rho * optimise::squared_violation(*this, g_, n_epigraph_);
}

}  // namespace tmdfe::absorber
