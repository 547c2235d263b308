#include "inverse/model_updating.h"

#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "common/error.h"
#include "common/format.h"
#include "optimise/ipopt_adapter.h"
#include "solver/modal_sensitivity.h"

namespace tmdfe::inverse {

namespace {

std::string num(double v, const char* format = "%.6g") { return format_number(v, format); }

/// A trial point whose modes cannot be tracked: the optimiser is told the evaluation failed
/// and cuts its step back.
class LostPairing : public optimise::RejectedPoint {
 public:
  using optimise::RejectedPoint::RejectedPoint;
};

/// The model and everything computed from it at one (scaled) point x.
struct State {
  Vector x;
  UpdatingModes modes;
  std::vector<Index> pairing;  ///< pool index per target
  Vector track_mac;            ///< MAC with the reference's paired mode (1 at the start)
  Vector r;                    ///< residuals (f − f̂)/f̂
  Matrix dr;                   ///< ∂r/∂x (n_targets × n_x)
  double J = 0;
};

/// The least-squares problem on x = p/s: evaluation, pairing and tracking. No Ipopt here.
class Fit {
 public:
  Fit(const UpdatingModel& model, const std::vector<UpdatingParameter>& params,
      const std::vector<UpdatingTarget>& targets, const UpdatingOptions& options)
      : model_(model), params_(params), targets_(targets), options_(options) {
    scale_.resize(n_x());
    for (Index k = 0; k < n_x(); ++k) {
      const UpdatingParameter& p = params_[k];
      scale_[k] = p.start != 0 ? std::abs(p.start) : std::max(std::abs(p.lower), std::abs(p.upper));
    }
  }

  Index n_x() const { return static_cast<Index>(params_.size()); }
  Index n_t() const { return static_cast<Index>(targets_.size()); }
  const Vector& scale() const { return scale_; }
  int n_evaluations() const { return n_evaluations_; }
  double weight(Index j) const { return targets_[j].weight; }

  /// The state at x; paired by the start rules when reference is null, else tracked against
  /// the reference's paired modes. Throws LostPairing when tracking fails.
  State evaluate(const Vector& x, const State* reference) {
    State s;
    s.x = x;
    ++n_evaluations_;
    s.modes = model_(x.cwiseProduct(scale_));
    check_sizes(s.modes);
    if (reference == nullptr) {
      pair_at_start(s);
    } else if (!options_.track_modes) {
      s.pairing = reference->pairing;
      s.track_mac = Vector::Ones(n_t());
    } else {
      track(*reference, s);
    }
    s.r.resize(n_t());
    s.dr.resize(n_t(), n_x());
    s.J = 0;
    for (Index j = 0; j < n_t(); ++j) {
      const UpdatingTarget& t = targets_[j];
      const Index m = s.pairing[j];
      const double f = s.modes.frequencies_hz[m];
      if (!std::isfinite(f)) throw LostPairing("a non-finite model frequency");
      s.r[j] = (f - t.frequency_hz) / t.frequency_hz;
      s.dr.row(j) = s.modes.dfreq_hz.row(m).cwiseProduct(scale_.transpose()) / t.frequency_hz;
      s.J += 0.5 * t.weight * s.r[j] * s.r[j];
    }
    return s;
  }

  /// MAC between the measured shape of target j and its paired mode (NaN without a shape).
  double shape_mac(const State& s, Index j) const {
    const UpdatingTarget& t = targets_[j];
    if (t.shape.size() == 0) return std::numeric_limits<double>::quiet_NaN();
    return shape_macs(s.modes, t)(0, s.pairing[j]);
  }

