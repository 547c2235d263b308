#pragma once
/// \file Small dynamic systems built in code for the harmonic-solver tests: a two-plane
/// cantilever beam with a spinning tip disc, discrete dashpots and partial hysteretic damping;
/// dense reference modes.
#include <cmath>
#include <utility>
#include <vector>

#include "common/types.h"
#include "solver/harmonic_solver.h"

namespace tmdfe::solver::test {

inline SparseMatrix sparse_from(Index n, const std::vector<Triplet>& t) {
  SparseMatrix a(n, n);
  a.setFromTriplets(t.begin(), t.end());
  return a;
}

/// All modes of K φ = λ M φ by a dense generalised symmetric eigensolver (Φᵀ M Φ = I).
inline std::pair<Matrix, Vector> dense_modes(const SparseMatrix& K, const SparseMatrix& M) {
  const Matrix kd(K), md(M);
  Eigen::GeneralizedSelfAdjointEigenSolver<Matrix> es(kd, md);
  return {es.eigenvectors(), es.eigenvalues()};
}

inline double rel_err(const ComplexMatrix& a, const ComplexMatrix& reference) {
  return (a - reference).norm() / reference.norm();
}

/// Cantilever of n_el Euler–Bernoulli elements bending in two planes (per free node the DOFs
/// v, θz, w, θy; the clamped root node is removed), steel 20 × 20 mm, L = 1 m, with
/// I_y = 1.3·I_z so no frequency repeats. Tip disc: mass 2 kg, J_t = 0.01, J_p = 0.018 kg·m²,
/// gyroscopic G on (θz, θy). Discrete non-proportional dashpots (node n/3 v and tip w to
/// ground, a node-to-node dashpot on v), hysteretic K_h = Σ ηₑKₑ with η = 0.03 on the root
/// half of the xy-plane elements only.
struct BeamModel {
  DynamicSystem sys;
  Index n_el = 0;
  Index dof(Index node, int local) const { return 4 * (node - 1) + local; }  // node ≥ 1
};

inline BeamModel make_beam(Index n_el) {
  const double E = 210e9, rho = 7850.0, b = 0.02, length = 1.0;
  const double area = b * b, iz = b * b * b * b / 12.0, iy = 1.3 * iz;
  const double le = length / static_cast<double>(n_el);
  BeamModel model;
  model.n_el = n_el;
  const Index n = 4 * n_el;
  std::vector<Triplet> tk, tm, tkh, tc, tg;

  // Hermite beam element on (u1, θ1, u2, θ2): stiffness EI/L³·[...], consistent mass ρAL/420·[...]
  const double ke[4][4] = {{12, 6 * le, -12, 6 * le},
                           {6 * le, 4 * le * le, -6 * le, 2 * le * le},
                           {-12, -6 * le, 12, -6 * le},
                           {6 * le, 2 * le * le, -6 * le, 4 * le * le}};
  const double me[4][4] = {{156, 22 * le, 54, -13 * le},
                           {22 * le, 4 * le * le, 13 * le, -3 * le * le},
                           {54, 13 * le, 156, -22 * le},
                           {-13 * le, -3 * le * le, -22 * le, 4 * le * le}};
  for (Index e = 0; e < n_el; ++e) {
    for (int plane = 0; plane < 2; ++plane) {
      const double ei = E * (plane == 0 ? iz : iy);
      const double eta = (plane == 0 && e < n_el / 2) ? 0.03 : 0.0;
      Index d[4];
      for (int node = 0; node < 2; ++node) {
        const Index g = e + node;  // global node, 0 = clamped
        for (int k = 0; k < 2; ++k) d[2 * node + k] = g == 0 ? -1 : model.dof(g, 2 * plane + k);
      }
      for (int r = 0; r < 4; ++r) {
        for (int c = 0; c < 4; ++c) {
          if (d[r] < 0 || d[c] < 0) continue;
          const double k = ei / (le * le * le) * ke[r][c];
          tk.emplace_back(d[r], d[c], k);
          if (eta > 0.0) tkh.emplace_back(d[r], d[c], eta * k);
          tm.emplace_back(d[r], d[c], rho * area * le / 420.0 * me[r][c]);
        }
      }
    }
  }
  // Tip disc.
  const Index tip = n_el;
  const double md = 2.0, jt = 0.01, jp = 0.018;
  tm.emplace_back(model.dof(tip, 0), model.dof(tip, 0), md);
  tm.emplace_back(model.dof(tip, 2), model.dof(tip, 2), md);
  tm.emplace_back(model.dof(tip, 1), model.dof(tip, 1), jt);
  tm.emplace_back(model.dof(tip, 3), model.dof(tip, 3), jt);
  tg.emplace_back(model.dof(tip, 1), model.dof(tip, 3), jp);
  tg.emplace_back(model.dof(tip, 3), model.dof(tip, 1), -jp);
  // Dashpots: grounded at node n/3 (v) and at the tip (w); node-to-node on v.
  tc.emplace_back(model.dof(n_el / 3, 0), model.dof(n_el / 3, 0), 40.0);
  tc.emplace_back(model.dof(tip, 2), model.dof(tip, 2), 15.0);
  const Index a = model.dof(n_el / 5 + 1, 0), c = model.dof(4 * n_el / 5, 0);
  const double c3 = 25.0;
  tc.emplace_back(a, a, c3);
  tc.emplace_back(c, c, c3);
  tc.emplace_back(a, c, -c3);
  tc.emplace_back(c, a, -c3);

  model.sys.K = sparse_from(n, tk);
  model.sys.M = sparse_from(n, tm);
  model.sys.Kh = sparse_from(n, tkh);
  model.sys.C = sparse_from(n, tc);
  model.sys.G = sparse_from(n, tg);
  return model;
}

/// Two load cases: unit tip force in v; a force 0.5i in w plus a moment 0.1 about θy at mid-span.
inline ComplexMatrix beam_loads(const BeamModel& model) {
  ComplexMatrix f = ComplexMatrix::Zero(model.sys.n_dofs(), 2);
  f(model.dof(model.n_el, 0), 0) = 1.0;
  f(model.dof(model.n_el / 2, 2), 1) = Complex(0.0, 0.5);
  f(model.dof(model.n_el / 2, 3), 1) = 0.1;
  return f;
}

}  // namespace tmdfe::solver::test
