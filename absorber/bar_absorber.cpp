/// \file Cantilever-bar absorber: validation, model building, element blocks, closed-form
/// estimates, clamped FE frequencies and length tuning.
#include "absorber/bar_absorber.h"

#include <cmath>
#include <numbers>
#include <sstream>

#include "common/error.h"
#include "common/format.h"
#include "fem/assembly.h"
#include "fem/beam_element.h"
#include "fem/constraints.h"
#include "fem/mass_element.h"
#include "fem/spring_element.h"
#include "solver/modal_solver.h"

namespace tmdfe::absorber {

namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

std::string num(double v) { return format_number(v); }

[[noreturn]] void bad(const BarAbsorberSpec& s, const std::string& field,
                      const std::string& value, const std::string& rule) {
  throw InputError("bar_absorbers." + s.name + "." + field + ": " + value + "; expected " +
                   rule);
}

void require_positive(const BarAbsorberSpec& s, const std::string& field, double v) {
  if (!(v > 0.0) || !std::isfinite(v)) bad(s, field, num(v), "a finite value > 0");
}

void require_non_negative(const BarAbsorberSpec& s, const std::string& field, double v) {
  if (!(v >= 0.0) || !std::isfinite(v)) bad(s, field, num(v), "a finite value >= 0");
}

std::string vec_str(const Vec3& v) {
  std::ostringstream os;
  os.precision(6);
  os << '[' << v.x() << ", " << v.y() << ", " << v.z() << ']';
  return os.str();
}

/// The base node a root ties to: the mount node, or its master when it is a link slave.
Index resolve_master(const fem::Model& model, Index mount) {
  if (mount < 0) return -1;
  for (const fem::RigidLink& l : model.links) {
    if (l.slave == mount) return l.master;
  }
  return mount;
}

/// Tip body inertia about its CG in the bar frame, and its mass.
void tip_in_bar_frame(const TipBody& t, double& m, Mat3& J, double& cg) {
  if (t.shape == TipShape::lumped) {
    m = t.mass;
    J = t.inertia;
    cg = t.offset;
    return;
  }
  const double r = 0.5 * t.diameter;
  m = t.density * std::numbers::pi * r * r * t.length;
  const double j_axis = 0.5 * m * r * r;
  const double j_across = m * (3.0 * r * r + t.length * t.length) / 12.0;
  if (t.axis == TipCylinderAxis::along_bar) {
    J = Vec3(j_axis, j_across, j_across).asDiagonal();
    cg = t.offset + 0.5 * t.length;
  } else {
    J = Vec3(j_across, j_axis, j_across).asDiagonal();
    cg = t.offset + r;
  }
}

/// Second moment for deflection in plane 1 (y, E·Iz) or 2 (z, E·Iy).
double plane_inertia(const fem::SectionProperties& s, int plane) {
  return plane == 1 ? s.Iz : s.Iy;
}

}  // namespace

const char* parameter_name(BarParameter k) {
  switch (k) {
    case BarParameter::width: return "b";
    case BarParameter::depth: return "d";
    case BarParameter::diameter: return "diameter";
    case BarParameter::length: return "length";
    case BarParameter::tip_mass: return "tip_mass";
    case BarParameter::tip_length: return "tip_length";
    case BarParameter::loss_factor: return "loss_factor";
    case BarParameter::damper: return "damper";
  }
  return "?";
}

const char* parameter_unit(BarParameter k) {
  switch (k) {
    case BarParameter::tip_mass: return "kg";
    case BarParameter::loss_factor: return "1";
    case BarParameter::damper: return "N*s/m";
    default: return "m";
  }
}

bool applies(const BarAbsorberSpec& s, BarParameter k) {
  const bool rect = s.section == BarSectionShape::rectangle;
  switch (k) {
    case BarParameter::width:
    case BarParameter::depth: return rect;
    case BarParameter::diameter: return !rect;
    case BarParameter::tip_mass: return s.tip.shape == TipShape::lumped;
    case BarParameter::tip_length: return s.tip.shape == TipShape::cylinder;
    default: return true;
  }
}

double parameter_value(const BarAbsorberSpec& s, BarParameter k) {
  switch (k) {
    case BarParameter::width: return s.b;
    case BarParameter::depth: return s.d;
    case BarParameter::diameter: return s.diameter;
    case BarParameter::length: return s.length;
    case BarParameter::tip_mass: return s.tip.mass;
    case BarParameter::tip_length: return s.tip.length;
    case BarParameter::loss_factor: return s.loss_factor;
    case BarParameter::damper: return s.damper;
  }
  return 0.0;
}

