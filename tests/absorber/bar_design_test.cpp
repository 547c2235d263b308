// BarAbsorberDesign: assembly against fem::assemble, fixed pattern, derivative matrices,
// constraint gradients and output derivatives against central differences, and bars on the
// study's pump (a 6-DOF rigid body on four mounts).
#include "absorber/bar_absorber_design.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>

#include "bar_test_helpers.h"
#include "common/error.h"
#include "solver/modal_solver.h"

namespace tmdfe::absorber {
namespace {

/// The study's pump (cases/pump_on_mounts.yaml): 65 kg body at the origin on four ground
/// mounts, plus two body points where bars can mount.
fem::Model pump_on_mounts(Index& top, Index& side) {
  fem::Model m;
  const Index ref = m.mesh.add_node(Vec3::Zero(), "pump");
  m.masses.push_back({ref, 65.0, Vec3(2.32, 2.32, 0.73).asDiagonal(), Vec3::Zero()});
  const double xy[4][2] = {{-0.15, -0.15}, {0.15, -0.15}, {-0.15, 0.15}, {0.15, 0.15}};
  for (const auto& p : xy) {
    const Index n = m.mesh.add_node(Vec3(p[0], p[1], 0));
    m.links.push_back({ref, n});
    fem::Spring s;
    s.n1 = n;
    s.location = m.mesh.x(n);
    s.k << 1.0e5, 2.375e5, 2.375e5, 0, 0, 0;
    s.c << 89, 181.25, 169.25, 0, 0, 0;
    m.springs.push_back(s);
  }
  top = m.mesh.add_node(Vec3(0.05, 0.0, 0.25), "pump.top");
  m.links.push_back({ref, top});
  side = m.mesh.add_node(Vec3(0.0, 0.2, 0.1), "pump.side");
  m.links.push_back({ref, side});
  return m;
}

BarAbsorberSpec cylinder_tip_bar(const std::string& name, Index mount, const fem::Model& m) {
  BarAbsorberSpec s = testing::steel_bar(0.09, 6);
  s.name = name;
  s.mount_node = mount;
  s.root = m.mesh.x(mount);
  s.tip.shape = TipShape::cylinder;
  s.tip.diameter = 0.05;
  s.tip.length = 0.042;
  s.tip.offset = 0.002;
  return s;
}

/// Three bars exposing every parameter type: rectangular with b, d, l, η, c; round with
/// D, l, tip-cylinder length; rectangular with a lumped tip mass.
BarAbsorberDesign three_bar_design(double budget = 3.0) {
  Index top = -1, side = -1;
  const fem::Model base = pump_on_mounts(top, side);
  BarDesignBar a{cylinder_tip_bar("bar_x", top, base),
                 {BarParameter::width, BarParameter::depth, BarParameter::length,
                  BarParameter::loss_factor, BarParameter::damper},
                 0.12, 0.004};
  a.spec.axis = Vec3(1, 0, 0.2);
  a.spec.b = 0.007;
  a.spec.loss_factor = 0.01;
  a.spec.damper = 2.0;
  BarDesignBar b{cylinder_tip_bar("bar_y", side, base),
                 {BarParameter::diameter, BarParameter::length, BarParameter::tip_length},
                 0.2, 0.005};
  b.spec.axis = Vec3(0, 1, 0);
  b.spec.y_reference = Vec3(1, 0, 1);
  b.spec.section = BarSectionShape::round;
  b.spec.diameter = 0.007;
  b.spec.tip.axis = TipCylinderAxis::across_bar;
  BarDesignBar c{cylinder_tip_bar("bar_z", top, base), {BarParameter::tip_mass, BarParameter::length}};
  c.spec.axis = Vec3(0, 0, 1);
  c.spec.tip.shape = TipShape::lumped;
  c.spec.tip.mass = 0.6;
  c.spec.tip.inertia = Vec3(1e-4, 2e-4, 3e-4).asDiagonal();
  c.spec.tip.offset = 0.015;
  return BarAbsorberDesign(base, {a, b, c}, budget);
}

Vector random_design(const BarAbsorberDesign& d, unsigned seed) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> u(0.85, 1.15);
  Vector p = d.initial_parameters();
  for (Index i = 0; i < p.size(); ++i) p(i) *= u(gen);
  return p;
}

double rel_diff(const SparseMatrix& a, const SparseMatrix& b) {
  return (a - b).norm() / std::max(b.norm(), 1e-300);
}

TEST(BarAbsorberDesign, AssemblyAgreesWithFemAssembleOfTheBuiltModel) {
  const BarAbsorberDesign d = three_bar_design();
  solver::DynamicSystem sys;
  d.assemble(d.initial_parameters(), sys);
  const fem::GlobalMatrices g = fem::assemble(d.model());
  const fem::Constraints& con = d.constraints();
  EXPECT_LT(rel_diff(sys.K, con.reduce(g.K)), 1e-14);
  EXPECT_LT(rel_diff(sys.M, con.reduce(g.M)), 1e-14);
  EXPECT_LT(rel_diff(sys.C, con.reduce(g.C)), 1e-14);
  EXPECT_LT(rel_diff(sys.Kh, con.reduce(g.Kh)), 1e-14);
  EXPECT_GT(sys.Kh.norm(), 0.0);
}

TEST(BarAbsorberDesign, SparsityPatternIsFixedAcrossDesigns) {
  const BarAbsorberDesign d = three_bar_design();
  solver::DynamicSystem s1, s2;
  Vector p = d.initial_parameters();
  d.assemble(p, s1);
  p = random_design(d, 7);
  p(3) = 0.0;  // η = 0
  p(4) = 0.0;  // c = 0
  d.assemble(p, s2);
  const SparseMatrix* a[4] = {&s1.K, &s1.M, &s1.C, &s1.Kh};
  const SparseMatrix* b[4] = {&s2.K, &s2.M, &s2.C, &s2.Kh};
  for (int w = 0; w < 4; ++w) {
    ASSERT_EQ(a[w]->nonZeros(), b[w]->nonZeros());
    EXPECT_TRUE(std::equal(a[w]->outerIndexPtr(), a[w]->outerIndexPtr() + a[w]->cols() + 1,
                           b[w]->outerIndexPtr()));
    EXPECT_TRUE(std::equal(a[w]->innerIndexPtr(), a[w]->innerIndexPtr() + a[w]->nonZeros(),
                           b[w]->innerIndexPtr()));
  }
}

TEST(BarAbsorberDesign, DerivativeMatricesMatchCentralDifferences) {
  const BarAbsorberDesign d = three_bar_design();
  const Vector p = random_design(d, 11);
  for (Index i = 0; i < d.n_parameters(); ++i) {
    solver::DynamicSystem der, plus, minus;
    d.derivative(p, i, der);
    const double h = 1e-4 * std::max(std::abs(p(i)), d.parameters()[i].typical);
    Vector pp = p, pm = p;
    pp(i) += h;
    pm(i) -= h;
    d.assemble(pp, plus);
    d.assemble(pm, minus);
    const SparseMatrix* an[4] = {&der.K, &der.M, &der.C, &der.Kh};
    const SparseMatrix* ap[4] = {&plus.K, &plus.M, &plus.C, &plus.Kh};
    const SparseMatrix* am[4] = {&minus.K, &minus.M, &minus.C, &minus.Kh};
    const char* names[4] = {"K", "M", "C", "Kh"};
    std::printf("%-18s", d.parameters()[i].name.c_str());
    for (int w = 0; w < 4; ++w) {
      const SparseMatrix fd = (*ap[w] - *am[w]) / (2 * h);
      if (an[w]->rows() == 0) {
        // Declared zero: the assembled matrices must not move.
        EXPECT_LE(fd.norm(), 1e-9 * ap[w]->norm()) << names[w] << " " << d.parameters()[i].name;
        std::printf("  d%s/dp = 0", names[w]);
        continue;
      }
      const double err = rel_diff(*an[w], fd);
      std::printf("  d%s rel %.1e", names[w], err);
      EXPECT_LT(err, 1e-6) << names[w] << " " << d.parameters()[i].name;
    }
    std::printf("\n");
  }
}

TEST(BarAbsorberDesign, DerivativesAreFourthOrderAccurate) {
  // Richardson check on one nonlinear entry: the derivative of K wrt the length agrees with a
  // much finer extrapolated difference to ≈ 1e-9, beyond what plain central differences give.
  const BarAbsorberDesign d = three_bar_design();
  const Vector p = d.initial_parameters();
  const Index il = 2;  // bar_x.length
  solver::DynamicSystem der;
  d.derivative(p, il, der);
  auto K_at = [&](double dl) {
    Vector q = p;
    q(il) += dl;
    solver::DynamicSystem s;
    d.assemble(q, s);
    return Matrix(s.K);
  };
  const double h = 1e-4 * p(il);
  const Matrix d1 = (K_at(h) - K_at(-h)) / (2 * h);
  const Matrix d2 = (K_at(2 * h) - K_at(-2 * h)) / (4 * h);
  const Matrix richardson = (4 * d1 - d2) / 3;
  const double err = (Matrix(der.K) - richardson).norm() / richardson.norm();
  std::printf("dK/dl vs Richardson-extrapolated differences: rel %.2e\n", err);
  EXPECT_LT(err, 1e-8);
}

TEST(BarAbsorberDesign, ExplicitConstraintsAndGradients) {
  const BarAbsorberDesign d = three_bar_design(2.5);
  const auto cons = d.explicit_constraints();
  // bar_x: b, d ≥ 4 mm, l ≤ 0.12; bar_y: D ≥ 5 mm, l ≤ 0.2; mass budget.
  ASSERT_EQ(cons.size(), 6u);
  EXPECT_EQ(cons.back().name, "added_mass <= budget");
  EXPECT_EQ(cons.back().upper, 2.5);
  const Vector p = random_design(d, 3);
  Vector g;
  Matrix jac;
  d.explicit_constraint_values(p, g, jac);
  // Mass by hand: ρ b d l + cylinder + ρ π D²/4 l + cylinder + ρ A l + lumped.
  double m = 0;
  for (Index j = 0; j < d.n_bars(); ++j) {
    const BarAbsorberSpec s = d.spec_at(p, j);
    const double area = s.section == BarSectionShape::round ? std::numbers::pi * s.diameter * s.diameter / 4
                                                            : s.b * s.d;
    const double tip = s.tip.shape == TipShape::lumped
                           ? s.tip.mass
                           : s.tip.density * std::numbers::pi * s.tip.diameter * s.tip.diameter / 4 *
                                 s.tip.length;
    m += s.material.rho * area * s.length + tip;
  }
  EXPECT_NEAR(g(5), m, 1e-14 * m);
  EXPECT_EQ(g(0), p(0));
  for (Index i = 0; i < d.n_parameters(); ++i) {
    const double h = 1e-6 * d.parameters()[i].typical;
    Vector pp = p, pm = p, gp, gm;
    Matrix jp;
    pp(i) += h;
    pm(i) -= h;
    d.explicit_constraint_values(pp, gp, jp);
    d.explicit_constraint_values(pm, gm, jp);
    const Vector fd = (gp - gm) / (2 * h);
    EXPECT_LT((fd - jac.col(i)).norm(), 1e-7 * std::max(1.0, jac.col(i).norm()))
        << d.parameters()[i].name;
  }
}

TEST(BarAbsorberDesign, OutputFunctionalsAndDerivatives) {
  const BarAbsorberDesign d = three_bar_design();
  const Vector p = random_design(d, 5);
  const auto out = d.outputs(p);
  ASSERT_EQ(out.size(), 12u);
  EXPECT_EQ(out[0].name, "bar_x.root_stress_y");
  EXPECT_EQ(out[7].name, "bar_y.tip_deflection_z");
  for (Index k = 0; k < 12; ++k) {
    ASSERT_EQ(out[k].ell.size(), d.n_dofs());
    for (Index i = 0; i < d.n_parameters(); ++i) {
      const Vector an = d.output_derivative(p, k, i);
      const double h = 1e-5 * std::max(std::abs(p(i)), d.parameters()[i].typical);
      Vector pp = p, pm = p;
      pp(i) += h;
      pm(i) -= h;
      const Vector fd = (d.outputs(pp)[k].ell - d.outputs(pm)[k].ell) / (2 * h);
      // Differences of ℓ carry rounding ε‖ℓ‖/h; beyond that they must agree to 1e-6.
      EXPECT_LE((an - fd).norm(), 1e-6 * fd.norm() + 1e-14 * out[k].ell.norm() / h)
          << out[k].name << " / " << d.parameters()[i].name;
    }
  }
  // Rigid motion of the pump body (at the initial design, whose node positions the model
  // holds): no bar stress or deflection.
  const auto out0 = d.outputs(d.initial_parameters());
  const Matrix R = d.constraints().restrict(fem::rigid_body_modes(d.model().mesh, Vec3(0.1, 0, 0)));
  for (Index k = 0; k < 12; ++k) {
    EXPECT_LT((out0[k].ell.transpose() * R).norm(), 1e-12 * out0[k].ell.norm()) << out0[k].name;
  }
}

TEST(BarAbsorberDesign, BarOnPumpAddsDofsAndTwoAbsorberModes) {
  Index top = -1, side = -1;
  const fem::Model base = pump_on_mounts(top, side);
  BarAbsorberSpec s = cylinder_tip_bar("bar", top, base);
  s.axis = Vec3(1, 0, 0);
  s.n_elements = 8;
  // Tune plane y to 47 Hz on a rigid base; plane z (b = 7 mm ≠ d) then sits lower.
  s.b = 0.007;
  s.length = tune_bar_length(s, 47.0, 1).length_fe;
  const BarFrequencies fc = clamped_bar_frequencies(s);
  const BarAbsorberDesign d(base, {BarDesignBar{s, {BarParameter::length}}});
  // Pump: 6 DOF (its points are link slaves); bar: root slaved, 8 free nodes × 6.
  const fem::Constraints base_con(base);
  EXPECT_EQ(base_con.n_reduced(), 6);
  EXPECT_EQ(d.n_dofs(), 6 + 6 * 8);

  solver::DynamicSystem sys;
  d.assemble(d.initial_parameters(), sys);
  solver::ModalOptions opts;
  opts.n_modes = 12;
  const solver::ModalResult r = solver::solve_modes(sys.K, sys.M, opts);
  ASSERT_EQ(r.status, solver::ModalStatus::success);
  // Kinetic-energy share of the bar: φᵀ M φ restricted to the bar's reduced DOFs (all but
  // the pump's first six).
  std::vector<double> absorber_hz;
  std::vector<int> plane;
  const auto out = d.outputs(d.initial_parameters());
  for (Index i = 0; i < r.modes.cols(); ++i) {
    const Vector phi = r.modes.col(i);
    const Vector Mphi = sys.M * phi;
    const double bar_share = phi.tail(6 * 8).dot(Mphi.tail(6 * 8));
    std::printf("mode %2d %8.3f Hz  bar energy share %.3f\n", i + 1, r.frequencies_hz(i),
                bar_share);
    if (r.frequencies_hz(i) < 100.0 && bar_share > 0.5) {
      absorber_hz.push_back(r.frequencies_hz(i));
      // Which plane: the tip-deflection functionals of the bar.
      const double dy = std::abs(out[2].ell.dot(phi)), dz = std::abs(out[3].ell.dot(phi));
      plane.push_back(dy > 10 * dz ? 1 : dz > 10 * dy ? 2 : 0);
    }
    if (r.frequencies_hz(i) < 30.0) {
      EXPECT_LT(bar_share, 0.05);
    }
  }
  ASSERT_EQ(absorber_hz.size(), 2u);
  EXPECT_EQ(plane[0], 2);  // d = 6 mm < b = 7 mm: bending along z first
  EXPECT_EQ(plane[1], 1);
  std::printf("clamped bar: %.3f (z), %.3f (y) Hz\n", fc.bending_z, fc.bending_y);
  // Above the pump's mount modes the base acts as a mass, which raises each bar mode above
  // its clamped-bar value; the y mode is pushed further by the 32 Hz rocking mode (the bar
  // sits 0.25 m above the CG). Each stays within 10 %.
  EXPECT_GT(absorber_hz[0], fc.bending_z);
  EXPECT_LT(absorber_hz[0], 1.1 * fc.bending_z);
  EXPECT_GT(absorber_hz[1], fc.bending_y);
  EXPECT_LT(absorber_hz[1], 1.1 * fc.bending_y);
}

TEST(BarAbsorberDesign, RejectsParametersThatDoNotFitTheBar) {
  Index top = -1, side = -1;
  const fem::Model base = pump_on_mounts(top, side);
  BarAbsorberSpec s = cylinder_tip_bar("bar_q", top, base);
  auto message = [&](std::vector<BarParameter> ps) {
    try {
      BarAbsorberDesign(base, {BarDesignBar{s, ps}});
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message({BarParameter::diameter}),
            "bar_absorbers.bar_q.parameters: diameter; expected a parameter of this bar's "
            "section and tip type");
  EXPECT_NE(message({BarParameter::length, BarParameter::length}).find("listed twice"),
            std::string::npos);
  EXPECT_NE(message({BarParameter::tip_mass}).find("tip_mass"), std::string::npos);
  EXPECT_EQ(message({BarParameter::tip_length, BarParameter::damper}), "no error");
}

}  // namespace
}  // namespace tmdfe::absorber
