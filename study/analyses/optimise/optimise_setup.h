#pragma once
/// \file The pieces of one optimise design problem on one model variant (internal to the
/// optimise analysis: run_optimise.cpp, optimise_reduction.cpp, optimise_placement.cpp):
/// the baseline model without the designed absorbers, the full DesignModel (bars on the
/// baseline, or the case's lumped absorbers on its System), the objective and constraints,
/// and the optimiser runs. A variant is the flexible model as the case gives it, or the
/// rigid-frame model (every DOF of the structure held: the machine on its mounts to ground).
#include <memory>
#include <string>
#include <vector>

#include "absorber/bar_absorber_design.h"
#include "absorber/objective.h"
#include "study/analyses/optimise/run_optimise.h"

namespace tmdfe::study::detail {

/// Row `full_dof` of T as a dense vector (ℓ of that DOF in reduced coordinates).
Vector t_row(const SparseMatrix& T, Index full_dof);

/// The built absorber of that name (a logic_error when the reader let an unknown one by).
const BuiltAbsorber& built(const BuiltModel& m, const std::string& name);

/// Per model node: 1 for the structure (case nodes, platform, mesh and member nodes), 0 for
/// body and absorber nodes.
std::vector<char> structural_nodes(const BuiltModel& m);

/// build_model(c, skip), then, when rigid, every DOF of every structural node that is not a
/// rigid-link slave fixed.
BuiltModel model_variant(const Case& c, const std::vector<std::string>& skip, bool rigid);

struct DesignSetup {
  bool bars = false;
  bool rigid = false;
  std::shared_ptr<const BuiltModel> base;      ///< without the designed absorbers
  std::shared_ptr<const System> base_sys;
  std::shared_ptr<const BuiltModel> labels;    ///< the model whose nodes T's rows number
  std::unique_ptr<absorber::DesignModel> model;
  const absorber::BarAbsorberDesign* bar_design = nullptr;
  Vector start;
  SparseMatrix T;  ///< full DOFs of `labels` (bars: + bar DOFs) → the design model's DOFs
  std::vector<Index> full_dof;  ///< design DOF → the full DOF it stands for (rows of T)
  absorber::Objective objective;
  std::vector<absorber::AmplitudeConstraint> constraints;
};

/// The absorbers the analysis designs, in order of first appearance.
std::vector<std::string> designed_absorbers(const OptimiseAnalysisDef& d);

/// The design problem on the case `c`. `m`, `s`: the case's flexible model and system when
/// already built (used for lumped designs; null → built here).
DesignSetup make_setup(const Case& c, const OptimiseAnalysisDef& d, bool rigid,
                       const BuiltModel* m = nullptr, const System* s = nullptr);

/// Load sets at each frequency as response points of `setup` (forces Tᵀ F).
std::vector<absorber::ResponsePoint> setup_points(const Case& c, const OptimiseAnalysisDef& d,
                                                  const DesignSetup& setup,
                                                  const std::vector<double>& frequencies_hz);

/// Load sets at the design frequencies as response points of the baseline system.
std::vector<absorber::ResponsePoint> baseline_points(const Case& c, const OptimiseAnalysisDef& d,
                                                     const DesignSetup& setup);

/// |y| of the analysis outputs (rows, in channel order) at each point (columns).
Matrix amplitudes(const absorber::DesignModel& model, const Vector& p,
                  const std::vector<absorber::ResponsePoint>& pts,
                  const std::vector<absorber::Output>& outs);

/// The baseline's (no designed absorbers) output amplitudes at the design frequencies, and
/// its objective (h2: +∞ for an undamped baseline).
Matrix baseline_amplitudes(const Case& c, const OptimiseAnalysisDef& d, const DesignSetup& setup,
                           double* objective = nullptr);

/// Objective value from output amplitudes (n_outputs × n_points), as DesignProblem poses it.
double objective_value(OptimiseAnalysisDef::Objective kind, const Matrix& amp,
                       const std::vector<absorber::Output>& outs);

/// Runs the analysis' method(s) on the problem. Throws NumericalError naming the method and
/// the binding constraints when one does not succeed. warm_start: the problem's start is a
/// design found elsewhere (optimise::IpoptOptions::warm_start).
std::vector<OptimiseMethodRun> run_methods(absorber::DesignProblem& problem,
                                           const OptimiseAnalysisDef& d,
                                           const std::string& name, const Log& log,
                                           bool warm_start = false);

/// Channels (before / start / after per output) from amplitude tables.
std::vector<OptimiseChannel> channels_of(const OptimiseAnalysisDef& d, const Matrix& before,
                                         const Matrix& start, const Matrix& after);

}  // namespace tmdfe::study::detail
