#include "study/analyses/run_campbell.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>
#include <sstream>

#include "common/format.h"
#include "fem/mass_element.h"
#include "common/progress.h"
#include "solver/complex_modes.h"
#include "study/analyses/run_modal.h"

namespace tmdfe::study {

namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

/// The modal basis: a modal analysis of the case's system (lowest n, or a band).
ModalRun modal_basis(const AnalysisDef& a, const BuiltModel& m, const System& s, const Log& log) {
  const CampbellAnalysisDef& d = a.as<CampbellAnalysisDef>();
  ModalAnalysisDef md;
  md.modes = d.modes;
  md.band_hz = d.band_hz;
  const AnalysisDef modal{a.where, a.name, md};
  ModalRun basis = run_modal(modal, m, s, log);
  if (basis.result.eigenvalues.size() == 0) {
    throw input_error(d.band_where, d.band_path,
                      "no modes in [" + format_number((*d.band_hz)[0]) + ", " +
                          format_number((*d.band_hz)[1]) +
                          "] Hz; expected a band with at least one mode as the modal basis");
  }
  return basis;
}

/// G of one rotor, −J_p·skew(a) on its node's rotations, reduced: Tᵀ G T.
SparseMatrix rotor_gyroscopic(const fem::Rotor& r, const fem::Model& model, const System& s) {
  const Mat3 g = -r.polar_inertia * fem::skew(r.axis);
  std::vector<Triplet> t;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      if (g(i, j) != 0.0) {
        t.emplace_back(fem::dof_index(r.node, 3 + i), fem::dof_index(r.node, 3 + j), g(i, j));
      }
    }
  }
  SparseMatrix full(model.n_dofs(), model.n_dofs());
  full.setFromTriplets(t.begin(), t.end());
  return s.constraints.reduce(full);
}

/// Whirl planes on the rotor body's reference node (its CG): the translation and the rotation
/// along e₁ → e₂ (e₁ × e₂ = axis), in reduced coordinates through the constraint rows, scaled
/// by √m and √(eᵢᵀ I eᵢ) so that their sum is the body's share of a mode's kinetic energy.
solver::WhirlOptions whirl_options(const BodyDef& body, const Vec3& axis, Index node,
                                   const fem::Model& model, const System& s) {
  Index least = 0;
  axis.cwiseAbs().minCoeff(&least);
  const Vec3 c = Vec3::Unit(least);
  const Vec3 e1 = (c - c.dot(axis) * axis).normalized();
  const Vec3 e2 = axis.cross(e1);
  Matrix unit = Matrix::Zero(model.n_dofs(), 4);
  for (int k = 0; k < 3; ++k) {
    unit(fem::dof_index(node, k), 0) = std::sqrt(body.mass) * e1(k);
    unit(fem::dof_index(node, k), 1) = std::sqrt(body.mass) * e2(k);
    unit(fem::dof_index(node, 3 + k), 2) = std::sqrt(e1.dot(body.inertia * e1)) * e1(k);
    unit(fem::dof_index(node, 3 + k), 3) = std::sqrt(e2.dot(body.inertia * e2)) * e2(k);
  }
  const Matrix reduced = s.constraints.reduce_rhs(unit);
  solver::WhirlOptions w;
  w.planes.push_back({reduced.col(0), reduced.col(1)});
  w.planes.push_back({reduced.col(2), reduced.col(3)});
  // Below a 1e-6 share of its kinetic energy in the rotor body's motion normal to the axis,
  // a mode does not whirl the rotor (and its sense would be rounding noise).
  w.min_size = 1e-6;
  // An elliptic orbit of semi-axes a ≥ b has |Im(q_a q̄_b)| / ((|q_a|² + |q_b|²)/2) =
  // 2ab/(a² + b²): 0.02 is b/a ≈ 1 %. Flatter orbits (e.g. from non-proportional damping
  // alone) are planar, "none".
  w.tolerance = 0.02;
  return w;
}

const fem::Rotor& rotor_of(const BuiltModel& m, Index node, const std::string& body) {
  for (const fem::Rotor& r : m.model.rotors) {
    if (r.node == node) return r;
  }
  throw InternalError("run_campbell: body '" + body + "' has no rotor in the model");
}

