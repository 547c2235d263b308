/// \file `type: simulate` and the shared sensor/load-shape helpers of the measurement analyses.
#include <chrono>
#include <cmath>
#include <numbers>

#include "signal/synthesis.h"
#include "solver/harmonic_solver.h"
#include "study/analyses/run_measure.h"

namespace tmdfe::study {

namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

/// The record's channels, and its inputs: one per tone (unit amplitude: the tone's load
/// vector is its input shape), then x, y, z of each random force point (their PSDs).
signal::SynthesisOptions synthesis_options(const SimulateAnalysisDef& d,
                                           const MeasurementDef& meas) {
  const Index n_tones = static_cast<Index>(d.tones.size());
  const Index n_inputs = n_tones + 3 * static_cast<Index>(d.random.size());
  signal::SynthesisOptions opt;
  opt.sample_rate = meas.sample_rate;
  opt.duration = d.duration;
  for (const SensorDef& ch : meas.channels) {
    opt.names.push_back(ch.column);
    opt.quantities.push_back(static_cast<signal::Quantity>(static_cast<int>(ch.quantity)));
  }
  for (Index t = 0; t < n_tones; ++t) {
    signal::Tone tone;
    tone.frequency = d.tones[static_cast<std::size_t>(t)].frequency_hz;
    tone.amplitude = signal::ComplexVector::Zero(n_inputs);
    tone.amplitude(t) = 1.0;
    opt.tones.push_back(tone);
  }
  for (std::size_t r = 0; r < d.random.size(); ++r) {
    signal::RandomBand band;
    band.f_low = d.random[r].f_low_hz;
    band.f_high = d.random[r].f_high_hz;
    band.psd = Vector::Zero(n_inputs);
    band.psd.segment(n_tones + 3 * static_cast<Index>(r), 3) = d.random[r].psd;
    opt.random.push_back(band);
  }
  if (!d.noise.empty()) {
    opt.noise_rms = Eigen::Map<const Vector>(d.noise.data(), static_cast<Index>(d.noise.size()));
  }
  opt.seed = d.seed;
  return opt;
}

}  // namespace

Matrix sensor_rows(const std::vector<SensorDef>& channels, const BuiltModel& m, const System& s) {
  // Row of T of the channel's full DOF: its motion in reduced coordinates (exact for points
  // tied rigidly to a body).
  const Eigen::SparseMatrix<double, Eigen::RowMajor, Index> Tr(s.constraints.T());
  Matrix S = Matrix::Zero(static_cast<Index>(channels.size()), Tr.cols());
  for (std::size_t i = 0; i < channels.size(); ++i) {
    const Index dof = fem::dof_index(resolve_node(m, channels[i].at), channels[i].direction);
    for (decltype(Tr)::InnerIterator it(Tr, dof); it; ++it) {
      S(static_cast<Index>(i), it.col()) = it.value();
    }
  }
  return S;
}

Matrix unit_load_shapes(Index node, const std::vector<int>& directions, const BuiltModel& m,
                        const System& s) {
  Matrix unit = Matrix::Zero(m.model.n_dofs(), static_cast<Index>(directions.size()));
  for (std::size_t j = 0; j < directions.size(); ++j) {
    unit(fem::dof_index(node, directions[j]), static_cast<Index>(j)) = 1.0;
  }
  return s.constraints.reduce_rhs(unit);
}

SimulateRun run_simulate(const Case& c, const AnalysisDef& a, const BuiltModel& m, const System& s,
                         const Log& log) {
  const auto t0 = std::chrono::steady_clock::now();
  const SimulateAnalysisDef& d = a.as<SimulateAnalysisDef>();
  const MeasurementDef& meas = c.measurements.at(d.measurement);
  SimulateRun run;
  run.name = a.name;
  run.measurement = d.measurement;
  run.file = meas.file;

  // Inputs: one per tone (its whole load vector at its frequency), then x, y, z of each
  // random force point.
  const Index n_tones = static_cast<Index>(d.tones.size());
  const Index n_inputs = n_tones + 3 * static_cast<Index>(d.random.size());
  solver::ComplexMatrix B = solver::ComplexMatrix::Zero(s.K.rows(), n_inputs);
  const SparseMatrix Tt = s.constraints.T().transpose();
  for (Index t = 0; t < n_tones; ++t) {
    const auto& tone = d.tones[static_cast<std::size_t>(t)];
    B.col(t) = Tt * resolve_loads(c, tone.loads, m).at(kTwoPi * tone.frequency_hz);
  }
  for (std::size_t r = 0; r < d.random.size(); ++r) {
    const Matrix shapes = unit_load_shapes(resolve_node(m, d.random[r].at), {0, 1, 2}, m, s);
    B.middleCols(n_tones + 3 * static_cast<Index>(r), 3) = shapes.cast<Complex>();
  }
  const Matrix S = sensor_rows(meas.channels, m, s);

  solver::DynamicSystem sys{s.K, s.M, s.C, s.Kh, SparseMatrix()};
  solver::DirectHarmonicSolver direct(sys);
  Index n_solves = 0;
  const signal::TransferFunction h = [&](double f) -> signal::ComplexMatrix {
    solver::ComplexMatrix Q;
    if (direct.solve(kTwoPi * f, 0.0, B, Q) != solver::HarmonicStatus::success) {
      throw NumericalError(a.name + ": the dynamic stiffness D(ω) is singular at " +
                           std::to_string(f) + " Hz; add damping");
    }
    ++n_solves;
    return S.cast<Complex>() * Q;
  };

  const signal::SynthesisOptions opt = synthesis_options(d, meas);
  if (log) {
    log(a.name + ": simulating " + std::to_string(meas.channels.size()) + " channels, " +
        std::to_string(d.duration) + " s at " + std::to_string(meas.sample_rate) + " Hz");
  }
  signal::TimeHistory th = signal::synthesize(h, opt);
  run.rms = (th.samples.colwise().squaredNorm() / static_cast<double>(th.n_samples()))
                .cwiseSqrt()
                .transpose();
  for (std::size_t i = 0; i < meas.channels.size(); ++i) {
    th.samples.col(static_cast<Index>(i)) /= meas.channels[i].scale;
  }
  run.record = std::move(th);
  run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (log) {
    log(a.name + ": " + std::to_string(run.record.n_samples()) + " samples, " +
        std::to_string(n_solves) + " harmonic solves in " + std::to_string(run.seconds) + " s");
  }
  return run;
}

}  // namespace tmdfe::study
