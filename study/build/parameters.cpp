/// \file resolve_parameters: case ParameterDefs → CaseParameters whose setters keep derived
/// geometry consistent (platform beam offsets, brace nodes; a bar regenerated from its spec);
/// the system of a case at a parameter vector; modes with their parameter sensitivities; mode
/// tracking.
#include "study/build/parameters.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>

#include "absorber/bar_absorber.h"
#include "solver/modal_sensitivity.h"
#include "solver/modal_solver.h"

namespace tmdfe::study {

namespace {

[[noreturn]] void fail(const ParameterDef& d, const std::string& what) {
  throw InputError(d.where, d.key_path, what);
}

void append(std::vector<Index>& to, const std::vector<Index>& from) {
  to.insert(to.end(), from.begin(), from.end());
}

/// What a platform's setters need: its deck shells, its beam members (their elements and
/// whether their centroid follows the depth) and braces (elements, nodes, the member they
/// meet), so that offsets follow thickness and depth as make_platform would place them.
struct PlatformGeometry {
  std::string name;
  const PlatformDef* def = nullptr;
  std::vector<Index> deck;
  double section_offset = 0;  ///< the deck's shell section offset (added to t/2 for underside)
  bool underside = false;
  struct Member {
    std::string name, section;
    std::vector<Index> beams;
    bool default_centroid = true;  ///< centroid at depth/2 (centroid_from_top not given)
  };
  std::vector<Member> members;
  struct Brace {
    std::vector<Index> beams;
    std::vector<Index> nodes;  ///< wall node, intermediate nodes, deck node (model indices)
    int member = -1;           ///< the deck beam it meets
  };
  std::vector<Brace> braces;

