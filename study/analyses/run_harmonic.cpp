#include "study/analyses/run_harmonic.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>
#include <sstream>

#include "common/format.h"
#include "common/progress.h"
#include "solver/complex_modes.h"
#include "solver/frequency_grid.h"
#include "solver/harmonic_driver.h"
#include "solver/self_checks.h"

namespace tmdfe::study {

namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

/// Selection rows: output channel → reduced DOFs (the row of T of the channel's DOF).
SparseMatrix selection(const std::vector<Index>& full_dofs, const SparseMatrix& T) {
  const Eigen::SparseMatrix<double, Eigen::RowMajor, Index> Tr(T);
  std::vector<Triplet> t;
  for (std::size_t i = 0; i < full_dofs.size(); ++i) {
    for (decltype(Tr)::InnerIterator it(Tr, full_dofs[i]); it; ++it) {
      t.emplace_back(static_cast<Index>(i), it.col(), it.value());
    }
  }
  SparseMatrix S(static_cast<Index>(full_dofs.size()), T.cols());
  S.setFromTriplets(t.begin(), t.end());
  return S;
}

Complex to_quantity(Complex u, double omega, OutputDef::Quantity q) {
  switch (q) {
    case OutputDef::Quantity::displacement: return u;
    case OutputDef::Quantity::velocity: return Complex(0, omega) * u;
    case OutputDef::Quantity::acceleration: return -omega * omega * u;
  }
  return u;
}

/// RMS of |x(f)| over [f1, f2]: √(∫|x|² df / (f2 − f1)) by the trapezoid rule on the grid.
double band_rms(const std::vector<double>& f, const std::vector<Complex>& x, double f1,
                double f2) {
  double integral = 0;
  for (std::size_t i = 0; i + 1 < f.size(); ++i) {
    const double a = std::max(f[i], f1), b = std::min(f[i + 1], f2);
    if (b <= a) continue;
    // linear interpolation of |x|² inside the interval
    auto at = [&](double g) {
      const double w = (g - f[i]) / (f[i + 1] - f[i]);
      return (1 - w) * std::norm(x[i]) + w * std::norm(x[i + 1]);
    };
    integral += 0.5 * (at(a) + at(b)) * (b - a);
  }
  return std::sqrt(integral / (f2 - f1));
}

/// Load shapes for modal truncation augmentation (Dickens et al. 1997): unit loads on every
/// DOF of the loaded points and of the discrete dashpots' nodes, in reduced coordinates, so
/// the static response to the loads and to the dashpot forces lies in the modal basis.
Matrix augmentation_shapes(const fem::HarmonicLoads& loads, const fem::BaseExcitation& base,
                           const BuiltModel& m, const System& s) {
  std::vector<Index> nodes = loads.point_nodes();
  for (const fem::Spring& sp : m.model.springs) {
    if (sp.c.isZero() && sp.loss_factor == 0) continue;
    nodes.push_back(sp.n1);
    if (sp.n2 >= 0) nodes.push_back(sp.n2);
  }
  std::sort(nodes.begin(), nodes.end());
  nodes.erase(std::unique(nodes.begin(), nodes.end()), nodes.end());
  Matrix unit = Matrix::Zero(m.model.n_dofs(), fem::kDofsPerNode * static_cast<Index>(nodes.size()));
  for (std::size_t i = 0; i < nodes.size(); ++i)
    for (int d = 0; d < fem::kDofsPerNode; ++d)
      unit(fem::dof_index(nodes[i], d), fem::kDofsPerNode * static_cast<Index>(i) + d) = 1.0;
  const Matrix point_shapes = s.constraints.reduce_rhs(unit);
  if (base.empty()) return point_shapes;
  const Matrix base_shapes = base.load_shapes();
  Matrix out(point_shapes.rows(), point_shapes.cols() + base_shapes.cols());
  out << point_shapes, base_shapes;
  return out;
}

solver::HarmonicMethod method_of(HarmonicAnalysisDef::Method m) {
  switch (m) {
    case HarmonicAnalysisDef::Method::direct: return solver::HarmonicMethod::direct;
    case HarmonicAnalysisDef::Method::modal: return solver::HarmonicMethod::modal;
    case HarmonicAnalysisDef::Method::automatic: break;
  }
  return solver::HarmonicMethod::automatic;
}

solver::HarmonicDriverOptions driver_options(const HarmonicAnalysisDef& h, double spin) {
  solver::HarmonicDriverOptions o;
  o.method = method_of(h.method);
  o.n_frequencies = h.points;
  o.f_max_hz = h.f_max_hz;
  o.modes = h.modes;
  o.modes_for_grid = h.resonance_points > 0;
  o.modal_damping = h.modal_damping;
  o.spin = spin;
  return o;
}

/// The complex modes of the modally reduced system at the analysis' spin; whirl is judged on
/// the first rotor's two rotations normal to its spin axis.
std::vector<DampedMode> damped_modes(const solver::DynamicSystem& sys,
                                     const solver::ModalResult& modes, double spin,
                                     double modal_damping, const BuiltModel& m, const System& s) {
  solver::WhirlOptions whirl;
  bool judge = false;
  if (spin != 0.0 && !m.model.rotors.empty()) {
    const fem::Rotor& r = m.model.rotors.front();
    Index axis = 0;
    r.axis.cwiseAbs().maxCoeff(&axis);
    const int rot_a = 3 + static_cast<int>((axis + 1) % 3);
    const int rot_b = 3 + static_cast<int>((axis + 2) % 3);
    for (Index i = 0; i < s.constraints.n_reduced(); ++i) {
      if (s.constraints.full_dof(i) == fem::dof_index(r.node, rot_a)) whirl.dof_a = i;
      if (s.constraints.full_dof(i) == fem::dof_index(r.node, rot_b)) whirl.dof_b = i;
    }
    judge = whirl.dof_a >= 0 && whirl.dof_b >= 0;
  }
  Vector zeta;
  if (modal_damping > 0) zeta = Vector::Constant(modes.eigenvalues.size(), modal_damping);
  std::vector<DampedMode> out;
  for (const auto& cm : solver::complex_modes(sys, modes.modes, modes.eigenvalues, spin,
                                              judge ? &whirl : nullptr, zeta)) {
    out.push_back({cm.frequency_hz, cm.damping_ratio, cm.whirl});
  }
  return out;
}

/// The grid of frequency_hz, with points clustered at the resonances in the band (when modes
/// were computed) and the `include` frequencies, sorted and unique.
std::vector<double> grid(const HarmonicAnalysisDef& h, const solver::ModalResult& modes) {
  std::vector<double> resonances;
  for (Index i = 0; i < modes.frequencies_hz.size(); ++i) {
    const double f = modes.frequencies_hz(i);
    if (f >= h.f_min_hz && f <= h.f_max_hz) resonances.push_back(f);
  }
  std::vector<double> out =
      solver::frequency_grid(h.f_min_hz, h.f_max_hz, h.points, h.log_spacing, resonances,
                             h.resonance_points, std::max(h.modal_damping, 0.01));
  for (double f : h.extra_hz) out.push_back(f);
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

/// The output channels of `h` and their selection rows S (reduced coordinates).
SparseMatrix output_channels(const HarmonicAnalysisDef& h, const BuiltModel& m, const System& s,
                             HarmonicRun& run, std::vector<Index>& dofs) {
  for (const OutputDef& o : h.outputs) {
    const Index node = resolve_node(m, o.at);
    for (int d : o.directions) {
      run.channels.push_back({o.at.name, d, o.quantity, {}, -1, 0, 0, o.relative});
      dofs.push_back(fem::dof_index(node, d));
    }
  }
  return selection(dofs, s.constraints.T());
}

/// Base motion: the solution's part of a channel's displacement (Y = S q) plus the motion
/// the solution leaves out (the base's rigid motion under uniform motion, the moving
/// supports otherwise), minus the base's rigid motion for a relative channel.
void add_base_motion(const fem::BaseExcitation& base, const std::vector<Index>& dofs,
                     const HarmonicRun& run, solver::ComplexMatrix& Y) {
  if (base.empty()) return;
  for (std::size_t k = 0; k < run.frequencies_hz.size(); ++k) {
    const double omega = kTwoPi * run.frequencies_hz[k];
    const Eigen::VectorXcd offset = base.absolute_offset(omega);
    const Eigen::VectorXcd rigid = base.rigid_motion(omega);
    for (std::size_t j = 0; j < dofs.size(); ++j) {
      const Index d = dofs[j];
      Y(static_cast<Index>(j), static_cast<Index>(k)) +=
          offset(d) - (run.channels[j].relative ? rigid(d) : Complex(0));
    }
  }
}

/// Each channel's values from the displacements Y (channel × frequency), its peak and its
/// band RMS over the grid.
void summarise(HarmonicRun& run, const solver::ComplexMatrix& Y, const HarmonicAnalysisDef& h) {
  const std::size_t nf = run.frequencies_hz.size();
  for (std::size_t j = 0; j < run.channels.size(); ++j) {
    HarmonicChannel& ch = run.channels[j];
    ch.values.resize(nf);
    for (std::size_t k = 0; k < nf; ++k) {
      ch.values[k] = to_quantity(Y(static_cast<Index>(j), static_cast<Index>(k)),
                                 kTwoPi * run.frequencies_hz[k], ch.quantity);
    }
  }
  for (auto& ch : run.channels) {
    for (std::size_t k = 0; k < nf; ++k) {
      if (std::abs(ch.values[k]) > ch.peak) {
        ch.peak = std::abs(ch.values[k]);
        ch.peak_hz = run.frequencies_hz[k];
      }
    }
    if (h.rms_band_hz) {
      ch.rms_band =
          band_rms(run.frequencies_hz, ch.values, (*h.rms_band_hz)[0], (*h.rms_band_hz)[1]);
    }
  }
}

[[noreturn]] void throw_singular(const std::string& name, double f_hz) {
  std::ostringstream msg;
  msg << name << ": the dynamic stiffness D(ω) is singular at " << f_hz
      << " Hz (an undamped resonance on a grid point?); add damping or move the grid";
  throw NumericalError(msg.str());
}

}  // namespace

const char* direction_name(int d) {
  static const char* names[] = {"x", "y", "z", "rx", "ry", "rz"};
  return (d >= 0 && d < 6) ? names[d] : "?";
}

namespace {

/// The backward error of the solution at the first, middle and last grid frequency, with a
/// warning above the tolerance: kBackwardErrorTolerance for the direct method, the modal
/// check tolerance for the modal one (its residual includes the truncation).
void self_check(HarmonicRun& run, solver::HarmonicDriver& driver, const solver::DynamicSystem& sys,
                double spin, const solver::HarmonicLoadFunction& F) {
  const std::vector<double>& f = run.frequencies_hz;
  if (f.empty()) return;
  std::vector<double> at{f.front()};
  for (double x : {f[f.size() / 2], f.back()}) {
    if (x != at.back()) at.push_back(x);
  }
  run.backward_error_tolerance =
      run.method == "direct" ? solver::kBackwardErrorTolerance : solver::kModalTolerance;
  for (const solver::BackwardError& e : solver::harmonic_backward_errors(driver, sys, spin, F, at)) {
    run.backward_errors.emplace_back(e.frequency_hz, e.value);
    if (!(e.value <= run.backward_error_tolerance)) {
      std::ostringstream msg;
      msg << "the " << run.method << " solution at " << e.frequency_hz
          << " Hz has backward error " << e.value << ", above " << run.backward_error_tolerance;
      run.warnings.push_back(msg.str());
    }
  }
}

}  // namespace

HarmonicRun run_harmonic(const Case& c, const AnalysisDef& a, const BuiltModel& m,
                         const System& s, const Log& log) {
  const auto t0 = std::chrono::steady_clock::now();
  const HarmonicAnalysisDef& h = a.as<HarmonicAnalysisDef>();
  HarmonicRun run;
  run.name = a.name;
  run.spin_hz = h.spin_hz.value_or(0.0);
  const double spin = kTwoPi * run.spin_hz;

  solver::DynamicSystem sys{s.K, s.M, s.C, s.Kh, s.G};
  if (run.spin_hz == 0.0) sys.G = SparseMatrix();
  solver::HarmonicDriver driver(sys, driver_options(h, spin));

  // Modes: needed for the modal method and for clustering grid points at resonances.
  if (driver.needs_modes()) {
    if (log) {
      log(a.name + ": computing modes for the " +
          (driver.modal_wanted() ? "modal method" : "grid"));
    }
    const solver::ModalResult& modes = [&]() -> const solver::ModalResult& {
      progress::Task task(std::string("eigen solve for the ") +
                          (driver.modal_wanted() ? "modal method" : "grid"));
      return driver.compute_modes();
    }();
    if (modes.status != solver::ModalStatus::success) {
      throw NumericalError(a.name + ": modal solve failed: " + modes.message);
    }
    if (modes.eigenvalues.size() > 0) {
      run.damped_modes = damped_modes(sys, modes, spin, h.modal_damping, m, s);
    }
  }
  run.frequencies_hz = grid(h, driver.modes());
  run.include_hz = h.extra_hz;

  std::vector<Index> channel_dofs;
  const SparseMatrix S = output_channels(h, m, s, run, channel_dofs);
  const SparseMatrix Tt = s.constraints.T().transpose();
  const fem::HarmonicLoads loads = resolve_loads(c, h.loads, m);
  const fem::BaseExcitation base = resolve_base_motion(c, h.loads, m, s);
  const solver::HarmonicLoadFunction F = [&](double omega) -> Eigen::VectorXcd {
    Eigen::VectorXcd f = Tt * loads.at(omega);
    if (!base.empty()) f += base.reduced_load(omega, spin);
    return f;
  };

  const Matrix shapes = driver.modal_wanted() ? augmentation_shapes(loads, base, m, s) : Matrix();
  {
    progress::Task task(driver.modal_wanted() ? "checking the modal method against direct"
                                              : "setting up the direct method");
    if (driver.choose_method(shapes, run.frequencies_hz, S, F) !=
        solver::HarmonicStatus::success) {
      throw_singular(a.name, driver.failed_hz());
    }
  }
  run.method = driver.method();
  run.method_reason = driver.method_reason();
  run.modal_check_error = driver.modal_check_error();
  run.modes_used = driver.modes_used();
  run.static_correction = driver.static_correction();
  run.augmentation_vectors = driver.augmentation_vectors();

  const std::size_t nf = run.frequencies_hz.size();
  solver::ComplexMatrix Y;
  {
    progress::Task sweep(run.method + " sweep, frequency", static_cast<Index>(nf));
    const auto step = [&](std::size_t done, std::size_t) {
      sweep.update(static_cast<Index>(done),
                   format_number(run.frequencies_hz[done - 1], 4) + " Hz");
    };
    if (driver.sweep(run.frequencies_hz, S, F, Y, step) != solver::HarmonicStatus::success) {
      throw_singular(a.name, driver.failed_hz());
    }
  }
  add_base_motion(base, channel_dofs, run, Y);
  summarise(run, Y, h);
  self_check(run, driver, sys, spin, F);
  for (double f : h.ods_hz) {
    Eigen::VectorXcd q;
    if (driver.solve_direct(f, F, q) != solver::HarmonicStatus::success) {
      throw_singular(a.name, driver.failed_hz());
    }
    Eigen::VectorXcd u = s.constraints.T() * q;
    if (!base.empty()) u += base.absolute_offset(kTwoPi * f);
    run.ods.push_back({f, u});
  }
  run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (log) {
    std::ostringstream msg;
    msg << a.name << ": " << nf << " frequencies by the " << run.method << " method in "
        << run.seconds << " s";
    log(msg.str());
  }
  return run;
}

}  // namespace tmdfe::study
