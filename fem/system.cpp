#include "fem/system.h"

namespace tmdfe::fem {

MassProperties mass_properties(const Model& model, const GlobalMatrices& g, const Constraints& con,
                               const SparseMatrix& M_r) {
  MassProperties p;
  const Matrix R0 = rigid_body_modes(model.mesh, Vec3::Zero());
  const Mat6 m0 = R0.transpose() * (g.M * R0);
  p.mass = m0(0, 0);
  if (p.mass > 0) {
    // lower-left block of Rᵀ M R about the origin is m·skew(c)
    const Mat3 mS = m0.block<3, 3>(3, 0);
    p.centre = Vec3(mS(2, 1), mS(0, 2), mS(1, 0)) / p.mass;
  }
  const Matrix R = rigid_body_modes(model.mesh, p.centre);
  p.rigid_mass = R.transpose() * (g.M * R);
  const Matrix Rr = con.restrict(R);
  p.free_mass = (Rr.transpose() * (M_r * Rr)).diagonal();
  return p;
}

System reduced_system(const Model& model, Constraints constraints, double rayleigh_alpha,
                      double rayleigh_beta) {
  System s{assemble(model), std::move(constraints), {}, {}, {}, {}, {}, {}, 0.0};
  s.K = s.constraints.reduce(s.full.K);
  s.M = s.constraints.reduce(s.full.M);
  s.C = s.constraints.reduce(s.full.C);
  if (rayleigh_alpha != 0 || rayleigh_beta != 0) {
    s.C += rayleigh_alpha * s.M + rayleigh_beta * s.K;
  }
  s.rayleigh_alpha = rayleigh_alpha;
  s.rayleigh_beta = rayleigh_beta;
  s.Kh = s.constraints.reduce(s.full.Kh);
  s.G = s.constraints.reduce(s.full.G);
  s.mass = mass_properties(model, s.full, s.constraints, s.M);
  return s;
}

}  // namespace tmdfe::fem
