/// \file build_model for loads: the load sets of a case resolved on the built model
/// (fem::HarmonicLoads), once per analysis rather than per frequency.
#include "study/build/build_model.h"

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
      }
    }
  }
  return out;
}

}  // namespace tmdfe::study