void fill_curves(const solver::CampbellCurves& tracked, CampbellRun& run) {
  for (std::size_t i = 0; i < tracked.curves.size(); ++i) {
    CampbellCurve c;
    for (const solver::ComplexMode& mode : tracked.curves[i]) {
      c.frequency_hz.push_back(mode.frequency_hz);
      c.damping_ratio.push_back(mode.damping_ratio);
      c.whirl.push_back(mode.whirl);
    }
    c.min_tracking_mac = tracked.min_mac[i];
    if (c.min_tracking_mac < 0.5) {
      std::ostringstream msg;
      msg << "mode " << i + 1 << ": the MAC between consecutive speeds fell to "
          << format_number(c.min_tracking_mac, 3)
          << "; the curves may have swapped: use more speed points";
      run.warnings.push_back(msg.str());
    }
    run.curves.push_back(std::move(c));
  }
}

}  // namespace

const char* whirl_name(int whirl) {
  return whirl > 0 ? "forward" : whirl < 0 ? "backward" : "none";
}

CampbellRun run_campbell(const Case& c, const AnalysisDef& a, const BuiltModel& m, const System& s,
                         const Log& log) {
  const auto t0 = std::chrono::steady_clock::now();
  const CampbellAnalysisDef& d = a.as<CampbellAnalysisDef>();
  CampbellRun run;
  run.name = a.name;
  run.rotor_body = d.rotor_body;
  run.modal_damping = d.modal_damping;
  run.speeds_hz = d.speeds_hz;
  run.orders = d.excitation_orders;

  const auto body_it = std::find_if(c.bodies.begin(), c.bodies.end(),
                                    [&](const auto& b) { return b.first == d.rotor_body; });
  TMDFE_ASSERT(body_it != c.bodies.end());
  const Index node = resolve_node(m, PointRef{a.where, d.rotor_body});
  const fem::Rotor& rotor = rotor_of(m, node, d.rotor_body);
  run.polar_inertia = rotor.polar_inertia;
  run.axis = rotor.axis;

  const ModalRun basis = modal_basis(a, m, s, log);
  const solver::ModalResult& modes = basis.result;
  run.modes_used = static_cast<int>(modes.eigenvalues.size());
  run.basis_frequencies_hz.assign(modes.frequencies_hz.data(),
                                  modes.frequencies_hz.data() + modes.frequencies_hz.size());

  const solver::DynamicSystem sys{s.K, s.M, s.C, s.Kh, rotor_gyroscopic(rotor, m.model, s)};
  const solver::WhirlOptions whirl = whirl_options(body_it->second, rotor.axis, node, m.model, s);
  Vector zeta;
  if (d.modal_damping > 0) zeta = Vector::Constant(modes.eigenvalues.size(), d.modal_damping);
  const solver::ComplexModeSolver solver(sys, modes.modes, modes.eigenvalues, &whirl, zeta);

  std::vector<double> spins;
  for (const double f : d.speeds_hz) spins.push_back(kTwoPi * f);
  if (log) {
    log(a.name + ": complex modes of " + std::to_string(run.modes_used) + " modes at " +
        std::to_string(spins.size()) + " speeds of rotor '" + d.rotor_body + "'");
  }
  const solver::CampbellCurves tracked = [&] {
    progress::Task task("complex modes at " + std::to_string(spins.size()) + " speeds");
    return solver::track_modes(solver::campbell_table(solver, spins));
  }();
  fill_curves(tracked, run);

  for (const solver::CampbellCrossing& x :
       solver::crossings(tracked, d.excitation_orders, &solver)) {
    run.critical_speeds.push_back({x.order, static_cast<int>(x.curve), x.spin / kTwoPi,
                                   x.frequency_hz, x.damping_ratio, x.whirl, x.refined});
    if (!x.refined) {
      run.warnings.push_back("the critical speed of mode " + std::to_string(x.curve + 1) +
                             " at order " + format_number(x.order) +
                             " is interpolated between speeds (the mode could not be followed)");
    }
  }
  run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (log) {
    log(a.name + ": " + std::to_string(run.critical_speeds.size()) + " critical speeds in " +
        format_number(run.seconds, 3) + " s");
  }
  return run;
}

}  // namespace tmdfe::study
