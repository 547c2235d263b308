/// \file Readers for the definitions: materials, sections, nodes, bodies (with inertia and
/// rotor), damping.
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

#include "study/case/case_keys.h"
#include "study/case/read_case_parts.h"

namespace tmdfe::study::detail {

namespace {

constexpr const char* kInertiaForms =
    "[Ixx, Iyy, Izz] or a 3x3 tensor [[Ixx, Ixy, Ixz], [Iyx, Iyy, Iyz], [Izx, Izy, Izz]] "
    "(kg*m^2)";

void read_section(const MapField& m, SectionDef& s) {
  const Field shape_f = m.require("shape");
  const std::string shape = text(shape_f, "a section shape");
  const auto dim = [&](const char* key) {
    const Field f = m.require(key);
    return plausible(f, key, "m", kSectionSize);
  };
  if (shape == "rectangle") {
    m.allow_only(keys::names("section.rectangle"));
    s.shape = SectionShape::rectangle;
    s.b = dim("b"), s.h = dim("h");
  } else if (shape == "circle") {
    m.allow_only(keys::names("section.circle"));
    s.shape = SectionShape::circle;
    s.d = dim("d");
  } else if (shape == "tube") {
    m.allow_only(keys::names("section.tube"));
    s.shape = SectionShape::tube;
    s.d = dim("d"), s.t = dim("t");
    if (!(s.t < s.d / 2)) {
      m.require("t").fail_expected("t < d/2 = " + fmt(s.d / 2) +
                                   " m (for a solid bar use shape: circle)");
    }
  } else if (shape == "rect_hollow") {
    m.allow_only(keys::names("section.rect_hollow"));
    s.shape = SectionShape::rect_hollow;
    s.b = dim("b"), s.h = dim("h"), s.t = dim("t");
    if (!(2 * s.t < std::min(s.b, s.h))) {
      m.require("t").fail_expected("t < min(b, h)/2 = " + fmt(std::min(s.b, s.h) / 2) +
                                   " m (for a solid section use shape: rectangle)");
    }
  } else if (shape == "i_section") {
    m.allow_only(keys::names("section.i_section"));
    s.shape = SectionShape::i_section;
    s.b = dim("b"), s.h = dim("h"), s.tw = dim("tw"), s.tf = dim("tf");
    if (!(2 * s.tf < s.h)) {
      m.require("tf").fail_expected("tf < h/2 = " + fmt(s.h / 2) +
                                    " m (the two flanges must leave room for the web)");
    }
    if (!(s.tw <= s.b)) m.require("tw").fail_expected("tw <= b = " + fmt(s.b) + " m");
  } else if (shape == "general") {
    m.allow_only(keys::names("section.general"));
    s.shape = SectionShape::general;
    s.A = positive(m.require("A"), "A", "m^2");
    s.Iy = positive(m.require("Iy"), "Iy", "m^4");
    s.Iz = positive(m.require("Iz"), "Iz", "m^4");
    s.J = positive(m.require("J"), "J", "m^4");
    if (auto f = m.find("Asy")) s.Asy = non_negative(*f, "Asy", "m^2");
    if (auto f = m.find("Asz")) s.Asz = non_negative(*f, "Asz", "m^2");
    if (auto f = m.find("depth")) {
      s.depth = plausible(*f, "depth", "m", kSectionSize);
    }
  } else {
    const std::vector<std::string>& shapes = keys::types("section");
    shape_f.fail("'" + shape +
                 "'; expected one of: rectangle, circle, tube, rect_hollow, "
                 "i_section, general." +
                 did_you_mean(shape, shapes));
  }
}

}  // namespace

void read_materials(const Field& f, CaseReader& r) {
  const MapField all(f, "a mapping of material names to {E, nu, rho}", true);
  for (const auto& e : all.entries()) {
    check_name(all.key(e), e.key, "material");
    const MapField m(e.value, "a material {E: Pa, nu: -, rho: kg/m^3, loss_factor: -}");
    m.allow_only(keys::names("material"));
    MaterialDef d;
    d.where = e.key_where;
    const Field ef = m.require("E");
    d.E = plausible(ef, "E", "Pa", kYoungsModulus);
    const Field nu = m.require("nu");
    d.nu = number(nu, "");
    if (!(d.nu > -1 && d.nu < 0.5)) nu.fail_expected("-1 < nu < 0.5");
    const Field rf = m.require("rho");
    d.rho = plausible(rf, "rho", "kg/m^3", kDensity);
    if (auto lf = m.find("loss_factor")) {
      d.loss_factor = plausible(*lf, "loss_factor", "", kLossFactor);
    }
    r.c.materials.emplace(e.key, d);
    r.material_names.push_back(e.key);
  }
}

void read_sections(const Field& f, CaseReader& r) {
  const MapField all(f, "a mapping of section names to {shape: ..., dimensions}", true);
  for (const auto& e : all.entries()) {
    check_name(all.key(e), e.key, "section");
    SectionDef s;
    s.where = e.key_where;
    read_section(MapField(e.value, "a section {shape: ..., dimensions in m}"), s);
    r.c.sections.emplace(e.key, s);
    r.section_names.push_back(e.key);
  }
}

void read_nodes(const Field& f, CaseReader& r) {
  const MapField all(f, "a mapping of node names to [x, y, z]", true);
  for (const auto& e : all.entries()) {
    check_name(all.key(e), e.key, "node");
    if (e.value.is_map()) {
      // A name for the existing node nearest to a point (resolved by build_model).
      const MapField m(e.value, "{nearest: [x, y, z], max_distance: m}");
      m.allow_only(keys::names("nearest_node"));
      NearestNodeDef d;
      d.where = e.key_where;
      d.point = vec3(m.require("nearest"), "the point [x, y, z]", "m");
      if (auto mf = m.find("max_distance")) d.max_distance = non_negative(*mf, "max_distance", "m");
      r.names.add(e.key, {NameKind::node, d.point, "", e.key_where, all.path_of(e.key)});
      r.c.nearest_nodes.emplace_back(e.key, d);
      continue;
    }
    NodeDef n;
    n.where = e.key_where;
    n.x = vec3(e.value, "node coordinates [x, y, z]", "m");
    r.names.add(e.key, {NameKind::node, n.x, "", e.key_where, all.path_of(e.key)});
    r.c.nodes.emplace_back(e.key, n);
  }
}

Mat3 read_inertia(const Field& f) {
  if (!f.is_list() || f.node().size() != 3) f.fail_expected(kInertiaForms);
  const std::vector<Field> rows = f.items(kInertiaForms);
  Mat3 I = Mat3::Zero();
  if (std::all_of(rows.begin(), rows.end(), [](const Field& x) { return x.is_scalar(); })) {
    for (int i = 0; i < 3; ++i) I(i, i) = non_negative(rows[i], "a principal moment", "kg*m^2");
  } else {
    for (int i = 0; i < 3; ++i) {
      const std::vector<double> row = numbers(rows[i], {3}, "a tensor row", "kg*m^2");
      for (int j = 0; j < 3; ++j) I(i, j) = row[j];
    }
  }
  const double scale = I.cwiseAbs().maxCoeff();
  for (int i = 0; i < 3; ++i) {
    for (int j = i + 1; j < 3; ++j) {
      if (std::abs(I(i, j) - I(j, i)) > 1e-9 * scale) {
        f.fail("not symmetric: row " + std::to_string(i + 1) + " column " + std::to_string(j + 1) +
               " is " + fmt(I(i, j)) + " but row " + std::to_string(j + 1) + " column " +
               std::to_string(i + 1) + " is " + fmt(I(j, i)) +
               "; expected a symmetric inertia tensor");
      }
    }
  }
  I = 0.5 * (I + I.transpose()).eval();
  // Principal moments λ1 ≤ λ2 ≤ λ3: a physical body has λ ≥ 0 and λ3 ≤ λ1 + λ2.
  const Eigen::SelfAdjointEigenSolver<Mat3> eig(I, Eigen::EigenvaluesOnly);
  const Vec3 l = eig.eigenvalues();
  const std::string moments = fmt(l(0)) + ", " + fmt(l(1)) + ", " + fmt(l(2)) + " kg*m^2";
  if (l(0) < -1e-9 * scale) {
    f.fail("principal moments " + moments +
           "; expected a positive semi-definite inertia "
           "(all principal moments >= 0)");
  }
  if (l(2) > (l(0) + l(1)) * (1 + 1e-3)) {
    f.fail("principal moments " + moments +
           "; expected each to be at most the sum of the "
           "other two (triangle inequality of a physical body)");
  }
  return I;
}

void read_bodies(const Field& f, CaseReader& r) {
  const MapField all(f, "a mapping of body names to {mass, cg, inertia, points}", true);
  for (const auto& e : all.entries()) {
    check_name(all.key(e), e.key, "body");
    const MapField m(e.value, "a body {mass, cg, inertia, points, rotor}");
    m.allow_only(keys::names("body"));
    BodyDef b;
    b.where = e.key_where;
    b.mass = positive(m.require("mass"), "mass", "kg");
    b.cg = vec3(m.require("cg"), "the centre of gravity [x, y, z]", "m");
    b.inertia = read_inertia(m.require("inertia"));
    r.names.add(e.key, {NameKind::body, b.cg, e.key, e.key_where, all.path_of(e.key)});
    if (auto pf = m.find("points")) {
      const MapField points(*pf, "a mapping of point names to [x, y, z]", true);
      for (const auto& p : points.entries()) {
        check_name(points.key(p), p.key, "body point");
        const Vec3 x = vec3(p.value, "point coordinates [x, y, z]", "m");
        r.names.add_body_point(e.key, p.key, x, p.key_where, points.path_of(p.key));
        b.points.emplace_back(p.key, x);
      }
    }
    if (auto rf = m.find("rotor")) {
      const MapField rotor(*rf, "a rotor {polar_inertia: kg*m^2, axis: [x, y, z]}");
      rotor.allow_only(keys::names("rotor"));
      BodyDef::Rotor d;
      d.polar_inertia = positive(rotor.require("polar_inertia"), "polar_inertia", "kg*m^2");
      d.axis = direction(rotor.require("axis"), "the spin axis [x, y, z]").normalized();
      b.rotor = d;
    }
    r.c.bodies.emplace_back(e.key, b);
  }
}

RayleighDef read_rayleigh(const Field& f) {
  const MapField m(f, "Rayleigh damping {alpha: 1/s, beta: s} (C = alpha M + beta K)");
  m.allow_only(keys::names("rayleigh"));
  RayleighDef d;
  if (auto af = m.find("alpha")) d.alpha = non_negative(*af, "alpha", "1/s");
  if (auto bf = m.find("beta")) {
    d.beta = plausible(*bf, "beta", "s", kRayleighBeta);
  }
  return d;
}

void read_damping(const Field& f, CaseReader& r) {
  const MapField m(f, "damping {rayleigh: {alpha: 1/s, beta: s}}", true);
  m.allow_only(keys::names("damping"));
  if (auto rf = m.find("rayleigh")) r.c.rayleigh = read_rayleigh(*rf);
}

}  // namespace tmdfe::study::detail