void set_parameter(BarAbsorberSpec& s, BarParameter k, double v) {
  switch (k) {
    case BarParameter::width: s.b = v; break;
    case BarParameter::depth: s.d = v; break;
    case BarParameter::diameter: s.diameter = v; break;
    case BarParameter::length: s.length = v; break;
    case BarParameter::tip_mass: s.tip.mass = v; break;
    case BarParameter::tip_length: s.tip.length = v; break;
    case BarParameter::loss_factor: s.loss_factor = v; break;
    case BarParameter::damper: s.damper = v; break;
  }
}

void validate(const BarAbsorberSpec& s, const fem::Model& model) {
  if (s.mount_node < -1 || s.mount_node >= model.mesh.n_nodes()) {
    bad(s, "mount_node", std::to_string(s.mount_node),
        "-1 (ground) or a node index below " + std::to_string(model.mesh.n_nodes()));
  }
  if (!s.root.allFinite()) bad(s, "root", vec_str(s.root), "finite coordinates");
  if (!(s.axis.norm() > 0.0) || !s.axis.allFinite()) {
    bad(s, "axis", vec_str(s.axis), "a non-zero direction");
  }
  const Vec3 x = s.axis.normalized();
  const Vec3 yperp = s.y_reference - s.y_reference.dot(x) * x;
  if (!s.y_reference.allFinite() || !(yperp.norm() > 1e-6 * s.y_reference.norm())) {
    bad(s, "y_reference", vec_str(s.y_reference), "a direction not parallel to the bar axis");
  }
  if (s.section == BarSectionShape::rectangle) {
    require_positive(s, "b", s.b);
    require_positive(s, "d", s.d);
  } else {
    require_positive(s, "diameter", s.diameter);
  }
  require_positive(s, "length", s.length);
  require_positive(s, "material.E", s.material.E);
  require_positive(s, "material.rho", s.material.rho);
  if (!(s.material.nu > -1.0 && s.material.nu < 0.5)) {
    bad(s, "material.nu", num(s.material.nu), "-1 < nu < 0.5");
  }
  if (s.n_elements < 1 || s.n_elements > 1000) {
    bad(s, "n_elements", std::to_string(s.n_elements), "1 to 1000");
  }
  const TipBody& t = s.tip;
  if (t.shape == TipShape::cylinder) {
    require_positive(s, "tip.diameter", t.diameter);
    require_positive(s, "tip.length", t.length);
    require_positive(s, "tip.density", t.density);
  } else {
    require_non_negative(s, "tip.mass", t.mass);
    const Mat3 J = 0.5 * (t.inertia + t.inertia.transpose());
    if (!t.inertia.allFinite() || (t.inertia - J).norm() > 1e-12 * (1.0 + J.norm()) ||
        Eigen::SelfAdjointEigenSolver<Mat3>(J).eigenvalues().minCoeff() < 0.0) {
      bad(s, "tip.inertia", "a non-symmetric or indefinite tensor",
          "a symmetric positive semi-definite tensor (kg m^2, bar frame)");
    }
  }
  require_non_negative(s, "tip.offset", t.offset);
  require_non_negative(s, "loss_factor", s.loss_factor);
  require_non_negative(s, "damper", s.damper);
}

Mat3 bar_frame(const BarAbsorberSpec& s) {
  const Vec3 x = s.axis.normalized();
  const Vec3 y = (s.y_reference - s.y_reference.dot(x) * x).normalized();
  Mat3 R;
  R.row(0) = x.transpose();
  R.row(1) = y.transpose();
  R.row(2) = x.cross(y).transpose();
  return R;
}

fem::SectionProperties bar_section(const BarAbsorberSpec& s) {
  return s.section == BarSectionShape::rectangle
             ? fem::rectangle_section(s.b, s.d, s.material.nu)
             : fem::circle_section(s.diameter, s.material.nu);
}

double bar_mass(const BarAbsorberSpec& s) {
  return s.material.rho * bar_section(s).A * s.length;
}

TipProperties tip_properties(const BarAbsorberSpec& s) {
  const Mat3 R = bar_frame(s);
  double m = 0.0, cg = 0.0;
  Mat3 J;
  tip_in_bar_frame(s.tip, m, J, cg);
  return {m, R.transpose() * J * R, cg * R.row(0).transpose()};
}

Vec3 bar_node_position(const BarAbsorberSpec& s, int i) {
  return s.root + (s.length * i / s.n_elements) * bar_frame(s).row(0).transpose();
}

