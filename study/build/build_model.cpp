#include "study/build/build_model.h"

#include <stdexcept>

#include "fem/section.h"

namespace tmdfe::study {

namespace detail {

fem::SectionProperties section_properties(const SectionDef& s, double nu) {
  switch (s.shape) {
    case SectionShape::rectangle: return fem::rectangle_section(s.b, s.h, nu);
    case SectionShape::circle: return fem::circle_section(s.d, nu);
    case SectionShape::tube: return fem::tube_section(s.d, s.t, nu);
    case SectionShape::rect_hollow: return fem::rect_hollow_section(s.b, s.h, s.t, nu);
    case SectionShape::i_section: return fem::i_section(s.b, s.h, s.tw, s.tf, nu);
    case SectionShape::general: return {s.A, s.Iy, s.Iz, s.J, s.Asy, s.Asz};
  }
  return {};
}

}  // namespace detail

namespace {

using detail::section_properties;

std::string member_label(const MemberDef& m, std::size_t i) {
  return m.name.empty() ? "members[" + std::to_string(i) + "]" : m.name;
}

}  // namespace

Index resolve_node(const BuiltModel& m, const PointRef& ref) {
  if (auto n = m.model.mesh.find(ref.name)) return *n;
  throw InputError(ref.where, ref.name, "not a known node, body or body point");
}

BuiltModel build_model(const Case& c, const std::vector<std::string>& skip) {
  BuiltModel out;
  out.meshes = mesh_case(c);
  fem::Model& model = out.model;
  mesh::Mesh& mesh = model.mesh;
  auto add_node = [&](const Vec3& x, const std::string& name, const SourceLocation& where,
                      const std::string& key) {
    out.origins.push_back({where, key});
    return mesh.add_node(x, name);
  };

  for (const auto& [name, node] : c.nodes) add_node(node.x, name, node.where, "nodes." + name);
  detail::add_platforms_and_meshes(c, out);
  detail::add_nearest_nodes(c, out);
  const Index n_before_bodies = mesh.n_nodes();
  for (const auto& [name, body] : c.bodies) {
    const Index ref = add_node(body.cg, name, body.where, "bodies." + name);
    model.masses.push_back({ref, body.mass, body.inertia, Vec3::Zero()});
    if (body.rotor) model.rotors.push_back({ref, body.rotor->polar_inertia, body.rotor->axis});
    for (const auto& [pname, x] : body.points) {
      const Index p = add_node(x, name + "." + pname, body.where,
                               "bodies." + name + ".points." + pname);
      model.links.push_back({ref, p});
    }
  }

  const std::size_t body_nodes = static_cast<std::size_t>(mesh.n_nodes() - n_before_bodies);
  for (std::size_t i = 0; i < c.members.size(); ++i) {
    const MemberDef& m = c.members[i];
    const MaterialDef& mdef = c.materials.at(m.material);
    const fem::Material mat{mdef.E, mdef.nu, mdef.rho};
    const RayleighDef ray = m.rayleigh.value_or(RayleighDef{});
    const fem::SectionProperties sec = section_properties(c.sections.at(m.section), mat.nu);
    const Index a = resolve_node(out, m.from), b = resolve_node(out, m.to);
    const Vec3 xa = mesh.x(a), xb = mesh.x(b);
    const Vec3 up = m.up_given ? m.up : default_member_up(xb - xa);
    const std::string label = member_label(m, i);
    const Index first = static_cast<Index>(model.beams.size());
    Index prev = a;
    for (int k = 1; k <= m.elements; ++k) {
      Index next = b;
      if (k < m.elements) {
        const double s = static_cast<double>(k) / m.elements;
        next = add_node(xa + s * (xb - xa), label + "/" + std::to_string(k), m.where,
                        "members[" + std::to_string(i) + "]");
      }
      model.beams.push_back(
          {prev, next, up, sec, mat, static_cast<Index>(i), mdef.loss_factor, ray.alpha, ray.beta});
      prev = next;
    }
    out.member_elements.emplace_back(first, static_cast<Index>(model.beams.size()));
  }

  for (const PointMassDef& p : c.point_masses) {
    model.masses.push_back({resolve_node(out, p.node), p.mass, p.inertia, p.offset});
  }

  for (std::size_t i = 0; i < c.mounts.size(); ++i) {
    const MountDef& d = c.mounts[i];
    fem::Spring s;
    s.n1 = resolve_node(out, d.a);
    s.n2 = d.b ? resolve_node(out, *d.b) : -1;
    s.location = d.location ? *d.location : mesh.x(s.n1);
    s.frame = d.frame;
    s.k = d.k;
    s.c = d.c;
    s.loss_factor = d.loss_factor;
    model.springs.push_back(s);
  }

  // Geometric selections see the structure: every node but those of the bodies.
  std::vector<Index> structural;
  std::vector<char> of_body(mesh.n_nodes(), 0);
  for (Index n = n_before_bodies; n < n_before_bodies + static_cast<Index>(body_nodes); ++n) {
    of_body[n] = 1;
  }
  for (Index n = 0; n < mesh.n_nodes(); ++n) {
    if (!of_body[n]) structural.push_back(n);
  }
  detail::add_node_selections(c, out, structural);
  add_absorbers(c, out, skip);

  for (const auto& [name, refs] : c.node_sets) {
    std::vector<Index> nodes;
    for (const PointRef& r : refs) nodes.push_back(resolve_node(out, r));
    mesh.add_set(name, std::move(nodes));
  }

  std::vector<char> is_slave(mesh.n_nodes(), 0);
  for (const fem::RigidLink& l : model.links) is_slave[l.slave] = 1;
  for (std::size_t i = 0; i < c.supports.size(); ++i) {
    const SupportDef& s = c.supports[i];
    for (const PointRef& ref : s.nodes) {
      const auto* set = mesh.find_set(ref.name);
      const std::vector<Index> nodes = set ? *set : std::vector<Index>{resolve_node(out, ref)};
      for (Index n : nodes) {
        if (is_slave[n]) {
          throw InputError(ref.where, "supports[" + std::to_string(i) + "].nodes",
                           "'" + mesh.node_label(n) +
                               "' is a rigid-body attachment point, which moves with its "
                               "body; support it through a mount to ground, or fix the body "
                               "itself");
        }
        for (int comp = 0; comp < fem::kDofsPerNode; ++comp) {
          if (s.fix[comp]) model.fixed.push_back({n, comp});
        }
      }
    }
  }
  return out;
}

}  // namespace tmdfe::study
