#include "study/build/system.h"

#include <chrono>

#include "solver/cholmod_solver.h"

namespace tmdfe::study {

[[noreturn]] void throw_mechanism(const BuiltModel& m, const System& s, Index reduced_dof,
                                  const std::string& detail) {
  const Index g = s.constraints.full_dof(reduced_dof);
  const Index node = g / fem::kDofsPerNode;
  const NodeOrigin& o = m.origins[node];
  throw InputError(o.where, o.key_path,
                   "the model has a mechanism: " + detail + " at DOF " +
                       std::to_string(reduced_dof) + " (" + m.model.dof_label(g) +
                       "); check supports, mounts and rigid links, or set "
                       "allow_rigid_modes: true for a free structure");
}

System build_system(const Case& c, const BuiltModel& m) {
  const auto t0 = std::chrono::steady_clock::now();
  System s =
      fem::reduced_system(m.model, fem::Constraints(m.model), c.rayleigh.alpha, c.rayleigh.beta);
  if (s.K.rows() == 0) {
    throw InputError(SourceLocation{c.file}, "model", "no free degrees of freedom are left");
  }

  bool need_pd = false;
  for (const AnalysisDef& a : c.analyses) {
    const auto* modal = a.get_if<ModalAnalysisDef>();
    need_pd |= !(modal && modal->allow_rigid_modes);
  }
  if (need_pd) {
    solver::CholmodSolver chol(solver::FactorKind::supernodal_llt);
    chol.analyze_pattern(s.K);
    const auto st = chol.factorize(s.K);
    if (st == solver::FactorStatus::not_positive_definite) {
      throw_mechanism(m, s, chol.failed_column(), "K is not positive definite");
    } else if (st != solver::FactorStatus::success) {
      throw NumericalError("CHOLMOD could not factorise K (out of memory or internal failure)");
    }
  }
  s.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return s;
}

}  // namespace tmdfe::study