fem::Beam bar_beam(const BarAbsorberSpec& s) {
  fem::Beam e;
  e.up = bar_frame(s).row(2).transpose();
  e.section = bar_section(s);
  e.material = s.material;
  e.loss_factor = s.loss_factor;
  return e;
}

BarAbsorberNodes add_bar_absorber(fem::Model& model, const BarAbsorberSpec& s) {
  validate(s, model);
  BarAbsorberNodes out;
  const int n = s.n_elements;
  for (int i = 0; i <= n; ++i) {
    std::string label = s.name;
    label += '.';
    label += i == 0 ? std::string("root") : i == n ? std::string("tip") : std::to_string(i);
    out.nodes.push_back(model.mesh.add_node(Vec3::Zero(), label));
  }
  out.root = out.nodes.front();
  out.tip = out.nodes.back();
  if (s.mount_node >= 0) {
    out.link = static_cast<Index>(model.links.size());
    model.links.push_back({-1, out.root});
  } else {
    for (int c = 0; c < fem::kDofsPerNode; ++c) model.fixed.push_back({out.root, c});
  }
  out.first_beam = static_cast<Index>(model.beams.size());
  for (int i = 0; i < n; ++i) {
    fem::Beam e;
    e.n1 = out.nodes[i];
    e.n2 = out.nodes[i + 1];
    model.beams.push_back(e);
  }
  out.tip_mass = static_cast<Index>(model.masses.size());
  model.masses.push_back({out.tip, 0.0, Mat3::Zero(), Vec3::Zero()});
  if (s.damper > 0.0) {
    fem::Spring sp;
    sp.n1 = out.tip;
    sp.n2 = out.root;
    out.damper = static_cast<Index>(model.springs.size());
    model.springs.push_back(sp);
  }
  regenerate_bar_absorber(model, out, s);
  return out;
}

void regenerate_bar_absorber(fem::Model& model, BarAbsorberNodes& nd, const BarAbsorberSpec& s) {
  const int n = s.n_elements;
  TMDFE_ASSERT(static_cast<int>(nd.nodes.size()) == n + 1);
  TMDFE_ASSERT((nd.link >= 0) == (s.mount_node >= 0));
  TMDFE_ASSERT(nd.damper >= 0 || s.damper == 0.0);
  for (int i = 0; i <= n; ++i) model.mesh.set_x(nd.nodes[i], bar_node_position(s, i));
  nd.master = resolve_master(model, s.mount_node);
  if (nd.link >= 0) model.links[nd.link].master = nd.master;
  const fem::Beam beam = bar_beam(s);
  for (int i = 0; i < n; ++i) {
    fem::Beam& e = model.beams[nd.first_beam + i];
    e.up = beam.up;
    e.section = beam.section;
    e.material = beam.material;
    e.loss_factor = beam.loss_factor;
  }
  const TipProperties tp = tip_properties(s);
  model.masses[nd.tip_mass] = {nd.tip, tp.mass, tp.inertia, tp.offset};
  if (nd.damper >= 0) {
    fem::Spring& sp = model.springs[nd.damper];
    sp.location = model.mesh.x(nd.tip);
    sp.frame = bar_frame(s);
    sp.c << 0.0, s.damper, s.damper, 0.0, 0.0, 0.0;
  }
}