  /// Refuses a start at which some parameter combination does not move the targets.
  void check_identifiable(const State& s) const {
    Matrix a = s.dr;
    for (Index j = 0; j < n_t(); ++j) a.row(j) *= std::sqrt(targets_[j].weight);
    const Eigen::JacobiSVD<Matrix> svd(a, Eigen::ComputeFullV);
    const Vector& sv = svd.singularValues();
    const double ratio = sv[0] > 0 ? sv[n_x() - 1] / sv[0] : 0.0;
    if (ratio >= options_.identifiability_tol) return;
    const Vector v = svd.matrixV().col(n_x() - 1);
    std::string combo;
    for (Index k = 0; k < n_x(); ++k) {
      if (std::abs(v[k]) < 0.1) continue;
      combo += (combo.empty() ? "" : ", ") + params_[k].name + " (" + num(v[k], "%+.2f") + ")";
    }
    throw NumericalError(
        "model updating: the parameters are not identifiable from these targets at the start "
        "(smallest/largest singular value of the scaled frequency Jacobian " +
        num(ratio, "%.2g") + "); the combination " + combo +
        " of the scaled parameters does not change the paired frequencies. Drop or fix one "
        "of them, or add targets that depend on it");
  }

 private:
  /// MAC of target t's measured shape with every pool mode on the measured rows (1 × pool).
  static Matrix shape_macs(const UpdatingModes& modes, const UpdatingTarget& t) {
    Matrix model_rows(static_cast<Index>(t.shape_rows.size()), modes.shapes.cols());
    for (std::size_t i = 0; i < t.shape_rows.size(); ++i) {
      model_rows.row(static_cast<Index>(i)) = modes.shapes.row(t.shape_rows[i]);
    }
    return solver::mac_matrix(Matrix(t.shape), model_rows);
  }

  const Matrix& tracking(const UpdatingModes& m) const {
    return m.tracking.cols() > 0 ? m.tracking : m.shapes;
  }

  void check_sizes(const UpdatingModes& m) const {
    const Index n_pool = m.frequencies_hz.size();
    TMDFE_ASSERT(n_pool > 0);
    TMDFE_ASSERT(m.dfreq_hz.rows() == n_pool && m.dfreq_hz.cols() == n_x());
    TMDFE_ASSERT(m.shapes.rows() == 0 || m.shapes.cols() == n_pool);
    TMDFE_ASSERT(m.tracking.cols() == 0 || m.tracking.cols() == n_pool);
    TMDFE_ASSERT(!options_.track_modes || tracking(m).rows() > 0);
  }

  void pair_at_start(State& s) const {
    const Index n_pool = s.modes.frequencies_hz.size();
    s.pairing.assign(static_cast<std::size_t>(n_t()), -1);
    s.track_mac = Vector::Ones(n_t());
    std::vector<Index> owner(static_cast<std::size_t>(n_pool), -1);
    auto take = [&](Index j, Index m) {
      if (owner[m] >= 0) {
        throw NumericalError("model updating: " + targets_[j].name + " and " +
                             targets_[owner[m]].name + " pair with the same mode (" +
                             std::to_string(m + 1) + " of the pool, " +
                             num(s.modes.frequencies_hz[m]) + " Hz) at the start");
      }
      owner[m] = j;
      s.pairing[j] = m;
    };
    for (Index j = 0; j < n_t(); ++j) {
      const UpdatingTarget& t = targets_[j];
      if (t.shape.size() > 0) continue;
      const Index m = t.rule(s.modes);
      if (m < 0 || m >= n_pool) {
        throw NumericalError("model updating: " + targets_[j].name + ": no mode of the pool of " +
                             std::to_string(n_pool) + " (up to " +
                             num(s.modes.frequencies_hz[n_pool - 1]) +
                             " Hz) fits its pairing rule at the start; compute more modes");
      }
      take(j, m);
    }
    // Measured shapes: greedily by the largest MAC among the modes still free.
    std::vector<Index> shaped;
    for (Index j = 0; j < n_t(); ++j) {
      if (targets_[j].shape.size() > 0) shaped.push_back(j);
    }
    if (shaped.empty()) return;
    Matrix mac(static_cast<Index>(shaped.size()), n_pool);
    for (std::size_t i = 0; i < shaped.size(); ++i) {
      mac.row(static_cast<Index>(i)) = shape_macs(s.modes, targets_[shaped[i]]);
    }
    for (Index m = 0; m < n_pool; ++m) {
      if (owner[m] >= 0) mac.col(m).setZero();
    }
    const std::vector<Index> pairs = solver::pair_by_mac(mac, options_.min_mac);
    for (std::size_t i = 0; i < shaped.size(); ++i) {
      const Index j = shaped[i];
      if (pairs[i] < 0) {
        Index best = 0;
        const double b = mac.row(static_cast<Index>(i)).maxCoeff(&best);
        throw NumericalError("model updating: " + targets_[j].name +
                             ": no free mode of the pool has MAC >= " + num(options_.min_mac) +
                             " with the measured shape at the start (best " + num(b, "%.3f") +
                             ", mode " + std::to_string(best + 1) + " at " +
                             num(s.modes.frequencies_hz[best]) +
                             " Hz); check the shape's points, directions and signs");
      }
      take(j, pairs[i]);
    }
  }

