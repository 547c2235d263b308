#include "study/analyses/run_case.h"

#include "study/build/parameters.h"

namespace tmdfe::study {

RunResults run_analyses(const Case& c, const BuiltModel& m, const System& s, const Log& log) {
  RunResults out;
  out.bars = bar_reports(m);
  check_parameters(c, m);  // every parameter definition valid before the first solve

  for (const AnalysisDef& a : c.analyses) {
    if (a.type == AnalysisType::harmonic) {
      out.harmonic.push_back(run_harmonic(c, a, m, s, log));
      continue;
    }
    if (a.type == AnalysisType::optimise) {
      out.optimise.push_back(run_optimise(c, a, m, s, log));
      continue;
    }
    if (a.type == AnalysisType::update) {
      out.updates.push_back(run_update(c, a, m, s, log));
      continue;
    }
    if (a.type == AnalysisType::static_) {
      out.statics.push_back(run_static(c, a, m, s, log));
      continue;
    }
    if (a.type == AnalysisType::simulate) {
      out.simulations.push_back(run_simulate(c, a, m, s, log));
      continue;
    }
    if (a.type == AnalysisType::identify) {
      out.identifications.push_back(run_identify(c, a, m, s, log));
      continue;
    }
    if (a.type == AnalysisType::sensitivity) {
      out.sensitivity.push_back(run_sensitivity(c, a, m, s, log));
      continue;
    }
    if (a.type == AnalysisType::evaluate) {
      out.evaluations.push_back(run_evaluate(c, a, log));
      continue;
    }
    out.modal.push_back(run_modal(a, m, s, log));
  }
  return out;
}

std::vector<SimulateRun> run_simulations(const Case& c, const BuiltModel& m, const System& s,
                                         const Log& log) {
  std::vector<SimulateRun> out;
  for (const AnalysisDef& a : c.analyses) {
    if (a.type == AnalysisType::simulate) out.push_back(run_simulate(c, a, m, s, log));
  }
  return out;
}

}  // namespace tmdfe::study
