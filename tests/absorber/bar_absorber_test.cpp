// Cantilever-bar absorber as FE components: static stiffness and stress against beam theory,
// frequencies against the exact tip-mass frequency equation, Rayleigh and closed forms with
// tip rotary inertia, and the study's 6×6 mm bar at 47 Hz.
#include "absorber/bar_absorber.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "bar_test_helpers.h"
#include "common/error.h"

namespace tmdfe::absorber {
namespace {

using testing::eb_tip_body_hz;
using testing::static_solve;
using testing::steel_bar;

constexpr double kPi = std::numbers::pi;

double kappa_rect(double nu) { return 10 * (1 + nu) / (12 + 11 * nu); }

/// Tip deflection (bar y or z) under a unit tip force along that direction, root clamped.
double tip_flexibility(const BarAbsorberSpec& s, int plane, Vector* u_out = nullptr,
                       BarAbsorberNodes* nodes_out = nullptr) {
  fem::Model m;
  const BarAbsorberNodes nd = add_bar_absorber(m, s);
  const Vec3 dir = bar_frame(s).row(plane).transpose();
  Vector f = Vector::Zero(m.n_dofs());
  f.segment<3>(fem::dof_index(nd.tip, 0)) = dir;
  const Vector u = static_solve(m, f);
  if (u_out) *u_out = u;
  if (nodes_out) *nodes_out = nd;
  return dir.dot(u.segment<3>(fem::dof_index(nd.tip, 0)));
}

// A skew bar (not along a global axis) so the frame and the rotation to global are exercised.
BarAbsorberSpec skew_bar(double l, double b, double d) {
  BarAbsorberSpec s = steel_bar(l);
  s.b = b;
  s.d = d;
  s.root = Vec3(0.1, -0.2, 0.3);
  s.axis = Vec3(1, 2, -0.5);
  s.y_reference = Vec3(0, 0.3, 1);
  return s;
}

TEST(BarAbsorber, SlenderTipStiffnessIsThreeEIOverLCubed) {
  const BarAbsorberSpec s = skew_bar(0.6, 0.006, 0.009);  // l/d ≈ 67
  const fem::SectionProperties sec = bar_section(s);
  const double E = s.material.E, G = s.material.G(), l = s.length;
  const double kGA = kappa_rect(0.3) * G * sec.A;
  for (int plane : {1, 2}) {
    const double EI = E * (plane == 1 ? sec.Iz : sec.Iy);
    const double k_fe = 1.0 / tip_flexibility(s, plane);
    const double k_eb = 3 * EI / (l * l * l);
    const double k_timo = 1.0 / (l * l * l / (3 * EI) + l / kGA);
    std::printf("plane %d: k_FE %.6e, 3EI/l^3 %.6e (rel %.2e), Timoshenko rel %.2e\n", plane,
                k_fe, k_eb, k_fe / k_eb - 1, k_fe / k_timo - 1);
    EXPECT_NEAR(k_fe / k_eb, 1.0, 3e-4);     // shear share (l/d)² ≈ 1e-4
    EXPECT_NEAR(k_fe / k_timo, 1.0, 1e-10);  // Timoshenko elements are exact for tip loads
  }
  // And the estimate struct says the same.
  const BarEstimates est = bar_estimates(s);
  EXPECT_NEAR(est.k_y, 3 * E * sec.Iz / (l * l * l), 1e-9 * est.k_y);
  EXPECT_NEAR(est.k_z, 3 * E * sec.Iy / (l * l * l), 1e-9 * est.k_z);
}

TEST(BarAbsorber, StubbyTipDeflectionIsTimoshenkoClosedForm) {
  const BarAbsorberSpec s = skew_bar(0.02, 0.006, 0.008);  // l/d = 2.5
  const fem::SectionProperties sec = bar_section(s);
  const double E = s.material.E, l = s.length;
  const double kGA = kappa_rect(0.3) * s.material.G() * sec.A;
  for (int plane : {1, 2}) {
    const double EI = E * (plane == 1 ? sec.Iz : sec.Iy);
    const double delta = tip_flexibility(s, plane);
    const double timo = l * l * l / (3 * EI) + l / kGA;
    const double eb = l * l * l / (3 * EI);
    std::printf("plane %d: delta FE/Timoshenko - 1 = %.2e, FE/EB - 1 = %.3f\n", plane,
                delta / timo - 1, delta / eb - 1);
    EXPECT_NEAR(delta / timo, 1.0, 1e-10);
    EXPECT_GT(delta / eb - 1, 0.05);  // the formula misses > 5 % of the compliance here
  }
}

TEST(BarAbsorber, TipMassFrequencyMatchesExactEquationAndRayleigh) {
  // The helper reproduces the published λ₁ table (benchmarks.md).
  const double table[][2] = {{0.1, 1.72274}, {0.5, 1.41996}, {1, 1.24792}, {2, 1.07620},
                             {10, 0.73578}};
  for (const auto& row : table) EXPECT_NEAR(testing::tip_mass_lambda(row[0]), row[1], 6e-6);

  for (double n : {0.5, 1.0, 10.0}) {
    BarAbsorberSpec s = steel_bar(0.6, 20);  // l/d = 100
    const fem::SectionProperties sec = bar_section(s);
    const double rhoA = s.material.rho * sec.A, EI = s.material.E * sec.Iz, l = s.length;
    s.tip.mass = n * rhoA * l;
    const double lambda = testing::tip_mass_lambda(n);
    const double exact = lambda * lambda / (l * l) * std::sqrt(EI / rhoA) / (2 * kPi);
    const BarFrequencies fe = clamped_bar_frequencies(s);
    const BarEstimates est = bar_estimates(s);
    std::printf("n=%g: FE %.6f Hz, exact %.6f (rel %.2e), Rayleigh %.6f (rel %.2e)\n", n,
                fe.bending_y, exact, fe.bending_y / exact - 1, est.rayleigh_hz_y,
                fe.bending_y / est.rayleigh_hz_y - 1);
    EXPECT_NEAR(fe.bending_y / exact, 1.0, 3e-4);  // Timoshenko + rotary inertia at l/d = 100
    EXPECT_LT(fe.bending_y, exact);                // both effects lower the frequency
    EXPECT_NEAR(fe.bending_z, fe.bending_y, 1e-9 * fe.bending_y);  // square section
    // Rayleigh's estimate: λ_R⁴ = 3/(n + 33/140); an upper bound, its own error known from λ.
    const double lambda_r = std::pow(3.0 / (n + 33.0 / 140.0), 0.25);
    EXPECT_NEAR(est.rayleigh_hz_y / exact, std::pow(lambda_r / lambda, 2), 1e-12);
    EXPECT_LT(fe.bending_y, est.rayleigh_hz_y);
    EXPECT_NEAR(fe.bending_y / est.rayleigh_hz_y, std::pow(lambda / lambda_r, 2), 3e-4);
  }
}

TEST(BarAbsorber, RectangularBarHasTwoBendingFrequenciesInRatioBOverD) {
  BarAbsorberSpec s = skew_bar(0.8, 0.012, 0.006);  // l/b ≈ 67
  s.tip.mass = 0.2;
  const BarFrequencies f = clamped_bar_frequencies(s);
  std::printf("b/d = 2: f_y %.5f Hz, f_z %.5f Hz, ratio %.6f\n", f.bending_y, f.bending_z,
              f.bending_y / f.bending_z);
  EXPECT_NEAR(f.bending_y / f.bending_z, 2.0, 2e-3);
  const BarEstimates est = bar_estimates(s);
  EXPECT_NEAR(est.formula_hz_y / est.formula_hz_z, 2.0, 1e-12);

  s.b = s.d = 0.008;
  const BarFrequencies g = clamped_bar_frequencies(s);
  EXPECT_NEAR(g.bending_y / g.bending_z, 1.0, 1e-9);
}

TEST(BarAbsorber, TipRotaryInertiaLowersFrequencyAsClosedFormPredicts) {
  BarAbsorberSpec s = skew_bar(0.15, 0.006, 0.006);
  s.material.rho = 1e-3;  // a massless bar, so the 2-DOF closed form is exact
  const fem::SectionProperties sec = bar_section(s);
  const double EI = s.material.E * sec.Iz, l = s.length;
  const double kGA = kappa_rect(0.3) * s.material.G() * sec.A;
  const double M = 0.5, e = 0.02;

  s.tip.mass = M;
  const double f_point = clamped_bar_frequencies(s).bending_y;
  const double k_timo = 1.0 / (l * l * l / (3 * EI) + l / kGA);
  EXPECT_NEAR(f_point, std::sqrt(k_timo / M) / (2 * kPi), 1e-6 * f_point);

  for (double J : {1e-4, 1e-3}) {
    s.tip.inertia = Vec3(0.7 * J, 2 * J, J).asDiagonal();  // J_zz turns with plane y
    s.tip.offset = e;
    const double fe = clamped_bar_frequencies(s).bending_y;
    const double closed = testing::massless_bar_tip_body_hz(EI, kGA, l, M, J, e);
    std::printf("J=%g: FE %.6f Hz, closed form %.6f (rel %.2e), point mass %.4f\n", J, fe,
                closed, fe / closed - 1, f_point);
    EXPECT_NEAR(fe / closed, 1.0, 1e-6);
    EXPECT_LT(fe, 0.97 * f_point);
  }
}

TEST(BarAbsorber, TorsionAndAxialEstimatesAgreeWithFE) {
  BarAbsorberSpec s = steel_bar(0.1);
  s.tip.shape = TipShape::cylinder;
  s.tip.diameter = 0.05;
  s.tip.length = 0.04;
  const BarEstimates est = bar_estimates(s);
  const BarFrequencies fe = clamped_bar_frequencies(s);
  std::printf("torsion FE %.3f est %.3f; axial FE %.3f est %.3f Hz\n", fe.torsion,
              est.torsion_hz, fe.axial, est.axial_hz);
  // Heavy tip: the one-DOF estimates (bar inertia lumped by 1/3) are within 1e-3.
  EXPECT_NEAR(fe.torsion / est.torsion_hz, 1.0, 1e-3);
  EXPECT_NEAR(fe.axial / est.axial_hz, 1.0, 1e-3);
  EXPECT_LT(fe.torsion, est.torsion_hz);  // Rayleigh quotients bound from above
  EXPECT_LT(fe.axial, est.axial_hz);
}

TEST(BarAbsorber, RootStressFunctionalMatchesBeamTheory) {
  const BarAbsorberSpec s = skew_bar(0.03, 0.006, 0.008);  // stubby: shear matters for δ
  const fem::SectionProperties sec = bar_section(s);
  const BarBlocks blk = bar_blocks(s);
  const double l = s.length;
  for (int plane : {1, 2}) {
    Vector u;
    BarAbsorberNodes nd;
    const double delta = tip_flexibility(s, plane, &u, &nd);  // unit force F = 1 N
    Eigen::Matrix<double, 12, 1> ue, ut;
    ue << u.segment<6>(fem::dof_index(nd.root, 0)), u.segment<6>(fem::dof_index(nd.nodes[1], 0));
    ut << u.segment<6>(fem::dof_index(nd.root, 0)), u.segment<6>(fem::dof_index(nd.tip, 0));
    const double sigma = (plane == 1 ? blk.stress_y : blk.stress_z).dot(ue);
    const double c = 0.5 * (plane == 1 ? s.b : s.d);
    const double I = plane == 1 ? sec.Iz : sec.Iy;
    // σ at the +fibre = −F l c / I (compression on the side the tip moves to).
    EXPECT_NEAR(sigma, -l * c / I, 1e-9 * l * c / I);
    EXPECT_NEAR((plane == 1 ? blk.tip_y : blk.tip_z).dot(ut), delta, 1e-12 * delta);
    // Cross-plane outputs are zero.
    EXPECT_NEAR((plane == 1 ? blk.stress_z : blk.stress_y).dot(ue), 0.0, 1e-9 * l * c / I);
  }
  // Rigid motion of the whole bar: no stress, no deflection.
  const Matrix R = fem::rigid_body_modes([&] {
    mesh::Mesh m;
    m.add_node(s.root);
    m.add_node(s.root + (l / s.n_elements) * s.axis.normalized());
    m.add_node(s.root + l * s.axis.normalized());
    return m;
  }(), Vec3(0.3, 0.1, -0.2));
  for (int j = 0; j < 6; ++j) {
    Eigen::Matrix<double, 12, 1> ue, ut;
    ue << R.col(j).segment<12>(0);
    ut << R.col(j).segment<6>(0), R.col(j).segment<6>(12);
    EXPECT_NEAR(blk.stress_y.dot(ue), 0.0, 1e-14 * blk.stress_y.norm());
    EXPECT_NEAR(blk.stress_z.dot(ue), 0.0, 1e-14 * blk.stress_z.norm());
    EXPECT_NEAR(blk.tip_y.dot(ut), 0.0, 1e-14);
    EXPECT_NEAR(blk.tip_z.dot(ut), 0.0, 1e-14);
  }
}

TEST(BarAbsorber, RootStressAtTipAmplitudeMatchesStaticClosedForm) {
  const BarAbsorberSpec s = skew_bar(0.5, 0.006, 0.006);  // slender: 3EIδc/(l²I) holds
  const BarBlocks blk = bar_blocks(s);
  Vector u;
  BarAbsorberNodes nd;
  const double delta = tip_flexibility(s, 1, &u, &nd);
  Eigen::Matrix<double, 12, 1> ue;
  ue << u.segment<6>(fem::dof_index(nd.root, 0)), u.segment<6>(fem::dof_index(nd.nodes[1], 0));
  // σ = 3EIδc/(l²I) = 3Eδc/l² for the tip amplitude δ.
  const double closed = 3 * s.material.E * delta * 0.5 * s.b / (s.length * s.length);
  EXPECT_NEAR(static_root_stress(s, 1, delta), closed, 1e-12 * closed);
  std::printf("sigma at delta = %.3e m: FE %.6e Pa, 3E delta c/l^2 %.6e (rel %.2e)\n", delta,
              -blk.stress_y.dot(ue), closed, -blk.stress_y.dot(ue) / closed - 1);
  EXPECT_NEAR(-blk.stress_y.dot(ue) / closed, 1.0, 2e-4);  // shear share ≈ 1e-4
}

TEST(BarAbsorber, StudyBarAt47HzFormulaVersusFE) {
  // The study: 6×6 mm steel bar (E = 200 GPa), 0.65 kg cylindrical tip, tuned to 47 Hz by
  // k = 3EI/l³. Tip: a steel cylinder Ø50 mm on the bar axis, screwed onto the end.
  BarAbsorberSpec s = steel_bar(0.1, 10);
  s.tip.shape = TipShape::cylinder;
  s.tip.diameter = 0.05;
  s.tip.length = 0.65 / (7850 * kPi * 0.025 * 0.025);
  const double target = 47.0;
  const BarTuningReport rep = tune_bar_length(s, target, 1);

  const fem::SectionProperties sec = bar_section(s);
  const double EI = s.material.E * sec.Iz, rhoA = s.material.rho * sec.A;
  const double M = 0.65, Lc = s.tip.length, r = 0.025;
  const double J = M * (3 * r * r + Lc * Lc) / 12, e = Lc / 2;
  // Independent route: the Euler–Bernoulli frequency equation with the rigid tip body.
  const double f_eb = eb_tip_body_hz(EI, rhoA, rep.length_formula, M, J, e);
  const double f_point = eb_tip_body_hz(EI, rhoA, rep.length_formula, M, 0, 0);
  const double l_eb = testing::first_root(
      [&](double l) { return eb_tip_body_hz(EI, rhoA, l, M, J, e) - target; },
      0.3 * rep.length_formula, rep.length_formula, 70);
  std::printf(
      "47 Hz, 6x6 mm, 0.65 kg (cylinder D 50 x %.1f mm): formula l = %.2f mm, FE l = %.2f mm "
      "(EB+tip body %.2f mm)\n  FE at formula length %.3f Hz: tuning error %.2f %% "
      "(EB+tip body %.3f Hz, EB point mass %.3f Hz, Rayleigh %.3f Hz); length error %.2f %%\n",
      1e3 * Lc, 1e3 * rep.length_formula, 1e3 * rep.length_fe, 1e3 * l_eb,
      rep.fe_at_formula.bending_y, rep.tuning_error_percent, f_eb, f_point,
      rep.estimates.rayleigh_hz_y, rep.length_error_percent);

  EXPECT_NEAR(rep.length_formula, std::cbrt(3 * EI / (M * std::pow(2 * kPi * target, 2))),
              1e-12);
  EXPECT_NEAR(rep.estimates.formula_hz_y, target, 1e-9);
  // The tuned FE bar has the target frequency.
  BarAbsorberSpec tuned = s;
  tuned.length = rep.length_fe;
  EXPECT_NEAR(clamped_bar_frequencies(tuned).bending_y, target, 1e-8);
  // The FE frequency lies below the EB value with the tip body (shear, rotary inertia of
  // the bar), within 1 %; and both lie below the point-mass EB value and the formula.
  const double f_fe = rep.fe_at_formula.bending_y;
  EXPECT_LT(f_fe, f_eb);
  EXPECT_GT(f_fe, 0.99 * f_eb);
  EXPECT_LT(f_eb, f_point);
  EXPECT_LT(f_point, target);
  EXPECT_NEAR(rep.tuning_error_percent, 100 * (f_eb - target) / target, 1.0);
  EXPECT_NEAR(rep.length_fe / l_eb, 1.0, 5e-3);
  EXPECT_LT(rep.tuning_error_percent, -10.0);  // the formula's bar is far off tune

  // Other 0.65 kg steel cylinders (reported, not asserted): the error follows the tip's size.
  for (double D : {0.04, 0.05, 0.06}) {
    for (TipCylinderAxis ax : {TipCylinderAxis::along_bar, TipCylinderAxis::across_bar}) {
      BarAbsorberSpec t = s;
      t.tip.diameter = D;
      t.tip.length = 0.65 / (7850 * kPi * D * D / 4);
      t.tip.axis = ax;
      const BarTuningReport q = tune_bar_length(t, target, 1);
      std::printf("  tip D %2.0f x %5.1f mm %s: formula l %.1f mm, FE l %.1f mm, tuning error "
                  "%.1f %%\n", 1e3 * D, 1e3 * t.tip.length,
                  ax == TipCylinderAxis::along_bar ? "along " : "across", 1e3 * q.length_formula,
                  1e3 * q.length_fe, q.tuning_error_percent);
    }
  }
}

TEST(BarAbsorber, TipDamperActsOnTheBarDeflectionOnly) {
  BarAbsorberSpec s = skew_bar(0.1, 0.006, 0.008);
  s.damper = 7.5;
  const BarBlocks blk = bar_blocks(s);
  const Mat3 R = bar_frame(s);
  const Vec3 tip = s.root + s.length * R.row(0).transpose();
  auto q_of = [](const Vec3& u_root, const Vec3& th_root, const Vec3& u_tip, const Vec3& th_tip) {
    Eigen::Matrix<double, 12, 1> q;  // (tip, root) DOF order of C_damper
    q << u_tip, th_tip, u_root, th_root;
    return q;
  };
  // Unit tip deflection along bar y and z: dissipation c; along the axis or a tip rotation: 0.
  for (int j = 0; j < 3; ++j) {
    const auto q = q_of(Vec3::Zero(), Vec3::Zero(), R.row(j).transpose(), Vec3::Zero());
    EXPECT_NEAR(q.dot(blk.C_damper * q), j == 0 ? 0.0 : 7.5, 1e-12);
    const auto r = q_of(Vec3::Zero(), Vec3::Zero(), Vec3::Zero(), R.row(j).transpose());
    EXPECT_NEAR(r.dot(blk.C_damper * r), 0.0, 1e-12);
  }
  // A rigid motion of bar and base: no force.
  const Vec3 v(0.3, -0.1, 0.2), w(0.5, 0.7, -0.4);
  const auto q = q_of(v + w.cross(s.root), w, v + w.cross(tip), w);
  EXPECT_LT((blk.C_damper * q).norm(), 1e-12);
}

TEST(BarAbsorber, ValidationNamesFieldValueAndRule) {
  fem::Model m;
  auto message = [&](BarAbsorberSpec s) {
    try {
      add_bar_absorber(m, s);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  BarAbsorberSpec s = steel_bar(0.1);
  s.name = "bar_x";
  s.length = -0.1;
  EXPECT_EQ(message(s), "bar_absorbers.bar_x.length: -0.1; expected a finite value > 0");
  s = steel_bar(0.1);
  s.y_reference = Vec3(2, 0, 0);
  EXPECT_NE(message(s).find("bar_absorbers.bar.y_reference: [2, 0, 0]; expected a direction "
                            "not parallel"),
            std::string::npos);
  s = steel_bar(0.1);
  s.mount_node = 3;
  EXPECT_NE(message(s).find("mount_node: 3; expected -1 (ground) or a node index below 0"),
            std::string::npos);
  s = steel_bar(0.1);
  s.tip.inertia(0, 1) = 1.0;
  EXPECT_NE(message(s).find("tip.inertia"), std::string::npos);
  s = steel_bar(0.1);
  s.section = BarSectionShape::round;
  EXPECT_NE(message(s).find("diameter: 0;"), std::string::npos);
  EXPECT_EQ(m.mesh.n_nodes(), 0);  // nothing added on failure
}

TEST(BarAbsorber, AddsNodesBeamsTipBodyAndLink) {
  fem::Model m;
  const Index body = m.mesh.add_node(Vec3(0, 0, 0), "body");
  const Index point = m.mesh.add_node(Vec3(0.1, 0, 0.2), "body.p");
  m.links.push_back({body, point});
  BarAbsorberSpec s = steel_bar(0.1, 5);
  s.mount_node = point;  // a rigid-body point: the root ties to the body's reference node
  s.root = Vec3(0.1, 0, 0.2);
  s.damper = 3.0;
  s.tip.mass = 0.4;
  s.tip.offset = 0.01;
  const BarAbsorberNodes nd = add_bar_absorber(m, s);
  EXPECT_EQ(nd.master, body);
  EXPECT_EQ(nd.nodes.size(), 6u);
  EXPECT_EQ(m.beams.size(), 5u);
  EXPECT_EQ(m.links.back().master, body);
  EXPECT_EQ(m.links.back().slave, nd.root);
  EXPECT_EQ(m.springs.size(), 1u);
  EXPECT_NEAR((m.mesh.x(nd.tip) - Vec3(0.2, 0, 0.2)).norm(), 0.0, 1e-15);
  EXPECT_NEAR((m.masses[nd.tip_mass].offset - Vec3(0.01, 0, 0)).norm(), 0.0, 1e-15);
  EXPECT_EQ(m.mesh.node_label(nd.tip), "bar.tip");
  // Total assembled mass in translation = bar + tip.
  const fem::GlobalMatrices g = fem::assemble(m);
  const Matrix R = fem::rigid_body_modes(m.mesh, Vec3::Zero());
  const double mass = R.col(1).dot(g.M * R.col(1));
  EXPECT_NEAR(mass, bar_mass(s) + 0.4, 1e-12);
}

}  // namespace
}  // namespace tmdfe::absorber
