#include "study/analyses/run_sensitivity.h"

#include <chrono>
#include <cmath>
#include <sstream>

#include "study/build/parameters.h"

namespace tmdfe::study {

SensitivityRun run_sensitivity(const Case& c, const AnalysisDef& a, const BuiltModel& m,
                               const System& s, const Log& log) {
  const auto t0 = std::chrono::steady_clock::now();
  const SensitivityAnalysisDef& d = a.as<SensitivityAnalysisDef>();
  const std::vector<CaseParameter> params = resolve_parameters(c, m, d.parameters);
  SensitivityRun run;
  run.name = a.name;
  for (const fem::ModelParameter& p : params) {
    run.parameters.push_back(p.name);
    run.units.push_back(p.unit);
  }
  run.values = parameter_values(params);
  if (log) {
    std::ostringstream msg;
    msg << a.name << ": lowest " << d.modes << " modes, " << params.size() << " parameters";
    log(msg.str());
  }
  ParameterModes pm;
  try {
    pm = modes_and_sensitivities(m, s, params, run.values, d.modes, d.cluster_tolerance);
  } catch (const NumericalError& e) {
    throw NumericalError(a.name + ": " + e.what());
  }
  run.frequencies_hz = pm.freq_hz;
  run.effective_mass = pm.effective_mass;
  run.free_mass = s.mass.free_mass;
  run.dominant = pm.dominant;
  run.raw = pm.dfreq_hz;
  run.normalised = Matrix::Zero(run.raw.rows(), run.raw.cols());
  // Below this a mode is rigid (run_analyses' zero-energy limit): no relative change.
  constexpr double kZeroHz = 1e-4;
  for (Index i = 0; i < run.raw.rows(); ++i) {
    const double f = pm.freq_hz(i);
    if (std::abs(f) < kZeroHz) continue;
    for (Index j = 0; j < run.raw.cols(); ++j) {
      run.normalised(i, j) = run.values(j) / f * run.raw(i, j);
    }
  }
  for (std::size_t i = 0; i < pm.cluster.size(); ++i) {
    if (pm.cluster[i] < 0) continue;
    if (i == 0 || pm.cluster[i - 1] != pm.cluster[i]) run.clusters.emplace_back();
    run.clusters.back().push_back(static_cast<int>(i));
  }
  for (const std::vector<int>& cl : run.clusters) {
    std::ostringstream w;
    w.precision(6);
    w << a.name << ": warning: modes " << cl.front() + 1 << "–" << cl.back() + 1
      << " are repeated (f = " << pm.freq_hz(cl.front()) << " … " << pm.freq_hz(cl.back())
      << " Hz, relative gap in λ ≤ " << d.cluster_tolerance
      << "): their shapes are not unique; the values in their rows are, per parameter, the "
         "sorted slopes of the branches that split off (subspace derivative), not per-mode "
         "sensitivities";
    run.warnings.push_back(w.str());
    if (log) log(w.str());
  }
  run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return run;
}

}  // namespace tmdfe::study
