// fem::ModelParameter derivatives against central differences of the whole assembly, and
// eigenvalue sensitivities against re-solved eigenvalues (modes tracked by MAC); closed
// forms: f ∝ √(E/ρ) for a uniform structure, f ∝ t for a thin homogeneous plate, a rigid
// body on springs; a repeated eigenvalue (square-section cantilever).
#include "fem/parameters.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <numbers>

#include "fem/section.h"
#include "model_fixtures.h"
#include "plate_fixtures.h"
#include "solver/modal_sensitivity.h"

namespace tmdfe::testing {
namespace {

const fem::Material kSteel{210e9, 0.3, 7850};

double rel(const SparseMatrix& a, const SparseMatrix& b) {
  const double nb = b.norm();
  return nb > 0 ? (a - b).norm() / nb : a.norm();
}

/// One matrix's error: ‖d − FD‖/‖FD‖, or ‖d‖/scale when FD is rounding noise (below
/// 1e-8·scale, scale = ‖A(p)‖/|p|): a matrix that does not depend on p must come out zero.
double one_error(const SparseMatrix& d, const SparseMatrix& fd, const SparseMatrix& a0, double p0) {
  const double scale = a0.norm() / std::abs(p0);
  return fd.norm() > 1e-8 * scale ? rel(d, fd) : d.norm() / std::max(scale, 1e-300);
}

/// Larger of the K and M errors against a central difference of the whole assembly at
/// step δ = step·|p|.
double matrix_error(const fem::Model& m, const fem::ModelParameter& p, double step = 1e-5) {
  const fem::GlobalMatrices d = fem::parameter_derivative(m, p);
  const double p0 = fem::parameter_value(m, p), h = step * std::abs(p0);
  const fem::GlobalMatrices a0 = fem::assemble(m);
  const fem::GlobalMatrices a = fem::assemble(fem::with_parameter(m, p, p0 + h));
  const fem::GlobalMatrices b = fem::assemble(fem::with_parameter(m, p, p0 - h));
  const SparseMatrix fk = (a.K - b.K) / (2 * h), fm = (a.M - b.M) / (2 * h);
  const double ek = one_error(d.K, fk, a0.K, p0), em = one_error(d.M, fm, a0.M, p0);
  std::printf("    %-22s dK err %.2e  dM err %.2e\n", p.name.c_str(), ek, em);
  return std::max(ek, em);
}

struct Modes {
  Vector lambda;
  Matrix phi;
};

Modes modes_of(const Reduced& r, int n) {
  solver::ModalOptions opt;
  opt.n_modes = n;
  const solver::ModalResult res = solver::solve_modes(r.K, r.M, opt);
  EXPECT_EQ(res.status, solver::ModalStatus::success) << res.message;
  return {res.eigenvalues, res.modes};
}

solver::EigenSensitivity sensitivity(const fem::Model& m, const fem::ModelParameter& p,
                                     const Reduced& r, const Modes& md) {
  const fem::GlobalMatrices d = fem::parameter_derivative(m, p);
  return solver::eigen_sensitivity(md.lambda, md.phi, r.con.reduce(d.K), r.con.reduce(d.M));
}

/// Largest |analytic − FD| of dλ/dp over the lowest n modes, relative to the largest |FD|;
/// FD = central difference of re-solved eigenvalues, each mode followed by M-weighted MAC.
double eigen_error(const fem::Model& m, const fem::ModelParameter& p, int n, double step = 1e-4) {
  const Reduced r0(m);
  const Modes md = modes_of(r0, n);
  const solver::EigenSensitivity s = sensitivity(m, p, r0, md);
  const double p0 = fem::parameter_value(m, p), h = step * std::abs(p0);
  const Modes plus = modes_of(Reduced(fem::with_parameter(m, p, p0 + h)), n);
  const Modes minus = modes_of(Reduced(fem::with_parameter(m, p, p0 - h)), n);
  const auto ip = solver::pair_by_mac(solver::mac_matrix(md.phi, plus.phi, r0.M), 0.9);
  const auto im = solver::pair_by_mac(solver::mac_matrix(md.phi, minus.phi, r0.M), 0.9);
  Vector fd(n);
  for (int i = 0; i < n; ++i) {
    EXPECT_GE(ip[i], 0) << "mode " << i + 1 << " lost by MAC tracking";
    EXPECT_GE(im[i], 0) << "mode " << i + 1 << " lost by MAC tracking";
    if (ip[i] < 0 || im[i] < 0) return 1.0;
    fd(i) = (plus.lambda(ip[i]) - minus.lambda(im[i])) / (2 * h);
  }
  const double err = (s.dlambda - fd).cwiseAbs().maxCoeff() / fd.cwiseAbs().maxCoeff();
  std::printf("    %-22s dλ/dp vs FD over %d modes: max rel err %.2e\n", p.name.c_str(), n, err);
  return err;
}

/// Normalised sensitivities (p/λ)(∂λ/∂p) = 2 (p/f)(∂f/∂p) of the lowest n modes.
Vector normalised_f(const fem::Model& m, const fem::ModelParameter& p, int n) {
  const Reduced r(m);
  const Modes md = modes_of(r, n);
  const solver::EigenSensitivity s = sensitivity(m, p, r, md);
  return 0.5 * fem::parameter_value(m, p) * s.dlambda.cwiseQuotient(md.lambda);
}

fem::Model cantilever(const fem::SectionProperties& s, int n = 10) {
  fem::Model m;
  add_beam_line(m, 1.0, n, s, kSteel);
  fix_all(m, 0);
  return m;
}

std::vector<Index> all_beams(const fem::Model& m) {
  std::vector<Index> b(m.beams.size());
  for (std::size_t i = 0; i < b.size(); ++i) b[i] = static_cast<Index>(i);
  return b;
}

std::vector<Index> all_shells(const fem::Model& m) {
  std::vector<Index> s(m.shells.size());
  for (std::size_t i = 0; i < s.size(); ++i) s[i] = static_cast<Index>(i);
  return s;
}

fem::ModelParameter rhs_height(const fem::Model& m, double b, double h, double t) {
  return fem::section_parameter(
      m, all_beams(m), h,
      [b, t](Index, double v) { return fem::rect_hollow_section(b, v, t, 0.3); }, "rhs.h");
}

/// Rigid body (40 kg, distinct inertias) on four ground springs at (±a, ±b, 0) around its
/// CG: the layout decouples every direction.
fem::Model body_on_springs(double a = 0.3, double b = 0.2) {
  fem::Model m;
  const Index n = m.mesh.add_node(Vec3::Zero(), "body");
  Mat3 I = Mat3::Zero();
  I.diagonal() << 1.2, 2.1, 2.9;
  m.masses.push_back({n, 40.0, I, Vec3::Zero()});
  Vec6 k;
  k << 1.0e5, 1.7e5, 2.4e5, 0, 0, 0;
  for (double sx : {-1.0, 1.0}) {
    for (double sy : {-1.0, 1.0}) {
      m.springs.push_back({n, -1, Vec3(sx * a, sy * b, 0), Mat3::Identity(), k, Vec6::Zero()});
    }
  }
  return m;
}

TEST(ModelParameter, BeamMatrixDerivativesMatchCentralDifferencesOfTheAssembly) {
  const double b = 0.05, h = 0.1, t = 0.004;
  fem::Model m = cantilever(fem::rect_hollow_section(b, h, t, 0.3));
  m.beams[3].loss_factor = 0.01;
  m.beams[4].rayleigh_beta = 1e-4;
  const auto E = fem::youngs_modulus_parameter(m, all_beams(m), {}, "E");
  const auto rho = fem::density_parameter(m, all_beams(m), {}, "rho");
  EXPECT_LT(matrix_error(m, E), 1e-9);
  EXPECT_LT(matrix_error(m, rho), 1e-9);
  EXPECT_LT(matrix_error(m, rhs_height(m, b, h, t)), 1e-7);
  // The linear route is exact for C and K_h too (β K, η K).
  const fem::GlobalMatrices d = fem::parameter_derivative(m, E);
  const fem::GlobalMatrices a = fem::assemble(fem::with_parameter(m, E, 2 * E.value));
  const fem::GlobalMatrices a0 = fem::assemble(m);
  EXPECT_LT(rel(d.C, (a.C - a0.C) / E.value), 1e-12);
  EXPECT_LT(rel(d.Kh, (a.Kh - a0.Kh) / E.value), 1e-12);
  EXPECT_EQ(d.M.norm(), 0.0);
}

TEST(ModelParameter, ShellThicknessDerivativeMatchesCentralDifferences) {
  PlateModel p = make_plate(0.6, 0.4, 4, 3, 0.005, kSteel);
  for (auto& s : p.model.shells) s.offset = 0.0025;  // nodes on the underside
  const auto t = fem::shell_thickness_parameter(p.model, all_shells(p.model), 0.5, "t");
  EXPECT_LT(matrix_error(p.model, t), 1e-7);
  // The underside stays on the nodes: offset = t/2 at any t.
  const fem::Model m2 = fem::with_parameter(p.model, t, 0.008);
  EXPECT_DOUBLE_EQ(m2.shells[0].offset, 0.004);
}

TEST(ModelParameter, SpringMassAndInertiaDerivativesAreExact) {
  const fem::Model m = body_on_springs();
  const std::vector<Index> springs{0, 1, 2, 3};
  EXPECT_LT(matrix_error(m, fem::spring_parameter(m, springs, 2, "k_z")), 1e-9);
  EXPECT_LT(matrix_error(m, fem::mass_parameter(m, {0}, "mass")), 1e-9);
  EXPECT_LT(matrix_error(m, fem::inertia_parameter(m, 0, 2, "Izz")), 1e-9);
}

TEST(ModelParameter, MixedValuesAreRejected) {
  fem::Model m = cantilever(fem::rectangle_section(0.02, 0.03, 0.3), 4);
  m.beams[2].material.E = 70e9;
  EXPECT_THROW(fem::youngs_modulus_parameter(m, all_beams(m), {}, "E"), std::invalid_argument);
  EXPECT_THROW(fem::density_parameter(m, {}, {}, "rho"), std::invalid_argument);
}

TEST(EigenSensitivity, CantileverMatchesReSolvedEigenvalues) {
  const double b = 0.05, h = 0.1, t = 0.004;
  const fem::Model m = cantilever(fem::rect_hollow_section(b, h, t, 0.3));
  EXPECT_LT(eigen_error(m, fem::youngs_modulus_parameter(m, all_beams(m), {}, "E"), 8), 1e-6);
  EXPECT_LT(eigen_error(m, fem::density_parameter(m, all_beams(m), {}, "rho"), 8), 1e-6);
  EXPECT_LT(eigen_error(m, rhs_height(m, b, h, t), 8), 1e-6);
  // Only part of the beam: E of the root half.
  EXPECT_LT(eigen_error(m, fem::youngs_modulus_parameter(m, {0, 1, 2, 3, 4}, {}, "E_root"), 8),
            1e-6);
}

TEST(EigenSensitivity, UniformStructureScalesWithRootOfEOverRho) {
  // K ∝ E and M ∝ ρ over the whole model: f ∝ √(E/ρ), (p/f)(∂f/∂p) = ±1/2 for every mode.
  const fem::Model m = cantilever(fem::rect_hollow_section(0.05, 0.1, 0.004, 0.3));
  const Vector sE = normalised_f(m, fem::youngs_modulus_parameter(m, all_beams(m), {}, "E"), 8);
  const Vector sr = normalised_f(m, fem::density_parameter(m, all_beams(m), {}, "rho"), 8);
  const double eE = (sE.array() - 0.5).abs().maxCoeff();
  const double er = (sr.array() + 0.5).abs().maxCoeff();
  std::printf("    normalised to E: max |s − 0.5| = %.2e; to ρ: max |s + 0.5| = %.2e\n", eE, er);
  EXPECT_LT(eE, 1e-10);
  EXPECT_LT(er, 1e-10);
}

fem::Model clamped_plate(double t) {
  PlateModel p = make_plate(0.5, 0.4, 10, 8, t, kSteel);
  for (Index n = 0; n < p.model.mesh.n_nodes(); ++n) {
    const Vec3& x = p.model.mesh.x(n);
    if (x.x() < 1e-9) fix(p.model, n, {0, 1, 2, 3, 4, 5});
  }
  return std::move(p.model);
}

TEST(EigenSensitivity, ShellPlateThicknessMatchesReSolvedEigenvalues) {
  const fem::Model m = clamped_plate(0.004);
  EXPECT_LT(eigen_error(m, fem::shell_thickness_parameter(m, all_shells(m), 0.0, "t"), 6), 1e-5);
}

TEST(EigenSensitivity, ThinHomogeneousPlateFrequencyIsProportionalToThickness) {
  // Kirchhoff bending: K ∝ t³, M ∝ t → f ∝ t. MITC4's transverse shear (∝ t) and rotary
  // inertia (∝ t³) move the bending modes of a plate with t/a = 0.002 by O((t/a)²)·(mode
  // number)², so the normalised sensitivity is 1 to about 1e-4 here.
  const fem::Model m = clamped_plate(0.001);
  const Vector s = normalised_f(m, fem::shell_thickness_parameter(m, all_shells(m), 0.0, "t"), 4);
  const double e = (s.array() - 1.0).abs().maxCoeff();
  std::printf("    plate t/a = 0.002: normalised to t = %.6f %.6f %.6f %.6f (max |s − 1| %.2e)\n",
              s(0), s(1), s(2), s(3), e);
  EXPECT_LT(e, 1e-3);
}

TEST(EigenSensitivity, RigidBodyOnSpringsMatchesClosedForms) {
  const fem::Model m = body_on_springs(0.3, 0.2);
  const Reduced r(m);
  const Modes md = modes_of(r, 6);
  // The vertical mode: f = √(4 k_z / m)/2π; ∂f/∂k_z = f/(2 k_z) for k_z of all four mounts,
  // ∂f/∂m = −f/(2m); the yaw mode f = √(4(k_x b² + k_y a²)/I_zz)/2π: ∂f/∂I_zz = −f/(2 I_zz).
  const double kz = 2.4e5, mass = 40.0, Izz = 2.9;
  const double fz = std::sqrt(4 * kz / mass) / (2 * std::numbers::pi);
  const double fyaw = std::sqrt(4 * (1.0e5 * 0.04 + 1.7e5 * 0.09) / Izz) / (2 * std::numbers::pi);
  auto mode_near = [&](double f) {
    Index best = 0;
    (md.lambda.array().sqrt() / (2 * std::numbers::pi) - f).abs().minCoeff(&best);
    return best;
  };
  const Index iz = mode_near(fz), iyaw = mode_near(fyaw);
  EXPECT_NEAR(hz(md.lambda(iz)), fz, 1e-9 * fz);
  EXPECT_NEAR(hz(md.lambda(iyaw)), fyaw, 1e-9 * fyaw);
  auto df = [&](const fem::ModelParameter& p, Index i) {
    const solver::EigenSensitivity s = sensitivity(m, p, r, md);
    return s.dlambda(i) / (8 * std::numbers::pi * std::numbers::pi * hz(md.lambda(i)));
  };
  const double dk = df(fem::spring_parameter(m, {0, 1, 2, 3}, 2, "k_z"), iz);
  const double dm = df(fem::mass_parameter(m, {0}, "mass"), iz);
  const double dI = df(fem::inertia_parameter(m, 0, 2, "Izz"), iyaw);
  std::printf("    df/dk_z %.9e (f/2k %.9e), df/dm %.9e, df/dIzz %.9e\n", dk, fz / (2 * kz), dm,
              dI);
  EXPECT_NEAR(dk, fz / (2 * kz), 1e-9 * fz / kz);
  EXPECT_NEAR(dm, -fz / (2 * mass), 1e-9 * fz / mass);
  EXPECT_NEAR(dI, -fyaw / (2 * Izz), 1e-9 * fyaw / Izz);
  // And against re-solved eigenvalues for each.
  EXPECT_LT(eigen_error(m, fem::spring_parameter(m, {0, 1, 2, 3}, 2, "k_z"), 6), 1e-6);
  EXPECT_LT(eigen_error(m, fem::mass_parameter(m, {0}, "mass"), 6), 1e-6);
  EXPECT_LT(eigen_error(m, fem::inertia_parameter(m, 0, 2, "Izz"), 6), 1e-6);
}

TEST(EigenSensitivity, RepeatedPairOfSquareCantileverSplitsAsTheClusterDerivative) {
  // b = h: bending in y and z have equal λ. Changing h splits them (E Iy ∝ h³, E Iz ∝ h);
  // the cluster derivative's eigenvalues are the slopes of the two branches, which a
  // central difference gives when each branch at p+δ is paired by MAC with itself at p−δ.
  const double a = 0.03;
  const fem::Model m = cantilever(fem::rectangle_section(a, a, 0.3));
  const auto p = fem::section_parameter(
      m, all_beams(m), a, [a](Index, double v) { return fem::rectangle_section(a, v, 0.3); }, "h");
  const Reduced r(m);
  const Modes md = modes_of(r, 4);
  const solver::EigenSensitivity s = sensitivity(m, p, r, md);
  ASSERT_GE(s.cluster[0], 0);
  ASSERT_EQ(s.cluster[0], s.cluster[1]);
  const double h = 1e-4 * a;
  const Modes plus = modes_of(Reduced(fem::with_parameter(m, p, a + h)), 4);
  const Modes minus = modes_of(Reduced(fem::with_parameter(m, p, a - h)), 4);
  const Matrix pm = plus.phi.leftCols(2), mm = minus.phi.leftCols(2);
  const auto pair = solver::pair_by_mac(solver::mac_matrix(pm, mm, r.M), 0.99);
  ASSERT_GE(pair[0], 0);
  ASSERT_GE(pair[1], 0);
  Vector fd(2);
  for (int i = 0; i < 2; ++i) fd(i) = (plus.lambda(i) - minus.lambda(pair[i])) / (2 * h);
  std::sort(fd.data(), fd.data() + 2);
  const double err = (s.dlambda.head(2) - fd).cwiseAbs().maxCoeff() / fd.cwiseAbs().maxCoeff();
  std::printf("    cluster slopes %.6e %.6e, FD branches %.6e %.6e, rel err %.2e\n", s.dlambda(0),
              s.dlambda(1), fd(0), fd(1), err);
  EXPECT_LT(err, 1e-6);
  // Closed form (Euler–Bernoulli): λ_y ∝ E Iz/(ρA) = E b²/12ρ does not depend on h, and
  // λ_z ∝ E Iy/(ρA) ∝ h²: slopes 0 and 2λ/h (shear deformation aside, ~1e-3 here).
  EXPECT_LT(std::abs(fd(0)), 1e-8 * fd(1));
  EXPECT_NEAR(fd(1), 2 * md.lambda(0) / a, 5e-3 * fd(1));
}

}  // namespace
}  // namespace tmdfe::testing
