// Craig–Bampton reduction vs the full system: boundary statics exact, eigenvalues and FRFs
// converging with the kept fixed-interface modes, a complete basis exact.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <iostream>
#include <numbers>

#include "common/error.h"
#include "solver/craig_bampton.h"
#include "test_matrices.h"

namespace tmdfe::solver::test {
namespace {

struct Problem {
  DynamicSystem sys;
  std::vector<Index> boundary;
};

Problem make_problem() {
  auto [K, M] = grid_problem(12, 9, 0.1, 0.1, 7);
  Problem p;
  p.sys.K = K;
  p.sys.M = M;
  // Rayleigh damping, ζ ≈ 2.5–4 % over the first six modes (6.4–16 Hz). At a resonance a
  // relative frequency error δ becomes a response error of about δ/ζ.
  p.sys.C = SparseMatrix(2e-4 * K + 2.5 * M);
  p.boundary = {13, 14, 50, 77, 100};
  return p;
}

Vector dense_eigenvalues(const SparseMatrix& K, const SparseMatrix& M) {
  return Eigen::GeneralizedSelfAdjointEigenSolver<Matrix>{Matrix(K), Matrix(M)}.eigenvalues();
}

TEST(CraigBampton, BoundaryStaticsAreExact) {
  const Problem p = make_problem();
  CraigBamptonOptions opt;
  opt.n_modes = 4;
  const CraigBamptonModel cb = craig_bampton(p.sys, p.boundary, opt);
  ASSERT_EQ(cb.reduced.K.rows(), 5 + 4);
  // Unit loads on the boundary DOFs: the reduced static response equals the full one there.
  const Matrix Kfull(p.sys.K);
  Matrix F = Matrix::Zero(p.sys.n_dofs(), 5);
  for (Index k = 0; k < 5; ++k) F(p.boundary[k], k) = 1.0;
  const Matrix u = Kfull.ldlt().solve(F);
  const Matrix ur = Matrix(cb.reduced.K).ldlt().solve(cb.T.transpose() * F);
  const Matrix back = cb.T * ur;
  EXPECT_LT((back - u).norm() / u.norm(), 1e-10);  // whole field: constraint modes are K-exact
}

TEST(CraigBampton, EigenvaluesConvergeAndACompleteBasisIsExact) {
  const Problem p = make_problem();
  const Vector full = dense_eigenvalues(p.sys.K, p.sys.M);
  double previous = 1e300;
  for (int m : {2, 8, 30}) {
    CraigBamptonOptions opt;
    opt.n_modes = m;
    const CraigBamptonModel cb = craig_bampton(p.sys, p.boundary, opt);
    const Vector red = dense_eigenvalues(cb.reduced.K, cb.reduced.M);
    double worst = 0;
    for (Index i = 0; i < 5; ++i) {
      EXPECT_GE(red(i), full(i) * (1 - 1e-12)) << "Rayleigh–Ritz bounds from above";
      worst = std::max(worst, (red(i) - full(i)) / full(i));
    }
    EXPECT_LT(worst, previous);
    previous = worst;
  }
  EXPECT_LT(previous, 1e-3);
  CraigBamptonOptions all;
  all.cutoff_hz = 1e6;  // every interior mode
  all.modal.dense_limit = 1000;
  const CraigBamptonModel cb = craig_bampton(p.sys, p.boundary, all);
  const Vector red = dense_eigenvalues(cb.reduced.K, cb.reduced.M);
  ASSERT_EQ(red.size(), full.size() - 0);
  EXPECT_LT((red - full).cwiseQuotient(full).cwiseAbs().maxCoeff(), 1e-9);
}

/// Largest FRF error at the interface DOFs over 0 < f ≤ f_max for a unit force on the first,
/// per channel relative to its largest response in the band (a pointwise ratio is meaningless
/// at a channel's anti-resonances).
double interface_frf_error(const Problem& p, const CraigBamptonModel& cb, double f_max) {
  DirectHarmonicSolver direct(p.sys), reduced(cb.reduced);
  ComplexMatrix F = ComplexMatrix::Zero(p.sys.n_dofs(), 1);
  F(p.boundary[0], 0) = 1.0;
  const ComplexMatrix Fr = cb.T.transpose().cast<Complex>() * F;
  const Index nb = cb.n_boundary();
  Vector err = Vector::Zero(nb), peak = Vector::Zero(nb);
  for (int k = 1; k <= 60; ++k) {
    const double w = 2 * std::numbers::pi * f_max * k / 60.0;
    ComplexMatrix q, qr;
    EXPECT_EQ(direct.solve(w, 0, F, q), HarmonicStatus::success);
    EXPECT_EQ(reduced.solve(w, 0, Fr, qr), HarmonicStatus::success);
    for (Index b = 0; b < nb; ++b) {
      err(b) = std::max(err(b), std::abs(qr(b, 0) - q(p.boundary[b], 0)));
      peak(b) = std::max(peak(b), std::abs(q(p.boundary[b], 0)));
    }
  }
  return err.cwiseQuotient(peak).maxCoeff();
}

TEST(CraigBampton, FrfAtTheInterfaceConvergesWithTheCutoff) {
  const Problem p = make_problem();
  const Vector full = dense_eigenvalues(p.sys.K, p.sys.M);
  const double f6 = std::sqrt(full(5)) / (2 * std::numbers::pi);
  std::vector<double> errors;
  for (double factor : {1.5, 3.0, 6.0}) {
    CraigBamptonOptions opt;
    opt.cutoff_hz = factor * f6;
    errors.push_back(interface_frf_error(p, craig_bampton(p.sys, p.boundary, opt), f6));
  }
  std::cout << "interface FRF error, cut-off 1.5/3/6 x f6: " << errors[0] << " " << errors[1]
            << " " << errors[2] << "\n";
  EXPECT_LT(errors[1], errors[0]);
  EXPECT_LT(errors[2], errors[1]);
  EXPECT_LT(errors[2], 1e-2);
}

TEST(CraigBampton, BadBoundaryIsRejected) {
  const Problem p = make_problem();
  EXPECT_THROW(craig_bampton(p.sys, {}), InputError);
  EXPECT_THROW(craig_bampton(p.sys, {3, 3}), InputError);
  EXPECT_THROW(craig_bampton(p.sys, {-1}), InputError);
}

}  // namespace
}  // namespace tmdfe::solver::test