  void track(const State& ref, State& s) const {
    const Matrix& t_ref = tracking(ref.modes);
    Matrix paired(t_ref.rows(), n_t());
    for (Index j = 0; j < n_t(); ++j) paired.col(j) = t_ref.col(ref.pairing[j]);
    const Matrix mac = solver::mac_matrix(paired, tracking(s.modes));
    const std::vector<Index> pairs = solver::pair_by_mac(mac, options_.min_mac);
    s.pairing.resize(static_cast<std::size_t>(n_t()));
    s.track_mac.resize(n_t());
    for (Index j = 0; j < n_t(); ++j) {
      if (pairs[j] < 0) {
        throw LostPairing(targets_[j].name + ": best MAC " + num(mac.row(j).maxCoeff(), "%.3f") +
                          " with its mode at the last accepted iterate (below " +
                          num(options_.min_mac) + ")");
      }
      s.pairing[j] = pairs[j];
      s.track_mac[j] = mac(j, pairs[j]);
    }
  }

  const UpdatingModel& model_;
  const std::vector<UpdatingParameter>& params_;
  const std::vector<UpdatingTarget>& targets_;
  const UpdatingOptions& options_;
  Vector scale_;
  int n_evaluations_ = 0;
};

/// The fit as the optimisers see it: J, ∇J and the Gauss–Newton Hessian on x = p/s, bounds
/// only; the reference for tracking moves to each accepted iterate. x, J and ∇J are O(1) by
/// construction, so it is posed with unit typical magnitudes and solved unscaled.
class FitProblem : public optimise::Problem {
 public:
  FitProblem(Fit& fit, const std::vector<UpdatingParameter>& params, State start)
      : fit_(fit), reference_(std::move(start)) {
    const Index n = fit.n_x();
    x_lower_.resize(n);
    x_upper_.resize(n);
    for (Index k = 0; k < n; ++k) {
      x_lower_[k] = params[k].lower / fit.scale()[k];
      x_upper_[k] = params[k].upper / fit.scale()[k];
      names_.push_back(params[k].name);
    }
    start_ = reference_.x;
    ones_ = Vector::Ones(n);
    tracking_mac_ = Vector::Ones(fit.n_t());
  }

  Index n_variables() const override { return fit_.n_x(); }
  Index n_constraints() const override { return 0; }
  const Vector& x_lower() const override { return x_lower_; }
  const Vector& x_upper() const override { return x_upper_; }
  const Vector& g_lower() const override { return none_; }
  const Vector& g_upper() const override { return none_; }
  const Vector& start() const override { return start_; }
  const Vector& x_typical() const override { return ones_; }
  double f_typical() const override { return 1.0; }
  const Vector& g_typical() const override { return none_; }
  const std::vector<std::string>& variable_names() const override { return names_; }
  const std::vector<std::string>& constraint_names() const override { return no_names_; }

