/// \file The case's absorbers as model components, so that modal, harmonic, static and
/// optimise analyses all see the same matrices.
#include <algorithm>

#include "study/build/build_model.h"

namespace tmdfe::study {

namespace {

bool skipped(const std::vector<std::string>& skip, const std::string& name) {
  return std::find(skip.begin(), skip.end(), name) != skip.end();
}

/// The node a point follows rigidly: its rigid-link master, or itself.
Index master_of(const fem::Model& model, Index node) {
  for (const fem::RigidLink& l : model.links) {
    if (l.slave == node && l.is_full()) return l.master;
  }
  return node;
}

/// Lumped absorber: per DOF group a node at the attachment point carrying the mass (no
/// rotary inertia), tied to the attachment's master by a partial rigid link in every DOF
/// except its own translations, and a spring/dashpot between the point and the node.
void add_lumped(const AbsorberDef& a, BuiltModel& out, BuiltAbsorber& b) {
  fem::Model& model = out.model;
  const Vec3 x = model.mesh.x(b.attachment);
  const Index master = master_of(model, b.attachment);
  std::vector<std::vector<int>> groups;
  if (a.form == AbsorberDef::Form::shared) {
    groups.push_back(a.directions);
  } else {
    for (int d : a.directions) groups.push_back({d});
  }
  for (const std::vector<int>& g : groups) {
    const std::string label =
        a.form == AbsorberDef::Form::shared ? a.name : a.name + "_" + "xyz"[g.front()];
    out.origins.push_back({a.where, "absorbers." + a.name});
    const Index node = model.mesh.add_node(x, label);
    model.masses.push_back({node, a.mass, Mat3::Zero(), Vec3::Zero()});
    fem::RigidLink link{master, node};
    for (int d : g) link.dofs[d] = false;
    model.links.push_back(link);
    fem::Spring s;
    s.n1 = b.attachment;
    s.n2 = node;
    s.location = x;
    for (int d : g) {
      const std::size_t i = static_cast<std::size_t>(
          std::find(a.directions.begin(), a.directions.end(), d) - a.directions.begin());
      s.k(d) = a.k[i];
      s.c(d) = a.c[i];
    }
    const Index spring = static_cast<Index>(model.springs.size());
    model.springs.push_back(s);
    for (std::size_t i = 0; i < g.size(); ++i) {
      b.nodes.push_back(node);
      b.springs.push_back(spring);
    }
  }
}

}  // namespace

absorber::BarAbsorberSpec bar_spec(const Case& c, const AbsorberDef& a, Index mount,
                                   const Vec3& mount_x) {
  absorber::BarAbsorberSpec s;
  s.name = a.name;
  s.mount_node = mount;
  s.root = a.root.value_or(mount_x);
  s.axis = a.axis;
  s.y_reference = a.y_reference;
  s.section = a.round ? absorber::BarSectionShape::round : absorber::BarSectionShape::rectangle;
  s.b = a.b;
  s.d = a.d;
  s.diameter = a.diameter;
  s.length = a.length;
  const MaterialDef& mat = c.materials.at(a.material);
  s.material = fem::Material{mat.E, mat.nu, mat.rho};
  s.n_elements = a.elements;
  if (a.tip_cylinder) {
    s.tip.shape = absorber::TipShape::cylinder;
    s.tip.diameter = a.tip_diameter;
    s.tip.length = a.tip_length;
    s.tip.density = a.tip_density;
    s.tip.axis =
        a.tip_across ? absorber::TipCylinderAxis::across_bar : absorber::TipCylinderAxis::along_bar;
  } else {
    s.tip.shape = absorber::TipShape::lumped;
    s.tip.mass = a.tip_mass;
    s.tip.inertia = a.tip_inertia;
  }
  s.tip.offset = a.tip_offset;
  s.loss_factor = a.loss_factor >= 0 ? a.loss_factor : mat.loss_factor;
  s.damper = a.damper;
  return s;
}

void add_absorbers(const Case& c, BuiltModel& out, const std::vector<std::string>& skip) {
  for (int pass = 0; pass < 2; ++pass) {
    const auto kind = pass == 0 ? AbsorberDef::Kind::lumped : AbsorberDef::Kind::bar;
    for (const AbsorberDef& a : c.absorbers) {
      if (a.kind != kind || skipped(skip, a.name)) continue;
      BuiltAbsorber b;
      b.name = a.name;
      b.def = &a;
      b.attachment = resolve_node(out, a.at);
      if (kind == AbsorberDef::Kind::lumped) {
        add_lumped(a, out, b);
      } else {
        b.spec = bar_spec(c, a, b.attachment, out.model.mesh.x(b.attachment));
        if (a.tune_hz) {
          b.spec.length = 0.1;  // any valid length: tune_bar_length ignores it
          try {
            b.tuning = absorber::tune_bar_length(b.spec, *a.tune_hz, a.tune_plane);
          } catch (const NumericalError& e) {
            throw InputError(a.where, "absorbers." + a.name + ".tune",
                             "no bar length tunes this bar to " + std::to_string(*a.tune_hz) +
                                 " Hz (" + e.what() + ")");
          }
          b.spec.length = a.tune_by_formula ? b.tuning->length_formula : b.tuning->length_fe;
        }
        const Index before = out.model.mesh.n_nodes();
        try {
          b.bar = absorber::add_bar_absorber(out.model, b.spec);
        } catch (const InputError& e) {
          throw InputError(a.where, "absorbers." + a.name, e.what());
        }
        for (Index n = before; n < out.model.mesh.n_nodes(); ++n) {
          out.origins.push_back({a.where, "absorbers." + a.name});
        }
      }
      out.absorbers.push_back(std::move(b));
    }
  }
}

}  // namespace tmdfe::study
