// Harmonic response of whole FE models: direct vs modal on a beam + rigid body with discrete
// (non-proportional) mount dampers, and a spinning rotor body's whirl against the closed form.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <numbers>

#include "fem/section.h"
#include "model_fixtures.h"
#include "solver/complex_modes.h"
#include "solver/harmonic_solver.h"

namespace tmdfe {
namespace {

const fem::Material kSteel{210e9, 0.3, 7850};

/// Cantilever (RHS 60×40×4, 1.2 m, 12 elements) carrying a 30 kg body on four mounts with
/// dashpots: damping only in the mounts, so it is far from proportional.
fem::Model beam_with_mounted_body() {
  fem::Model m;
  const auto s = fem::rect_hollow_section(0.06, 0.04, 0.004, kSteel.nu);
  testing::add_beam_line(m, 1.2, 12, s, kSteel);
  testing::fix_all(m, 0);
  const Index tip = m.mesh.n_nodes() - 1, mid = 8;
  const Index body = m.mesh.add_node(Vec3(1.05, 0.0, 0.25), "body");
  m.masses.push_back({body, 30.0, Vec3(0.4, 0.5, 0.3).asDiagonal(), Vec3::Zero()});
  int i = 0;
  for (Index seat : {mid, tip, mid, tip}) {
    const Vec3 x = m.mesh.x(seat) + Vec3(0, (i++ < 2 ? -0.1 : 0.1), 0.05);
    const Index p = m.mesh.add_node(x);
    m.links.push_back({body, p});
    fem::Spring sp;
    sp.n1 = p;
    sp.n2 = seat;
    sp.location = x;
    sp.k << 2e5, 3e5, 5e5, 0, 0, 0;
    sp.c << 150, 250, 400, 0, 0, 0;
    sp.loss_factor = 0.05;
    m.springs.push_back(sp);
  }
  return m;
}

struct BeamBodyHarmonic {
  fem::Model model = beam_with_mounted_body();
  testing::Reduced r{model};
  solver::DynamicSystem sys;
  solver::ComplexMatrix F;
  BeamBodyHarmonic() {
    sys = {r.K, r.M, r.con.reduce(r.full.C), r.con.reduce(r.full.Kh), SparseMatrix()};
    Eigen::VectorXcd f = Eigen::VectorXcd::Zero(model.n_dofs());
    f(fem::dof_index(12, 0)) = 3.0;                         // body, x
    f(fem::dof_index(12, 2)) = Complex(0.0, 2.0);          // body, z, 90°
    F = r.con.reduce_rhs(f.real()) + Complex(0, 1) * r.con.reduce_rhs(f.imag());
  }
};

double rel_error(const solver::ComplexMatrix& a, const solver::ComplexMatrix& b) { return (a - b).norm() / b.norm(); }

TEST(HarmonicModel, ModalWithAllModesEqualsDirect) {
  BeamBodyHarmonic s;
  Eigen::GeneralizedSelfAdjointEigenSolver<Matrix> es(Matrix(s.r.K), Matrix(s.r.M));
  solver::DirectHarmonicSolver direct(s.sys);
  solver::ModalHarmonicSolver modal(s.sys, es.eigenvectors(), es.eigenvalues());
  for (double f : {3.0, 11.0, 23.5, 47.0, 120.0, 400.0}) {
    solver::ComplexMatrix qd, qm;
    ASSERT_EQ(direct.solve(2 * std::numbers::pi * f, 0, s.F, qd), solver::HarmonicStatus::success);
    ASSERT_EQ(modal.solve(2 * std::numbers::pi * f, 0, s.F, qm), solver::HarmonicStatus::success);
    EXPECT_LT(rel_error(qm, qd), 1e-6) << f << " Hz";
  }
}

/// Worst relative error against the direct solution over 2–200 Hz.
double worst_error(const solver::DynamicSystem& sys, const solver::ComplexMatrix& F,
                   solver::ModalHarmonicSolver& modal) {
  solver::DirectHarmonicSolver direct(sys);
  double worst = 0;
  for (double f = 2.0; f <= 200.0; f += 6.6) {
    solver::ComplexMatrix qd, qm;
    direct.solve(2 * std::numbers::pi * f, 0, F, qd);
    modal.solve(2 * std::numbers::pi * f, 0, F, qm);
    worst = std::max(worst, rel_error(qm, qd));
  }
  return worst;
}

solver::ModalResult lowest_modes(const BeamBodyHarmonic& s, int n) {
  solver::ModalOptions mo;
  mo.n_modes = n;
  auto modes = solver::solve_modes(s.r.K, s.r.M, mo);
  EXPECT_EQ(modes.status, solver::ModalStatus::success);
  return modes;
}

TEST(HarmonicModel, StaticCorrectionRecoversTruncatedModesWithoutDiscreteDampers) {
  BeamBodyHarmonic s;
  s.sys.C = SparseMatrix();
  s.sys.Kh = SparseMatrix();
  const auto modes = lowest_modes(s, 12);  // f12 ≈ 700 Hz, band 0–200 Hz
  solver::ModalHarmonicOptions without;
  without.static_correction = false;
  solver::ModalHarmonicSolver corrected(s.sys, modes.modes, modes.eigenvalues);
  solver::ModalHarmonicSolver plain(s.sys, modes.modes, modes.eigenvalues, without);
  ASSERT_TRUE(corrected.static_correction_active()) << corrected.static_correction_message();
  const double e_corrected = worst_error(s.sys, s.F, corrected);
  const double e_plain = worst_error(s.sys, s.F, plain);
  // measured: 1.3e-3 corrected, 0.21 plain
  EXPECT_LT(e_corrected, 2e-3);
  EXPECT_LT(e_corrected, 0.02 * e_plain);
}

TEST(HarmonicModel, AugmentedModalBasisHandlesStrongDiscreteDampers) {
  // With the mount dashpots the static correction alone stalls at ~7 %: the residual response
  // is not damped in the reduced space. Static-residual vectors of the loaded and the dashpot
  // DOFs in the basis (modal truncation augmentation) restore the accuracy.
  BeamBodyHarmonic s;
  const auto modes = lowest_modes(s, 12);
  const Index n = s.r.K.rows();
  std::vector<Index> dofs;
  for (Index i = 0; i < n; ++i)
    if (std::abs(s.F(i, 0)) > 0) dofs.push_back(i);
  const Matrix c(s.sys.C);
  for (Index i = 0; i < n; ++i)
    if (c.row(i).cwiseAbs().maxCoeff() > 0) dofs.push_back(i);
  solver::ModalHarmonicOptions mta;
  mta.load_shapes = Matrix::Zero(n, static_cast<Index>(dofs.size()));
  for (std::size_t j = 0; j < dofs.size(); ++j) mta.load_shapes(dofs[j], static_cast<Index>(j)) = 1;
  solver::ModalHarmonicSolver augmented(s.sys, modes.modes, modes.eigenvalues, mta);
  solver::ModalHarmonicSolver corrected(s.sys, modes.modes, modes.eigenvalues);
  ASSERT_TRUE(augmented.augmented()) << augmented.augmentation_message();
  const double e_aug = worst_error(s.sys, s.F, augmented);
  const double e_corr = worst_error(s.sys, s.F, corrected);
  EXPECT_LT(e_aug, 1e-4);  // measured 1.05e-5
  EXPECT_LT(e_aug, 0.01 * e_corr);
}

TEST(HarmonicModel, SpinningRotorBodyWhirlsAtTheClosedFormFrequencies) {
  // Body (transverse inertia Jt about x and y, rotor polar Jp about z) on four vertical
  // mounts at (±a, 0, 0), (0, ±a, 0) in its CG plane: tilt stiffness kθ = 2 k a².
  const double Jt = 0.8, Jp = 0.5, k = 2e5, a = 0.2, spin = 2 * std::numbers::pi * 50;
  fem::Model m;
  const Index body = m.mesh.add_node(Vec3::Zero(), "rotor");
  m.masses.push_back({body, 20.0, Vec3(Jt, Jt, 0.6).asDiagonal(), Vec3::Zero()});
  m.rotors.push_back({body, Jp, Vec3::UnitZ()});
  for (const Vec3& x : {Vec3(a, 0, 0), Vec3(-a, 0, 0), Vec3(0, a, 0), Vec3(0, -a, 0)}) {
    const Index p = m.mesh.add_node(x);
    m.links.push_back({body, p});
    fem::Spring sp;
    sp.n1 = p;
    sp.location = x;
    sp.k << 1e5, 1e5, k, 0, 0, 1e3;
    m.springs.push_back(sp);
  }
  testing::Reduced r(m);
  const SparseMatrix G = r.con.reduce(fem::assemble(m).G);
  EXPECT_LT((Matrix(G) + Matrix(G).transpose()).norm(), 1e-14);
  solver::DynamicSystem sys{r.K, r.M, SparseMatrix(), SparseMatrix(), G};
  Eigen::GeneralizedSelfAdjointEigenSolver<Matrix> es(Matrix(r.K), Matrix(r.M));
  solver::WhirlOptions w;
  w.dof_a = 3;  // rx of the body (reduced DOFs are the body's own 6)
  w.dof_b = 4;  // ry
  const auto cm = solver::complex_modes(sys, es.eigenvectors(), es.eigenvalues(), spin, &w);
  const double kt = 2 * k * a * a, h = Jp * spin;
  const double forward = (h + std::sqrt(h * h + 4 * Jt * kt)) / (2 * Jt) / (2 * std::numbers::pi);
  const double backward = (-h + std::sqrt(h * h + 4 * Jt * kt)) / (2 * Jt) / (2 * std::numbers::pi);
  bool found_f = false, found_b = false;
  for (const auto& mode : cm) {
    if (std::abs(mode.frequency_hz / forward - 1) < 1e-9) {
      found_f = true;
      EXPECT_EQ(mode.whirl, +1);
    }
    if (std::abs(mode.frequency_hz / backward - 1) < 1e-9) {
      found_b = true;
      EXPECT_EQ(mode.whirl, -1);
    }
  }
  EXPECT_TRUE(found_f) << forward;
  EXPECT_TRUE(found_b) << backward;
}

}  // namespace
}  // namespace tmdfe