  double f(const Vector& x) override { return at(x).J; }
  Vector grad_f(const Vector& x) override {
    const State& s = at(x);
    Vector g = Vector::Zero(x.size());
    for (Index j = 0; j < fit_.n_t(); ++j) g += fit_.weight(j) * s.r[j] * s.dr.row(j).transpose();
    // Gradients are evaluated at accepted iterates only: the next reference candidate.
    accepted_ = s;
    return g;
  }
  Vector g(const Vector&) override { return Vector(); }
  Matrix jac_g(const Vector& x) override { return Matrix(0, x.size()); }
  bool has_hessian() const override { return true; }
  /// σ Σ_j w_j (∂r_j/∂x)(∂r_j/∂x)ᵀ.
  Matrix hessian(const Vector& x, double sigma, const Vector&) override {
    const State& s = at(x);
    Matrix h = Matrix::Zero(x.size(), x.size());
    for (Index j = 0; j < fit_.n_t(); ++j) {
      h += fit_.weight(j) * s.dr.row(j).transpose() * s.dr.row(j);
    }
    return sigma * h;
  }
  void iterate_accepted() override {
    if (!accepted_) return;
    tracking_mac_ = tracking_mac_.cwiseMin(accepted_->track_mac);
    reference_ = std::move(*accepted_);
    accepted_.reset();
    // A cached state elsewhere was paired against the old reference.
    if (cache_ && cache_->x != reference_.x) cache_.reset();
  }
  /// J at the solution: the model evaluated afresh at x with its modes tracked from the last
  /// accepted iterate (which x normally is), kept as final_state(). A pairing lost there
  /// leaves final_state() empty, the reason in final_loss(), and J NaN.
  double objective_at(const Vector& x) override {
    final_.reset();
    try {
      final_ = fit_.evaluate(x, &reference_);
    } catch (const LostPairing& e) {
      final_loss_ = e.what();
      return std::numeric_limits<double>::quiet_NaN();
    }
    return final_->J;
  }

  const std::optional<State>& final_state() const { return final_; }
  const std::string& final_loss() const { return final_loss_; }
  /// Smallest tracking MAC per target over the accepted iterates.
  const Vector& tracking_mac() const { return tracking_mac_; }

 private:
  /// The state at x, tracked against the reference; cached for the calls at one point.
  const State& at(const Vector& x) {
    if (!cache_ || cache_->x != x) {
      cache_.reset();
      cache_ = fit_.evaluate(x, &reference_);
    }
    return *cache_;
  }

