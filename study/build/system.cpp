#include "study/build/system.h"

#include <chrono>

#include "fem/mass_element.h"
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

MassProperties mass_properties(const fem::Model& model, const fem::GlobalMatrices& g,
                               const fem::Constraints& con, const SparseMatrix& M_r) {
  MassProperties p;
  const Matrix R0 = fem::rigid_body_modes(model.mesh, Vec3::Zero());
  const Mat6 m0 = R0.transpose() * (g.M * R0);
  p.mass = m0(0, 0);
  if (p.mass > 0) {
    // lower-left block of Rᵀ M R about the origin is m·skew(c)
    const Mat3 mS = m0.block<3, 3>(3, 0);
    p.centre = Vec3(mS(2, 1), mS(0, 2), mS(1, 0)) / p.mass;
  }
  const Matrix R = fem::rigid_body_modes(model.mesh, p.centre);
  p.rigid_mass = R.transpose() * (g.M * R);
  const Matrix Rr = con.restrict(R);
  p.free_mass = (Rr.transpose() * (M_r * Rr)).diagonal();
  return p;
}

System reduced_system(const Case& c, const fem::Model& model, fem::Constraints constraints) {
  System s{fem::assemble(model), std::move(constraints), {}, {}, {}, {}, {}, {}, 0.0};
  s.K = s.constraints.reduce(s.full.K);
  s.M = s.constraints.reduce(s.full.M);
  s.C = s.constraints.reduce(s.full.C);
  if (c.rayleigh.alpha != 0 || c.rayleigh.beta != 0) {
    s.C += c.rayleigh.alpha * s.M + c.rayleigh.beta * s.K;
  }
  s.Kh = s.constraints.reduce(s.full.Kh);
  s.G = s.constraints.reduce(s.full.G);
  s.mass = mass_properties(model, s.full, s.constraints, s.M);
  return s;
}

System build_system(const Case& c, const BuiltModel& m) {
  const auto t0 = std::chrono::steady_clock::now();
  System s = reduced_system(c, m.model, fem::Constraints(m.model));
  if (s.K.rows() == 0) {
    throw InputError(SourceLocation{c.file}, "model", "no free degrees of freedom are left");
  }

  bool need_pd = false;
  for (const AnalysisDef& a : c.analyses) need_pd |= !a.modal.allow_rigid_modes;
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