  double top(double t) const { return underside ? 0.0 : 0.5 * t; }
  double thickness(const fem::Model& m) const { return m.shells[deck.front()].thickness; }
  std::vector<Index> all_beams() const {
    std::vector<Index> out;
    for (const Member& mb : members) append(out, mb.beams);
    for (const Brace& b : braces) append(out, b.beams);
    return out;
  }
  std::vector<Index> brace_beams() const {
    std::vector<Index> out;
    for (const Brace& b : braces) append(out, b.beams);
    return out;
  }
  /// Braces end on their deck beam's centroid: top offset and intermediate nodes on the
  /// straight line from the wall point (as mesh::make_platform places them).
  void update_braces(fem::Model& m) const {
    for (const Brace& b : braces) {
      const Vec3 off = m.beams[members[b.member].beams.front()].offset1;
      m.beams[b.beams.back()].offset2 = off;
      const Vec3 wall = m.mesh.x(b.nodes.front());
      const Vec3 top_point = m.mesh.x(b.nodes.back()) + off;
      const double n = static_cast<double>(b.nodes.size() - 1);
      for (std::size_t s = 1; s + 1 < b.nodes.size(); ++s) {
        m.mesh.set_x(b.nodes[s], wall + (static_cast<double>(s) / n) * (top_point - wall));
      }
    }
  }
  /// Member beams' centroid at −(top(t) + c) below the deck nodes.
  void set_centroid(fem::Model& m, const Member& mb, double t, double c) const {
    for (Index i : mb.beams) {
      m.beams[i].offset1.z() = m.beams[i].offset2.z() = -(top(t) + c);
    }
  }
  /// Current distance from a member's top face to its centroid.
  double centroid(const fem::Model& m, const Member& mb) const {
    return -m.beams[mb.beams.front()].offset1.z() - top(thickness(m));
  }
};

PlatformGeometry platform_geometry(const Case& c, const BuiltModel& m, std::size_t index) {
  const auto& [name, d] = c.platforms[index];
  PlatformGeometry g;
  g.name = name;
  g.def = &d;
  g.deck = m.shell_regions.at(name);
  g.section_offset = c.shell_sections.at(d.shell).offset;
  g.underside = d.params.node_plane == mesh::DeckNodePlane::underside;
  const mesh::Platform& p = *m.meshes.platforms.at(name);
  auto default_centroid = [&](const std::string& member) {
    if (member == "edge_beam_neg_y" || member == "edge_beam_pos_y") {
      return d.params.edge_beam_centroid_from_top == 0;
    }
    for (const auto* list : {&d.params.stiffeners, &d.params.cross_beams}) {
      for (const mesh::PlatformBeam& b : *list) {
        if (b.name == member) return b.centroid_from_top == 0;
      }
    }
    return true;
  };
  for (const mesh::BeamMember& bm : p.beams) {
    g.members.push_back({bm.name, d.beam_sections.at(bm.name).first,
                         m.beam_regions.at(name + "." + bm.name), default_centroid(bm.name)});
  }
  const Index base = m.platform_first_node.at(name);
  for (const mesh::BraceMember& br : p.braces) {
    PlatformGeometry::Brace b;
    b.beams = m.beam_regions.at(name + "." + br.name);
    for (const auto& e : br.elements) b.nodes.push_back(base + e[0]);
    b.nodes.push_back(base + br.elements.back()[1]);
    // make_platform's rule: the first of edge beams, stiffeners, cross beams (p.beams order)
    // passing through the brace's deck node.
    for (std::size_t k = 0; k < p.beams.size() && b.member < 0; ++k) {
      for (const auto& e : p.beams[k].elements) {
        if (e[0] == br.deck_node || e[1] == br.deck_node) b.member = static_cast<int>(k);
      }
    }
    TMDFE_ASSERT(b.member >= 0);
    g.braces.push_back(std::move(b));
  }
  return g;
}

/// Beams and shells of a region name, with the platform it belongs to (if any) and whether
/// the region holds the platform's whole deck.
struct Region {
  std::vector<Index> beams, shells;
  int platform = -1;
  bool deck = false;
};

Region find_region(const Case& c, const BuiltModel& m, const ParameterDef& d) {
  Region r;
  // The beams of a platform or mesh: its beam_regions entries "<name>.<part>" (not
  // Beam::group, which bar absorbers leave at 0).
  auto group_beams = [&](const std::string& owner) {
    for (const auto& [key, beams] : m.beam_regions) {
      if (key.rfind(owner + ".", 0) == 0) append(r.beams, beams);
    }
    std::sort(r.beams.begin(), r.beams.end());
  };
  const std::string& name = d.name;
  for (std::size_t i = 0; i < c.platforms.size(); ++i) {
    const std::string& p = c.platforms[i].first;
    if (name == p) {
      r.shells = m.shell_regions.at(p);
      group_beams(p);
      r.platform = static_cast<int>(i);
      r.deck = true;
      return r;
    }
    if (name.rfind(p + ".", 0) != 0) continue;
    const std::string part = name.substr(p.size() + 1);
    r.platform = static_cast<int>(i);
    if (part == "deck") {
      r.shells = m.shell_regions.at(p);
      r.deck = true;
      return r;
    }
    if (part == "edge_beams") {
      for (const char* side : {"edge_beam_neg_y", "edge_beam_pos_y"}) {
        if (const auto it = m.beam_regions.find(p + "." + side); it != m.beam_regions.end()) {
          append(r.beams, it->second);
        }
      }
      if (r.beams.empty()) fail(d, "platform '" + p + "' has no edge beams");
      return r;
    }
    if (const auto it = m.beam_regions.find(name); it != m.beam_regions.end()) {
      r.beams = it->second;
      return r;
    }
    fail(d, "'" + name + "' is not a part of platform '" + p +
                "'; expected deck, edge_beams or the name of one of its beams or braces");
  }
  for (std::size_t i = 0; i < c.meshes.size(); ++i) {
    if (name != c.meshes[i].first) continue;
    if (const auto it = m.shell_regions.find(name); it != m.shell_regions.end()) {
      r.shells = it->second;
    }
    group_beams(name);
    return r;
  }
  for (std::size_t i = 0; i < c.members.size(); ++i) {
    if (c.members[i].name == name || "members[" + std::to_string(i) + "]" == name) {
      const auto [first, last] = m.member_elements[i];
      for (Index e = first; e < last; ++e) r.beams.push_back(e);
      return r;
    }
  }
  fail(d, "'" + name + "' is not a platform, platform part, mesh or member");
}

/// A fem helper's std::invalid_argument as an InputError at the definition.
template <typename F>
fem::ModelParameter at_def(const ParameterDef& d, F&& make) {
  try {
    return make();
  } catch (const std::invalid_argument& e) {
    fail(d, e.what());
  }
}

fem::ModelParameter region_parameter(const Case& c, const BuiltModel& m, const ParameterDef& d) {
  const Region r = find_region(c, m, d);
  const std::string name = d.name + "." + d.property;
  if (d.property == "E" || d.property == "rho") {
    if (r.beams.empty() && r.shells.empty()) fail(d, "region '" + d.name + "' has no elements");
    return at_def(d, [&] {
      return d.property == "E" ? fem::youngs_modulus_parameter(m.model, r.beams, r.shells, name)
                               : fem::density_parameter(m.model, r.beams, r.shells, name);
    });
  }
  // thickness
  if (r.shells.empty()) {
    fail(d, "region '" + d.name +
                "' has no shell elements; expected a platform, its deck or "
                "a mesh with shells for property thickness");
  }
  if (r.platform < 0 || !r.deck) {
    return at_def(d, [&] { return fem::shell_thickness_parameter(m.model, r.shells, 0.0, name); });
  }
  // A platform deck: make_platform puts the beams under the deck's underside, so the shell
  // offset (underside) or the beam offsets (mid_surface) follow t.
  auto g = std::make_shared<const PlatformGeometry>(platform_geometry(c, m, r.platform));
  fem::ModelParameter p =
      at_def(d, [&] { return fem::shell_thickness_parameter(m.model, g->deck, 0.0, name); });
  p.beams = g->all_beams();
  p.set = [g](fem::Model& model, double t) {
    std::vector<double> cent;
    for (const auto& mb : g->members) cent.push_back(g->centroid(model, mb));
    for (Index i : g->deck) {
      model.shells[i].thickness = t;
      model.shells[i].offset = g->section_offset + (g->underside ? 0.5 * t : 0.0);
    }
    for (std::size_t k = 0; k < g->members.size(); ++k) {
      g->set_centroid(model, g->members[k], t, cent[k]);
    }
    g->update_braces(model);
  };
  return p;
}

/// The depth dimension of a section shape (what hangs a platform beam below the deck).
const char* depth_dimension(SectionShape s) {
  switch (s) {
    case SectionShape::rectangle:
    case SectionShape::rect_hollow:
    case SectionShape::i_section:
      return "h";
    case SectionShape::circle:
    case SectionShape::tube:
      return "d";
    case SectionShape::general:
      return "";
  }
  return "";
}

double* dimension(SectionDef& s, const std::string& property) {
  if (property == "b") return &s.b;
  if (property == "h") return &s.h;
  if (property == "d") return &s.d;
  if (property == "t") return &s.t;
  if (property == "tw") return &s.tw;
  return &s.tf;
}

fem::ModelParameter section_dim_parameter(const Case& c, const BuiltModel& m,
                                          const ParameterDef& d) {
  const SectionDef& sec = c.sections.at(d.name);
  std::vector<Index> beams;
  for (std::size_t i = 0; i < c.members.size(); ++i) {
    if (c.members[i].section != d.name) continue;
    for (Index e = m.member_elements[i].first; e < m.member_elements[i].second; ++e) {
      beams.push_back(e);
    }
  }
  for (const auto& [mname, md] : c.meshes) {
    for (const MeshDef::Members& mm : md.members) {
      if (mm.section == d.name) append(beams, m.beam_regions.at(mname + "." + mm.group));
    }
  }
  // Platform members of this section whose centroid hangs at depth/2 below the deck.
  struct Follow {
    std::shared_ptr<const PlatformGeometry> g;
    std::vector<std::size_t> members;
  };
  std::vector<Follow> follow;
  const bool is_depth = d.property == depth_dimension(sec.shape);
  for (std::size_t i = 0; i < c.platforms.size(); ++i) {
    auto g = std::make_shared<const PlatformGeometry>(platform_geometry(c, m, i));
    Follow f{g, {}};
    for (std::size_t k = 0; k < g->members.size(); ++k) {
      if (g->members[k].section != d.name) continue;
      append(beams, g->members[k].beams);
      if (is_depth && g->members[k].default_centroid) f.members.push_back(k);
    }
    // Braces of this section (their own section), and every brace when a deck beam moves.
    for (const mesh::BraceMember& br : m.meshes.platforms.at(g->name)->braces) {
      if (g->def->beam_sections.at(br.name).first == d.name) {
        append(beams, m.beam_regions.at(g->name + "." + br.name));
      }
    }
    if (!f.members.empty()) follow.push_back(std::move(f));
  }
  std::sort(beams.begin(), beams.end());
  beams.erase(std::unique(beams.begin(), beams.end()), beams.end());
  if (beams.empty()) fail(d, "section '" + d.name + "' is used by no beam of the model");
  std::vector<double> nu;
  for (Index b : beams) nu.push_back(m.model.beams[b].material.nu);
  SectionDef def = sec;
  const double value = *dimension(def, d.property);
  std::string prop = d.property;
  // Beam index → ν, looked up by position in the sorted list.
  auto recompute = [beams, nu, def, prop](Index beam, double v) {
    SectionDef s = def;
    *dimension(s, prop) = v;
    const auto k = std::lower_bound(beams.begin(), beams.end(), beam) - beams.begin();
    return detail::section_properties(s, nu[static_cast<std::size_t>(k)]);
  };
  fem::ModelParameter p = at_def(d, [&] {
    return fem::section_parameter(m.model, beams, value, recompute, d.name + "." + d.property);
  });
  if (!follow.empty()) {
    // The braces move with the deck beams they meet: listed (for the derivative), but their
    // own section stays.
    for (const Follow& f : follow) append(p.beams, f.g->brace_beams());
    std::sort(p.beams.begin(), p.beams.end());
    p.beams.erase(std::unique(p.beams.begin(), p.beams.end()), p.beams.end());
    auto base_set = p.set;
    p.set = [base_set, follow](fem::Model& model, double v) {
      base_set(model, v);
      for (const Follow& f : follow) {
        const double t = f.g->thickness(model);
        for (std::size_t k : f.members) f.g->set_centroid(model, f.g->members[k], t, 0.5 * v);
        f.g->update_braces(model);
      }
    };
  }
  return p;
}

const std::vector<std::string>& mount_properties() {
  static const std::vector<std::string> p = {"k_x", "k_y", "k_z", "k_rx", "k_ry", "k_rz"};
  return p;
}

fem::ModelParameter mount_parameter(const Case& c, const ParameterDef& d, const BuiltModel& m) {
  std::vector<Index> springs;
  if (d.name == "all") {
    for (std::size_t i = 0; i < c.mounts.size(); ++i) springs.push_back(static_cast<Index>(i));
  } else {
    springs.push_back(std::stoi(d.name));  // the reader checked it is an index
  }
  if (springs.empty()) fail(d, "the case has no mounts");
  const auto& props = mount_properties();
  const int comp =
      static_cast<int>(std::find(props.begin(), props.end(), d.property) - props.begin());
  return at_def(d, [&] {
    return fem::spring_parameter(
        m.model, springs, comp,
        "mounts" + (d.name == "all" ? "" : "[" + d.name + "]") + "." + d.property);
  });
}

fem::ModelParameter body_parameter(const Case& c, const ParameterDef& d, const BuiltModel& m) {
  // build_model pushes one PointMass per body first, in file order.
  Index index = -1;
  for (std::size_t i = 0; i < c.bodies.size(); ++i) {
    if (c.bodies[i].first == d.name) index = static_cast<Index>(i);
  }
  TMDFE_ASSERT(index >= 0);
  const std::string name = d.name + "." + d.property;
  if (d.property == "mass")
    return at_def(d, [&] { return fem::mass_parameter(m.model, {index}, name); });
  const int axis = d.property == "Ixx" ? 0 : d.property == "Iyy" ? 1 : 2;
  return at_def(d, [&] { return fem::inertia_parameter(m.model, index, axis, name); });
}

/// A bar dimension: the build spec's value; the entries a bar's regeneration rewrites. Its
/// set and get stay empty (they would need the bar's current spec: see CaseParameter).
CaseParameter absorber_parameter(const ParameterDef& d, const BuiltModel& m) {
  Index bar = -1;
  for (std::size_t i = 0; i < m.absorbers.size(); ++i) {
    if (m.absorbers[i].name == d.name) bar = static_cast<Index>(i);
  }
  if (bar < 0) fail(d, "absorber '" + d.name + "' is not in the model");
  const BuiltAbsorber& a = m.absorbers[static_cast<std::size_t>(bar)];
  if (a.def->kind != AbsorberDef::Kind::bar) {
    fail(d, "absorber '" + d.name + "' is a lumped absorber; expected a bar absorber");
  }
  const bool round = a.spec.section == absorber::BarSectionShape::round;
  if (round && (d.property == "width" || d.property == "depth")) {
    fail(d, "property " + d.property + " of the round bar '" + d.name +
                "'; expected diameter, length or tip_mass");
  }
  if (!round && d.property == "diameter") {
    fail(d, "property diameter of the rectangular bar '" + d.name +
                "'; expected width, depth, length or tip_mass");
  }
  if (d.property == "tip_mass" && a.spec.tip.shape != absorber::TipShape::lumped) {
    fail(d, "property tip_mass of bar '" + d.name +
                "', whose tip is a cylinder (its mass follows from its size); expected a "
                "lumped tip (tip_mass given) for this parameter");
  }
  CaseParameter p;
  p.name = d.name + "." + d.property;
  p.unit = d.property == "tip_mass" ? "kg" : "m";
  p.bar = bar;
  p.field = bar_parameter(d.property);
  p.value = absorber::parameter_value(a.spec, p.field);
  for (int i = 0; i < a.spec.n_elements; ++i) p.beams.push_back(a.bar.first_beam + i);
  p.masses = {a.bar.tip_mass};
  if (a.bar.damper >= 0) p.springs = {a.bar.damper};
  p.linear = d.property == "tip_mass";
  return p;
}

/// Any other target's fem parameter as a CaseParameter.
CaseParameter case_parameter(fem::ModelParameter p) {
  CaseParameter out;
  static_cast<fem::ModelParameter&>(out) = std::move(p);
  return out;
}

}  // namespace

absorber::BarParameter bar_parameter(const std::string& p) {
  using P = absorber::BarParameter;
  if (p == "width") return P::width;
  if (p == "depth") return P::depth;
  if (p == "diameter") return P::diameter;
  if (p == "length") return P::length;
  if (p == "tip_mass") return P::tip_mass;
  if (p == "tip_length") return P::tip_length;
  if (p == "loss_factor") return P::loss_factor;
  return P::damper;
}

void set_parameter(BuiltModel& m, const CaseParameter& p, double value) {
  if (p.bar < 0) {
    p.set(m.model, value);
    return;
  }
  BuiltAbsorber& a = m.absorbers[static_cast<std::size_t>(p.bar)];
  absorber::set_parameter(a.spec, p.field, value);
  absorber::regenerate_bar_absorber(m.model, a.bar, a.spec);
}

double parameter_value(const BuiltModel& m, const CaseParameter& p) {
  if (p.bar < 0) return fem::parameter_value(m.model, p);
  return absorber::parameter_value(m.absorbers[static_cast<std::size_t>(p.bar)].spec, p.field);
}

fem::ModelParameter fem_parameter(const BuiltModel& m, const CaseParameter& p) {
  fem::ModelParameter out = p;
  if (p.bar < 0) return out;
  const BuiltAbsorber& a = m.absorbers[static_cast<std::size_t>(p.bar)];
  out.value = absorber::parameter_value(a.spec, p.field);
  out.set = [spec = a.spec, nodes = a.bar, field = p.field](fem::Model& model, double v) {
    absorber::BarAbsorberSpec s = spec;
    absorber::BarAbsorberNodes nd = nodes;
    absorber::set_parameter(s, field, v);
    absorber::regenerate_bar_absorber(model, nd, s);
  };
  return out;
}

std::vector<CaseParameter> resolve_parameters(const Case& c, const BuiltModel& m,
                                              const std::vector<ParameterDef>& defs) {
  std::vector<CaseParameter> out;
  for (const ParameterDef& d : defs) {
    CaseParameter p;
    switch (d.target) {
      case ParameterDef::Target::region:
        p = case_parameter(region_parameter(c, m, d));
        break;
      case ParameterDef::Target::section:
        p = case_parameter(section_dim_parameter(c, m, d));
        break;
      case ParameterDef::Target::mounts:
        p = case_parameter(mount_parameter(c, d, m));
        break;
      case ParameterDef::Target::body:
        p = case_parameter(body_parameter(c, d, m));
        break;
      case ParameterDef::Target::absorber:
        p = absorber_parameter(d, m);
        break;
    }
    if (p.value == 0) {
      fail(d, p.name +
                  " = 0 in the model; expected a non-zero value (sensitivities are "
                  "normalised by p, and updating scales by it)");
    }
    if (d.lower && d.upper && !(*d.lower <= p.value && p.value <= *d.upper)) {
      fail(d, p.name + " = " + std::to_string(p.value) + " " + p.unit +
                  " lies outside [lower, upper]; expected bounds around the model's value");
    }
    out.push_back(std::move(p));
  }
  return out;
}

void check_parameters(const Case& c, const BuiltModel& m) {
  for (const AnalysisDef& a : c.analyses) {
    if (const auto* d = a.get_if<SensitivityAnalysisDef>()) resolve_parameters(c, m, d->parameters);
    if (const auto* d = a.get_if<UpdateAnalysisDef>()) resolve_parameters(c, m, d->parameters);
  }
}

Vector parameter_values(const std::vector<CaseParameter>& params) {
  Vector v(static_cast<Index>(params.size()));
  for (std::size_t i = 0; i < params.size(); ++i) v(static_cast<Index>(i)) = params[i].value;
  return v;
}

BuiltModel model_at(const BuiltModel& m, const std::vector<CaseParameter>& params,
                    const Vector& values) {
  TMDFE_ASSERT(values.size() == static_cast<Index>(params.size()));
  BuiltModel out = m;
  for (std::size_t i = 0; i < params.size(); ++i) {
    set_parameter(out, params[i], values(static_cast<Index>(i)));
  }
  return out;
}

ParameterSystem system_at(const Case& c, const BuiltModel& m, const System& base,
                          const std::vector<CaseParameter>& params, const Vector& values) {
  BuiltModel at = model_at(m, params, values);
  System s = fem::reduced_system(at.model, base.constraints, c.rayleigh.alpha, c.rayleigh.beta);
  return ParameterSystem{std::move(at), std::move(s)};
}

std::pair<SparseMatrix, SparseMatrix> reduced_parameter_derivative(const BuiltModel& m,
                                                                   const fem::Constraints& con,
                                                                   const CaseParameter& p,
                                                                   double value) {
  const fem::GlobalMatrices d = fem::parameter_derivative(m.model, fem_parameter(m, p), value);
  return {con.reduce(d.K), con.reduce(d.M)};
}

ParameterModes modes_and_sensitivities(const BuiltModel& m, const System& s,
                                       const std::vector<CaseParameter>& params,
                                       const Vector& values, int n_modes,
                                       double cluster_tolerance) {
  TMDFE_ASSERT(values.size() == static_cast<Index>(params.size()));
  solver::ModalOptions opt;
  opt.n_modes = n_modes;
  const solver::ModalResult r = solver::solve_modes(s.K, s.M, opt);
  if (r.status != solver::ModalStatus::success) {
    throw NumericalError("modes for the sensitivities: " + r.message);
  }
  ParameterModes out;
  out.lambda = r.eigenvalues;
  out.freq_hz = r.frequencies_hz;
  out.modes = r.modes;
  const Index nm = r.eigenvalues.size();
  const Matrix R = fem::rigid_body_modes(m.model.mesh, s.mass.centre);
  out.effective_mass =
      solver::participation_factors(r.modes, s.M, s.constraints.restrict(R)).cwiseAbs2();
  for (Index i = 0; i < nm; ++i) {
    Index dir = 0;
    out.effective_mass.row(i).maxCoeff(&dir);
    out.dominant.push_back(static_cast<int>(dir));
  }
  const Index np = static_cast<Index>(params.size());
  out.dlambda = Matrix::Zero(nm, np);
  out.dfreq_hz = Matrix::Zero(nm, np);
  out.cluster = solver::eigenvalue_clusters(out.lambda, cluster_tolerance,
                                            nm ? out.lambda.cwiseAbs().maxCoeff() * 1e-12 : 0.0);
  for (Index j = 0; j < np; ++j) {
    const auto [dK, dM] = reduced_parameter_derivative(m, s.constraints, params[j], values(j));
    const solver::EigenSensitivity e =
        solver::eigen_sensitivity(out.lambda, out.modes, dK, dM, cluster_tolerance);
    out.dlambda.col(j) = e.dlambda;
    out.dfreq_hz.col(j) = e.dfreq_hz;
  }
  return out;
}

std::vector<Index> track_modes(const Matrix& modes0, const Matrix& modes1, const SparseMatrix& M,
                               double min_mac) {
  return solver::pair_by_mac(solver::mac_matrix(modes0, modes1, M), min_mac);
}

}  // namespace tmdfe::study
