#pragma once
/// \file `type: optimise` analyses: absorber parameters (lumped k, c per direction, or bar
/// dimensions, tip, loss factor, damper) minimising an RMS, peak or H2 response of the
/// case's outputs under its loads, by Ipopt, Nelder–Mead or both. Lumped absorbers are
/// designed on the case's reduced System (absorber::LumpedAbsorberDesign), bars through
/// absorber::BarAbsorberDesign on the case's fem::Model without them, at their built specs
/// (or with the mounts a placement moves them to). A design is returned only when the
/// optimiser succeeded; otherwise NumericalError names the binding constraints.
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "absorber/bar_absorber.h"
#include "optimise/design_result.h"
#include "study/build/system.h"

namespace tmdfe::study {

/// One optimiser's outcome.
struct OptimiseMethodRun {
  std::string method;  ///< "ipopt" or "nelder_mead"
  optimise::DesignResult result;
};

/// One Ipopt start of a design (multi-start): where it began and where it ended.
struct OptimiseStart {
  std::string label;   ///< "case", "tuned", "space-filling 1", ..., "warm"
  std::string status;  ///< optimise::to_string of its DesignStatus
  double start_objective = 0, objective = 0;
  int iterations = 0, evaluations = 0;
  bool chosen = false;  ///< the best feasible result, reported as the design
  std::string message;
};

/// The design checked between the grid points: the response on a fine grid over the design
/// band (on the model designed on: the reduced one with `reduction:`), in every scenario,
/// before and after.
struct RobustnessCheck {
  std::vector<double> frequencies_hz;
  std::vector<std::string> scenarios;  ///< "nominal", then the scenario names
  std::vector<std::string> outputs;    ///< "<point>.<direction>"
  /// Per scenario: |y| (outputs × frequencies) without and with the designed absorbers.
  std::vector<Matrix> before, after;
  double worst_before = 0, worst_after = 0;  ///< largest |y| over outputs, points, scenarios
  /// Largest after/before over frequencies and scenarios of the outputs' combined magnitude
  /// √(Σ_k w_k |y_k|²) (`no_amplification: per_output`: of each output), and where.
  double worst_ratio = 0, worst_ratio_hz = 0;
  std::string worst_ratio_output, worst_ratio_scenario;
  bool never_amplifies = false;  ///< worst_ratio ≤ 1 (+1e-6, the constraints' tolerance)
  /// Largest after/before of any single output (reported whatever the rule), and where.
  double worst_output_ratio = 0, worst_output_ratio_hz = 0;
  std::string worst_output, worst_output_scenario;
};

/// A row of the design table: one absorber direction (lumped) or one bar.
struct DesignTableRow {
  std::string absorber, direction;  ///< direction "x" / "y" / "z" (lumped) or "bar"
  double mass = 0;                  ///< absorber or tip mass (kg)
  double k = 0, c = 0;              ///< N/m, N·s/m (lumped; bar: 3EI/l³ of the tuned plane, 0)
  double f_hz = 0, zeta = 0;  ///< √(k/m)/2π; c/(2√(k m)) (bar: FE clamped frequency, η/2)
  // bar sizing: the study's formula l = (3EI/k)^(1/3) and the FE bar with its real mass
  double b = 0, d = 0, length_formula = 0, length_fe = 0, tuning_error_percent = 0;
  double relative_amplitude = 0;  ///< absorber stroke |x_a − x_point| or bar tip deflection (m)
  double root_stress = 0;         ///< root bending stress at that amplitude (Pa)
};

/// Responses at the outputs before (no designed absorbers), at the start and at the design.
struct OptimiseChannel {
  std::string point;
  int direction = 0;
  std::vector<double> before, start, after;  ///< |y| (m) per frequency
  double before_rms = 0, after_rms = 0;      ///< √(mean |y|²) over the frequencies
  double reduction_percent = 0;              ///< (1 − after_rms / before_rms) · 100
};

/// `reduction`: the design loop ran on a Craig–Bampton model; the final check is on the
/// full model (objective and channels of OptimiseRun are the full model's).
struct ReductionReport {
  std::string method = "craig_bampton";
  double cutoff_hz = 0;   ///< as asked (0: by count)
  int requested_modes = 0;
  Index n_full_dofs = 0, n_boundary = 0, n_modes = 0;
  double highest_interface_mode_hz = 0;  ///< highest kept fixed-interface mode
  double reduction_seconds = 0;          ///< derivative check, reduction, projection
  /// Wall time of one objective evaluation (responses and adjoint gradients at every design
  /// frequency), mean over repeated evaluations at the design (s).
  double seconds_per_evaluation_reduced = 0, seconds_per_evaluation_full = 0;
  double speedup = 0;  ///< full / reduced
  /// max over check frequencies and outputs of |y_red − y_full| / max_f |y_full| (%), at the
  /// design, over the check band; where it occurs.
  double frf_error_percent = 0;
  double frf_error_frequency_hz = 0;
  std::string frf_error_output;
  std::array<double, 2> check_band_hz{0, 0};
  int check_points = 0;
  bool frf_within_tolerance = true;  ///< frf_error_percent < 1
  double objective_reduced = 0;      ///< at the design, on the reduced model
  double objective_full = 0;         ///< at the design, on the full model
};

/// `placement`: the mounting points chosen among the candidates.
struct PlacementCandidate {
  std::string absorber, point;
  std::vector<double> amplitude;  ///< baseline |u · working direction| per frequency (m)
  double rms = 0;  ///< rank: √(mean of amplitude²) (m); objective: the objective at the tuning
  bool chosen = false;
};
struct PlacementCombination {
  std::vector<std::string> points;  ///< per placed bar, in placement order
  double objective = 0;             ///< at its design (on the model designed on); NaN: failed
  std::string message;              ///< why the design failed ("" when it succeeded)
  bool chosen = false;
};
struct PlacementReport {
  std::string rule;                                         ///< rank | enumerate
  std::vector<std::pair<std::string, std::string>> chosen;  ///< bar → point
  std::vector<PlacementCandidate> ranking;                  ///< rank
  std::vector<PlacementCombination> combinations;           ///< enumerate
};

/// `compare_rigid`: the rigid-frame design next to the flexible-frame one.
struct RigidComparisonRow {
  std::string output;  ///< "<point>.<direction>"
  /// Reduction of the channel RMS (%) against the baseline of the model evaluated on.
  double rigid_on_rigid = 0, rigid_on_flexible = 0, flexible_on_flexible = 0;
};
struct RigidComparison {
  Vector rigid_design, flexible_design;  ///< in OptimiseRun::variables order
  /// The flexible-frame design is the better of two starts: the case's values and the
  /// rigid-frame design; true when the latter won.
  bool flexible_started_from_rigid = false;
  /// The rigid-frame design likewise: from the case's start or from the flexible design.
  bool rigid_started_from_flexible = false;
  double objective_rigid_on_rigid = 0, objective_rigid_on_flexible = 0,
         objective_flexible_on_flexible = 0;
  /// Largest scaled constraint violation (stress, clearance, ...) of the rigid-frame design
  /// on the flexible model (0: feasible there) and the constraints it violates.
  double rigid_on_flexible_violation = 0;
  std::vector<std::string> rigid_on_flexible_violated;
  std::vector<RigidComparisonRow> rows;
};

/// A designed bar at the design: its spec and the point it is mounted at as the case spells
/// it (the placement's choice, else the absorber's `at`).
struct DesignedBar {
  absorber::BarAbsorberSpec spec;
  std::string at;
};

struct OptimiseRun {
  std::string name;
  std::string objective;  ///< rms, peak, h2
  std::vector<double> frequencies_hz;
  std::vector<std::string> variables;  ///< "<absorber>.<parameter>"
  std::vector<std::string> units;
  Vector start;  ///< the case's values
  std::vector<std::string> constraint_names;
  std::vector<OptimiseMethodRun> runs;  ///< in the order run; runs[0] gives the design
  std::vector<OptimiseStart> starts;    ///< the flexible design's Ipopt starts
  std::optional<double> nominal_speed_hz;  ///< speed_hz: the nominal speed
  std::vector<std::string> scenario_names;  ///< beyond the nominal model
  int refinements = 0;  ///< grid points added between grid points (peak objectives)
  std::optional<RobustnessCheck> robustness;
  std::vector<std::string> warnings;
  /// Objective without the designed absorbers (h2 of an undamped baseline: +∞), at the
  /// start and at the design.
  double objective_before = 0, objective_start = 0, objective_after = 0;
  std::vector<OptimiseChannel> channels;
  std::vector<DesignTableRow> table;
  double added_mass = 0;  ///< kg (bars: Σ ρAl + tip; lumped: Σ masses)
  double seconds = 0;
  std::optional<ReductionReport> reduction;
  std::optional<PlacementReport> placement;
  std::optional<RigidComparison> rigid;
  std::vector<DesignedBar> designed_bars;  ///< bars at the design, in design order
};

/// Runs one optimise analysis. Throws NumericalError when an optimiser does not succeed
/// (infeasible or failed: the message names the method and the binding constraints).
OptimiseRun run_optimise(const Case& c, const AnalysisDef& a, const BuiltModel& m, const System& s,
                         const Log& log);

/// Closed-form and FE figures of a bar absorber built into the model.
struct BarReport {
  std::string name;
  absorber::BarAbsorberSpec spec;
  absorber::BarEstimates estimates;
  absorber::BarFrequencies fe;                      ///< clamped on a rigid base
  std::optional<absorber::BarTuningReport> tuning;  ///< when the case asked to tune it
  double operating_amplitude = 0;                   ///< m (0: not given)
  double root_stress_y = 0, root_stress_z = 0;      ///< 3Eδc/l² at that amplitude (Pa)
};
std::vector<BarReport> bar_reports(const BuiltModel& m);

}  // namespace tmdfe::study
