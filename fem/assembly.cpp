#include "fem/assembly.h"

#include "fem/beam_element.h"
#include "fem/mass_element.h"
#include "fem/spring_element.h"

namespace tmdfe::fem {

namespace {

enum Which { kK, kM, kC, kKh, kG, kCount };

/// Triplet lists of the five global matrices. Every element adds every entry of its block to
/// all five lists (0 where a matrix has none), so the assembled matrices share one pattern.
struct Triplets {
  std::array<std::vector<Triplet>, kCount> t;

  template <int N>
  void add(const std::array<Index, N / kDofsPerNode>& nodes,
           const std::array<const Eigen::Matrix<double, N, N>*, kCount>& blocks) {
    for (int a = 0; a < N; ++a) {
      const Index ga = dof_index(nodes[a / kDofsPerNode], a % kDofsPerNode);
      for (int b = 0; b < N; ++b) {
        const Index gb = dof_index(nodes[b / kDofsPerNode], b % kDofsPerNode);
        for (int w = 0; w < kCount; ++w) t[w].emplace_back(ga, gb, blocks[w] ? (*blocks[w])(a, b) : 0.0);
      }
    }
  }
};

}  // namespace

GlobalMatrices assemble(const Model& model) {
  const Index n = model.n_dofs();
  Triplets tr;
  const std::size_t estimate = 144 * (model.beams.size() + model.springs.size()) +
                               36 * (model.masses.size() + model.rotors.size());
  for (auto& t : tr.t) t.reserve(estimate);

  Mat12 ke, me, ce, he;
  for (const Beam& e : model.beams) {
    const Vec3& x1 = model.mesh.x(e.n1);
    const Vec3& x2 = model.mesh.x(e.n2);
    beam_stiffness(x1, x2, e.up, e.section, e.material, ke);
    beam_mass(x1, x2, e.up, e.section, e.material, me);
    const bool damped = e.rayleigh_alpha != 0 || e.rayleigh_beta != 0;
    if (damped) ce = e.rayleigh_alpha * me + e.rayleigh_beta * ke;
    if (e.loss_factor != 0) he = e.loss_factor * ke;
    tr.add<12>({e.n1, e.n2}, {&ke, &me, damped ? &ce : nullptr,
                              e.loss_factor != 0 ? &he : nullptr, nullptr});
  }
  for (const PointMass& p : model.masses) {
    const Mat6 m6 = mass_matrix(p.mass, p.inertia, p.offset);
    tr.add<6>({p.node}, {nullptr, &m6, nullptr, nullptr, nullptr});
  }
  for (const Rotor& r : model.rotors) {
    Mat6 g6 = Mat6::Zero();
    g6.block<3, 3>(3, 3) = -r.polar_inertia * skew(r.axis);
    tr.add<6>({r.node}, {nullptr, nullptr, nullptr, nullptr, &g6});
  }
  for (const Spring& s : model.springs) {
    if (s.n2 < 0) {
      Mat6 k6, c6, h6;
      ground_spring_matrix(model.mesh.x(s.n1), s.location, s.frame, s.k, k6);
      ground_spring_matrix(model.mesh.x(s.n1), s.location, s.frame, s.c, c6);
      h6 = s.loss_factor * k6;
      tr.add<6>({s.n1}, {&k6, nullptr, &c6, &h6, nullptr});
    } else {
      const Vec3& x1 = model.mesh.x(s.n1);
      const Vec3& x2 = model.mesh.x(s.n2);
      spring_matrix(x1, x2, s.location, s.frame, s.k, ke);
      spring_matrix(x1, x2, s.location, s.frame, s.c, ce);
      he = s.loss_factor * ke;
      tr.add<12>({s.n1, s.n2}, {&ke, nullptr, &ce, &he, nullptr});
    }
  }

  GlobalMatrices g;
  std::array<SparseMatrix*, kCount> out = {&g.K, &g.M, &g.C, &g.Kh, &g.G};
  for (int w = 0; w < kCount; ++w) {
    out[w]->resize(n, n);
    out[w]->setFromTriplets(tr.t[w].begin(), tr.t[w].end());
  }
  return g;
}

}  // namespace tmdfe::fem
