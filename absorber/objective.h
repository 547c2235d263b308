#pragma once
/// \file Objectives and constraints of absorber design, and the DesignProblem that poses them
/// as a smooth nonlinear program for Ipopt (and, by penalty, for Nelder–Mead). All response
/// functionals are of the harmonic outputs y_kj = ℓ_k(p)ᵀ D(ω_j,p)⁻¹ F_j (adjoint.h) or of
/// the white-noise mean square (h2_response.h); gradients are exact.
#include <string>
#include <vector>

#include "absorber/adjoint.h"
#include "absorber/h2_response.h"

namespace tmdfe::absorber {

/// Outputs observed at a set of excitation points.
struct ResponseSet {
  std::vector<ResponsePoint> points;
  std::vector<Output> outputs;
};

/// A fixed force F (N, n_dofs) at each frequency (Hz) of a grid; weights 1/N (a band mean).
std::vector<ResponsePoint> band_points(const std::vector<double>& frequencies_hz,
                                       const ComplexVector& force);
/// Unbalance over a speed range: at running speed Ω (Hz in speeds_hz) the force is Ω²·u
/// (u in N·s² = kg·m, the unbalance m·e in complex per-DOF distribution), excitation frequency
/// ω = Ω, and spin Ω for gyroscopic terms when spin_follows. Weights 1/N.
std::vector<ResponsePoint> speed_range_points(const std::vector<double>& speeds_hz,
                                              const ComplexVector& unbalance, bool spin_follows);
/// A given (e.g. identified) load spectrum: column j of forces (n_dofs × N, N) at
/// frequencies_hz[j]. Weights 1/N.
std::vector<ResponsePoint> spectrum_points(const std::vector<double>& frequencies_hz,
                                           const ComplexMatrix& forces);

/// RMS over the set: \f$ J = \sqrt{\sum_j v_j \sum_k w_k |y_{kj}|^2} \f$ (v_j point weights,
/// w_k output weights; with v_j = 1/N the study's √(mean_j Σ_k w_k|y_k(ω_j)|²)), with dJ/dp.
double rms_response(const DesignModel& model, const Vector& p, const ResponseSet& set,
                    Vector* grad = nullptr, LinearAlgebra algebra = LinearAlgebra::automatic);
/// |y_kj|² for every (point j, output k), k fastest (size n_outputs·n_points), and, if jac,
/// its Jacobian (rows as the values, columns = parameters).
Vector squared_amplitudes(const DesignModel& model, const Vector& p, const ResponseSet& set,
                          Matrix* jac = nullptr, LinearAlgebra algebra = LinearAlgebra::automatic);

enum class ObjectiveKind {
  rms,   ///< rms_response over `response` (m)
  peak,  ///< min–max of |y_kj|² over `response` by an epigraph variable t (m²)
  h2,    ///< white-noise mean square (h2_response; m²)
};

struct Objective {
  ObjectiveKind kind = ObjectiveKind::rms;
  ResponseSet response;  ///< rms, peak
  WhiteNoiseLoad noise;  ///< h2
  std::vector<Output> h2_outputs;
};

/// |y_kj| ≤ limit for every output k of `set` at every point j (tip clearance, root stress).
/// Posed as |y_kj|²/limit² ≤ 1; named "<name>[<output>@<f> Hz]".
struct AmplitudeConstraint {
  std::string name;
  ResponseSet set;
  double limit = 0;
};

/// The nonlinear program min f(x) s.t. g_L ≤ g(x) ≤ g_U, x_L ≤ x ≤ x_U, with x = p, or
/// x = [p, t] for the peak objective (f = t, constraints |y_kj|² − t ≤ 0). Constraints in
/// order: epigraph (peak), amplitude constraints, the model's explicit constraints. Values
/// and gradients are cached for the last x. No Ipopt here: ipopt_problem.h adapts it.
class DesignProblem {
 public:
  /// start: the initial design p (e.g. Den Hartog's), inside the bounds (clipped otherwise).
  /// Throws InputError for a non-positive amplitude limit or an empty response set.
  DesignProblem(const DesignModel& model, Objective objective,
                std::vector<AmplitudeConstraint> constraints, const Vector& start,
                LinearAlgebra algebra = LinearAlgebra::automatic);

