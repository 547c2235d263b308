#pragma once
/// \file The pieces of one optimise design problem (internal to the optimise analysis:
/// run_optimise.cpp, optimise_reduction.cpp, optimise_placement.cpp). OptimiseInputs is what
/// the analysis takes from its case, resolved once: the loads, the baseline model without the
/// designed absorbers and the models with them, flexible as the case gives it and (for
/// compare_rigid) with the frame held (every DOF of the structure: the machine on its mounts
/// to ground), and the designed bars' specs. Everything below it works on those built models
/// and specs, never on the Case: a design setup (the DesignModel, its objective and
/// constraints) is posed on one variant, with the bars at given specs (placement moves a
/// spec's mount and poses the design again).
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "absorber/bar_absorber_design.h"
#include "absorber/lumped_absorber.h"
#include "absorber/objective.h"
#include "optimise/multistart.h"
#include "study/analyses/optimise/run_optimise.h"

namespace tmdfe::study::detail {

/// Row `full_dof` of T as a dense vector (ℓ of that DOF in reduced coordinates).
Vector t_row(const SparseMatrix& T, Index full_dof);

/// The built absorber of that name (a logic_error when the reader let an unknown one by).
const BuiltAbsorber& built(const BuiltModel& m, const std::string& name);

/// Per model node: 1 for the structure (case nodes, platform, mesh and member nodes), 0 for
/// body and absorber nodes.
std::vector<char> structural_nodes(const BuiltModel& m);

/// A copy of `m` with every DOF of every structural node that is not a rigid-link slave
/// fixed: the rigid frame.
BuiltModel rigid_frame(const BuiltModel& m);

/// The analysis' load sets resolved on a model (full DOFs of that model); F(ω) by .at(ω).
using Loads = std::function<fem::HarmonicLoads(const BuiltModel& model)>;

/// One variant of the models a design is posed on: the baseline without the designed
/// absorbers and its system, and (lumped designs) the model with them and its system.
struct DesignModels {
  bool rigid = false;
  std::shared_ptr<const BuiltModel> base, with;
  std::shared_ptr<const System> base_sys, with_sys;
};

/// What the optimise analysis takes from its case, resolved once.
struct OptimiseInputs {
  const OptimiseAnalysisDef* def = nullptr;
  Loads loads;
  std::vector<Index> load_nodes;  ///< nodes point loads act on (not pressures)
  /// base_motion loads resolved on a model and its system (empty: none): relative
  /// formulation for relative outputs, direct partitioning for absolute ones.
  std::function<fem::BaseExcitation(const BuiltModel&, const System&)> base_motion;
  double rayleigh_beta = 0;       ///< the case's global β (C += β K, so ∂C/∂k = β ∂K/∂k)
  std::vector<std::string> designed;  ///< the designed absorbers, in order of first appearance
  bool bars = false;                  ///< bar absorbers (else lumped ones)
  std::vector<absorber::BarAbsorberSpec> specs;  ///< the designed bars as built
  fem::Material sizing_material;                 ///< size_bars' material (lumped designs)
  DesignModels flexible;
  std::optional<DesignModels> rigid;  ///< when compare_rigid
  /// The design grid (Hz): the analysis' frequencies or speeds, refined for a peak objective
  /// (the worst case between grid points, run_optimise.cpp).
  std::vector<double> frequencies_hz;
  /// speed_hz: force loads are amplitudes at this speed and grow as (Ω/Ω_nom)² (0: fixed).
  double nominal_hz = 0;
  /// speed_hz and a body with a rotor: the rotor spins at the excitation frequency.
  bool spin_follows = false;
  /// `scenarios`: the flexible variant with the mounts' translational rates scaled by each
  /// factor (the nominal variant is `flexible`), and their names ("mounts -20%").
  std::vector<DesignModels> scenarios;
  std::vector<std::string> scenario_names;
};

/// The inputs of analysis `d` of case `c`; `m`, `s`: the case's model and system as built.
/// `c`, `d`, `m` and `s` must outlive the inputs (the loads read the case's load sets).
OptimiseInputs optimise_inputs(const Case& c, const OptimiseAnalysisDef& d, const BuiltModel& m,
                               const System& s);

struct DesignSetup {
  bool bars = false;
  bool rigid = false;
  std::string scenario;  ///< "" for the nominal model, else its name
  std::shared_ptr<const BuiltModel> base;      ///< without the designed absorbers
  std::shared_ptr<const System> base_sys;
  std::shared_ptr<const BuiltModel> labels;    ///< the model whose nodes T's rows number
  std::shared_ptr<const System> labels_sys;    ///< its system (base motion loads)
  std::unique_ptr<absorber::DesignModel> model;
  const absorber::BarAbsorberDesign* bar_design = nullptr;
  Vector start;
  SparseMatrix T;  ///< full DOFs of `labels` (bars: + bar DOFs) → the design model's DOFs
  std::vector<Index> full_dof;  ///< design DOF → the full DOF it stands for (rows of T)
  absorber::Objective objective;
  std::vector<absorber::AmplitudeConstraint> constraints;
};

/// The design problem on one variant. Bars at `specs` (the designed bars, mounts numbered as
/// in the variant's baseline), or the lumped absorbers of the variant's model with them.
DesignSetup make_setup(const OptimiseInputs& in, const DesignModels& variant,
                       const std::vector<absorber::BarAbsorberSpec>& specs);

/// The nominal flexible setup followed by one per scenario (`scenarios`), bars at `specs`.
std::vector<DesignSetup> make_flexible_setups(const OptimiseInputs& in,
                                              const std::vector<absorber::BarAbsorberSpec>& specs);

/// The setups as DesignScenarios (models, objectives and constraints borrowed from them).
std::vector<absorber::DesignScenario> scenarios_of(const std::vector<const DesignSetup*>& setups);

/// Load sets at each frequency as response points of `setup` (forces Tᵀ F).
std::vector<absorber::ResponsePoint> setup_points(const OptimiseInputs& in,
                                                  const DesignSetup& setup,
                                                  const std::vector<double>& frequencies_hz);

/// Load sets at the design frequencies as response points of a variant's baseline system.
std::vector<absorber::ResponsePoint> baseline_points(const OptimiseInputs& in,
                                                     const DesignModels& variant);

/// A system with no parameters (a baseline's responses through the design machinery).
absorber::LumpedAbsorberDesign fixed_system(const System& s);

/// |y| of the analysis outputs (rows, in channel order) at each point (columns).
Matrix amplitudes(const absorber::DesignModel& model, const Vector& p,
                  const std::vector<absorber::ResponsePoint>& pts,
                  const std::vector<absorber::Output>& outs);

/// A variant's baseline (no designed absorbers) output amplitudes at the design frequencies,
/// and its objective (h2: +∞ for an undamped baseline).
Matrix baseline_amplitudes(const OptimiseInputs& in, const DesignModels& variant,
                           double* objective = nullptr);

/// A variant's baseline load points at the given frequencies (Hz) and its outputs (on the
/// baseline system's reduced DOFs).
std::vector<absorber::ResponsePoint> baseline_points_at(const OptimiseInputs& in,
                                                        const DesignModels& variant,
                                                        const std::vector<double>& frequencies_hz);
std::vector<absorber::Output> baseline_outputs(const OptimiseInputs& in,
                                               const DesignModels& variant);

/// A variant's baseline output amplitudes at the given frequencies (Hz).
Matrix baseline_amplitudes_at(const OptimiseInputs& in, const DesignModels& variant,
                              const std::vector<double>& frequencies_hz);

/// Objective value from output amplitudes (n_outputs × n_points), as DesignProblem poses it.
double objective_value(OptimiseAnalysisDef::Objective kind, const Matrix& amp,
                       const std::vector<absorber::Output>& outs);

/// Runs the analysis' method(s) on the problem: Ipopt from each of `starts` (the best
/// feasible result kept, every start's outcome appended to `outcomes`), Nelder–Mead from the
/// problem's start. Throws NumericalError naming the method and the binding constraints when
/// one does not succeed. warm_start: the one start is a design found elsewhere
/// (optimise::IpoptOptions::warm_start).
std::vector<OptimiseMethodRun> run_methods(absorber::DesignProblem& problem,
                                           const OptimiseAnalysisDef& d,
                                           const std::string& name, const Log& log,
                                           const std::vector<optimise::StartPoint>& starts,
                                           std::vector<OptimiseStart>& outcomes,
                                           bool warm_start = false);

/// Channels (before / start / after per output) from amplitude tables.
std::vector<OptimiseChannel> channels_of(const OptimiseAnalysisDef& d, const Matrix& before,
                                         const Matrix& start, const Matrix& after);

}  // namespace tmdfe::study::detail