BarBlocks bar_blocks(const BarAbsorberSpec& s) {
  const Mat3 R = bar_frame(s);
  const Vec3 x = R.row(0).transpose();
  const Vec3 y = R.row(1).transpose();
  const Vec3 z = R.row(2).transpose();
  const fem::Beam beam = bar_beam(s);
  const fem::SectionProperties& sec = beam.section;
  const Vec3 x1 = bar_node_position(s, 0);
  const Vec3 x2 = bar_node_position(s, 1);
  const Vec3 x_tip = bar_node_position(s, s.n_elements);

  BarBlocks b;
  fem::beam_stiffness(x1, x2, beam.up, sec, beam.material, b.K_beam);
  fem::beam_mass(x1, x2, beam.up, sec, beam.material, b.M_beam);
  const TipProperties tp = tip_properties(s);
  b.M_tip = fem::mass_matrix(tp.mass, tp.inertia, tp.offset);
  Vec6 c;
  c << 0.0, s.damper, s.damper, 0.0, 0.0, 0.0;
  fem::spring_matrix(x_tip, x1, x_tip, R, c, b.C_damper);

  // Local end moments of the first element: (T K_global) rows 3..5 = R · K_global rows 3..5
  // (K_local T = T K_global for the orthogonal T = diag(R, R, R, R)).
  const double cy = s.section == BarSectionShape::rectangle ? 0.5 * s.b : 0.5 * s.diameter;
  const double cz = s.section == BarSectionShape::rectangle ? 0.5 * s.d : 0.5 * s.diameter;
  const Eigen::Matrix<double, 3, 12> moments = R * b.K_beam.middleRows<3>(3);
  b.stress_y = (cy / sec.Iz) * moments.row(2).transpose();
  b.stress_z = (-cz / sec.Iy) * moments.row(1).transpose();

  // δ_e = e·u_tip − e·u_root − (r × e)·θ_root with r = l x̂ (root DOFs first, then tip).
  const Vec3 r = s.length * x;
  auto tip_row = [&](const Vec3& e) {
    BarBlocks::Row12 row = BarBlocks::Row12::Zero();
    row.segment<3>(0) = -e;
    row.segment<3>(3) = -r.cross(e);
    row.segment<3>(6) = e;
    return row;
  };
  b.tip_y = tip_row(y);
  b.tip_z = tip_row(z);
  return b;
}

double static_root_stress(const BarAbsorberSpec& s, int plane, double delta) {
  const bool rect = s.section == BarSectionShape::rectangle;
  const double c = 0.5 * (rect ? (plane == 1 ? s.b : s.d) : s.diameter);
  return 3.0 * s.material.E * delta * c / (s.length * s.length);
}

BarEstimates bar_estimates(const BarAbsorberSpec& s) {
  const fem::SectionProperties sec = bar_section(s);
  const double E = s.material.E, l = s.length, rho = s.material.rho;
  double m = 0.0, cg = 0.0;
  Mat3 J;
  tip_in_bar_frame(s.tip, m, J, cg);
  BarEstimates e;
  e.bar_mass = rho * sec.A * l;
  e.tip_mass = m;
  const double l3 = l * l * l;
  e.k_y = 3.0 * E * sec.Iz / l3;
  e.k_z = 3.0 * E * sec.Iy / l3;
  auto hz = [](double omega2) { return std::sqrt(omega2) / kTwoPi; };
  e.formula_hz_y = hz(e.k_y / m);
  e.formula_hz_z = hz(e.k_z / m);
  const double m_rayleigh = m + 33.0 / 140.0 * e.bar_mass;
  e.rayleigh_hz_y = hz(e.k_y / m_rayleigh);
  e.rayleigh_hz_z = hz(e.k_z / m_rayleigh);
  e.torsion_hz = hz((s.material.G() * sec.J / l) / (J(0, 0) + rho * (sec.Iy + sec.Iz) * l / 3.0));
  e.axial_hz = hz((E * sec.A / l) / (m + e.bar_mass / 3.0));
  return e;
}

BarFrequencies clamped_bar_frequencies(const BarAbsorberSpec& spec) {
  BarAbsorberSpec s = spec;
  s.mount_node = -1;
  fem::Model model;
  add_bar_absorber(model, s);
  const fem::GlobalMatrices g = fem::assemble(model);
  const fem::Constraints con(model);
  const SparseMatrix K = con.reduce(g.K), M = con.reduce(g.M);

  // All modes of the small dense problem from M x = μ K x (K is positive definite on the
  // clamped bar), λ = 1/μ: Eigen's Cholesky of K keeps the lowest modes accurate to working
  // precision even when the bar's elements are light against the tip body (a negative shift
  // scaled by the median diagonal k/m, as solver::solve_modes' dense path uses, would sit
  // orders of magnitude below these modes and cost digits in λ = σ + 1/θ).
  const Matrix Kd(K), Md(M);
  if (Eigen::LLT<Matrix>(Kd).info() != Eigen::Success) {
    throw NumericalError("bar absorber '" + s.name +
                         "': the clamped bar's K is not positive definite");
  }
  const Eigen::GeneralizedSelfAdjointEigenSolver<Matrix> es(Md, Kd);
  if (es.info() != Eigen::Success || es.eigenvalues().maxCoeff() <= 0.0) {
    throw NumericalError("bar absorber '" + s.name +
                         "': modal solve of the clamped bar did not converge");
  }
  // Eigen normalises xᵀ K x = 1, so xᵀ M x = μ: φ = x/√μ is mass-normalised.
  Vector hz(es.eigenvalues().size());
  Matrix modes = es.eigenvectors();
  for (Index i = 0; i < hz.size(); ++i) {
    const double mu = std::max(es.eigenvalues()(i), 1e-300);
    hz(i) = std::sqrt(1.0 / mu) / kTwoPi;
    modes.col(i) /= std::sqrt(mu);
  }

  // Base-excitation participation Γ = Φᵀ M R for base translation along bar x, y and
  // rotation about bar x through the root; the mode with the largest Γ² in each direction.
  const Mat3 Rf = bar_frame(s);
  const Matrix R6 = fem::rigid_body_modes(model.mesh, s.root);
  Matrix R(R6.rows(), 4);
  R.col(0) = R6.leftCols(3) * Rf.row(1).transpose();
  R.col(1) = R6.leftCols(3) * Rf.row(2).transpose();
  R.col(2) = R6.rightCols(3) * Rf.row(0).transpose();
  R.col(3) = R6.leftCols(3) * Rf.row(0).transpose();
  const Matrix gamma = solver::participation_factors(modes, M, con.restrict(R));
  std::array<double, 4> f{};
  for (int j = 0; j < 4; ++j) {
    Index best = 0;
    gamma.col(j).cwiseAbs2().maxCoeff(&best);
    f[j] = hz(best);
  }
  return {f[0], f[1], f[2], f[3]};
}

