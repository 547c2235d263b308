#include "study/run_case.h"

#include <chrono>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "fem/mass_element.h"
#include "solver/cholmod_solver.h"
#include "study/parameters.h"

namespace tmdfe::study {

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

/// The case-file position of the node owning a reduced DOF, as an InputError.
[[noreturn]] void mechanism_error(const BuiltModel& m, const System& s, Index reduced_dof,
                                  const std::string& detail) {
  const Index g = s.constraints.full_dof(reduced_dof);
  const Index node = g / fem::kDofsPerNode;
  const NodeOrigin& o = m.origins[node];
  throw InputError(o.where, o.key_path,
                   "the model has a mechanism: " + detail + " at DOF " +
                       std::to_string(reduced_dof) + " (" + m.model.dof_label(g) +
                       "); check supports, mounts and rigid links, or set "
                       "allow_rigid_modes: true for a free structure");
}

}  // namespace

MassProperties mass_properties(const fem::Model& model, const fem::GlobalMatrices& g,
                               const fem::Constraints& con, const SparseMatrix& M_r) {
  MassProperties p;
  const Matrix R0 = fem::rigid_body_modes(model.mesh, Vec3::Zero());
  const Mat6 m0 = R0.transpose() * (g.M * R0);
  p.mass = m0(0, 0);
  if (p.mass > 0) {
    // lower-left block of Rᵀ M R about the origin is m·skew(c)
    const Mat3 mS = m0.block<3, 3>(3, 0);
    p.centre = Vec3(mS(2, 1), mS(0, 2), mS(1, 0)) / p.mass;
  }
  const Matrix R = fem::rigid_body_modes(model.mesh, p.centre);
  p.rigid_mass = R.transpose() * (g.M * R);
  const Matrix Rr = con.restrict(R);
  p.free_mass = (Rr.transpose() * (M_r * Rr)).diagonal();
  return p;
}

System reduced_system(const Case& c, const fem::Model& model, fem::Constraints constraints) {
  System s{fem::assemble(model), std::move(constraints), {}, {}, {}, {}, {}, {}, 0.0};
  s.K = s.constraints.reduce(s.full.K);
  s.M = s.constraints.reduce(s.full.M);
  s.C = s.constraints.reduce(s.full.C);
  if (c.rayleigh.alpha != 0 || c.rayleigh.beta != 0) {
    s.C += c.rayleigh.alpha * s.M + c.rayleigh.beta * s.K;
  }
  s.Kh = s.constraints.reduce(s.full.Kh);
  s.G = s.constraints.reduce(s.full.G);
  s.mass = mass_properties(model, s.full, s.constraints, s.M);
  return s;
}

System build_system(const Case& c, const BuiltModel& m) {
  const auto t0 = std::chrono::steady_clock::now();
  System s = reduced_system(c, m.model, fem::Constraints(m.model));
  if (s.K.rows() == 0) {
    throw InputError(SourceLocation{c.file}, "model", "no free degrees of freedom are left");
  }

  bool need_pd = false;
  for (const AnalysisDef& a : c.analyses) need_pd |= !a.modal.allow_rigid_modes;
  if (need_pd) {
    solver::CholmodSolver chol(solver::FactorKind::supernodal_llt);
    chol.analyze_pattern(s.K);
    const auto st = chol.factorize(s.K);
    if (st == solver::FactorStatus::not_positive_definite) {
      mechanism_error(m, s, chol.failed_column(), "K is not positive definite");
    } else if (st != solver::FactorStatus::success) {
      throw NumericalError("CHOLMOD could not factorise K (out of memory or internal failure)");
    }
  }
  s.seconds = seconds_since(t0);
  return s;
}

RunResults run_analyses(const Case& c, const BuiltModel& m, const System& s, const Log& log) {
  RunResults out;
  // A mode below this frequency (SI: 1e-4 Hz, a period of hours) has no elastic energy to
  // speak of: a rigid-body or mechanism mode that the LLᵀ check of K let through at rounding
  // level. (A ratio to a diagonal-based eigenvalue scale would flag the lowest modes of
  // finely meshed slender structures.)
  constexpr double kZeroEnergyHz = 1e-4;
  const Matrix R = fem::rigid_body_modes(m.model.mesh, s.mass.centre);
  const Matrix Rr = s.constraints.restrict(R);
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
    const auto t0 = std::chrono::steady_clock::now();
    solver::ModalOptions opt;
    opt.n_modes = a.modal.modes;
    if (a.modal.band_hz) {
      opt.band_hz_min = (*a.modal.band_hz)[0];
      opt.band_hz_max = (*a.modal.band_hz)[1];
    }
    if (a.modal.shift_hz) {
      const double w = 2.0 * M_PI * *a.modal.shift_hz;
      opt.shift = w * w;
    }
    if (log) {
      std::ostringstream msg;
      msg << a.name << ": " << s.K.rows() << " free DOF, ";
      if (a.modal.band_hz) {
        msg << "all modes in " << opt.band_hz_min << "–" << opt.band_hz_max << " Hz";
      } else {
        msg << "lowest " << opt.n_modes << " modes";
      }
      log(msg.str());
    }
    ModalRun run;
    run.name = a.name;
    run.result = solver::solve_modes(s.K, s.M, opt);
    const solver::ModalResult& r = run.result;
    switch (r.status) {
      case solver::ModalStatus::success: break;
      case solver::ModalStatus::factorization_failed:
        if (r.failed_dof >= 0) mechanism_error(m, s, r.failed_dof, "K − σM is singular");
        throw NumericalError(a.name + ": " + r.message);
      case solver::ModalStatus::not_converged:
        throw NumericalError(a.name + ": eigensolver did not converge: " + r.message);
      case solver::ModalStatus::missed_modes:
        throw NumericalError(a.name + ": Sturm check failed: " + r.message);
    }
    if (!a.modal.allow_rigid_modes) {
      for (Index i = 0; i < r.eigenvalues.size(); ++i) {
        if (std::abs(r.frequencies_hz(i)) < kZeroEnergyHz) {
          Index dof = 0;
          r.modes.col(i).cwiseAbs().maxCoeff(&dof);
          mechanism_error(m, s, dof,
                          "mode " + std::to_string(i + 1) + " has zero energy (f ≈ " +
                              std::to_string(r.frequencies_hz(i)) + " Hz) and moves most");
        }
      }
    }
    run.modes_full = s.constraints.expand(r.modes);
    run.participation = solver::participation_factors(r.modes, s.M, Rr);
    run.effective_mass = run.participation.cwiseAbs2();
    run.seconds = seconds_since(t0);
    if (log) {
      std::ostringstream msg;
      msg << a.name << ": " << r.eigenvalues.size() << " modes in " << run.seconds
          << " s, Sturm check " << r.sturm_count << " = " << r.sturm_expected;
      log(msg.str());
    }
    out.modal.push_back(std::move(run));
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
