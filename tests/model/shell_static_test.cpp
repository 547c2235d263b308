// Static shell and eccentric-beam checks through assembly, constraints and CHOLMOD:
// Scordelis–Lo roof, the composite T-section (deck strip + offset stiffener, offset beam or
// offset shell) against the composite EI, offset beams against explicit rigid links, load
// vectors against their resultants, and a beam + deck platform's mesh convergence.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "fem/beam_element.h"
#include "fem/loads.h"
#include "plate_fixtures.h"
#include "solver/cholmod_solver.h"

namespace tmdfe {
namespace {

using testing::fix;
using testing::fix_all;
using testing::make_plate;
using testing::Reduced;

/// Static solve K_r u_r = Tᵀ f by CHOLMOD LLᵀ; full displacement vector.
Vector solve_static(const Reduced& r, const Vector& f) {
  solver::CholmodSolver chol;
  chol.analyze_pattern(r.K);
  EXPECT_EQ(chol.factorize(r.K), solver::FactorStatus::success);
  const Vector ur = chol.solve(Vector(r.con.reduce_rhs(f)));
  return r.con.expand(ur);
}

// ------------------------------------------------------------------ Scordelis–Lo roof
/// Quarter of the roof (MacNeal & Harder 1985): R = 25, half length 25 (x = 0 is the
/// mid-span symmetry plane, x = 25 the diaphragm), φ from the crown (symmetry) to the free
/// edge at 40°; t = 0.25, E = 4.32e8, ν = 0, self-weight 90 per unit area as gravity
/// (ρ t g = 90 with g = 1). Returns the vertical displacement at the free edge's midpoint.
double scordelis_lo(int n, bool triangles) {
  fem::Model m;
  const auto g = mesh::cylindrical_panel(m.mesh, 25.0, 0.0, 25.0, 0.0, 40.0 * std::numbers::pi / 180.0, n,
                                         n, triangles);
  const fem::Material mat{4.32e8, 0.0, 90.0 / 0.25};
  auto add = [&](std::array<Index, 4> nodes) {
    fem::Shell s;
    s.nodes = nodes;
    s.thickness = 0.25;
    s.material = mat;
    m.shells.push_back(s);
  };
  for (const auto& q : g.quads) add(q);
  for (const auto& t : g.triangles) add({t[0], t[1], t[2], -1});
  for (int j = 0; j <= n; ++j) {
    fix(m, g.node(n, j), {1, 2});     // diaphragm: translations in its plane
    fix(m, g.node(0, j), {0, 4, 5});  // symmetry x = 0
  }
  for (int i = 0; i <= n; ++i) fix(m, g.node(i, 0), {1, 3, 5});  // symmetry y = 0 (crown)
  const Reduced r(m);
  const Vector u = solve_static(r, fem::gravity_load(r.full.M, Vec3(0, 0, -1)));
  return u(fem::dof_index(g.node(0, n), 2));
}

TEST(ScordelisLoRoof, QuadsConvergeToWithinTwoPercentOfReference) {
  const double ref = 0.3024;
  double prev_err = 1e9;
  for (int n : {4, 8, 16}) {
    const double w = -scordelis_lo(n, false);
    const double err = std::abs(w / ref - 1);
    std::printf("  quads %2dx%-2d: w = %.4f (%.3f of 0.3024)\n", n, n, w, w / ref);
    EXPECT_LT(err, prev_err * 1.05 + 1e-3) << n;  // not diverging with refinement
    prev_err = err;
  }
  EXPECT_LT(prev_err, 0.02);
}

// The CST membrane is the weak part of the flat triangle (16×16 cells: 0.949): 32×32.
TEST(ScordelisLoRoof, TrianglesWithinTwoPercentAt32x32) {
  const double w = -scordelis_lo(32, true);
  std::printf("  triangles 32x32: w = %.4f (%.3f of 0.3024)\n", w, w / 0.3024);
  EXPECT_NEAR(w / 0.3024, 1.0, 0.02);
}

// ------------------------------------------------------------------ composite T-section
/// Cantilever deck strip (b = 0.2, t = 0.01, L = 2, ν = 0 so the strip bends like a beam)
/// with a 0.01 × 0.1 stiffener under its centre line, joined either by an offset beam
/// (beam_offset) or by an offset deck (shell_offset), loaded by a tip moment. Returns
/// EI = M/κ from the rotation gradient in the interior, where the section is in pure bending.
double t_section_ei(double beam_offset, double shell_offset, double* exact) {
  const fem::Material mat{210e9, 0.0, 7850};
  const double b = 0.2, t = 0.01, L = 2.0, bw = 0.01, h = 0.1;
  const int nx = 20;
  auto p = make_plate(L, b, nx, 2, t, mat);
  for (auto& s : p.model.shells) s.offset = shell_offset;
  // Shift the plate so that its centre line is y = 0.
  fem::Model& m = p.model;
  fem::Model shifted;
  for (Index i = 0; i < m.mesh.n_nodes(); ++i) shifted.mesh.add_node(m.mesh.x(i) - Vec3(0, b / 2, 0));
  shifted.shells = m.shells;
  const auto sec = fem::rectangle_section(bw, h, mat.nu);
  for (int i = 0; i < nx; ++i) {
    fem::Beam e{p.grid.node(i, 1), p.grid.node(i + 1, 1), Vec3::UnitZ(), sec, mat, 0};
    e.offset1 = e.offset2 = Vec3(0, 0, beam_offset);
    shifted.beams.push_back(e);
  }
  for (int j = 0; j <= 2; ++j) fix_all(shifted, p.grid.node(0, j));
  const double M0 = 1000.0;
  Vector f = Vector::Zero(shifted.n_dofs());
  fem::add_point_load(f, p.grid.node(nx, 1), (Vec6() << 0, 0, 0, 0, M0, 0).finished());
  const Reduced r(shifted);
  const Vector u = solve_static(r, f);
  const double th1 = u(fem::dof_index(p.grid.node(5, 1), 4));
  const double th2 = u(fem::dof_index(p.grid.node(15, 1), 4));
  // Composite section about its neutral axis; d = distance deck mid-surface → stiffener.
  const double d = std::abs(beam_offset - shell_offset);
  const double Ad = b * t, Ab = bw * h;
  const double zna = Ab * d / (Ad + Ab);  // below the deck mid-surface
  *exact = mat.E * (b * t * t * t / 12 + Ad * zna * zna + bw * h * h * h / 12 +
                    Ab * (d - zna) * (d - zna));
  return M0 * (0.5 * L) / (th2 - th1);
}

TEST(EccentricBeam, OffsetStiffenerGivesCompositeEI) {
  double exact = 0;
  const double ei = t_section_ei(-0.055, 0.0, &exact);
  std::printf("  EI %.6e (composite %.6e, %+.3f %%)\n", ei, exact, 100 * (ei / exact - 1));
  EXPECT_NEAR(ei / exact, 1.0, 0.005);
  double plain = 0;
  const double ei0 = t_section_ei(0.0, 0.0, &plain);  // no offset: just the two parts
  EXPECT_NEAR(ei0 / plain, 1.0, 0.005);
  EXPECT_GT(exact / plain, 3.0);
}

TEST(EccentricShell, OffsetDeckGivesCompositeEI) {
  double exact = 0;
  const double ei = t_section_ei(0.0, 0.055, &exact);
  std::printf("  EI %.6e (composite %.6e, %+.3f %%)\n", ei, exact, 100 * (ei / exact - 1));
  EXPECT_NEAR(ei / exact, 1.0, 0.005);
}

// Two routes: an offset beam vs the plain beam on extra nodes tied by rigid links.
TEST(EccentricBeam, EqualsPlainBeamOnRigidLinks) {
  const fem::Material mat{210e9, 0.3, 7850};
  const auto sec = fem::rectangle_section(0.03, 0.05, mat.nu);
  const Vec3 x1(0.1, 0.2, 0.3), x2(1.1, -0.3, 0.6), o1(0.02, -0.05, 0.1), o2(-0.03, 0.04, 0.12);
  fem::Model a;
  a.mesh.add_node(x1);
  a.mesh.add_node(x2);
  fem::Beam e{0, 1, Vec3(0.1, 0.2, 1.0), sec, mat, 0};
  e.offset1 = o1;
  e.offset2 = o2;
  a.beams.push_back(e);
  fem::Model b;
  b.mesh.add_node(x1);
  b.mesh.add_node(x2);
  b.mesh.add_node(x1 + o1);
  b.mesh.add_node(x2 + o2);
  b.beams.push_back({2, 3, Vec3(0.1, 0.2, 1.0), sec, mat, 0});
  b.links = {{0, 2}, {1, 3}};
  const Reduced ra(a), rb(b);
  ASSERT_EQ(ra.K.rows(), 12);
  ASSERT_EQ(rb.K.rows(), 12);
  EXPECT_LT((Matrix(ra.K) - Matrix(rb.K)).norm(), 1e-12 * Matrix(ra.K).norm());
  EXPECT_LT((Matrix(ra.M) - Matrix(rb.M)).norm(), 1e-12 * Matrix(ra.M).norm());
}

TEST(EccentricBeam, ZeroOffsetIsBitForBitThePlainBeam) {
  const fem::Material mat{210e9, 0.3, 7850};
  const auto sec = fem::rectangle_section(0.03, 0.05, mat.nu);
  fem::Model m;
  m.mesh.add_node(Vec3(0.1, 0.2, 0.3));
  m.mesh.add_node(Vec3(1.1, -0.3, 0.6));
  m.beams.push_back({0, 1, Vec3(0.1, 0.2, 1.0), sec, mat, 0});
  const auto g = fem::assemble(m);
  Mat12 k, mm;
  fem::beam_stiffness(m.mesh.x(0), m.mesh.x(1), m.beams[0].up, sec, mat, k);
  fem::beam_mass(m.mesh.x(0), m.mesh.x(1), m.beams[0].up, sec, mat, mm);
  const Matrix K(g.K), M(g.M);
  for (int i = 0; i < 12; ++i) {
    for (int j = 0; j < 12; ++j) {
      EXPECT_EQ(K(i, j), k(i, j));
      EXPECT_EQ(M(i, j), mm(i, j));
    }
  }
}

// ------------------------------------------------------------------ loads
TEST(Loads, GravityResultantIsTotalWeightAndPressureIsPA) {
  const fem::Material mat{210e9, 0.3, 7850};
  auto p = make_plate(2.0, 1.5, 4, 3, 0.01, mat);
  // A stiffener and a point mass as well, both eccentric.
  const auto sec = fem::rectangle_section(0.02, 0.05, mat.nu);
  fem::Beam e{p.grid.node(0, 1), p.grid.node(4, 1), Vec3::UnitZ(), sec, mat, 0};
  e.offset1 = e.offset2 = Vec3(0, 0, -0.03);
  p.model.beams.push_back(e);
  p.model.masses.push_back({p.grid.node(2, 2), 12.0, Mat3::Identity(), Vec3(0, 0, 0.2)});
  const double mass = mat.rho * (2.0 * 1.5 * 0.01 + sec.A * 2.0) + 12.0;
  const auto g = fem::assemble(p.model);
  const Vec3 acc(0.5, -1.0, -9.81);
  const Vector f = fem::gravity_load(g.M, acc);
  const Matrix R = fem::rigid_body_modes(p.model.mesh, Vec3::Zero());
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(R.col(k).dot(f), mass * acc(k), 1e-9 * mass * 10);
  const Vector fp = fem::pressure_load(p.model, std::vector<double>(p.model.shells.size(), 250.0));
  EXPECT_NEAR(R.col(2).dot(fp), 250.0 * 3.0, 1e-9);
  EXPECT_NEAR(R.col(0).dot(fp), 0.0, 1e-9);  // no in-plane resultant
  // Moment about x of a uniform pressure on [0,2]×[0,1.5]: ∫ y p dA = p · A · 0.75.
  EXPECT_NEAR(R.col(3).dot(fp), 250.0 * 3.0 * 0.75, 1e-9);
}

// ------------------------------------------------------------------ platform
/// Deck 4 × 3 m (t = 10 mm) on edge beams (0.1 × 0.2 m) and four 2 m columns (tube 150 × 8),
/// fixed at the base; k cells per metre (a flexible deck: its plate modes are modes 1, 5, 6). Edge beams on the deck nodes or hung below it.
Vector platform_hz(int k, bool eccentric) {
  const fem::Material steel{210e9, 0.3, 7850};
  auto p = make_plate(4.0, 3.0, 4 * k, 3 * k, 0.01, steel);
  fem::Model& m = p.model;
  const auto edge = fem::rectangle_section(0.1, 0.2, steel.nu);
  const auto col = fem::tube_section(0.15, 0.008, steel.nu);
  const Vec3 off = eccentric ? Vec3(0, 0, -0.105) : Vec3::Zero();
  auto add_edge = [&](Index a, Index b) {
    fem::Beam e{a, b, Vec3::UnitZ(), edge, steel, 0};
    e.offset1 = e.offset2 = off;
    m.beams.push_back(e);
  };
  const int nx = 4 * k, ny = 3 * k;
  for (int i = 0; i < nx; ++i) {
    add_edge(p.grid.node(i, 0), p.grid.node(i + 1, 0));
    add_edge(p.grid.node(i, ny), p.grid.node(i + 1, ny));
  }
  for (int j = 0; j < ny; ++j) {
    add_edge(p.grid.node(0, j), p.grid.node(0, j + 1));
    add_edge(p.grid.node(nx, j), p.grid.node(nx, j + 1));
  }
  for (const Index top : {p.grid.node(0, 0), p.grid.node(nx, 0), p.grid.node(nx, ny),
                          p.grid.node(0, ny)}) {
    const Vec3 x = m.mesh.x(top) + off;
    const auto line = mesh::beam_line(m.mesh, x - Vec3(0, 0, 2.0), x, 4, -1, top);
    for (const auto& s : line.segments) {
      fem::Beam e{s[0], s[1], Vec3::UnitX(), col, steel, 0};
      if (s[1] == top) e.offset2 = off;  // the column meets the edge beam, below the deck
      m.beams.push_back(e);
    }
    fix_all(m, line.nodes.front());
  }
  const Reduced r(m);
  solver::ModalOptions o;
  o.n_modes = 6;
  const auto res = solver::solve_modes(r.K, r.M, o);
  EXPECT_EQ(res.status, solver::ModalStatus::success) << res.message;
  return res.frequencies_hz;
}

TEST(Platform, FirstModesConvergeWithMeshRefinement) {
  for (const bool ecc : {false, true}) {
    const Vector f1 = platform_hz(2, ecc), f2 = platform_hz(4, ecc), f4 = platform_hz(8, ecc);
    double d12 = 0, d24 = 0;
    for (int i = 0; i < 4; ++i) {
      std::printf("  %s mode %d: %.3f %.3f %.3f Hz\n", ecc ? "eccentric" : "concentric", i + 1,
                  f1(i), f2(i), f4(i));
      d12 = std::max(d12, std::abs(f1(i) / f2(i) - 1));
      d24 = std::max(d24, std::abs(f2(i) / f4(i) - 1));
    }
    // Bilinear deck: the change per halving falls by ~4 (h²). Modes 5–6 (deck plate modes
    // with several half waves) change by 16 % and 4 % and are left out.
    std::printf("  max change 2->4: %.2f %%, 4->8: %.2f %%\n", 100 * d12, 100 * d24);
    EXPECT_LT(d24, 0.35 * d12) << ecc;
    EXPECT_LT(d24, 0.02) << ecc;
  }
}

}  // namespace
}  // namespace tmdfe
