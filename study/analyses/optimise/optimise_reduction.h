#pragma once
/// \file The optimise analysis' reduced design loop (`reduction:`): the boundary DOF set of
/// a design setup, the design problem on an absorber::ReducedDesign, and the final check on
/// the full model (FRF error in a band, objective, time per evaluation).
///
/// Boundary: every design DOF of a body or absorber node (the machine, the bars: everything
/// a design parameter touches), and of the structure's nodes where an absorber or a body
/// attaches, where a point load acts and where an output is observed, and (lumped designs,
/// whose parameters are springs) where a spring attaches.
/// The rest of the structure (platform, mesh and member nodes) is the interior, represented
/// by its fixed-interface modes.
#include <memory>
#include <vector>

#include "absorber/reduced_design.h"
#include "study/analyses/optimise/optimise_setup.h"

namespace tmdfe::study::detail {

/// The boundary as design-DOF indices of setup.model, ascending.
std::vector<Index> reduction_boundary(const OptimiseInputs& in, const DesignSetup& setup);

struct ReducedSetup {
  std::unique_ptr<absorber::ReducedDesign> model;
  absorber::Objective objective;  ///< setup's, with forces and ℓ taken through Tᵀ
  std::vector<absorber::AmplitudeConstraint> constraints;
};

/// Reduces setup.model at setup.start. Throws NumericalError when the interior with the
/// boundary held has a mechanism (e.g. a free structure).
ReducedSetup reduce_setup(const OptimiseInputs& in, const DesignSetup& setup);

/// Forces of response points taken through Tᵀ.
std::vector<absorber::ResponsePoint> reduce_points(const absorber::ReducedDesign& red,
                                                   std::vector<absorber::ResponsePoint> pts);

/// The final check at design p: FRF error over the check band at the analysis outputs,
/// objectives on both models, time per evaluation of each. `full_problem`, `red_problem`:
/// the design problems on the two models (their objective_at gives the objectives).
ReductionReport check_reduction(const OptimiseInputs& in, const DesignSetup& full,
                                const ReducedSetup& red, const Vector& p,
                                absorber::DesignProblem& full_problem,
                                absorber::DesignProblem& red_problem);

}  // namespace tmdfe::study::detail
