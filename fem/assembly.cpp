#include "fem/assembly.h"

#include "fem/beam_element.h"
#include "fem/mass_element.h"
#include "fem/spring_element.h"

namespace tmdfe::fem {

namespace {

/// Adds a dense element matrix `ke` on the DOFs of `nodes` (6 each) to the triplet list.
/// Every pattern entry is added to all three lists (with 0 where the matrix has none) so
/// the three assembled matrices share one pattern.
template <int N>
void scatter(const std::array<Index, N / kDofsPerNode>& nodes,
             const Eigen::Matrix<double, N, N>* k, const Eigen::Matrix<double, N, N>* m,
             const Eigen::Matrix<double, N, N>* c, std::vector<Triplet>& tk,
             std::vector<Triplet>& tm, std::vector<Triplet>& tc) {
  for (int a = 0; a < N; ++a) {
    const Index ga = dof_index(nodes[a / kDofsPerNode], a % kDofsPerNode);
    for (int b = 0; b < N; ++b) {
      const Index gb = dof_index(nodes[b / kDofsPerNode], b % kDofsPerNode);
      tk.emplace_back(ga, gb, k ? (*k)(a, b) : 0.0);
      tm.emplace_back(ga, gb, m ? (*m)(a, b) : 0.0);
      tc.emplace_back(ga, gb, c ? (*c)(a, b) : 0.0);
    }
  }
}

}  // namespace

GlobalMatrices assemble(const Model& model) {
  const Index n = model.n_dofs();
  std::vector<Triplet> tk, tm, tc;
  const std::size_t estimate = 144 * (model.beams.size() + model.springs.size()) +
                               36 * model.masses.size();
  tk.reserve(estimate);
  tm.reserve(estimate);
  tc.reserve(estimate);

  Mat12 ke, me;
  for (const Beam& e : model.beams) {
    const Vec3& x1 = model.mesh.x(e.n1);
    const Vec3& x2 = model.mesh.x(e.n2);
    beam_stiffness(x1, x2, e.up, e.section, e.material, ke);
    beam_mass(x1, x2, e.up, e.section, e.material, me);
    scatter<12>({e.n1, e.n2}, &ke, &me, nullptr, tk, tm, tc);
  }
  for (const PointMass& p : model.masses) {
    const Mat6 m6 = mass_matrix(p.mass, p.inertia, p.offset);
    scatter<6>({p.node}, nullptr, &m6, nullptr, tk, tm, tc);
  }
  for (const Spring& s : model.springs) {
    if (s.n2 < 0) {
      Mat6 k6, c6;
      ground_spring_matrix(model.mesh.x(s.n1), s.location, s.frame, s.k, k6);
      ground_spring_matrix(model.mesh.x(s.n1), s.location, s.frame, s.c, c6);
      scatter<6>({s.n1}, &k6, nullptr, &c6, tk, tm, tc);
    } else {
      Mat12 ce;
      spring_matrix(model.mesh.x(s.n1), model.mesh.x(s.n2), s.location, s.frame, s.k, ke);
      spring_matrix(model.mesh.x(s.n1), model.mesh.x(s.n2), s.location, s.frame, s.c, ce);
      scatter<12>({s.n1, s.n2}, &ke, nullptr, &ce, tk, tm, tc);
    }
  }

  GlobalMatrices g;
  g.K.resize(n, n);
  g.M.resize(n, n);
  g.C.resize(n, n);
  g.K.setFromTriplets(tk.begin(), tk.end());
  g.M.setFromTriplets(tm.begin(), tm.end());
  g.C.setFromTriplets(tc.begin(), tc.end());
  return g;
}

}  // namespace tmdfe::fem
