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
  for (double f : frequencies_hz) pts.push_back({kTwoPi * f, 0.0, force, w, {}});
  return pts;
}

std::vector<ResponsePoint> speed_range_points(const std::vector<double>& speeds_hz,
                                              const ComplexVector& unbalance, bool spin_follows) {
  std::vector<ResponsePoint> pts;
  const double w = 1.0 / static_cast<double>(std::max<size_t>(speeds_hz.size(), 1));
  for (double f : speeds_hz) {
    const double omega = kTwoPi * f;
    pts.push_back({omega, spin_follows ? omega : 0.0, (omega * omega) * unbalance, w, {}});
  }
  return pts;
}

std::vector<ResponsePoint> spectrum_points(const std::vector<double>& frequencies_hz,
                                           const ComplexMatrix& forces) {
  TMDFE_ASSERT(static_cast<Index>(frequencies_hz.size()) == forces.cols());
  std::vector<ResponsePoint> pts;
  const double w = 1.0 / static_cast<double>(std::max<size_t>(frequencies_hz.size(), 1));
  for (size_t j = 0; j < frequencies_hz.size(); ++j) {
    pts.push_back({kTwoPi * frequencies_hz[j], 0.0, forces.col(static_cast<Index>(j)), w, {}});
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
    : DesignProblem(std::vector<DesignScenario>{{"", &model, std::move(objective),
                                                 std::move(constraints)}},
                    start, algebra) {}

DesignProblem::DesignProblem(std::vector<DesignScenario> scenarios, const Vector& start,
                             LinearAlgebra algebra)
    : scenarios_(std::move(scenarios)), algebra_(algebra) {
  TMDFE_ASSERT(!scenarios_.empty() && scenarios_.front().model);
  TMDFE_ASSERT(start.size() == model().n_parameters());
  check_scenarios();
  epigraph_ = kind() == ObjectiveKind::peak ||
              (kind() == ObjectiveKind::rms && scenarios_.size() > 1);
  set_variables(start);
  set_constraint_layout();
  set_typical_magnitudes();
}

namespace {

bool same_points(const std::vector<ResponsePoint>& a, const std::vector<ResponsePoint>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t j = 0; j < a.size(); ++j) {
    if (a[j].omega != b[j].omega || a[j].spin != b[j].spin || a[j].force != b[j].force)
      return false;
  }
  return true;
}

std::string scenario_prefix(const DesignScenario& s) { return s.name.empty() ? "" : s.name + ":"; }

}  // namespace

/// Every scenario poses the same objective kind on a model with the same parameters; the
/// amplitude limits are positive.
void DesignProblem::check_scenarios() {
  for (const DesignScenario& sc : scenarios_) {
    TMDFE_ASSERT(sc.model && sc.model->n_parameters() == model().n_parameters());
    if (sc.objective.kind != kind())
      throw InputError(SourceLocation{}, "scenarios", "scenarios with different objectives");
    if (kind() != ObjectiveKind::h2) check_set(sc.objective.response, "objective.response");
    std::vector<char> shares;
    for (const AmplitudeConstraint& c : sc.constraints) {
      check_set(c.set, "constraints." + c.name);
      const std::size_t rows = c.set.points.size() * (c.combined ? 1 : c.set.outputs.size());
      if (c.limits.empty() ? !(c.limit > 0)
                           : c.limits.size() != rows ||
                                 std::any_of(c.limits.begin(), c.limits.end(),
                                             [](double l) { return !(l > 0); })) {
        throw InputError(SourceLocation{}, "constraints." + c.name + ".limit",
                         std::to_string(c.limit) + "; expected a positive amplitude limit" +
                             (c.limits.empty() ? "" : " per point and output"));
      }
      shares.push_back(kind() != ObjectiveKind::h2 &&
                       same_points(c.set.points, sc.objective.response.points));
    }
    shares_points_.push_back(shares);
  }
  if (kind() == ObjectiveKind::h2 && scenarios_.size() > 1) {
    throw InputError(SourceLocation{}, "scenarios",
                     std::to_string(scenarios_.size()) +
                         " scenarios with the h2 objective; expected rms or peak");
  }
}

/// Bounds, typical magnitudes, names and the start of p from the model's parameters (the
/// epigraph variable's slot is filled by set_typical_magnitudes).
void DesignProblem::set_variables(const Vector& start) {
  const auto& params = model().parameters();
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
  for (const DesignScenario& sc : scenarios_) {
    if (!epigraph_) break;
    const std::string pre = scenario_prefix(sc);
    if (kind() == ObjectiveKind::rms) {
      g_names_.push_back("rms[" + (sc.name.empty() ? std::string("all") : sc.name) + "]");
      ++n_epigraph_;
      continue;
    }
    for (const ResponsePoint& pt : sc.objective.response.points) {
      for (const Output& o : sc.objective.response.outputs) {
        g_names_.push_back("peak[" + pre + o.name + "@" + hz_label(pt.omega) + " Hz]");
        ++n_epigraph_;
      }
    }
  }
  for (const DesignScenario& sc : scenarios_) {
    const std::string pre = scenario_prefix(sc);
    for (const AmplitudeConstraint& c : sc.constraints) {
      for (const ResponsePoint& pt : c.set.points) {
        if (c.combined) {
          g_names_.push_back(c.name + "[" + pre + "@" + hz_label(pt.omega) + " Hz]");
          ++n_amplitude_;
          continue;
        }
        for (const Output& o : c.set.outputs) {
          g_names_.push_back(c.name + "[" + pre + o.name + "@" + hz_label(pt.omega) + " Hz]");
          ++n_amplitude_;
        }
      }
    }
  }
  const std::vector<ExplicitConstraint> ex = model().explicit_constraints();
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

/// Typical magnitudes at the start (see x_typical()); the epigraph t starts at the largest
/// row (feasible).
void DesignProblem::set_typical_magnitudes() {
  const Index np = n_parameters();
  if (epigraph_) {
    start_[np] = 0.0;
    evaluate(start_, false);
    const double top = epigraph_value();
    start_[np] = top;
    x_lower_[np] = 0.0;
    x_upper_[np] = 1e300;
    x_typical_[np] = top > 0 ? top : 1.0;
    x_names_.push_back(kind() == ObjectiveKind::peak ? "peak_squared" : "worst_mean_square");
    have_values_ = false;
  }
  // f_typ: for the epigraph form t's start value; otherwise the change of f when every
  // variable moves by its typical magnitude, ‖∇f(x₀) ∘ x_typ‖∞ (gradient-based: a flat
  // objective, e.g. a band RMS the absorbers change by 1 %, otherwise leaves L-BFGS creeping
  // with tiny steps), falling back to |f(x₀)|.
  evaluate(start_, !epigraph_);
  if (epigraph_) {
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

double DesignProblem::epigraph_value() const {
  // rows are r − t; the caller evaluated them at t = x[np]
  return n_epigraph_ > 0 ? g_.head(n_epigraph_).maxCoeff() + cached_x_[n_parameters()] : j_;
}

namespace {

/// |y_kj|² of outputs [first, first + n) of h, output fastest, and their Jacobian.
Vector squares(const HarmonicOutputs& h, Index first, Index n, Matrix* jac, Index np) {
  const Index npts = h.y.cols();
  Vector a(n * npts);
  if (jac) jac->resize(n * npts, np);
  for (Index j = 0; j < npts; ++j) {
    for (Index k = 0; k < n; ++k) {
      const Complex y = h.y(first + k, j);
      a[j * n + k] = std::norm(y);
      if (jac)
        jac->row(j * n + k) =
            2.0 * (std::conj(y) * h.dy[static_cast<size_t>(j)].row(first + k)).real();
    }
  }
  return a;
}

/// The weighted mean square Σ_j v_j Σ_k w_k |y_kj|² of the first outputs of h, and its
/// gradient.
double mean_square(const HarmonicOutputs& h, const ResponseSet& set, Vector* grad, Index np) {
  double ms = 0;
  if (grad) *grad = Vector::Zero(np);
  for (size_t j = 0; j < set.points.size(); ++j) {
    for (size_t k = 0; k < set.outputs.size(); ++k) {
      const double w = set.points[j].weight * set.outputs[k].weight;
      const Complex y = h.y(static_cast<Index>(k), static_cast<Index>(j));
      ms += w * std::norm(y);
      if (grad)
        *grad += 2.0 * w * (std::conj(y) * h.dy[j].row(static_cast<Index>(k))).real().transpose();
    }
  }
  return ms;
}

}  // namespace

/// One scenario's rows: its epigraph rows (at epi_row) and amplitude constraints (at
/// amp_row), both advanced; single-scenario rms and h2 set j_, dj_.
void DesignProblem::evaluate_scenario(std::size_t s, const Vector& x, bool gradient,
                                      Index& epi_row, Index& amp_row) {
  const DesignScenario& sc = scenarios_[s];
  const DesignModel& model = *sc.model;
  const Index np = n_parameters();
  const Vector p = x.head(np);
  // The objective's outputs and every constraint on the same points, in one pass.
  std::vector<Output> outs;
  std::vector<Index> first(sc.constraints.size(), -1);
  const bool response = kind() != ObjectiveKind::h2;
  if (response) outs = sc.objective.response.outputs;
  for (std::size_t c = 0; c < sc.constraints.size(); ++c) {
    if (!shares_points_[s][c]) continue;
    first[c] = static_cast<Index>(outs.size());
    outs.insert(outs.end(), sc.constraints[c].set.outputs.begin(),
                sc.constraints[c].set.outputs.end());
  }
  HarmonicOutputs h;
  if (response)
    h = harmonic_outputs(model, p, sc.objective.response.points, outs, gradient, algebra_);
  const Index n_obj = response ? static_cast<Index>(sc.objective.response.outputs.size()) : 0;

  if (kind() == ObjectiveKind::h2) {
    j_ = h2_response(model, p, sc.objective.noise, sc.objective.h2_outputs,
                     gradient ? &dj_ : nullptr);
  } else if (kind() == ObjectiveKind::rms) {
    Vector dms;
    const double ms = mean_square(h, sc.objective.response, gradient ? &dms : nullptr, np);
    if (!epigraph_) {
      j_ = std::sqrt(ms);
      if (gradient) dj_ = j_ > 0 ? Vector(dms / (2.0 * j_)) : Vector(Vector::Zero(np));
    } else {
      g_[epi_row] = ms - x[np];
      if (gradient) {
        dg_.row(epi_row).head(np) = dms.transpose();
        dg_(epi_row, np) = -1.0;
      }
      ++epi_row;
    }
  } else {
    Matrix jac;
    const Vector a = squares(h, 0, n_obj, gradient ? &jac : nullptr, np);
    g_.segment(epi_row, a.size()) = a.array() - x[np];
    if (gradient) {
      dg_.block(epi_row, 0, a.size(), np) = jac;
      dg_.col(np).segment(epi_row, a.size()).setConstant(-1.0);
    }
    epi_row += a.size();
  }
  // Amplitude constraints |y|²/limit².
  for (std::size_t c = 0; c < sc.constraints.size(); ++c) {
    const AmplitudeConstraint& ac = sc.constraints[c];
    const Index n = static_cast<Index>(ac.set.outputs.size());
    Matrix jac;
    Vector a;
    if (first[c] >= 0) {
      a = squares(h, first[c], n, gradient ? &jac : nullptr, np);
    } else {
      const HarmonicOutputs hc =
          harmonic_outputs(model, p, ac.set.points, ac.set.outputs, gradient, algebra_);
      a = squares(hc, 0, n, gradient ? &jac : nullptr, np);
    }
    if (ac.combined) {
      // Σ_k w_k |y_kj|² per point j (rows j·n + k of a)
      const Index npts = a.size() / std::max<Index>(n, 1);
      Vector sum = Vector::Zero(npts);
      Matrix jsum = gradient ? Matrix(Matrix::Zero(npts, np)) : Matrix();
      for (Index j = 0; j < npts; ++j) {
        for (Index k = 0; k < n; ++k) {
          const double w = ac.set.outputs[static_cast<size_t>(k)].weight;
          sum[j] += w * a[j * n + k];
          if (gradient) jsum.row(j) += w * jac.row(j * n + k);
        }
      }
      a = sum;
      if (gradient) jac = jsum;
    }
    for (Index r = 0; r < a.size(); ++r) {
      const double l = ac.limits.empty() ? ac.limit : ac.limits[static_cast<size_t>(r)];
      a[r] /= l * l;
      if (gradient) jac.row(r) /= l * l;
    }
    g_.segment(amp_row, a.size()) = a;
    if (gradient) dg_.block(amp_row, 0, a.size(), np) = jac;
    amp_row += a.size();
  }
}

void DesignProblem::evaluate(const Vector& x, bool gradient) {
  if (gradient ? (have_gradients_ && cached_grad_x_ == x) : (have_values_ && cached_x_ == x)) {
    return;
  }
  const Index np = n_parameters();
  g_.resize(n_constraints());
  if (gradient) dg_ = Matrix::Zero(n_constraints(), n_variables());
  if (epigraph_) dj_ = Vector::Zero(np);
  Index epi_row = 0, amp_row = n_epigraph_;
  for (std::size_t s = 0; s < scenarios_.size(); ++s)
    evaluate_scenario(s, x, gradient, epi_row, amp_row);
  TMDFE_ASSERT(epi_row == n_epigraph_ && amp_row == n_epigraph_ + n_amplitude_);
  if (n_explicit_ > 0) {
    Vector ge;
    Matrix je;
    model().explicit_constraint_values(x.head(np), ge, je);
    TMDFE_ASSERT(ge.size() == n_explicit_ && je.rows() == n_explicit_ && je.cols() == np);
    g_.segment(amp_row, n_explicit_) = ge;
    if (gradient) dg_.block(amp_row, 0, n_explicit_, np) = je;
  }
  cached_x_ = x;
  have_values_ = true;
  if (epigraph_) j_ = epigraph_value();
  if (!gradient) ++n_values_;
  if (gradient) {
    cached_grad_x_ = x;
    have_gradients_ = true;
    ++n_gradients_;
  }
}

double DesignProblem::f(const Vector& x) {
  if (epigraph_) return x[n_parameters()];
  evaluate(x, false);
  return j_;
}

Vector DesignProblem::grad_f(const Vector& x) {
  Vector gr = Vector::Zero(n_variables());
  if (epigraph_) {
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
  if (epigraph_) {
    evaluate(x, false);
    x[n_parameters()] = j_;
  }
  return x;
}

double DesignProblem::objective_at(const Vector& p) {
  Vector x = Vector::Zero(n_variables());
  x.head(n_parameters()) = p;
  evaluate(x, false);
  // rms over several scenarios: t is the worst mean square; report its root
  return epigraph_ && kind() == ObjectiveKind::rms ? std::sqrt(std::max(j_, 0.0)) : j_;
}

double DesignProblem::penalised(const Vector& p, double rho) {
  const double j = objective_at(p);
  // The epigraph rows are eliminated with t; the others are cached at p.
  return j + f_typical_ * rho * optimise::squared_violation(*this, g_, n_epigraph_);
}

}  // namespace tmdfe::absorber