  Fit& fit_;
  State reference_;
  std::optional<State> accepted_, cache_, final_;
  std::string final_loss_;
  Vector x_lower_, x_upper_, start_, ones_, none_, tracking_mac_;
  std::vector<std::string> names_, no_names_;
};

void check_arguments(const std::vector<UpdatingParameter>& params,
                     const std::vector<UpdatingTarget>& targets) {
  if (params.empty()) throw InputError("model updating: no parameters to fit");
  if (targets.empty()) throw InputError("model updating: no target frequencies");
  for (const UpdatingParameter& p : params) {
    if (!(std::isfinite(p.lower) && std::isfinite(p.upper) && p.lower < p.upper)) {
      throw InputError("model updating: " + p.name + ": bounds [" + num(p.lower) + ", " +
                       num(p.upper) + "]; expected finite lower < upper");
    }
    if (!(p.start >= p.lower && p.start <= p.upper)) {
      throw InputError("model updating: " + p.name + ": start " + num(p.start) +
                       " outside its bounds [" + num(p.lower) + ", " + num(p.upper) + "]");
    }
  }
  if (params.size() > targets.size()) {
    throw InputError("model updating: " + std::to_string(params.size()) + " parameters but " +
                     std::to_string(targets.size()) +
                     " target frequencies; expected at most as many parameters as targets "
                     "(the fit would not be unique)");
  }
  for (const UpdatingTarget& t : targets) {
    if (!(t.frequency_hz > 0 && std::isfinite(t.frequency_hz))) {
      throw InputError("model updating: " + t.name + ": frequency " + num(t.frequency_hz) +
                       " Hz; expected > 0");
    }
    if (!(t.weight > 0 && std::isfinite(t.weight))) {
      throw InputError("model updating: " + t.name + ": weight " + num(t.weight) +
                       "; expected > 0");
    }
    if (t.shape.size() != static_cast<Index>(t.shape_rows.size())) {
      throw InputError("model updating: " + t.name + ": " + std::to_string(t.shape.size()) +
                       " shape values for " + std::to_string(t.shape_rows.size()) + " rows");
    }
    if (t.shape.size() == 0 && !t.rule) {
      throw InputError("model updating: " + t.name + ": neither a measured shape nor a rule");
    }
    if (t.shape.size() > 0 && t.shape.squaredNorm() == 0) {
      throw InputError("model updating: " + t.name + ": the measured shape is all zero");
    }
  }
}

void fill_state(const Fit& fit, const State& s, const std::vector<UpdatingTarget>& targets,
                Vector& f, Vector& err, std::vector<Index>& mode, Vector& mac) {
  const Index nt = fit.n_t();
  f.resize(nt);
  err.resize(nt);
  mac.resize(nt);
  mode = s.pairing;
  for (Index j = 0; j < nt; ++j) {
    f[j] = s.modes.frequencies_hz[s.pairing[j]];
    err[j] = 100.0 * (f[j] - targets[j].frequency_hz) / targets[j].frequency_hz;
    mac[j] = fit.shape_mac(s, j);
  }
}

/// Exact (Gauss–Newton) Hessian, no scaling (x and J are already O(1)).
optimise::IpoptOptions ipopt_options(const UpdatingOptions& options) {
  optimise::IpoptOptions o;
  o.print_level = options.print_level;
  o.tol = options.tol;
  o.max_iter = options.max_iterations;
  o.accept_best_feasible = false;  // a fit that did not converge is a failure, not a fit
  o.scaling = optimise::IpoptScaling::none;
  o.hessian = optimise::IpoptHessian::exact;
  // A fit that cannot match (non-zero residual at the optimum) converges only linearly
  // under Gauss–Newton; stop it once the scaled gradient is below acceptable_tol and J has
  // stopped changing (relative 1e-10) for three iterations.
  o.acceptable =
      optimise::IpoptAcceptableStop{std::max(options.tol, options.acceptable_tol), 3, 1e-10};
  if (options.derivative_test) o.derivative_test = optimise::IpoptDerivativeTest::second_order;
  return o;
}

}  // namespace

UpdatingResult update_parameters(const UpdatingModel& model,
                                 const std::vector<UpdatingParameter>& parameters,
                                 const std::vector<UpdatingTarget>& targets,
                                 const UpdatingOptions& options) {
  check_arguments(parameters, targets);
  Fit fit(model, parameters, targets, options);
  UpdatingResult out;
  const Index nx = fit.n_x();
  out.start.resize(nx);
  for (Index k = 0; k < nx; ++k) {
    out.names.push_back(parameters[k].name);
    out.start[k] = parameters[k].start;
  }

  State start = fit.evaluate(out.start.cwiseQuotient(fit.scale()), nullptr);
  fit.check_identifiable(start);
  fill_state(fit, start, targets, out.frequency_start_hz, out.error_start_percent, out.mode_start,
             out.shape_mac_start);
  out.objective_start = start.J;

  FitProblem problem(fit, parameters, std::move(start));
  const optimise::DesignResult r = optimise::solve_ipopt(problem, ipopt_options(options));
  out.status = r.optimiser_message;
  out.iterations = r.iterations;
  out.n_rejected_trials = r.n_rejected_points;
  if (!r.ok()) {
    std::string msg = "model updating failed: " + out.status + " after " +
                      std::to_string(out.iterations) + " iterations";
    if (!r.last_rejection.empty()) {
      msg += "; " + std::to_string(r.n_rejected_points) +
             " trial points were rejected for a lost mode pairing, the last: " + r.last_rejection;
    }
    throw NumericalError(msg);
  }
  if (!problem.final_state()) {
    throw NumericalError("model updating: the mode pairing is lost at the solution: " +
                         problem.final_loss());
  }
  const State& final_state = *problem.final_state();
  out.tracking_mac = problem.tracking_mac().cwiseMin(final_state.track_mac);
  out.solution = r.design.cwiseProduct(fit.scale());
  fill_state(fit, final_state, targets, out.frequency_hz, out.error_percent, out.mode,
             out.shape_mac);
  out.objective = final_state.J;
  for (Index k = 0; k < nx; ++k) {
    const double tol = 1e-6 * fit.scale()[k];
    if (out.solution[k] - parameters[k].lower <= tol)
      out.at_bounds.push_back(out.names[k] + "=lower");
    if (parameters[k].upper - out.solution[k] <= tol)
      out.at_bounds.push_back(out.names[k] + "=upper");
  }
  out.n_evaluations = fit.n_evaluations();
  return out;
}

}  // namespace tmdfe::inverse
