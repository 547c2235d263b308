/// \file `type: identify`: measured record → flat-top amplitude spectra → receptance of the
/// model at the sensor rows → inverse::identify per line → dominant tones.
#include <chrono>
#include <cmath>
#include <numbers>
#include <sstream>

#include "signal/spectrum.h"
#include "study/analyses/run_measure.h"

namespace tmdfe::study {

namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;
using solver::ComplexMatrix;

inverse::Regularisation regularisation(const std::string& method) {
  if (method == "l_curve") return inverse::Regularisation::l_curve;
  if (method == "none") return inverse::Regularisation::none;
  if (method == "fixed") return inverse::Regularisation::fixed;
  return inverse::Regularisation::gcv;
}

/// (iω)^k for a channel quantity (k = 0 displacement, 1 velocity, 2 acceleration).
Complex omega_power(double omega, OutputDef::Quantity q) {
  const int k = static_cast<int>(q);
  return std::pow(Complex(0, omega), k);
}

/// Receptance from the identified load components to the sensors, per frequency, in the
/// sensors' quantities.
std::vector<ComplexMatrix> sensor_receptance(const MeasurementDef& meas,
                                             const IdentifyAnalysisDef& d,
                                             const std::vector<double>& freqs, const BuiltModel& m,
                                             const System& s) {
  const Matrix S = sensor_rows(meas.channels, m, s);
  const Matrix B = unit_load_shapes(resolve_node(m, d.at), d.directions, m, s);
  solver::DynamicSystem sys{s.K, s.M, s.C, s.Kh, SparseMatrix()};
  std::vector<ComplexMatrix> H = inverse::receptance(sys, S, B, freqs);
  for (std::size_t j = 0; j < freqs.size(); ++j) {
    const double omega = kTwoPi * freqs[j];
    // receptance gives displacement per unit load; the sensors see (iω)^k times it
    for (Index i = 0; i < H[j].rows(); ++i) {
      H[j].row(i) *= omega_power(omega, meas.channels[static_cast<std::size_t>(i)].quantity);
    }
  }
  return H;
}

/// Tones: peak lines of |f|, refined between lines. The identified forces cannot be refined
/// on their own: dividing by H(f) line by line bends the window's shape across its main
/// lobe (a biased offset, ~0.5° of phase here). The responses do have the exact flat-top
/// shape, so the channel that sees the tone most is refined (signal::refine_peak) and its
/// correction factor Â(f_tone)/Â_k applied to the force on the peak line k.
std::vector<inverse::Tone> dominant_tones(const IdentifyAnalysisDef& d,
                                           const inverse::LoadSpectrum& forces,
                                           const signal::Spectrum& spec,
                                           const std::vector<Index>& lines) {
  inverse::ToneOptions topt;
  topt.threshold = d.tone_threshold;
  topt.relative_threshold = d.tone_relative_threshold;
  std::vector<inverse::Tone> tones = inverse::dominant_tones(forces, topt);
  for (inverse::Tone& t : tones) {
    const Index k = lines[static_cast<std::size_t>(t.line)];
    if (k <= 1 || k + 1 >= spec.n_lines() - 1) continue;  // refine_peak needs both neighbours
    Index ch = 0;
    spec.values.row(k).cwiseAbs().maxCoeff(&ch);
    if (std::abs(spec.values(k, ch)) == 0) continue;
    const signal::Peak p = signal::refine_peak(spec, ch, k);
    const Complex f = forces.inputs(t.input, t.line) * (p.amplitude / spec.values(k, ch));
    t.frequency_hz = p.frequency;
    t.amplitude = std::abs(f);
    t.phase = std::arg(f);
  }
  return tones;
}

}  // namespace

IdentifyRun run_identify(const Case& c, const AnalysisDef& a, const MeasurementRecords& records,
                         const BuiltModel& m, const System& s, const Log& log) {
  const auto t0 = std::chrono::steady_clock::now();
  const IdentifyAnalysisDef& d = a.as<IdentifyAnalysisDef>();
  const MeasurementDef& meas = c.measurements.at(d.measurement);
  IdentifyRun run;
  run.name = a.name;
  run.measurement = d.measurement;
  run.point = d.at.name;
  run.directions = d.directions;
  run.method = d.method;
  run.n_channels = static_cast<Index>(meas.channels.size());

  // Flat-top: a tone between lines keeps its amplitude within 0.2 % on its peak line, and the
  // identification is linear per line, so the identified forces carry the same property.
  const signal::TimeHistory& th = measurement_record(records, d.measurement);
  const signal::Spectrum spec =
      signal::amplitude_spectrum(th, signal::WindowType::flat_top, signal::Detrend::mean);
  run.line_spacing_hz = th.sample_rate / static_cast<double>(th.n_samples());
  std::vector<Index> lines;
  std::vector<double> freqs;
  for (Index k = 1; k < spec.n_lines(); ++k) {
    const double f = spec.frequency(k);
    if (f >= d.f_min_hz && f <= d.f_max_hz) {
      lines.push_back(k);
      freqs.push_back(f);
    }
  }
  if (log) {
    std::ostringstream msg;
    msg << a.name << ": identifying " << d.directions.size() << " load components from "
        << meas.channels.size() << " channels on " << lines.size() << " lines ("
        << run.line_spacing_hz << " Hz apart), method " << d.method;
    log(msg.str());
  }

  const std::vector<ComplexMatrix> H = sensor_receptance(meas, d, freqs, m, s);
  ComplexMatrix Y(run.n_channels, static_cast<Index>(lines.size()));
  for (std::size_t j = 0; j < lines.size(); ++j) {
    Y.col(static_cast<Index>(j)) = spec.values.row(lines[j]).transpose();
  }

  inverse::IdentificationOptions opt;
  opt.method = regularisation(d.method);
  opt.lambda = d.lambda;
  if (!d.noise.empty()) {
    opt.channel_weights.resize(run.n_channels);
    for (Index i = 0; i < run.n_channels; ++i) {
      const double sigma = d.noise[static_cast<std::size_t>(i)];
      opt.channel_weights(i) = sigma > 0 ? 1.0 / sigma : 1.0;
    }
  }
  run.spectrum = inverse::identify(freqs, H, Y, opt);

  run.tones = dominant_tones(d, run.spectrum, spec, lines);
  run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (log) {
    std::ostringstream msg;
    msg << a.name << ": " << run.tones.size() << " dominant tones in " << run.seconds << " s";
    log(msg.str());
  }
  return run;
}

}  // namespace tmdfe::study
