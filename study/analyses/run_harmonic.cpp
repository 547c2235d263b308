#include "study/analyses/run_harmonic.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>
#include <sstream>

#include "fem/loads.h"
#include "fem/mass_element.h"
#include "solver/complex_modes.h"
#include "solver/frequency_grid.h"
#include "solver/harmonic_solver.h"
#include "solver/modal_solver.h"

namespace tmdfe::study {

namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;
/// Above this many free DOF × frequency points the automatic choice prefers the modal method.
constexpr double kDirectWorkLimit = 2e7;
/// The modal method is accepted by the automatic choice when its error against the direct
/// solution at the check points stays below this (relative, max over outputs).
constexpr double kModalTolerance = 1e-3;

Complex phasor(double amplitude, double phase_deg) {
  return std::polar(amplitude, phase_deg * std::numbers::pi / 180.0);
}

/// Linear interpolation of a load table at f (zero outside its range).
std::array<Complex, 6> interpolate(const LoadDef& l, double f) {
  std::array<Complex, 6> v{};
  const auto& t = l.table_hz;
  if (t.empty() || f < t.front() || f > t.back()) return v;
  const auto it = std::lower_bound(t.begin(), t.end(), f);
  const std::size_t j = static_cast<std::size_t>(it - t.begin());
  if (j == 0 || t[j] == f) return l.table_values[j];
  const double w = (f - t[j - 1]) / (t[j] - t[j - 1]);
  for (int k = 0; k < 6; ++k) v[k] = (1 - w) * l.table_values[j - 1][k] + w * l.table_values[j][k];
  return v;
}

/// Unit vectors (u1, u2) with u1 × u2 = axis: u1 is global x projected normal to the axis
/// (global y when the axis is along x).
std::pair<Vec3, Vec3> plane_basis(const Vec3& axis) {
  Vec3 e = std::abs(axis.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
  Vec3 u1 = (e - e.dot(axis) * axis).normalized();
  return {u1, axis.cross(u1)};
}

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
Matrix augmentation_shapes(const Case& c, const HarmonicAnalysisDef& h, const BuiltModel& m,
                           const System& s) {
  std::vector<Index> nodes;
  for (const std::string& set : h.loads)
    for (const LoadDef& l : c.loads.at(set)) nodes.push_back(resolve_node(m, l.at));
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
  return s.constraints.reduce_rhs(unit);
}

}  // namespace

const char* direction_name(int d) {
  static const char* names[] = {"x", "y", "z", "rx", "ry", "rz"};
  return (d >= 0 && d < 6) ? names[d] : "?";
}

Eigen::VectorXcd load_vector(const Case& c, const std::vector<std::string>& sets,
                             const BuiltModel& m, double omega) {
  Eigen::VectorXcd f = Eigen::VectorXcd::Zero(m.model.n_dofs());
  const double f_hz = omega / kTwoPi;
  for (const std::string& name : sets) {
    for (const LoadDef& l : c.loads.at(name)) {
      if (l.kind == LoadDef::Kind::pressure) {
        // Uniform pressure phasor p e^{iφ} on the region's shells (consistent nodal loads).
        std::vector<double> p(m.model.shells.size(), 0.0);
        for (Index s : resolve_shells(m, l.on)) p[s] = l.pressure;
        f += phasor(1.0, l.phase_deg) * fem::pressure_load(m.model, p).cast<Complex>();
        continue;
      }
      const Index node = resolve_node(m, l.at);
      auto add = [&](int comp, Complex v) { f(fem::dof_index(node, comp)) += v; };
      switch (l.kind) {
        case LoadDef::Kind::force:
          for (int k = 0; k < 3; ++k) {
            add(k, phasor(l.force(k), l.force_phase_deg(k)));
            add(3 + k, phasor(l.moment(k), l.moment_phase_deg(k)));
          }
          break;
        case LoadDef::Kind::unbalance: {
          // F(t) = m e Ω² (u1 cos(Ωt + φ) + u2 sin(Ωt + φ)) = Re{m e Ω² e^{iφ}(u1 − i u2) e^{iΩt}}
          const auto [u1, u2] = plane_basis(l.axis.normalized());
          const Complex a = phasor(l.mass_eccentricity * omega * omega, l.phase_deg);
          for (int k = 0; k < 3; ++k) add(k, a * Complex(u1(k), -u2(k)));
          break;
        }
        case LoadDef::Kind::spectrum: {
          const auto v = interpolate(l, f_hz);
          for (int k = 0; k < 6; ++k) add(k, v[k]);
          break;
        }
        case LoadDef::Kind::pressure: break;  // handled above
      }
    }
  }
  return f;
}

HarmonicRun run_harmonic(const Case& c, const AnalysisDef& a, const BuiltModel& m,
                         const System& s, const Log& log) {
  const auto t0 = std::chrono::steady_clock::now();
  const HarmonicAnalysisDef& h = a.harmonic;
  HarmonicRun run;
  run.name = a.name;
  run.spin_hz = h.spin_hz.value_or(0.0);
  const double spin = kTwoPi * run.spin_hz;
  const Index n = s.K.rows();

  solver::DynamicSystem sys{s.K, s.M, s.C, s.Kh, s.G};
  if (run.spin_hz == 0.0) sys.G = SparseMatrix();

  // Modes: needed for the modal method and for clustering grid points at resonances.
  const bool want_modal = h.method == HarmonicAnalysisDef::Method::modal ||
                          (h.method == HarmonicAnalysisDef::Method::automatic &&
                           double(n) * h.points > kDirectWorkLimit);
  solver::ModalResult modes;
  if (want_modal || h.resonance_points > 0) {
    solver::ModalOptions mo;
    if (h.modes > 0) {
      mo.n_modes = std::min<int>(h.modes, static_cast<int>(n) - 1);
    } else {
      // every mode up to twice the top of the band (the static correction covers the rest)
      mo.band_hz_min = 0.0;
      mo.band_hz_max = 2.0 * h.f_max_hz;
    }
    if (log) log(a.name + ": computing modes for the " + (want_modal ? "modal method" : "grid"));
    modes = solver::solve_modes(s.K, s.M, mo);
    if (modes.status != solver::ModalStatus::success) {
      throw NumericalError(a.name + ": modal solve failed: " + modes.message);
    }
  }

  if (modes.eigenvalues.size() > 0) {
    // Whirl is judged on the first rotor's two rotations normal to its spin axis.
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
    if (h.modal_damping > 0) zeta = Vector::Constant(modes.eigenvalues.size(), h.modal_damping);
    for (const auto& cm : solver::complex_modes(sys, modes.modes, modes.eigenvalues, spin,
                                                judge ? &whirl : nullptr, zeta)) {
      run.damped_modes.push_back({cm.frequency_hz, cm.damping_ratio, cm.whirl});
    }
  }

  std::vector<double> resonances;
  for (Index i = 0; i < modes.frequencies_hz.size(); ++i) {
    const double f = modes.frequencies_hz(i);
    if (f >= h.f_min_hz && f <= h.f_max_hz) resonances.push_back(f);
  }
  run.frequencies_hz = solver::frequency_grid(h.f_min_hz, h.f_max_hz, h.points, h.log_spacing,
                                              resonances, h.resonance_points,
                                              std::max(h.modal_damping, 0.01));
  for (double f : h.extra_hz) run.frequencies_hz.push_back(f);
  run.include_hz = h.extra_hz;
  std::sort(run.frequencies_hz.begin(), run.frequencies_hz.end());
  run.frequencies_hz.erase(std::unique(run.frequencies_hz.begin(), run.frequencies_hz.end()),
                           run.frequencies_hz.end());

  // Output channels and their selection rows.
  std::vector<Index> dofs;
  for (const OutputDef& o : h.outputs) {
    const Index node = resolve_node(m, o.at);
    for (int d : o.directions) {
      run.channels.push_back({o.at.name, d, o.quantity, {}, -1, 0, 0});
      dofs.push_back(fem::dof_index(node, d));
    }
  }
  const SparseMatrix S = selection(dofs, s.constraints.T());
  const SparseMatrix Tt = s.constraints.T().transpose();

  std::unique_ptr<solver::DirectHarmonicSolver> direct;
  std::unique_ptr<solver::ModalHarmonicSolver> modal;
  auto make_direct = [&] {
    if (!direct) direct = std::make_unique<solver::DirectHarmonicSolver>(sys);
  };
  if (want_modal) {
    solver::ModalHarmonicOptions opt;
    if (h.modal_damping > 0) {
      opt.modal_damping_ratios = Vector::Constant(modes.eigenvalues.size(), h.modal_damping);
    }
    opt.load_shapes = augmentation_shapes(c, h, m, s);
    modal = std::make_unique<solver::ModalHarmonicSolver>(sys, modes.modes, modes.eigenvalues, opt);
    run.method = "modal";
    run.modes_used = static_cast<int>(modes.eigenvalues.size());
    run.static_correction = modal->augmented() || modal->static_correction_active();
    run.augmentation_vectors = static_cast<int>(modal->n_augmentation_vectors());
  } else {
    make_direct();
    run.method = "direct";
  }

  auto solve_at = [&](double f_hz, bool use_modal, Eigen::VectorXcd& q) {
    const double omega = kTwoPi * f_hz;
    const Eigen::VectorXcd F = Tt * load_vector(c, h.loads, m, omega);
    solver::ComplexMatrix Q;
    const auto st = use_modal ? modal->solve(omega, spin, F, Q) : direct->solve(omega, spin, F, Q);
    if (st != solver::HarmonicStatus::success) {
      std::ostringstream msg;
      msg << a.name << ": the dynamic stiffness D(ω) is singular at " << f_hz
          << " Hz (an undamped resonance on a grid point?); add damping or move the grid";
      throw NumericalError(msg.str());
    }
    q = Q.col(0);
  };

  // The automatic choice checks the modal method against the direct one at a few points.
  if (h.method == HarmonicAnalysisDef::Method::automatic && want_modal) {
    make_direct();
    double worst = 0;
    const std::size_t nf = run.frequencies_hz.size();
    for (std::size_t k : {nf / 5, nf / 2, (4 * nf) / 5}) {
      Eigen::VectorXcd qm, qd;
      solve_at(run.frequencies_hz[k], true, qm);
      solve_at(run.frequencies_hz[k], false, qd);
      const Eigen::VectorXcd ym = S * qm, yd = S * qd;
      worst = std::max(worst, (ym - yd).norm() / std::max(yd.norm(), 1e-300));
    }
    run.modal_check_error = worst;
    if (worst > kModalTolerance) {
      run.method = "direct";
      run.method_reason = "automatic: modal method error " + std::to_string(worst) +
                          " above tolerance " + std::to_string(kModalTolerance) +
                          " at the check points; direct solve used";
    } else {
      run.method_reason = "automatic: modal method (" + std::to_string(run.modes_used) +
                          " modes + " + std::to_string(run.augmentation_vectors) +
                          " static-residual vectors) checked against direct at 3 points, max relative error " +
                          std::to_string(worst);
    }
  } else if (h.method == HarmonicAnalysisDef::Method::automatic) {
    run.method_reason = "automatic: direct (exact for any damping; model small enough)";
  } else {
    run.method_reason = "requested";
  }
  const bool use_modal = run.method == "modal";

  const std::size_t nf = run.frequencies_hz.size();
  for (auto& ch : run.channels) ch.values.resize(nf);
  std::size_t next_report = nf / 10;
  for (std::size_t k = 0; k < nf; ++k) {
    Eigen::VectorXcd q;
    solve_at(run.frequencies_hz[k], use_modal, q);
    const Eigen::VectorXcd y = S * q;
    const double omega = kTwoPi * run.frequencies_hz[k];
    for (std::size_t j = 0; j < run.channels.size(); ++j) {
      run.channels[j].values[k] = to_quantity(y(j), omega, run.channels[j].quantity);
    }
    if (log && nf >= 200 && k + 1 >= next_report) {
      log(a.name + ": " + std::to_string(100 * (k + 1) / nf) + " % of " + std::to_string(nf) +
          " frequencies");
      next_report += nf / 10;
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
      ch.rms_band = band_rms(run.frequencies_hz, ch.values, (*h.rms_band_hz)[0], (*h.rms_band_hz)[1]);
    }
  }
  for (double f : h.ods_hz) {
    Eigen::VectorXcd q;
    make_direct();
    solve_at(f, false, q);
    run.ods.push_back({f, s.constraints.T() * q});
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
