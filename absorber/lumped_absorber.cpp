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

/// T_d = [a_dᵀ, −e_uᵀ] over (base, absorber DOF u): triplets of s·T_dᵀT_d, zeros kept for the
/// pattern.
void add_direction(const Vector& a, Index u, double s, std::vector<Triplet>& t) {
  std::vector<std::pair<Index, double>> entries;
  for (Index r = 0; r < a.size(); ++r) {
    if (a[r] != 0.0) entries.emplace_back(r, a[r]);
  }
  entries.emplace_back(u, -1.0);
  for (const auto& [r, vr] : entries) {
    for (const auto& [c, vc] : entries) t.emplace_back(r, c, s * vr * vc);
  }
}

/// Triplets of mass · M̂ on the absorber DOFs from u on.
void add_mass(const Matrix& mh, Index u, double mass, std::vector<Triplet>& t) {
  for (Index r = 0; r < mh.rows(); ++r) {
    for (Index c = 0; c < mh.cols(); ++c) t.emplace_back(u + r, u + c, mass * mh(r, c));
  }
}

void check(const LumpedAbsorber& a, Index n_base) {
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
    if (d.attachment.size() != n_base) {
      throw InputError(SourceLocation{}, a.name + ".attachment_" + d.label,
                       "size " + std::to_string(d.attachment.size()) + "; expected " +
                           std::to_string(n_base) + " (the base DOFs)");
    }
  }
}

enum class Kind { mass, k, c };

/// A parameter of an appended absorber: ∂M (mass), ∂K (k) or ∂C (c) from the unit triplets;
/// K and M n × n (zero where they do not depend on it), C only for a dashpot.
LinearParameter appended_parameter(ParameterInfo info, double value, Kind kind, Index n,
                                   const std::vector<Triplet>& unit) {
  LinearParameter q{std::move(info), value, {}};
  q.derivative.K.resize(n, n);
  q.derivative.M.resize(n, n);
  SparseMatrix& d = kind == Kind::mass ? q.derivative.M
                    : kind == Kind::k  ? q.derivative.K
                                       : q.derivative.C;
  d = from_triplets(n, unit);
  return q;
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
    : absorbers_(std::move(absorbers)), n_base_dofs_(base.n_dofs()) {
  Index n = n_base_dofs_;
  for (const LumpedAbsorber& a : absorbers_) {
    check(a, n_base_dofs_);
    first_dof_.push_back(n);
    n += static_cast<Index>(a.directions.size());
  }
  // A(p₀): the base, then per absorber its mass and per direction k and c. K, C are linear in
  // k_d, c_d (∂/∂k_d = T_dᵀT_d, the element at unit value), M in the mass.
  std::vector<Triplet> tk, tm, tc, tkh, tg;
  add_base(base.K, tk);
  add_base(base.M, tm);
  add_base(base.C, tc);
  add_base(base.Kh, tkh);
  add_base(base.G, tg);
  std::vector<LinearParameter> params;
  for (std::size_t j = 0; j < absorbers_.size(); ++j) {
    const LumpedAbsorber& a = absorbers_[j];
    const Index u = first_dof_[j];
    add_mass(a.unit_mass_matrix, u, a.mass, tm);
    if (a.mass_choice.design) {
      std::vector<Triplet> t;
      add_mass(a.unit_mass_matrix, u, 1.0, t);
      params.push_back(appended_parameter(make_info(a.name + ".mass", "kg", a.mass, a.mass_choice),
                                          a.mass, Kind::mass, n, t));
    }
    for (std::size_t d = 0; d < a.directions.size(); ++d) {
      const AbsorberDirection& dir = a.directions[d];
      const Index ud = u + static_cast<Index>(d);
      add_direction(dir.attachment, ud, dir.k, tk);
      add_direction(dir.attachment, ud, dir.c, tc);
      std::vector<Triplet> t;
      add_direction(dir.attachment, ud, 1.0, t);
      const bool rotational = dir.label.size() == 2 && dir.label[0] == 'r';
      if (dir.k_choice.design) {
        const ParameterInfo info = make_info(a.name + ".k_" + dir.label,
                                             rotational ? "N·m/rad" : "N/m", dir.k, dir.k_choice);
        params.push_back(appended_parameter(info, dir.k, Kind::k, n, t));
      }
      if (dir.c_choice.design) {
        const ParameterInfo info = make_info(
            a.name + ".c_" + dir.label, rotational ? "N·m·s/rad" : "N·s/m", dir.c, dir.c_choice);
        params.push_back(appended_parameter(info, dir.c, Kind::c, n, t));
      }
    }
  }
  system_.K = from_triplets(n, tk);
  system_.M = from_triplets(n, tm);
  system_.C = from_triplets(n, tc);
  system_.Kh = present(base.Kh) ? from_triplets(n, tkh) : SparseMatrix();
  system_.G = present(base.G) ? from_triplets(n, tg) : SparseMatrix();
  set_parameters(std::move(params));
}

LumpedAbsorberDesign::LumpedAbsorberDesign(solver::DynamicSystem system,
                                           std::vector<LinearParameter> parameters)
    : system_(std::move(system)), n_base_dofs_(system_.K.rows()) {
  set_parameters(std::move(parameters));
}

void LumpedAbsorberDesign::set_parameters(std::vector<LinearParameter> params) {
  p0_.resize(static_cast<Index>(params.size()));
  for (std::size_t i = 0; i < params.size(); ++i) {
    p0_(static_cast<Index>(i)) = params[i].value;
    info_.push_back(std::move(params[i].info));
    derivatives_.push_back(std::move(params[i].derivative));
  }
}

void LumpedAbsorberDesign::assemble(const Vector& p, solver::DynamicSystem& sys) const {
  TMDFE_ASSERT(p.size() == n_parameters());
  sys = system_;
  for (Index i = 0; i < p.size(); ++i) {
    const double dp = p(i) - p0_(i);
    const solver::DynamicSystem& d = derivatives_[static_cast<size_t>(i)];
    const std::pair<SparseMatrix*, const SparseMatrix*> terms[4] = {
        {&sys.K, &d.K}, {&sys.M, &d.M}, {&sys.C, &d.C}, {&sys.Kh, &d.Kh}};
    for (const auto& [a, da] : terms) {
      if (!present(*da)) continue;
      if (present(*a)) {
        *a += dp * *da;
      } else {
        *a = dp * *da;
      }
    }
  }
}

void LumpedAbsorberDesign::derivative(const Vector& p, Index i, solver::DynamicSystem& d) const {
  TMDFE_ASSERT(p.size() == n_parameters() && i >= 0 && i < n_parameters());
  d = derivatives_[static_cast<size_t>(i)];
}

Vector LumpedAbsorberDesign::absorber_dof(Index j, Index d) const {
  Vector e = Vector::Zero(n_dofs());
  e[first_dof(j) + d] = 1.0;
  return e;
}

Vector LumpedAbsorberDesign::base_output(const Vector& ell_base) const {
  TMDFE_ASSERT(ell_base.size() == n_base_dofs());
  Vector e = Vector::Zero(n_dofs());
  e.head(n_base_dofs()) = ell_base;
  return e;
}

}  // namespace tmdfe::absorber
