// ReducedDesign (Craig–Bampton-reduced DesignModel) against the full model it wraps: the
// cheap boundary-block update equals the exact projection Tᵀ A(p) T, design derivatives are
// exact, the objective gradient matches central differences, the FRF converges with the kept
// modes (and a complete modal basis reproduces the full model), and a parameter on an
// interior DOF is refused.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "absorber/lumped_absorber.h"
#include "absorber/objective.h"
#include "absorber/reduced_design.h"
#include "common/error.h"
#include "design_fixtures.h"

namespace tmdfe::absorber::test {
namespace {

constexpr Index kN = 60;  // chain DOFs

/// Fixed–free chain of kN masses m_i and springs k_i (varied along the chain so that no
/// modes repeat), Rayleigh damping and a hysteretic part: modes from about 4 Hz to about
/// 320 Hz, about a dozen below 100 Hz.
solver::DynamicSystem chain() {
  std::vector<Triplet> k, m;
  for (Index i = 0; i < kN; ++i) {
    const double ki = 2.0e6 * (1.0 + 0.3 * std::sin(0.7 * i));
    const double mi = 2.0 * (1.0 + 0.2 * std::cos(1.3 * i));
    m.emplace_back(i, i, mi);
    k.emplace_back(i, i, ki);  // spring i joins DOF i to DOF i−1 (or the wall)
    if (i > 0) {
      k.emplace_back(i - 1, i - 1, ki);
      k.emplace_back(i - 1, i, -ki);
      k.emplace_back(i, i - 1, -ki);
    }
  }
  solver::DynamicSystem s;
  s.K = sparse(kN, k);
  s.M = sparse(kN, m);
  s.C = SparseMatrix(2e-5 * s.K + 0.5 * s.M);
  s.Kh = SparseMatrix(0.002 * s.K);
  return s;
}

/// Two absorbers (DOFs 60 and 61) on chain DOFs 40 and 59, all of m, k, c designed.
LumpedAbsorberDesign chain_with_absorbers() {
  LumpedAbsorber a = single_absorber("a", "x", unit(kN, 40), 1.5, 6.0e4, 40.0);
  LumpedAbsorber b = single_absorber("b", "x", unit(kN, kN - 1), 2.0, 1.5e5, 60.0);
  for (LumpedAbsorber* x : {&a, &b}) {
    x->mass_choice = {true, 0.5, 5.0, 0};
    x->directions[0].k_choice = {true, 1e3, 1e6, 0};
    x->directions[0].c_choice = {true, 1.0, 500.0, 0};
  }
  return LumpedAbsorberDesign(chain(), {a, b});
}

const std::vector<Index> kBoundary = {40, kN - 1, kN, kN + 1};

solver::CraigBamptonOptions modes(int n) {
  solver::CraigBamptonOptions o;
  o.n_modes = n;
  return o;
}

Vector other_design(const Vector& p0) {
  Vector p = p0;
  for (Index i = 0; i < p.size(); ++i) p(i) *= 1.0 + 0.37 * std::sin(1.0 + i);
  return p;
}

ResponseSet band_set(Index n, double f1, double f2, int points) {
  ComplexVector F = ComplexVector::Zero(n);
  F(20) = 10.0;  // interior force: exercises the projection of the load too
  F(kN - 1) = Complex(0.0, 5.0);
  std::vector<double> f;
  for (int j = 0; j < points; ++j) f.push_back(f1 + (f2 - f1) * j / (points - 1));
  ResponseSet set;
  set.points = band_points(f, F);
  return set;
}

/// Amplitude error of the reduced outputs, max over frequencies and outputs, relative to each
/// output's largest full amplitude in the band (the analysis' criterion).
double frf_error(const ReducedDesign& red, const DesignModel& full, const Vector& p,
                 const ResponseSet& set, const std::vector<Vector>& ells) {
  std::vector<Output> full_out, red_out;
  for (std::size_t k = 0; k < ells.size(); ++k) {
    full_out.push_back({"o" + std::to_string(k), ells[k], -1, 1.0});
    red_out.push_back({"o" + std::to_string(k), red.reduce(ells[k]), -1, 1.0});
  }
  std::vector<ResponsePoint> red_pts = set.points;
  for (ResponsePoint& pt : red_pts) pt.force = red.reduce(pt.force);
  const ComplexMatrix yf = harmonic_outputs(full, p, set.points, full_out, false).y;
  const ComplexMatrix yr = harmonic_outputs(red, p, red_pts, red_out, false).y;
  double worst = 0;
  for (Index k = 0; k < yf.rows(); ++k) {
    const double scale = yf.row(k).cwiseAbs().maxCoeff();
    worst = std::max(worst, (yr.row(k) - yf.row(k)).cwiseAbs().maxCoeff() / scale);
  }
  return worst;
}

TEST(ReducedDesign, MatricesAtAnotherDesignEqualTheExactProjection) {
  const LumpedAbsorberDesign full = chain_with_absorbers();
  const Vector p0 = full.initial_design();
  const ReducedDesign red(full, p0, kBoundary, modes(8));
  ASSERT_EQ(red.n_dofs(), 4 + 8);
  const Vector p = other_design(p0);
  solver::DynamicSystem r, f;
  red.assemble(p, r);
  full.assemble(p, f);
  // Route 2: project the full matrices at p directly. Equal because A(p) − A(p₀) lives in
  // the boundary block, where T has unit rows.
  const Matrix& T = red.T();
  const SparseMatrix* rs[4] = {&r.K, &r.M, &r.C, &r.Kh};
  const SparseMatrix* fs[4] = {&f.K, &f.M, &f.C, &f.Kh};
  for (int w = 0; w < 4; ++w) {
    const Matrix exact = T.transpose() * (*fs[w] * T);
    EXPECT_LT((Matrix(*rs[w]) - exact).norm() / exact.norm(), 1e-12) << w;
  }
  // The boundary block of the reduced K is the full K's boundary block (constraint modes on
  // a unit row) plus the static condensation of the interior: check the absorber rows, which
  // see no interior at all, entry by entry.
  const Matrix Kr(r.K), Kf(f.K);
  for (int a : {2, 3})
    for (int b = 0; b < 4; ++b)
      EXPECT_NEAR(Kr(a, b), Kf(kBoundary[a], kBoundary[b]), 1e-9 * Kf.norm()) << a << b;
}

TEST(ReducedDesign, DerivativesAreTheFullBoundaryBlocks) {
  const LumpedAbsorberDesign full = chain_with_absorbers();
  const Vector p0 = full.initial_design();
  const ReducedDesign red(full, p0, kBoundary, modes(8));
  const Vector p = other_design(p0);
  for (Index i = 0; i < full.n_parameters(); ++i) {
    solver::DynamicSystem dr, df;
    red.derivative(p, i, dr);
    full.derivative(p, i, df);
    const SparseMatrix* rs[3] = {&dr.K, &dr.M, &dr.C};
    const SparseMatrix* fs[3] = {&df.K, &df.M, &df.C};
    for (int w = 0; w < 3; ++w) {
      if (fs[w]->rows() == 0 || fs[w]->nonZeros() == 0) continue;
      ASSERT_GT(rs[w]->rows(), 0) << i << " " << w;
      const Matrix exact = red.T().transpose() * (*fs[w] * red.T());
      EXPECT_LT((Matrix(*rs[w]) - exact).norm(), 1e-12 * exact.norm()) << i << " " << w;
    }
  }
}

TEST(ReducedDesign, ObjectiveGradientMatchesCentralDifferences) {
  const LumpedAbsorberDesign full = chain_with_absorbers();
  const Vector p0 = full.initial_design();
  const ReducedDesign red(full, p0, kBoundary, modes(10));
  ResponseSet set = band_set(full.n_dofs(), 5.0, 40.0, 12);
  for (ResponsePoint& pt : set.points) pt.force = red.reduce(pt.force);
  set.outputs.push_back({"tip", red.reduce(unit(full.n_dofs(), kN - 1)), -1, 1.0});
  set.outputs.push_back({"mid", red.reduce(unit(full.n_dofs(), 30)), -1, 0.5});
  const Vector p = other_design(p0);
  Vector grad;
  const double J = rms_response(red, p, set, &grad);
  ASSERT_GT(J, 0.0);
  for (Index i = 0; i < p.size(); ++i) {
    const double h = 1e-5 * std::abs(p(i));
    Vector a = p, b = p;
    a(i) += h;
    b(i) -= h;
    const double fd = (rms_response(red, a, set) - rms_response(red, b, set)) / (2 * h);
    EXPECT_NEAR(grad(i), fd, 1e-6 * std::abs(fd) + 1e-9 * J / std::abs(p(i))) << i;
  }
}

TEST(ReducedDesign, FrfErrorFallsAsModesAreAddedAndACompleteBasisIsExact) {
  const LumpedAbsorberDesign full = chain_with_absorbers();
  const Vector p0 = full.initial_design();
  const Vector p = other_design(p0);
  const ResponseSet set = band_set(full.n_dofs(), 2.0, 60.0, 59);
  const std::vector<Vector> ells = {unit(full.n_dofs(), kN - 1), unit(full.n_dofs(), 30),
                                    unit(full.n_dofs(), kN + 1)};
  double previous = 1e300;
  for (int m : {4, 10, 20, 35}) {
    const ReducedDesign red(full, p0, kBoundary, modes(m));
    const double e = frf_error(red, full, p, set, ells);
    EXPECT_LT(e, previous) << m;
    previous = e;
  }
  EXPECT_LT(previous, 1e-3);  // 35 of 58 interior modes: well below 0.1 %
  // 57 of 58 interior modes (the eigen solver's limit is n − 1): only the highest, far above
  // the band, is missing, and its quasi-static part is in the constraint modes
  const ReducedDesign all(full, p0, kBoundary, modes(kN + 2 - 4));
  EXPECT_EQ(all.n_modes(), kN + 2 - 4 - 1);
  EXPECT_LT(frf_error(all, full, p, set, ells), 1e-5);
}

TEST(ReducedDesign, CutoffKeepsEveryFixedInterfaceModeBelowIt) {
  const LumpedAbsorberDesign full = chain_with_absorbers();
  solver::CraigBamptonOptions o;
  o.cutoff_hz = 50.0;
  const ReducedDesign red(full, full.initial_design(), kBoundary, o);
  const Vector f = red.interface_frequencies_hz();
  ASSERT_GE(f.size(), 3);
  EXPECT_LE(f.maxCoeff(), 50.0);
  o.cutoff_hz = 0;
  o.n_modes = static_cast<int>(f.size()) + 1;
  const ReducedDesign more(full, full.initial_design(), kBoundary, o);
  EXPECT_GT(more.interface_frequencies_hz()(f.size()), 50.0);  // the next one is above
}

TEST(ReducedDesign, ParameterOnAnInteriorDofIsRefusedByName) {
  const LumpedAbsorberDesign full = chain_with_absorbers();
  // absorber 'a' attaches at DOF 40: leave it out of the boundary
  try {
    const ReducedDesign red(full, full.initial_design(), {kN - 1, kN, kN + 1}, modes(5));
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("parameter 'a."));
    EXPECT_THAT(e.what(), ::testing::HasSubstr("interior"));
  }
}

}  // namespace
}  // namespace tmdfe::absorber::test
