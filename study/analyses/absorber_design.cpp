#include "study/analyses/absorber_design.h"

#include "fem/spring_element.h"

namespace tmdfe::study {

SpringAbsorberDesign::SpringAbsorberDesign(const System& s, const fem::Model& model,
                                           double rayleigh_beta,
                                           std::vector<SpringParameter> params)
    : base_{s.K, s.M, s.C, s.Kh, SparseMatrix()}, p0_(static_cast<Index>(params.size())) {
  const Index n_full = model.n_dofs();
  for (std::size_t i = 0; i < params.size(); ++i) {
    const SpringParameter& q = params[i];
    const fem::Spring& sp = model.springs[static_cast<std::size_t>(q.spring)];
    Vec6 unit = Vec6::Zero();
    unit(q.component) = 1.0;
    std::vector<Triplet> t;
    std::vector<Index> dofs;
    if (sp.n2 >= 0) {
      Mat12 ke;
      fem::spring_matrix(model.mesh.x(sp.n1), model.mesh.x(sp.n2), sp.location, sp.frame, unit, ke);
      for (int a = 0; a < 12; ++a)
        for (int b = 0; b < 12; ++b)
          if (ke(a, b) != 0.0)
            t.emplace_back(fem::dof_index(a < 6 ? sp.n1 : sp.n2, a % 6),
                           fem::dof_index(b < 6 ? sp.n1 : sp.n2, b % 6), ke(a, b));
    } else {
      Mat6 ke;
      fem::ground_spring_matrix(model.mesh.x(sp.n1), sp.location, sp.frame, unit, ke);
      for (int a = 0; a < 6; ++a)
        for (int b = 0; b < 6; ++b)
          if (ke(a, b) != 0.0)
            t.emplace_back(fem::dof_index(sp.n1, a), fem::dof_index(sp.n1, b), ke(a, b));
    }
    SparseMatrix full(n_full, n_full);
    full.setFromTriplets(t.begin(), t.end());
    const SparseMatrix unit_r = s.constraints.reduce(full);
    const SparseMatrix zero(unit_r.rows(), unit_r.cols());
    dK_.push_back(q.stiffness ? unit_r : zero);
    dC_.push_back(q.stiffness ? SparseMatrix(rayleigh_beta * unit_r) : unit_r);
    p0_(static_cast<Index>(i)) = q.stiffness ? sp.k(q.component) : sp.c(q.component);
    const double typical =
        std::max(std::abs(p0_(static_cast<Index>(i))), q.upper > 0 ? 1e-3 * q.upper : 1.0);
    info_.push_back({q.name, q.stiffness ? "N/m" : "N s/m", q.lower, q.upper, typical});
  }
}

void SpringAbsorberDesign::assemble(const Vector& p, solver::DynamicSystem& sys) const {
  sys = base_;
  for (Index i = 0; i < p.size(); ++i) {
    const double dp = p(i) - p0_(i);
    sys.K += dp * dK_[static_cast<std::size_t>(i)];
    sys.C += dp * dC_[static_cast<std::size_t>(i)];
  }
}

void SpringAbsorberDesign::derivative(const Vector&, Index i, solver::DynamicSystem& d) const {
  d = solver::DynamicSystem{dK_[static_cast<std::size_t>(i)], SparseMatrix(),
                            dC_[static_cast<std::size_t>(i)], SparseMatrix(), SparseMatrix()};
}

}  // namespace tmdfe::study
