/// \file Reader for model-parameter lists (`parameters:` of sensitivity and update analyses)
/// and the sensitivity analysis.
#include <algorithm>
#include <cmath>

#include "study/case/case_keys.h"
#include "study/case/read_case_parts.h"

namespace tmdfe::study::detail {

namespace {

const std::vector<std::string>& target_keys() {
  static const std::vector<std::string> k = {"region", "section", "mounts", "body", "absorber"};
  return k;
}

/// The region names a case offers: platforms, their deck, edge beams, beams and braces,
/// meshes, named members and "members[i]".
std::vector<std::string> region_names(const Case& c) {
  std::vector<std::string> out;
  for (const auto& [name, d] : c.platforms) {
    out.push_back(name);
    out.push_back(name + ".deck");
    if (d.params.edge_beam_depth != 0) out.push_back(name + ".edge_beams");
    for (const auto& [beam, sec] : d.beam_sections) out.push_back(name + "." + beam);
  }
  for (const auto& [name, d] : c.meshes) out.push_back(name);
  for (std::size_t i = 0; i < c.members.size(); ++i) {
    if (!c.members[i].name.empty()) out.push_back(c.members[i].name);
    out.push_back("members[" + std::to_string(i) + "]");
  }
  return out;
}

/// Dimensions a section shape has (SectionDef's doc).
std::vector<std::string> section_dimensions(SectionShape s) {
  switch (s) {
    case SectionShape::rectangle:
      return {"b", "h"};
    case SectionShape::circle:
      return {"d"};
    case SectionShape::tube:
      return {"d", "t"};
    case SectionShape::rect_hollow:
      return {"b", "h", "t"};
    case SectionShape::i_section:
      return {"b", "h", "tw", "tf"};
    case SectionShape::general:
      return {};
  }
  return {};
}

std::string join(const std::vector<std::string>& w) {
  std::string s;
  for (const std::string& x : w) s += (s.empty() ? "" : ", ") + x;
  return s;
}

/// The unit of a property for the bounds' messages.
std::string unit_of(const ParameterDef& d) {
  const std::string& p = d.property;
  if (p == "E") return "Pa";
  if (p == "rho") return "kg/m^3";
  if (p == "mass" || p == "tip_mass") return "kg";
  if (p[0] == 'I') return "kg*m^2";
  if (p == "k_x" || p == "k_y" || p == "k_z") return "N/m";
  if (p.rfind("k_r", 0) == 0) return "N*m/rad";
  return "m";
}

/// The one target key of a parameter: sets d.target; none or two → an error.
Field read_target(const MapField& m, const Field& item, ParameterDef& d) {
  std::optional<Field> target;
  for (std::size_t k = 0; k < target_keys().size(); ++k) {
    const auto f = m.find(target_keys()[k]);
    if (!f) continue;
    if (target) {
      f->fail("given together with " + target->path().substr(target->path().rfind('.') + 1) +
              "; expected exactly one of region, section, mounts, body, absorber");
    }
    target = f;
    d.target = static_cast<ParameterDef::Target>(k);
  }
  if (!target) {
    item.fail(
        "a parameter without a target; expected exactly one of region, section, mounts, "
        "body, absorber");
  }
  return *target;
}

void read_region_target(const Field& target, const Field& pf, const Case& c, ParameterDef& d) {
  d.name = reference(target, region_names(c), "region");
  static const std::vector<std::string> props = {"E", "rho", "thickness"};
  d.property = props[choice(pf, props, "a region property")];
  bool has_shells = false;
  for (const auto& [name, p] : c.platforms) {
    has_shells |= d.name == name || d.name == name + ".deck";
  }
  for (const auto& [name, md] : c.meshes) has_shells |= d.name == name && !md.shells.empty();
  if (d.property == "thickness" && !has_shells) {
    pf.fail("'thickness' of region '" + d.name +
            "', which has no shells; expected a platform, its deck or a mesh with shells");
  }
}

void read_section_target(const Field& target, const Field& pf, const Case& c, ParameterDef& d) {
  std::vector<std::string> known;
  for (const auto& [name, s] : c.sections) known.push_back(name);
  d.name = reference(target, known, "section");
  const std::vector<std::string> dims = section_dimensions(c.sections.at(d.name).shape);
  if (dims.empty()) {
    pf.fail("'" + text(pf, "a property") + "' of the general section '" + d.name +
            "'; expected a section with dimensions (rectangle, circle, tube, rect_hollow, "
            "i_section): a general section's properties are not tied to a dimension");
  }
  d.property = dims[choice(pf, dims, "a dimension of this section")];
}

void read_mounts_target(const Field& target, const Field& pf, const Case& c, ParameterDef& d) {
  const std::string s = text(target, "all or a mount index");
  const int n = static_cast<int>(c.mounts.size());
  if (n == 0) target.fail("'" + s + "', but the case has no mounts");
  if (s != "all") {
    double v = 0;
    if (!parse_number(s, v) || v < 0 || v >= n || v != std::floor(v)) {
      target.fail_expected("all or a mount index 0.." + std::to_string(n - 1) +
                           " (position in mounts:)");
    }
  }
  d.name = s;
  static const std::vector<std::string> props = {"k_x", "k_y", "k_z", "k_rx", "k_ry", "k_rz"};
  d.property = props[choice(pf, props, "a mount stiffness (local axes)")];
}

void read_body_target(const Field& target, const Field& pf, const Case& c, ParameterDef& d) {
  std::vector<std::string> known;
  for (const auto& [name, b] : c.bodies) known.push_back(name);
  d.name = reference(target, known, "body");
  static const std::vector<std::string> props = {"mass", "Ixx", "Iyy", "Izz"};
  d.property = props[choice(pf, props, "a body property")];
}

void read_absorber_target(const Field& target, const Field& pf, const Case& c, ParameterDef& d) {
  std::vector<std::string> known;
  for (const AbsorberDef& a : c.absorbers) known.push_back(a.name);
  d.name = reference(target, known, "absorber");
  const AbsorberDef& a = *std::find_if(c.absorbers.begin(), c.absorbers.end(),
                                       [&](const AbsorberDef& x) { return x.name == d.name; });
  if (a.kind != AbsorberDef::Kind::bar) {
    target.fail("'" + d.name +
                "' is a lumped absorber; expected a bar absorber (lumped k and c are "
                "design variables of optimise)");
  }
  std::vector<std::string> props;
  if (a.round) {
    props = {"diameter", "length"};
  } else {
    props = {"width", "depth", "length"};
  }
  if (!a.tip_cylinder) props.push_back("tip_mass");
  d.property = props[choice(pf, props, "a property of this bar (" + join(props) + ")")];
  if (d.property == "length" && a.tune_hz) {
    pf.fail("'length' of bar '" + d.name +
            "', whose length is tuned (tune_hz); expected a bar with a given length");
  }
}

/// `lower` and `upper` (SI, > 0, upper > lower) as `bounds` allows or requires them.
void read_bounds(const MapField& m, const Field& item, ParameterBounds bounds, ParameterDef& d) {
  if (bounds == ParameterBounds::forbidden) return;
  const auto lf = m.find("lower"), uf = m.find("upper");
  if (bounds == ParameterBounds::required && (!lf || !uf)) {
    item.fail("a parameter without " + std::string(!lf ? "lower" : "upper") +
              "; expected lower and upper bounds (" + unit_of(d) + ")");
  }
  if (lf) d.lower = positive(*lf, "lower", unit_of(d));
  if (uf) {
    d.upper = positive(*uf, "upper", unit_of(d));
    if (d.lower && !(*d.upper > *d.lower)) uf->fail_expected("upper > lower = " + fmt(*d.lower));
  }
}

ParameterDef read_parameter(const Field& item, const CaseReader& r, ParameterBounds bounds) {
  const Case& c = r.c;
  const MapField m(item,
                   "a parameter {region | section | mounts | body | absorber: NAME, property: "
                   "P, lower, upper}");
  if (bounds == ParameterBounds::forbidden) {
    m.allow_only(keys::names("parameter"));
  } else {
    m.allow_only(keys::names("bounded_parameter"));
  }
  ParameterDef d;
  d.where = item.where();
  d.key_path = item.path();
  const Field target = read_target(m, item, d);
  const Field pf = m.require("property");
  using T = ParameterDef::Target;
  switch (d.target) {
    case T::region: read_region_target(target, pf, c, d); break;
    case T::section: read_section_target(target, pf, c, d); break;
    case T::mounts: read_mounts_target(target, pf, c, d); break;
    case T::body: read_body_target(target, pf, c, d); break;
    case T::absorber: read_absorber_target(target, pf, c, d); break;
  }
  read_bounds(m, item, bounds, d);
  return d;
}

}  // namespace

std::vector<ParameterDef> read_parameters(const Field& f, const CaseReader& r,
                                          ParameterBounds bounds) {
  const std::vector<Field> items =
      f.items("a list of parameters, e.g. [{region: platform, property: E}]");
  if (items.empty()) f.fail("an empty list; expected at least one parameter");
  std::vector<ParameterDef> out;
  for (const Field& item : items) {
    ParameterDef d = read_parameter(item, r, bounds);
    for (const ParameterDef& e : out) {
      if (e.target == d.target && e.name == d.name && e.property == d.property) {
        item.fail("the same parameter as " + e.key_path + " (" + d.name + "." + d.property +
                  "); expected each parameter once");
      }
    }
    out.push_back(std::move(d));
  }
  return out;
}

void read_sensitivity(const MapField& m, SensitivityAnalysisDef& d, const CaseReader& r) {
  if (auto nf = m.find("modes")) {
    d.modes = integer(*nf);
    if (d.modes < 1) nf->fail_expected("an integer >= 1");
  }
  d.parameters = read_parameters(m.require("parameters"), r, ParameterBounds::forbidden);
  if (auto tf = m.find("cluster_tolerance")) {
    d.cluster_tolerance = number(*tf, "");
    if (!(d.cluster_tolerance > 0 && d.cluster_tolerance < 0.1)) {
      tf->fail_expected("0 < cluster_tolerance < 0.1 (relative eigenvalue gap)");
    }
  }
}

}  // namespace tmdfe::study::detail
