#include "absorber/lumped_absorber.h"

#include <cmath>
#include <utility>

#include "common/error.h"

namespace tmdfe::absorber {

namespace {

bool present(const SparseMatrix& a) { return a.rows() > 0 && a.cols() > 0; }

const char* const kAxis[6] = {"x", "y", "z", "rx", "ry", "rz"};

/// Base matrix a (n × n or empty) extended to N × N, as triplets.
void add_base(const SparseMatrix& a, std::vector<Triplet>& t) {
  if (!present(a)) return;
  for (Index j = 0; j < a.outerSize(); ++j) {
    for (SparseMatrix::InnerIterator it(a, j); it; ++it) t.emplace_back(it.row(), j, it.value());
  }
}

SparseMatrix from_triplets(Index n, const std::vector<Triplet>& t) {
  SparseMatrix a(n, n);
  a.setFromTriplets(t.begin(), t.end());  // keeps explicit zeros: the pattern is fixed
  a.makeCompressed();
  return a;
}

ParameterInfo make_info(const std::string& name, const std::string& unit, double value,
                        const ParameterChoice& choice) {
  if (!(choice.lower <= choice.upper)) {
    throw InputError(SourceLocation{}, name,
                     "bounds [" + std::to_string(choice.lower) + ", " +
                         std::to_string(choice.upper) + "]; expected lower <= upper");
  }
  double typical = choice.typical;
  if (typical <= 0) typical = std::abs(value) > 0 ? std::abs(value) : std::abs(choice.upper);
  if (!(typical > 0)) typical = 1;
  return {name, unit, choice.lower, choice.upper, typical};
}

}  // namespace

LumpedAbsorber single_absorber(const std::string& name, const std::string& label,
                               const Vector& attachment, double mass, double k, double c) {
  LumpedAbsorber a;
  a.name = name;
  a.mass = mass;
  a.unit_mass_matrix = Matrix::Identity(1, 1);
  AbsorberDirection d;
  d.label = label;
  d.attachment = attachment;
  d.k = k;
  d.c = c;
  a.directions.push_back(d);
  return a;
}

LumpedAbsorber three_direction_absorber(const std::string& name, const Matrix& attachment,
                                        double mass, const Vec3& k, const Vec3& c) {
  TMDFE_ASSERT(attachment.rows() == 3);
  LumpedAbsorber a;
  a.name = name;
  a.mass = mass;
  a.unit_mass_matrix = Matrix::Identity(3, 3);
  for (int d = 0; d < 3; ++d) {
    a.directions.push_back({kAxis[d], attachment.row(d).transpose(), k[d], c[d], {}, {}});
  }
  return a;
}

LumpedAbsorber rigid_body_absorber(const std::string& name, const Matrix& attachment,
                                   const Mat6& body_mass, const Vec6& k, const Vec6& c) {
  TMDFE_ASSERT(attachment.rows() == 6);
  LumpedAbsorber a;
  a.name = name;
  a.mass = body_mass(0, 0);
  TMDFE_ASSERT(a.mass > 0);
  a.unit_mass_matrix = body_mass / a.mass;
  for (int d = 0; d < 6; ++d) {
    a.directions.push_back({kAxis[d], attachment.row(d).transpose(), k[d], c[d], {}, {}});
  }
  return a;
}

LumpedAbsorberDesign::LumpedAbsorberDesign(solver::DynamicSystem base,
                                           std::vector<LumpedAbsorber> absorbers)
    : base_(std::move(base)), absorbers_(std::move(absorbers)) {
  const Index n = base_.n_dofs();
  n_dofs_ = n;
  for (size_t j = 0; j < absorbers_.size(); ++j) {
    const LumpedAbsorber& a = absorbers_[j];
    const Index nd = static_cast<Index>(a.directions.size());
    if (nd < 1 || nd > 6 || a.unit_mass_matrix.rows() != nd || a.unit_mass_matrix.cols() != nd) {
      throw InputError(SourceLocation{}, a.name,
                       std::to_string(nd) + " directions with a " +
                           std::to_string(a.unit_mass_matrix.rows()) + "×" +
                           std::to_string(a.unit_mass_matrix.cols()) +
                           " mass matrix; expected 1–6 directions and a square mass matrix of "
                           "that size");
    }
    if (!(a.mass > 0) || Eigen::LLT<Matrix>(a.unit_mass_matrix).info() != Eigen::Success) {
      throw InputError(SourceLocation{}, a.name + ".mass",
                       std::to_string(a.mass) +
                           "; expected a positive mass and a positive "
                           "definite mass matrix");
    }
    for (const AbsorberDirection& d : a.directions) {
      if (d.attachment.size() != n) {
        throw InputError(SourceLocation{}, a.name + ".attachment_" + d.label,
                         "size " + std::to_string(d.attachment.size()) + "; expected " +
                             std::to_string(n) + " (the base DOFs)");
      }
    }
    first_dof_.push_back(n_dofs_);
    n_dofs_ += nd;

    mass_param_.push_back(-1);
    k_param_.emplace_back(static_cast<size_t>(nd), -1);
    c_param_.emplace_back(static_cast<size_t>(nd), -1);
    if (a.mass_choice.design) {
      mass_param_.back() = static_cast<Index>(info_.size());
      info_.push_back(make_info(a.name + ".mass", "kg", a.mass, a.mass_choice));
    }
    for (Index d = 0; d < nd; ++d) {
      const AbsorberDirection& dir = a.directions[static_cast<size_t>(d)];
      const bool rotational = dir.label.size() == 2 && dir.label[0] == 'r';
      if (dir.k_choice.design) {
        k_param_.back()[static_cast<size_t>(d)] = static_cast<Index>(info_.size());
        info_.push_back(make_info(a.name + ".k_" + dir.label, rotational ? "N·m/rad" : "N/m", dir.k,
                                  dir.k_choice));
      }
      if (dir.c_choice.design) {
        c_param_.back()[static_cast<size_t>(d)] = static_cast<Index>(info_.size());
        info_.push_back(make_info(a.name + ".c_" + dir.label, rotational ? "N·m·s/rad" : "N·s/m",
                                  dir.c, dir.c_choice));
      }
    }
  }
}

Vector LumpedAbsorberDesign::initial_design() const {
  Vector p(n_parameters());
  for (size_t j = 0; j < absorbers_.size(); ++j) {
    const LumpedAbsorber& a = absorbers_[j];
    if (mass_param_[j] >= 0) p[mass_param_[j]] = a.mass;
    for (size_t d = 0; d < a.directions.size(); ++d) {
      if (k_param_[j][d] >= 0) p[k_param_[j][d]] = a.directions[d].k;
      if (c_param_[j][d] >= 0) p[c_param_[j][d]] = a.directions[d].c;
    }
  }
  return p;
}

double LumpedAbsorberDesign::value(const Vector& p, Index j, Index d, Kind kind) const {
  const size_t jj = static_cast<size_t>(j), dd = static_cast<size_t>(d);
  const LumpedAbsorber& a = absorbers_[jj];
  Index slot = -1;
  double stored = 0;
  switch (kind) {
    case Kind::mass:
      slot = mass_param_[jj];
      stored = a.mass;
      break;
    case Kind::k:
      slot = k_param_[jj][dd];
      stored = a.directions[dd].k;
      break;
    case Kind::c:
      slot = c_param_[jj][dd];
      stored = a.directions[dd].c;
      break;
  }
  return slot >= 0 ? p[slot] : stored;
}

void LumpedAbsorberDesign::add_direction(Index j, Index d, double s,
                                         std::vector<Triplet>& t) const {
  // T_d = [a_dᵀ, −e_uᵀ] over (base, absorber DOF u); s·T_dᵀT_d, zeros kept for the pattern.
  const Vector& a =
      absorbers_[static_cast<size_t>(j)].directions[static_cast<size_t>(d)].attachment;
  const Index u = first_dof(j) + d;
  std::vector<std::pair<Index, double>> entries;
  for (Index r = 0; r < a.size(); ++r) {
    if (a[r] != 0.0) entries.emplace_back(r, a[r]);
  }
  entries.emplace_back(u, -1.0);
  for (const auto& [r, vr] : entries) {
    for (const auto& [c, vc] : entries) t.emplace_back(r, c, s * vr * vc);
  }
}

void LumpedAbsorberDesign::add_mass(Index j, double mass, std::vector<Triplet>& t) const {
  const Matrix& mh = absorbers_[static_cast<size_t>(j)].unit_mass_matrix;
  const Index u = first_dof(j);
  for (Index r = 0; r < mh.rows(); ++r) {
    for (Index c = 0; c < mh.cols(); ++c) t.emplace_back(u + r, u + c, mass * mh(r, c));
  }
}

void LumpedAbsorberDesign::assemble(const Vector& p, solver::DynamicSystem& sys) const {
  TMDFE_ASSERT(p.size() == n_parameters());
  std::vector<Triplet> tk, tm, tc, tkh, tg;
  add_base(base_.K, tk);
  add_base(base_.M, tm);
  add_base(base_.C, tc);
  add_base(base_.Kh, tkh);
  add_base(base_.G, tg);
  for (Index j = 0; j < static_cast<Index>(absorbers_.size()); ++j) {
    add_mass(j, value(p, j, 0, Kind::mass), tm);
    const Index nd = static_cast<Index>(absorbers_[static_cast<size_t>(j)].directions.size());
    for (Index d = 0; d < nd; ++d) {
      add_direction(j, d, value(p, j, d, Kind::k), tk);
      add_direction(j, d, value(p, j, d, Kind::c), tc);
    }
  }
  sys.K = from_triplets(n_dofs_, tk);
  sys.M = from_triplets(n_dofs_, tm);
  sys.C = from_triplets(n_dofs_, tc);
  sys.Kh = present(base_.Kh) ? from_triplets(n_dofs_, tkh) : SparseMatrix();
  sys.G = present(base_.G) ? from_triplets(n_dofs_, tg) : SparseMatrix();
}

void LumpedAbsorberDesign::derivative(const Vector& p, Index i, solver::DynamicSystem& d) const {
  TMDFE_ASSERT(p.size() == n_parameters() && i >= 0 && i < n_parameters());
  d = solver::DynamicSystem{};
  // K, C linear in k_d, c_d (∂/∂k_d = T_dᵀT_d, the element at unit value); M linear in mass.
  for (size_t j = 0; j < absorbers_.size(); ++j) {
    const Index jj = static_cast<Index>(j);
    std::vector<Triplet> t;
    if (mass_param_[j] == i) {
      add_mass(jj, 1.0, t);
      d.M = from_triplets(n_dofs_, t);
      d.K.resize(n_dofs_, n_dofs_);
      return;
    }
    for (size_t dd = 0; dd < absorbers_[j].directions.size(); ++dd) {
      if (k_param_[j][dd] == i || c_param_[j][dd] == i) {
        add_direction(jj, static_cast<Index>(dd), 1.0, t);
        (k_param_[j][dd] == i ? d.K : d.C) = from_triplets(n_dofs_, t);
        if (d.K.rows() == 0) d.K.resize(n_dofs_, n_dofs_);
        d.M.resize(n_dofs_, n_dofs_);
        return;
      }
    }
  }
}

Vector LumpedAbsorberDesign::absorber_dof(Index j, Index d) const {
  Vector e = Vector::Zero(n_dofs_);
  e[first_dof(j) + d] = 1.0;
  return e;
}

Vector LumpedAbsorberDesign::base_output(const Vector& ell_base) const {
  TMDFE_ASSERT(ell_base.size() == n_base_dofs());
  Vector e = Vector::Zero(n_dofs_);
  e.head(n_base_dofs()) = ell_base;
  return e;
}

}  // namespace tmdfe::absorber
