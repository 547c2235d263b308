#include "study/analyses/run_modal.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>
#include <sstream>

#include "common/progress.h"
#include "solver/self_checks.h"

namespace tmdfe::study {

namespace {

/// The self-checks of a solved modal run: every mode's residual and the M-orthonormality
/// against their tolerances, and the Sturm count (a warning line each; the solver already
/// fails far worse ones).
void self_check(ModalRun& run, const System& s) {
  const solver::ModalResult& r = run.result;
  run.orthogonality_error = solver::mass_orthogonality_error(r.modes, s.M);
  const auto text = [](double v) {
    std::ostringstream o;
    o << v;
    return o.str();
  };
  for (Index i = 0; i < r.relative_residuals.size(); ++i) {
    if (!(r.relative_residuals(i) <= kResidualTolerance)) {
      run.warnings.push_back("mode " + std::to_string(i + 1) + " has relative residual " +
                             text(r.relative_residuals(i)) + ", above " +
                             text(kResidualTolerance));
    }
  }
  if (!(run.orthogonality_error <= solver::kOrthogonalityTolerance)) {
    run.warnings.push_back("the modes are M-orthonormal only to " + text(run.orthogonality_error) +
                           " (max |phi_i' M phi_j - delta_ij|), above " +
                           text(solver::kOrthogonalityTolerance));
  }
  if (r.sturm_count != r.sturm_expected) {
    run.warnings.push_back("the Sturm count " + std::to_string(r.sturm_count) +
                           " differs from the modes computed below its shift, " +
                           std::to_string(r.sturm_expected));
  }
}

/// The scale of the upper spectrum, median of K_ii/M_ii over the DOFs with both positive (as
/// the modal solver's λ_ref); 0 when there are none.
double lambda_ref(const SparseMatrix& K, const SparseMatrix& M) {
  const Vector k = K.diagonal(), m = M.diagonal();
  std::vector<double> ratio;
  ratio.reserve(static_cast<std::size_t>(k.size()));
  for (Index i = 0; i < k.size(); ++i) {
    if (k(i) > 0 && m(i) > 0) ratio.push_back(k(i) / m(i));
  }
  if (ratio.empty()) return 0.0;
  auto mid = ratio.begin() + static_cast<std::ptrdiff_t>(ratio.size() / 2);
  std::nth_element(ratio.begin(), mid, ratio.end());
  return *mid;
}

/// Without a separate LLᵀ of K (build_system skips it when this solve finds mechanisms
/// itself), a mechanism with mass is a mode whose λ is at the round-off level of shift-invert
/// about the automatic shift: the solver puts that at ε·λ_ref·O(10..100) and the lowest
/// elastic λ of fine beam and plate meshes at ~1e-10·λ_ref; measured: a pinned 400-element
/// beam's rigid rotation at λ = −2e-4 (−0.002 Hz, 2e-19·λ_ref), its first bending mode at
/// 1e-11·λ_ref. A computed λ ≤ 0 is always round-off (K is positive semi-definite).
bool zero_energy(double lambda, double lambda_scale) {
  constexpr double kRoundOff = 1e-13;
  return lambda <= kRoundOff * lambda_scale;
}

}  // namespace

ModalRun run_modal(const AnalysisDef& a, const BuiltModel& m, const System& s, const Log& log,
                   solver::DistributedSolver* backend) {
  // A mode below this frequency (SI: 1e-4 Hz, a period of hours) has no elastic energy to
  // speak of: a rigid-body or mechanism mode that the LLᵀ check of K let through at rounding
  // level. (A ratio to a diagonal-based eigenvalue scale would flag the lowest modes of
  // finely meshed slender structures.)
  constexpr double kZeroEnergyHz = 1e-4;
  const Matrix R = fem::rigid_body_modes(m.model.mesh, s.mass.centre);
  const Matrix Rr = s.constraints.restrict(R);
  const ModalAnalysisDef& d = a.as<ModalAnalysisDef>();
  const auto t0 = std::chrono::steady_clock::now();
  solver::ModalOptions opt;
  opt.n_modes = d.modes;
  if (d.band_hz) {
    opt.band_hz_min = (*d.band_hz)[0];
    opt.band_hz_max = (*d.band_hz)[1];
  }
  if (d.shift_hz) {
    const double w = 2.0 * std::numbers::pi * *d.shift_hz;
    opt.shift = w * w;
  }
  if (log) {
    std::ostringstream msg;
    msg << a.name << ": " << s.K.rows() << " free DOF, ";
    if (d.band_hz) {
      msg << "all modes in " << opt.band_hz_min << "–" << opt.band_hz_max << " Hz";
    } else {
      msg << "lowest " << opt.n_modes << " modes";
    }
    log(msg.str());
  }
  ModalRun run;
  run.name = a.name;
  {
    progress::Task task("eigen solve, " + std::to_string(s.K.rows()) + " free DOF" +
                        (backend ? ", " + backend->describe() : std::string()));
    run.result = backend ? backend->solve_modes(opt) : solver::solve_modes(s.K, s.M, opt);
  }
  progress::detail(a.name + ": " + run.result.method + ", " +
                   std::to_string(run.result.n_factorizations) + " factorisations, Sturm count " +
                   std::to_string(run.result.sturm_count));
  const solver::ModalResult& r = run.result;
  switch (r.status) {
    case solver::ModalStatus::success: break;
    case solver::ModalStatus::factorization_failed:
      if (r.failed_dof >= 0) throw_mechanism(m, s, r.failed_dof, "K − σM is singular");
      throw NumericalError(a.name + ": " + r.message);
    case solver::ModalStatus::not_converged:
      throw NumericalError(a.name + ": eigensolver did not converge: " + r.message);
    case solver::ModalStatus::missed_modes:
      throw NumericalError(a.name + ": Sturm check failed: " + r.message);
  }
  if (!d.allow_rigid_modes) {
    // build_system leaves the mechanism check of the lowest modes at the automatic shift to
    // this solve (study/build/system.h, needs_mechanism_check)
    const bool own_check = !d.band_hz && !d.shift_hz;
    const double scale = own_check ? lambda_ref(s.K, s.M) : 0.0;
    for (Index i = 0; i < r.eigenvalues.size(); ++i) {
      if (std::abs(r.frequencies_hz(i)) < kZeroEnergyHz ||
          (own_check && zero_energy(r.eigenvalues(i), scale))) {
        Index dof = 0;
        r.modes.col(i).cwiseAbs().maxCoeff(&dof);
        throw_mechanism(m, s, dof,
                        "mode " + std::to_string(i + 1) + " has zero energy (f ≈ " +
                            std::to_string(r.frequencies_hz(i)) + " Hz) and moves most");
      }
    }
  }
  run.rigid_body.assign(static_cast<std::size_t>(r.eigenvalues.size()), false);
  for (Index i = 0; i < r.eigenvalues.size(); ++i) {
    if (std::abs(r.frequencies_hz(i)) < kZeroEnergyHz) {
      run.rigid_body[static_cast<std::size_t>(i)] = true;
      run.result.frequencies_hz(i) = 0.0;
    }
  }
  self_check(run, s);
  run.modes_full = s.constraints.expand(r.modes);
  run.participation = solver::participation_factors(r.modes, s.M, Rr);
  run.effective_mass = run.participation.cwiseAbs2();
  run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (log) {
    std::ostringstream msg;
    msg << a.name << ": " << r.eigenvalues.size() << " modes in " << run.seconds
        << " s, Sturm check " << r.sturm_count << " = " << r.sturm_expected;
    log(msg.str());
  }
  return run;
}

}  // namespace tmdfe::study
