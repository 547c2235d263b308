#pragma once
/// \file NLopt's global methods over a Problem, for benchmarks against multi-start Ipopt:
/// - mlsl_lds: AUGLAG around G_MLSL_LDS whose local searches are LD_LBFGS, on the full x
///   (auxiliaries included) with the Problem's exact gradients. Argued choice: MLSL handles
///   bounds only, so the constraints go into NLopt's augmented Lagrangian (Birgin & Martínez),
///   which stays smooth for L-BFGS and reaches feasibility with a moderate ρ, where a
///   quadratic penalty would need a large ρ and leave L-BFGS ill-conditioned, and where
///   eliminating an epigraph bound would make the objective non-smooth. Each AUGLAG
///   subproblem is one MLSL run of max_evaluations/4 evaluations. Without constraints, MLSL
///   alone.
/// - direct_l: GN_DIRECT_L (Gablonsky & Kelley's locally biased DIRECT) on the penalised
///   objective over the solution variables: objective_at(p) + f_typ·ρ·Σᵢ (vᵢ/g_typ,ᵢ)²
///   (Problem::penalised's form, evaluated at complete(p)).
/// - isres: GN_ISRES (Runarsson & Yao's stochastic ranking evolution strategy) over the
///   solution variables, objective_at(p) with the constraints native (scaled by g_typ).
/// All search the same internal space as Ipopt (variable_map.h: x/x_typ or ln(x/x_typ)) in a
/// finite box: a bound of magnitude ≥ 1e19 is replaced by start ± 100·x_typ (clipped to the
/// other bound; for a log variable the upper bound start·1e4). The design is the best
/// feasible point evaluated (candidates.h), not NLopt's own answer (DIRECT's penalty optimum
/// violates an active constraint by about λ/(2ρ)); status solved when one exists, whatever
/// stopped NLopt (the evaluation budget, normally). Multipliers: NaN.
#include "optimise/design_result.h"
#include "optimise/problem.h"

namespace tmdfe::optimise {

enum class NloptGlobal {
  mlsl_lds,  ///< AUGLAG(G_MLSL_LDS(LD_LBFGS)), exact gradients
  direct_l,  ///< GN_DIRECT_L on the penalised objective
  isres,     ///< GN_ISRES with native constraints
};

/// "mlsl_lds", "direct_l", "isres".
const char* to_string(NloptGlobal method);

struct NloptGlobalOptions {
  int max_evaluations = 2000;  ///< NLopt's maxeval (every objective call counts)
  unsigned seed = 1;           ///< nlopt::srand before the run (MLSL, ISRES are random)
  double penalty = 1e6;        ///< ρ of direct_l's quadratic penalty
  /// Feasible: bounds and constraints within this (scaled; CandidateSet), also NLopt's
  /// constraint tolerance for mlsl_lds and isres.
  double feasibility_tol = 1e-6;
  double local_xtol_rel = 1e-8;  ///< mlsl_lds: L-BFGS local searches (internal variables)
  /// mlsl_lds: evaluations per AUGLAG subproblem (one MLSL run); 0: max_evaluations / 4.
  int subproblem_evaluations = 0;
  BindingOptions binding;  ///< binding report tolerances
};

/// Runs the method with options.max_evaluations = max_evaluations and options.seed = seed.
DesignResult solve_nlopt_global(Problem& problem, NloptGlobal method, int max_evaluations,
                                unsigned seed);

/// Runs the method. n_objective_evaluations counts objective calls without gradient,
/// n_gradient_evaluations those with (mlsl_lds), iterations both. An exception from the
/// problem other than RejectedPoint is rethrown; a RejectedPoint values the point at 1e30.
DesignResult solve_nlopt_global(Problem& problem, NloptGlobal method,
                                const NloptGlobalOptions& options);

}  // namespace tmdfe::optimise
