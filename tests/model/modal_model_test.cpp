// Whole-model modal tests: assembly + constraints + sparse shift-invert eigensolver against
// closed forms, NAFEMS FV2, the rigid-body-on-mounts reference and a dense eigensolver.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <numbers>

#include "fem/mass_element.h"
#include "fem/section.h"
#include "model_fixtures.h"

namespace tmdfe {
namespace {

using testing::add_beam_line;
using testing::fix_all;
using testing::hz;
using testing::Reduced;

const fem::Material kSteel{210e9, 0.3, 7850};
const fem::Material kNafems{200e9, 0.3, 8000};

solver::ModalResult modes(const Reduced& r, int n, bool expect_success = true) {
  solver::ModalOptions o;
  o.n_modes = n;
  auto res = solver::solve_modes(r.K, r.M, o);
  if (expect_success) {
    EXPECT_EQ(res.status, solver::ModalStatus::success) << res.message;
  }
  return res;
}

TEST(CantileverBeam, FirstFourBendingFrequenciesMatchEulerBernoulliAt20Elements) {
  // Slender (L/h = 100), b ≠ h so the two bending planes separate: check the weak plane
  // (deflection along y, bending about z) which is the lowest family.
  const double L = 1.0, b = 0.005, h = 0.010;
  const auto s = fem::rectangle_section(b, h, kSteel.nu);
  fem::Model m;
  add_beam_line(m, L, 20, s, kSteel);
  fix_all(m, 0);
  Reduced r(m);
  const double beta[] = {1.8751040687, 4.6940911330, 7.8547574382, 10.995540735};
  // Frequencies of each plane; pick the modes whose shape is mostly uy (weak plane).
  auto res = modes(r, 12);
  const Matrix phi = r.con.expand(res.modes);
  std::vector<double> weak, strong;
  for (Index i = 0; i < res.eigenvalues.size(); ++i) {
    double uy = 0, uz = 0;
    for (Index n = 0; n < m.mesh.n_nodes(); ++n) {
      uy += std::abs(phi(fem::dof_index(n, 1), i));
      uz += std::abs(phi(fem::dof_index(n, 2), i));
    }
    if (uy > 10 * uz) weak.push_back(res.frequencies_hz(i));
    if (uz > 10 * uy) strong.push_back(res.frequencies_hz(i));
  }
  ASSERT_GE(weak.size(), 4u);
  ASSERT_GE(strong.size(), 2u);
  const double rhoA = kSteel.rho * s.A;
  for (int i = 0; i < 4; ++i) {
    const double f = beta[i] * beta[i] / (2 * std::numbers::pi * L * L) * std::sqrt(kSteel.E * s.Iz / rhoA);
    EXPECT_NEAR(weak[i] / f, 1.0, 1e-3) << "weak-plane mode " << i + 1;
  }
  for (int i = 0; i < 2; ++i) {
    const double f = beta[i] * beta[i] / (2 * std::numbers::pi * L * L) * std::sqrt(kSteel.E * s.Iy / rhoA);
    EXPECT_NEAR(strong[i] / f, 1.0, 1e-3) << "strong-plane mode " << i + 1;
  }
}

TEST(CantileverBeam, AxialModesMatchRodTheory) {
  const double L = 2.0;
  const auto s = fem::circle_section(0.05, kSteel.nu);
  fem::Model m;
  add_beam_line(m, L, 40, s, kSteel);
  fix_all(m, 0);
  // Suppress everything but ux so that only axial modes remain.
  for (Index n = 1; n < m.mesh.n_nodes(); ++n)
    for (int c = 1; c < 6; ++c) m.fixed.push_back({n, c});
  Reduced r(m);
  auto res = modes(r, 2);
  for (int i = 1; i <= 2; ++i) {
    const double f = (2 * i - 1) / (4 * L) * std::sqrt(kSteel.E / kSteel.rho);
    EXPECT_NEAR(res.frequencies_hz(i - 1) / f, 1.0, 1e-3);
  }
}

TEST(FreeFreeBeam, SixZeroModesThenElasticOnes) {
  const double L = 1.5;
  const auto s = fem::rectangle_section(0.02, 0.03, kSteel.nu);
  fem::Model m;
  add_beam_line(m, L, 30, s, kSteel);
  Reduced r(m);
  auto res = modes(r, 8);
  ASSERT_EQ(res.eigenvalues.size(), 8);
  const double f1 = 4.730041 * 4.730041 / (2 * std::numbers::pi * L * L) *
                    std::sqrt(kSteel.E * s.Iz / (kSteel.rho * s.A));
  for (int i = 0; i < 6; ++i) EXPECT_LT(std::abs(res.frequencies_hz(i)), 1e-3 * f1) << i;
  // first elastic mode: free-free bending in the weak (x-y) plane
  EXPECT_NEAR(res.frequencies_hz(6) / f1, 1.0, 1e-3);
}

/// NAFEMS FV2: pin-ended double cross, in-plane vibration. 8 arms, 4 elements each.
TEST(NafemsFV2, PinEndedDoubleCrossFrequencies) {
  const double L = 5.0;
  const auto s = fem::rectangle_section(0.125, 0.125, kNafems.nu);
  fem::Model m;
  const Index centre = m.mesh.add_node(Vec3::Zero(), "C");
  for (int arm = 0; arm < 8; ++arm) {
    const double a = arm * std::numbers::pi / 4;
    const Vec3 dir(std::cos(a), std::sin(a), 0);
    Index prev = centre;
    for (int k = 1; k <= 4; ++k) {
      const Index n = m.mesh.add_node(dir * (L * k / 4));
      m.beams.push_back({prev, n, Vec3::UnitZ(), s, kNafems, arm});
      prev = n;
    }
    m.fixed.push_back({prev, 0});
    m.fixed.push_back({prev, 1});
  }
  for (Index n = 0; n < m.mesh.n_nodes(); ++n)
    for (int c : {2, 3, 4}) m.fixed.push_back({n, c});  // out-of-plane suppressed
  Reduced r(m);
  auto res = modes(r, 16);
  const double target[16] = {11.336, 17.709, 17.709, 17.709, 17.709, 17.709, 17.709, 17.709,
                             45.345, 57.390, 57.390, 57.390, 57.390, 57.390, 57.390, 57.390};
  for (int i = 0; i < 16; ++i) {
    // Timoshenko shear flexibility (L/h = 40) lowers the frequencies slightly below the
    // Euler-Bernoulli targets; the 4-element mesh error is well below 1 %.
    EXPECT_NEAR(res.frequencies_hz(i) / target[i], 1.0, 0.01) << "mode " << i + 1;
    EXPECT_LT(res.frequencies_hz(i), target[i] * 1.001) << "mode " << i + 1;
  }
  EXPECT_EQ(res.sturm_count, res.sturm_expected);
}

/// Reference layout of benchmarks.md: 100 kg body, four ground mounts at (±0.3, ±0.2, z0).
fem::Model body_on_mounts(double z0) {
  fem::Model m;
  const Index cg = m.mesh.add_node(Vec3(0.1, -0.2, 0.5), "body");  // arbitrary placement
  Mat3 J = Vec3(5, 8, 10).asDiagonal();
  m.masses.push_back({cg, 100.0, J, Vec3::Zero()});
  for (double sx : {-1.0, 1.0}) {
    for (double sy : {-1.0, 1.0}) {
      const Index p = m.mesh.add_node(m.mesh.x(cg) + Vec3(0.3 * sx, 0.2 * sy, z0));
      m.links.push_back({cg, p});
      fem::Spring sp;
      sp.n1 = p;
      sp.location = m.mesh.x(p);
      sp.k << 1e5, 1e5, 4e5, 0, 0, 0;
      m.springs.push_back(sp);
    }
  }
  return m;
}

TEST(RigidBodyOnMounts, DecoupledLayoutMatchesReference) {
  Reduced r(body_on_mounts(0.0));
  ASSERT_EQ(r.K.rows(), 6);  // the four attachment points are eliminated exactly
  auto res = modes(r, 5);
  std::vector<double> want = {10.0658, 10.0658, 11.4768, 18.0063, 20.1317, 21.3529};
  // Spectra needs nev < n: 5 of 6 here, the sixth is checked by the dense test below.
  for (int i = 0; i < 5; ++i) EXPECT_NEAR(res.frequencies_hz(i), want[i], 2e-4) << i;
}

TEST(RigidBodyOnMounts, CoupledLayoutMatchesReferenceDense) {
  Reduced r(body_on_mounts(-0.1));
  Eigen::GeneralizedSelfAdjointEigenSolver<Matrix> es(Matrix(r.K), Matrix(r.M));
  std::vector<double> f;
  for (int i = 0; i < 6; ++i) f.push_back(hz(es.eigenvalues()(i)));
  std::vector<double> want = {9.6515, 9.8924, 11.4768, 18.7793, 20.1317, 21.7272};
  for (int i = 0; i < 6; ++i) EXPECT_NEAR(f[i], want[i], 2e-4) << i;
  auto res = modes(r, 5);
  for (int i = 0; i < 5; ++i) EXPECT_NEAR(res.frequencies_hz(i), want[i], 2e-4) << i;
}

TEST(CantileverWithEccentricTipBody, SparseAgreesWithDenseGeneralizedEigen) {
  const auto s = fem::rect_hollow_section(0.06, 0.04, 0.004, kSteel.nu);
  fem::Model m;
  add_beam_line(m, 1.2, 24, s, kSteel);
  fix_all(m, 0);
  const Index tip = m.mesh.n_nodes() - 1;
  // Body with CG off the beam axis, a full (non-diagonal) inertia tensor, tied to the tip
  // through a rigid link from its own reference node.
  const Index ref = m.mesh.add_node(m.mesh.x(tip) + Vec3(0.1, 0.05, 0.15), "body");
  Mat3 J;
  J << 0.8, 0.1, -0.05, 0.1, 0.6, 0.02, -0.05, 0.02, 0.4;
  m.masses.push_back({ref, 25.0, J, Vec3::Zero()});
  m.links.push_back({ref, tip});
  Reduced r(m);
  ASSERT_GT(r.K.rows(), 100);
  Eigen::GeneralizedSelfAdjointEigenSolver<Matrix> es(Matrix(r.K), Matrix(r.M));
  auto res = modes(r, 10);
  for (int i = 0; i < 10; ++i) {
    EXPECT_NEAR(res.eigenvalues(i) / es.eigenvalues()(i), 1.0, 1e-9) << i;
    const double overlap = std::abs(es.eigenvectors().col(i).dot(r.M * res.modes.col(i)));
    EXPECT_NEAR(overlap, 1.0, 1e-6) << i;
    EXPECT_LT(res.relative_residuals(i), 1e-8) << i;
  }
}

TEST(TipMassCantilever, FirstRootMatchesExactFrequencyEquation) {
  // n = M/(mL) = 1: λ₁ = 1.24792 (benchmarks.md).
  const double L = 0.8;
  const auto s = fem::rectangle_section(0.006, 0.006, kSteel.nu);
  fem::Model m;
  add_beam_line(m, L, 40, s, kSteel);
  fix_all(m, 0);
  const double mL = kSteel.rho * s.A * L;
  m.masses.push_back({m.mesh.n_nodes() - 1, mL, Mat3::Zero(), Vec3::Zero()});
  Reduced r(m);
  auto res = modes(r, 1);
  const double lam = 1.24792;
  const double f = lam * lam / (2 * std::numbers::pi * L * L) * std::sqrt(kSteel.E * s.Iy / (kSteel.rho * s.A));
  EXPECT_NEAR(res.frequencies_hz(0) / f, 1.0, 2e-4);
}

TEST(EffectiveMass, SumsToTotalMassWithAllModes) {
  Reduced r(body_on_mounts(-0.1));
  Eigen::GeneralizedSelfAdjointEigenSolver<Matrix> es(Matrix(r.K), Matrix(r.M));
  fem::Model m = body_on_mounts(-0.1);
  const Matrix R = r.con.restrict(fem::rigid_body_modes(m.mesh, m.mesh.x(0)));
  const Matrix G = solver::participation_factors(es.eigenvectors(), r.M, R);
  const Vector sums = G.cwiseAbs2().colwise().sum();
  EXPECT_NEAR(sums(0), 100.0, 1e-9);
  EXPECT_NEAR(sums(2), 100.0, 1e-9);
  EXPECT_NEAR(sums(3), 5.0, 1e-9);
  EXPECT_NEAR(sums(5), 10.0, 1e-9);
}

}  // namespace
}  // namespace tmdfe
