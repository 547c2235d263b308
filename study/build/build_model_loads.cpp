/// \file build_model for loads: the load sets of a case resolved on the built model
/// (fem::HarmonicLoads), once per analysis rather than per frequency.
#include "study/build/build_model.h"

#include <algorithm>

namespace tmdfe::study {

fem::HarmonicLoads resolve_loads(const Case& c, const std::vector<std::string>& sets,
                                 const BuiltModel& m) {
  fem::HarmonicLoads out(m.model.n_dofs());
  for (const std::string& name : sets) {
    for (const LoadDef& l : c.loads.at(name)) {
      switch (l.kind) {
        case LoadDef::Kind::pressure: {
          // Uniform pressure phasor p e^{iφ} on the region's shells (consistent nodal loads).
          std::vector<double> p(m.model.shells.size(), 0.0);
          for (Index s : resolve_shells(m, l.on)) p[s] = l.pressure;
          out.add_vector(fem::pressure_load(m.model, p), l.phase_deg);
          break;
        }
        case LoadDef::Kind::force: {
          Vec6 amplitude, phase;
          amplitude << l.force, l.moment;
          phase << l.force_phase_deg, l.moment_phase_deg;
          out.add_point(resolve_node(m, l.at), amplitude, phase);
          break;
        }
        case LoadDef::Kind::unbalance:
          out.add_unbalance(resolve_node(m, l.at), l.mass_eccentricity, l.phase_deg,
                            l.axis.normalized());
          break;
        case LoadDef::Kind::spectrum:
          out.add_spectrum(resolve_node(m, l.at), l.table_hz, l.table_values);
          break;
        case LoadDef::Kind::base_motion:
          break;  // resolve_base_motion: it needs the system
      }
    }
  }
  return out;
}

namespace {

/// The supported DOFs of the nodes a base_motion load names (nodes or node sets).
std::vector<Index> moving_dofs(const LoadDef& l, const BuiltModel& m, const std::string& key) {
  std::vector<Index> out;
  for (const PointRef& ref : l.supports) {
    const auto* set = m.model.mesh.find_set(ref.name);
    const std::vector<Index> nodes = set ? *set : std::vector<Index>{resolve_node(m, ref)};
    const std::size_t before = out.size();
    for (Index n : nodes) {
      for (const fem::FixedDof& f : m.model.fixed)
        if (f.node == n) out.push_back(fem::dof_index(n, f.component));
    }
    if (out.size() == before) {
      throw InputError(ref.where, key,
                       "'" + ref.name + "' has no supported DOF; expected a node or node set "
                       "of supports[].nodes (a base motion moves supports)");
    }
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

}  // namespace

bool has_base_motion(const Case& c, const std::vector<std::string>& sets) {
  for (const std::string& name : sets)
    for (const LoadDef& l : c.loads.at(name))
      if (l.kind == LoadDef::Kind::base_motion) return true;
  return false;
}

fem::BaseExcitation resolve_base_motion(const Case& c, const std::vector<std::string>& sets,
                                        const BuiltModel& m, const fem::System& s) {
  fem::BaseExcitation out(m.model, s);
  for (const std::string& name : sets) {
    const std::vector<LoadDef>& list = c.loads.at(name);
    for (std::size_t i = 0; i < list.size(); ++i) {
      const LoadDef& l = list[i];
      if (l.kind != LoadDef::Kind::base_motion) continue;
      fem::SupportMotion motion;
      for (int d = 0; d < 6; ++d) motion.amplitude(d) = l.motion[static_cast<std::size_t>(d)];
      motion.quantity = static_cast<fem::MotionQuantity>(l.motion_quantity);
      motion.about = l.about;
      motion.uniform = l.supports.empty();
      if (!motion.uniform) {
        motion.dofs =
            moving_dofs(l, m, "loads." + name + "[" + std::to_string(i) + "].supports");
      }
      out.add(motion);
    }
  }
  return out;
}

}  // namespace tmdfe::study
