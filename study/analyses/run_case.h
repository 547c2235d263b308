#pragma once
/// \file Runs the analyses of a case on its built model. No file output here
/// (study::write_results does that), so a failed run leaves nothing behind.
#include <string>
#include <vector>

#include "solver/distributed_job.h"
#include "study/analyses/run_campbell.h"
#include "study/analyses/run_harmonic.h"
#include "study/analyses/run_measure.h"
#include "study/analyses/run_modal.h"
#include "study/analyses/optimise/run_optimise.h"
#include "study/analyses/run_sensitivity.h"
#include "study/analyses/run_static.h"
#include "study/analyses/run_update.h"
#include "study/build/system.h"

namespace tmdfe::study {

struct RunResults {
  /// The solves of a distributed backend (tmdfe run --backend petsc), in order: each rank's
  /// rows, factor and peak memory, the phase times (timings.json, not results.json: memory
  /// and times differ run to run).
  std::vector<solver::DistributedResult> backend_solves;
  std::vector<ModalRun> modal;
  std::vector<HarmonicRun> harmonic;
  std::vector<StaticRun> statics;
  std::vector<SimulateRun> simulations;
  std::vector<IdentifyRun> identifications;
  std::vector<EvaluateRun> evaluations;
  std::vector<OptimiseRun> optimise;
  std::vector<UpdateRun> updates;
  std::vector<SensitivityRun> sensitivity;
  std::vector<CampbellRun> campbell;
  std::vector<BarReport> bars;  ///< every bar absorber of the model: estimates vs FE
};

/// Runs every analysis; `records` of load_measurements(c). Throws NumericalError (eigen not
/// converged, missed modes) or InputError (mechanism detected while solving). With `backend`
/// (modal and static analyses only: check_backend_analyses) their solves are made there.
RunResults run_analyses(const Case& c, const MeasurementRecords& records, const BuiltModel& m,
                        const System& s, const Log& log,
                        solver::DistributedSolver* backend = nullptr);

/// Throws the InputError of the first analysis that a distributed backend cannot run (only
/// modal and static ones), at its case position.
void check_backend_analyses(const Case& c, const std::string& backend);

/// Runs only the simulate analyses (`tmdfe simulate`).
std::vector<SimulateRun> run_simulations(const Case& c, const BuiltModel& m, const System& s,
                                         const Log& log);

}  // namespace tmdfe::study
