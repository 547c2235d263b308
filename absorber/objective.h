#pragma once
/// \file Objectives and constraints of absorber design, and the DesignProblem that poses them
/// as a smooth nonlinear program (an optimise::Problem: for Ipopt and, by penalty, for
/// Nelder–Mead). All response
/// functionals are of the harmonic outputs y_kj = ℓ_k(p)ᵀ D(ω_j,p)⁻¹ F_j (adjoint.h) or of
/// the white-noise mean square (h2_response.h); gradients are exact.
#include <string>
#include <vector>

#include "absorber/adjoint.h"
#include "absorber/h2_response.h"
#include "optimise/problem.h"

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

/// |y_kj| ≤ limit for every output k of `set` at every point j (tip clearance, root stress),
/// or ≤ limits[j·n_outputs + k] when `limits` is given (e.g. the untreated response: "no
/// amplification"). Posed as |y_kj|²/limit² ≤ 1; named "<name>[<output>@<f> Hz]".
struct AmplitudeConstraint {
  std::string name;
  ResponseSet set;
  double limit = 0;
  std::vector<double> limits;  ///< per (point, output), output fastest; empty: `limit`
  /// One row per point on the outputs' combined magnitude √(Σ_k w_k |y_kj|²) ≤ limits[j]
  /// (`limits` per point) instead of one row per output; named "<name>[@<f> Hz]".
  bool combined = false;
};

/// One parameter scenario of a robust design: the same design parameters p acting on another
/// model (mounts stiffer or softer, a platform within its uncertainty), with its objective
/// response and constraints. The design is judged by its worst scenario.
struct DesignScenario {
  std::string name;  ///< prefix of the constraint names ("" for a single scenario)
  const DesignModel* model = nullptr;
  Objective objective;
  std::vector<AmplitudeConstraint> constraints;
};

/// The nonlinear program min f(x) s.t. g_L ≤ g(x) ≤ g_U, x_L ≤ x ≤ x_U over one or more
/// scenarios, with x = p, or x = [p, t] in epigraph form: the peak objective (f = t,
/// rows |y_kjs|² − t ≤ 0 over every scenario s) and the rms objective over several scenarios
/// (rows MS_s − t ≤ 0, MS_s the scenario's mean square; the objective reported is √t).
/// Constraints in order: epigraph rows, each scenario's amplitude constraints, the explicit
/// constraints of the (shared) parameters. Each scenario's responses at the objective's
/// points are computed in one pass for the objective and every constraint on the same
/// points (one factorisation per point). Values and gradients are cached for the last x.
/// No optimiser here: optimise/ adapts it.
class DesignProblem : public optimise::Problem {
 public:
  /// start: the initial design p (e.g. Den Hartog's), inside the bounds (clipped otherwise).
  /// Throws InputError for a non-positive amplitude limit or an empty response set.
  DesignProblem(const DesignModel& model, Objective objective,
                std::vector<AmplitudeConstraint> constraints, const Vector& start,
                LinearAlgebra algebra = LinearAlgebra::automatic);
  /// Several scenarios sharing their parameters (every model has the same parameters; the
  /// first gives bounds, typical magnitudes and explicit constraints). The h2 objective takes
  /// one scenario only (InputError otherwise).
  DesignProblem(std::vector<DesignScenario> scenarios, const Vector& start,
                LinearAlgebra algebra = LinearAlgebra::automatic);

  Index n_parameters() const { return model().n_parameters(); }
  Index n_variables() const override { return n_parameters() + (epigraph() ? 1 : 0); }
  Index n_constraints() const override { return static_cast<Index>(g_names_.size()); }
  bool epigraph() const { return epigraph_; }
  /// The first scenario's model.
  const DesignModel& model() const { return *scenarios_.front().model; }
  const std::vector<DesignScenario>& scenarios() const { return scenarios_; }

  const Vector& x_lower() const override { return x_lower_; }
  const Vector& x_upper() const override { return x_upper_; }
  const Vector& g_lower() const override { return g_lower_; }
  const Vector& g_upper() const override { return g_upper_; }
  /// Typical magnitudes: x from the model (t: its start value); f: the start value of t
  /// (epigraph) or ‖∇f(x₀) ∘ x_typ‖∞ (else |f(x₀)|); g: 1 for amplitude constraints (posed as
  /// ratios), t's typical for epigraph rows, the bound or start magnitude for explicit ones.
  const Vector& x_typical() const override { return x_typical_; }
  double f_typical() const override { return f_typical_; }
  const Vector& g_typical() const override { return g_typical_; }
  const std::vector<std::string>& variable_names() const override { return x_names_; }
  const std::vector<std::string>& constraint_names() const override { return g_names_; }
  /// x at the start design (t = the start's largest epigraph row).
  const Vector& start() const override { return start_; }

  double f(const Vector& x) override;
  Vector grad_f(const Vector& x) override;
  Vector g(const Vector& x) override;
  /// Dense Jacobian (n_constraints × n_variables).
  Matrix jac_g(const Vector& x) override;

  /// The solution is the design p; t (epigraph) is auxiliary.
  Index n_solution_variables() const override { return n_parameters(); }
  /// x = p, or [p, the largest epigraph row at p].
  Vector complete(const Vector& p) override;
  /// Penalty form for derivative-free search on p alone: the objective with t eliminated
  /// plus f_typ·ρ·Σᵢ (violationᵢ / g_typᵢ)² over the non-epigraph constraints (quadratic
  /// exterior penalty; feasible points are not penalised).
  double penalised(const Vector& p, double rho) override;
  /// The objective with t eliminated: rms J (several scenarios: the worst J), peak
  /// max |y|² (m²), h2 J.
  double objective_at(const Vector& p) override;

  /// Response evaluations without gradient (forward solves only) and with gradient
  /// (forward + adjoint solves, values included); one per call, whatever the scenarios.
  int n_value_evaluations() const override { return n_values_; }
  int n_gradient_evaluations() const override { return n_gradients_; }

 private:
  ObjectiveKind kind() const { return scenarios_.front().objective.kind; }
  void check_scenarios();
  void set_variables(const Vector& start);
  void set_constraint_layout();
  void set_typical_magnitudes();
  void evaluate(const Vector& x, bool gradient);
  void evaluate_scenario(std::size_t s, const Vector& p, bool gradient, Index& epi_row,
                         Index& amp_row);
  /// The largest epigraph row at the cached point (t eliminated).
  double epigraph_value() const;

  std::vector<DesignScenario> scenarios_;
  /// Per scenario and constraint: its points are the objective's (computed in one pass).
  std::vector<std::vector<char>> shares_points_;
  LinearAlgebra algebra_;
  bool epigraph_ = false;
  Index n_epigraph_ = 0, n_amplitude_ = 0, n_explicit_ = 0;
  Vector x_lower_, x_upper_, g_lower_, g_upper_, x_typical_, g_typical_, start_;
  double f_typical_ = 1;
  std::vector<std::string> x_names_, g_names_;

  // Cache: objective part (with t eliminated: J or the largest row), constraints, derivatives.
  Vector cached_x_, cached_grad_x_;
  bool have_values_ = false, have_gradients_ = false;
  double j_ = 0;  ///< rms / h2 value (single scenario)
  Vector g_;      ///< constraint values
  Vector dj_;     ///< dJ/dp
  Matrix dg_;     ///< dg/dx
  int n_values_ = 0, n_gradients_ = 0;
};

}  // namespace tmdfe::absorber