  Index n_parameters() const { return model_.n_parameters(); }
  Index n_variables() const { return n_parameters() + (epigraph() ? 1 : 0); }
  Index n_constraints() const { return static_cast<Index>(g_names_.size()); }
  bool epigraph() const { return objective_.kind == ObjectiveKind::peak; }
  const DesignModel& model() const { return model_; }

  const Vector& x_lower() const { return x_lower_; }
  const Vector& x_upper() const { return x_upper_; }
  const Vector& g_lower() const { return g_lower_; }
  const Vector& g_upper() const { return g_upper_; }
  /// Typical magnitudes: x from the model (t: its start value); f: the start peak (epigraph)
  /// or ‖∇f(x₀) ∘ x_typ‖∞ (else |f(x₀)|); g: 1 for amplitude constraints (posed as ratios),
  /// the start peak for epigraph rows, the bound or start magnitude for explicit ones.
  const Vector& x_typical() const { return x_typical_; }
  double f_typical() const { return f_typical_; }
  const Vector& g_typical() const { return g_typical_; }
  const std::vector<std::string>& variable_names() const { return x_names_; }
  const std::vector<std::string>& constraint_names() const { return g_names_; }
  /// x at the start design (t = the start peak for the epigraph form).
  const Vector& start() const { return start_; }

  double f(const Vector& x);
  Vector grad_f(const Vector& x);
  Vector g(const Vector& x);
  /// Dense Jacobian (n_constraints × n_variables).
  Matrix jac_g(const Vector& x);

  /// The design part p of x.
  Vector design(const Vector& x) const { return x.head(n_parameters()); }
  /// Penalty form for derivative-free search on p alone: the objective with t eliminated
  /// (peak: max_kj |y_kj|²) plus f_typ·ρ·Σᵢ (violationᵢ / g_typᵢ)² over the non-epigraph
  /// constraints (quadratic exterior penalty; feasible points are not penalised).
  double penalised(const Vector& p, double rho);
  /// The objective with t eliminated (rms: J, peak: max |y|², h2: J).
  double objective_at(const Vector& p);

  /// Response evaluations without gradient (forward solves only) and with gradient
  /// (forward + adjoint solves, values included).
  int n_value_evaluations() const { return n_values_; }
  int n_gradient_evaluations() const { return n_gradients_; }

 private:
  /// Bounds, typical magnitudes, names and the clipped start of p (the constructor's parts).
  void set_variables(const Vector& start);
  /// Names and bounds of the constraints: epigraph, amplitude, explicit.
  void lay_out_constraints();
  /// The epigraph t at the start peak, f_typ and g_typ from the start (see x_typical()).
  void set_typical_magnitudes();
  void evaluate(const Vector& x, bool gradient);

  const DesignModel& model_;
  Objective objective_;
  std::vector<AmplitudeConstraint> constraints_;
  LinearAlgebra algebra_;
  Index n_epigraph_ = 0, n_amplitude_ = 0, n_explicit_ = 0;
  Vector x_lower_, x_upper_, g_lower_, g_upper_, x_typical_, g_typical_, start_;
  double f_typical_ = 1;
  std::vector<std::string> x_names_, g_names_;

  // Cache: objective part (with t eliminated: J or |y|²), constraints, derivatives.
  Vector cached_x_, cached_grad_x_;
  bool have_values_ = false, have_gradients_ = false;
  double j_ = 0;  ///< rms / h2 value
  Vector g_;      ///< constraint values
  Vector dj_;     ///< dJ/dp
  Matrix dg_;     ///< dg/dx
  int n_values_ = 0, n_gradients_ = 0;
};

}  // namespace tmdfe::absorber
