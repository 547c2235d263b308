#pragma once
/// \file Mounting-point choice of the optimise analysis (`placement:`): rank the candidate
/// points by the baseline response along each bar's working direction, or design every
/// combination and keep the best objective. A placement moves the bars' specs (their mount
/// and root); the design is then posed again on the same baseline.
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "study/analyses/optimise/optimise_setup.h"

namespace tmdfe::study::detail {

using Placement = std::vector<std::pair<std::string, std::string>>;  ///< bar → point

/// The designed bars' specs (OptimiseInputs::specs) with the mounts of `at`: the mount node
/// of each point in the baseline, the root at that point (or where the case put the bar's
/// root). Bars not in `at` keep their mounts.
std::vector<absorber::BarAbsorberSpec> placed_specs(const OptimiseInputs& in, const Placement& at);

/// rank: per placed bar, every candidate's baseline |u · working direction| per design
/// frequency on the flexible baseline; the largest RMS over the frequencies wins. The working
/// direction is the tuned bending plane's tip motion (bar y, or bar z for plane 2).
PlacementReport rank_placement(const OptimiseInputs& in);

/// The classical tuning of the designed absorbers as a start of `setup`'s parameters: each
/// bar's free length tuned by FE (clamped) to f_nom/(1 + μ) and, where the case lets it be
/// designed, its damper (or loss factor) at Den Hartog's ζ_a = √(3μ / (8(1 + μ))); each lumped
/// absorber direction's k and c likewise. μ is the absorber mass over the apparent mass of
/// the untreated structure at the mounting point along the working direction at f_nom,
/// 1/(ω²|H(ω)|) with H the driving-point receptance (the modal mass in that direction when
/// one mode dominates; the body's mass for a machine far above its mount resonances). f_nom:
/// the nominal speed, or the middle of the design grid. Values are clipped into the bounds.
Vector tuned_start(const OptimiseInputs& in, const DesignSetup& setup);

/// objective: per placed bar in order, each free candidate (not taken by an earlier bar) is
/// scored by `score(specs)` — the objective at the tuned start with the bars at `specs` — and
/// the lowest wins. Records every candidate's score (PlacementCandidate::rms holds it).
PlacementReport objective_placement(
    const OptimiseInputs& in,
    const std::function<double(const std::vector<absorber::BarAbsorberSpec>&)>& score,
    const Log& log, const std::string& name);

/// enumerate: `design(specs)` returns the objective of the design with the bars at `specs`
/// (throws NumericalError when the optimiser fails, which is recorded and skipped). Throws
/// NumericalError when every combination fails.
PlacementReport enumerate_placement(
    const OptimiseInputs& in,
    const std::function<double(const std::vector<absorber::BarAbsorberSpec>&)>& design,
    const Log& log, const std::string& name);

}  // namespace tmdfe::study::detail