BarTuningReport tune_bar_length(const BarAbsorberSpec& spec, double target_hz, int plane) {
  if (plane != 1 && plane != 2) {
    throw InputError("bar_absorbers." + spec.name + ".plane: " + std::to_string(plane) +
                     "; expected 1 (y) or 2 (z)");
  }
  if (!(target_hz > 0.0)) bad(spec, "target_hz", num(target_hz), "a frequency > 0");
  BarAbsorberSpec s = spec;
  s.mount_node = -1;  // tuned on a rigid base
  validate(s, fem::Model{});
  double m = 0.0, cg = 0.0;
  Mat3 J;
  tip_in_bar_frame(s.tip, m, J, cg);
  require_positive(s, "tip.mass", m);
  const double omega = kTwoPi * target_hz;
  const double EI = s.material.E * plane_inertia(bar_section(s), plane);

  BarTuningReport rep;
  rep.target_hz = target_hz;
  rep.plane = plane;
  rep.length_formula = std::cbrt(3.0 * EI / (m * omega * omega));
  auto fe_hz = [&](double l) {
    s.length = l;
    const BarFrequencies f = clamped_bar_frequencies(s);
    return plane == 1 ? f.bending_y : f.bending_z;
  };
  s.length = rep.length_formula;
  rep.estimates = bar_estimates(s);
  rep.fe_at_formula = clamped_bar_frequencies(s);
  const double f0 = plane == 1 ? rep.fe_at_formula.bending_y : rep.fe_at_formula.bending_z;
  rep.tuning_error_percent = 100.0 * (f0 - target_hz) / target_hz;

  // Bracket the root of g(l) = f_FE(l) − target (f_FE falls with l), then the Illinois
  // variant of regula falsi (hand-written: a scalar root find on an eigenvalue, ~20 solves;
  // no project dependency offers one).
  double a = rep.length_formula, ga = f0 - target_hz;
  double b = a, gb = ga;
  const double step = ga < 0.0 ? 1.0 / 1.2 : 1.2;
  while (ga * gb > 0.0) {
    a = b;
    ga = gb;
    b *= step;
    if (b < 0.1 * rep.length_formula || b > 3.0 * rep.length_formula) {
      throw NumericalError("bar absorber '" + s.name + "': no length between l/10 and 3l of the "
                           "formula length " + num(rep.length_formula) + " m tunes it to " +
                           num(target_hz) + " Hz");
    }
    gb = fe_hz(b) - target_hz;
  }
  int side = 0;
  double c = b;
  for (int it = 0; it < 100; ++it) {
    c = (a * gb - b * ga) / (gb - ga);
    const double gc = fe_hz(c) - target_hz;
    if (std::abs(gc) < 1e-10 * target_hz || std::abs(b - a) < 1e-14 * c) break;
    if (gc * gb > 0.0) {
      b = c;
      gb = gc;
      if (side == -1) ga *= 0.5;
      side = -1;
    } else {
      a = c;
      ga = gc;
      if (side == 1) gb *= 0.5;
      side = 1;
    }
  }
  rep.length_fe = c;
  rep.length_error_percent = 100.0 * (rep.length_formula - rep.length_fe) / rep.length_fe;
  return rep;
}

}  // namespace tmdfe::absorber
