#include "study/analyses/run_case.h"

#include <variant>

#include "common/progress.h"
#include "study/build/parameters.h"

namespace tmdfe::study {

namespace {

/// Runs one analysis into its list of results (std::visit of AnalysisSpec).
struct AnalysisRunner {
  const Case& c;
  const AnalysisDef& a;
  const MeasurementRecords& records;
  const BuiltModel& m;
  const System& s;
  const Log& log;
  RunResults& out;
  solver::DistributedSolver* backend;
  void operator()(const ModalAnalysisDef&) const {
    out.modal.push_back(run_modal(a, m, s, log, backend));
    // The results use the expanded shapes only: one copy of the mode matrix, not two.
    out.modal.back().result.modes.resize(0, 0);
  }
  void operator()(const HarmonicAnalysisDef&) const {
    out.harmonic.push_back(run_harmonic(c, a, m, s, log));
  }
  void operator()(const StaticAnalysisDef&) const {
    out.statics.push_back(run_static(c, a, m, s, log, backend));
  }
  void operator()(const IdentifyAnalysisDef&) const {
    out.identifications.push_back(run_identify(c, a, records, m, s, log));
  }
  void operator()(const EvaluateAnalysisDef&) const {
    out.evaluations.push_back(run_evaluate(c, a, records, log));
  }
  void operator()(const SimulateAnalysisDef&) const {
    out.simulations.push_back(run_simulate(c, a, m, s, log));
  }
  void operator()(const OptimiseAnalysisDef&) const {
    out.optimise.push_back(run_optimise(c, a, m, s, log));
  }
  void operator()(const SensitivityAnalysisDef&) const {
    out.sensitivity.push_back(run_sensitivity(c, a, m, s, log));
  }
  void operator()(const UpdateAnalysisDef&) const {
    out.updates.push_back(run_update(c, a, m, s, log));
  }
  void operator()(const CampbellAnalysisDef&) const {
    out.campbell.push_back(run_campbell(c, a, m, s, log));
  }
};

}  // namespace

RunResults run_analyses(const Case& c, const MeasurementRecords& records, const BuiltModel& m,
                        const System& s, const Log& log, solver::DistributedSolver* backend) {
  RunResults out;
  out.bars = bar_reports(m);
  check_parameters(c, m);  // every parameter definition valid before the first solve

  for (const AnalysisDef& a : c.analyses) {
    progress::Task task(a.name, 0, progress::Timing::always);
    std::visit(AnalysisRunner{c, a, records, m, s, log, out, backend}, a.spec);
  }
  return out;
}

void check_backend_analyses(const Case& c, const std::string& backend) {
  for (const AnalysisDef& a : c.analyses) {
    if (a.type() == AnalysisType::modal || a.type() == AnalysisType::static_) continue;
    throw input_error(a.where, "analyses." + a.name + ".type",
                     "'" + std::string(analysis_type_name(a.type())) + "' is not solved by " +
                         "--backend " + backend + ", which runs modal and static analyses " +
                         "only; run this case without --backend, or split it");
  }
}

std::vector<SimulateRun> run_simulations(const Case& c, const BuiltModel& m, const System& s,
                                         const Log& log) {
  std::vector<SimulateRun> out;
  for (const AnalysisDef& a : c.analyses) {
    if (a.type() != AnalysisType::simulate) continue;
    progress::Task task(a.name, 0, progress::Timing::always);
    out.push_back(run_simulate(c, a, m, s, log));
  }
  return out;
}

}  // namespace tmdfe::study
