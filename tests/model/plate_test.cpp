// Plate vibration benchmarks with the MITC4 / MITC3 shells through assembly, constraints and
// the modal solver: NAFEMS FV16, Barton's cantilever plate, the simply supported Kirchhoff
// plate at t/a = 0.001 (no shear locking) and its convergence rate.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "plate_fixtures.h"

namespace tmdfe {
namespace {

using testing::fix;
using testing::fix_all;
using testing::make_plate;
using testing::PlateModel;
using testing::Reduced;

const fem::Material kNafems{200e9, 0.3, 8000};

Vector lowest_hz(const fem::Model& m, int n) {
  const Reduced r(m);
  solver::ModalOptions o;
  o.n_modes = n;
  const auto res = solver::solve_modes(r.K, r.M, o);
  EXPECT_EQ(res.status, solver::ModalStatus::success) << res.message;
  return res.frequencies_hz;
}

/// λ = ω a² √(ρt/D).
double lambda_factor(double a, double t, const fem::Material& mat) {
  const double D = mat.E * t * t * t / (12 * (1 - mat.nu * mat.nu));
  return 2 * std::numbers::pi * a * a * std::sqrt(mat.rho * t / D);
}

/// Cantilever square plate, edge x = 0 clamped (all six DOFs).
PlateModel cantilever_plate(double a, double t, int n, const mesh::PlateOptions& opts = {}) {
  PlateModel p = make_plate(a, a, n, n, t, kNafems, opts);
  for (int j = 0; j <= n; ++j) fix_all(p.model, p.grid.node(0, j));
  return p;
}

const double kFv16[6] = {0.421, 1.029, 2.582, 3.306, 3.753, 6.555};

void expect_fv16(const Vector& f, double tol, const char* what) {
  for (int i = 0; i < 6; ++i) {
    const double err = f(i) / kFv16[i] - 1;
    std::printf("  %s mode %d: %.4f Hz (target %.3f, %+.2f %%)\n", what, i + 1, f(i), kFv16[i],
                100 * err);
    EXPECT_LT(std::abs(err), tol) << what << " mode " << i + 1;
  }
}

// Consistent mass: the bilinear element converges from above (8×8 is +0.1 … +3.4 %).
TEST(NafemsFv16, QuadRegular16x16WithinOnePercent) {
  expect_fv16(lowest_hz(cantilever_plate(10, 0.05, 16).model, 6), 0.01, "quad 16x16");
}

TEST(NafemsFv16, QuadDistorted16x16WithinTwoPercent) {
  mesh::PlateOptions o;
  o.distortion = 0.3;
  o.seed = 16;
  expect_fv16(lowest_hz(cantilever_plate(10, 0.05, 16, o).model, 6), 0.02, "distorted 16x16");
}

TEST(NafemsFv16, Triangles16x16WithinTwoPercent) {
  mesh::PlateOptions o;
  o.triangles = true;
  expect_fv16(lowest_hz(cantilever_plate(10, 0.05, 16, o).model, 6), 0.02, "tri 16x16");
}

TEST(CantileverPlate, QuadMatchesBartonLambdaWithinOnePercent) {
  const double a = 1.0, t = 0.002;
  const double barton[6] = {3.492, 8.525, 21.43, 27.33, 31.11, 54.44};
  const Vector f = lowest_hz(cantilever_plate(a, t, 16).model, 6);
  for (int i = 0; i < 6; ++i) {
    const double lambda = f(i) * lambda_factor(a, t, kNafems);
    std::printf("  mode %d: lambda %.3f (Barton %.3f)\n", i + 1, lambda, barton[i]);
    EXPECT_NEAR(lambda / barton[i], 1.0, 0.01) << "mode " << i + 1;
  }
}

/// Square plate a = 1, t = 0.001, hard simply supported (w and the tangential rotation fixed
/// on the edges), in-plane DOFs fixed so that only plate bending remains.
PlateModel ss_plate(int n, bool triangles = false) {
  mesh::PlateOptions o;
  o.triangles = triangles;
  PlateModel p = make_plate(1.0, 1.0, n, n, 0.001, kNafems, o);
  for (int j = 0; j <= n; ++j) {
    for (int i = 0; i <= n; ++i) {
      const Index k = p.grid.node(i, j);
      fix(p.model, k, {0, 1, 5});
      if (i == 0 || i == n) fix(p.model, k, {2, 3});
      if ((j == 0 || j == n) && i != 0 && i != n) fix(p.model, k, {2, 4});
      if ((j == 0 || j == n) && (i == 0 || i == n)) fix(p.model, k, {4});
    }
  }
  return p;
}

const double kSs[6] = {19.739, 49.348, 49.348, 78.957, 98.696, 98.696};

void expect_ss(const Vector& f, double tol1, double tol, int n = 6) {
  for (int i = 0; i < n; ++i) {
    const double lambda = f(i) * lambda_factor(1.0, 0.001, kNafems);
    std::printf("  mode %d: lambda %.3f (exact %.3f, %+.2f %%)\n", i + 1, lambda, kSs[i],
                100 * (lambda / kSs[i] - 1));
    EXPECT_NEAR(lambda / kSs[i], 1.0, i == 0 ? tol1 : tol) << "mode " << i + 1;
  }
}

// Mode 1 within 1 % at 16×16 (modes 2–4, 8 cells per half wave: within 2 %; modes 5–6 are
// +4 % there); a locking element at t/a = 0.001 would be off by orders of magnitude.
TEST(SimplySupportedPlate, ThinQuad16x16WithinOnePercentOfKirchhoff) {
  expect_ss(lowest_hz(ss_plate(16).model, 4), 0.01, 0.02, 4);
}

TEST(SimplySupportedPlate, ThinQuad32x32AllSixWithinOnePercent) {
  expect_ss(lowest_hz(ss_plate(32).model, 6), 0.01, 0.01);
}

TEST(SimplySupportedPlate, ThinTriangles32x32WithinTwoPercentOfKirchhoff) {
  expect_ss(lowest_hz(ss_plate(32, true).model, 6), 0.01, 0.02);
}

// Bilinear MITC4 converges as h² in frequency: each halving of h cuts the first-mode error
// by about 4. A locking element would stall far from the Kirchhoff value instead.
TEST(SimplySupportedPlate, FirstModeConvergesAtSecondOrder) {
  double prev = 0;
  for (int n : {4, 8, 16}) {
    const double lambda = lowest_hz(ss_plate(n).model, 1)(0) * lambda_factor(1.0, 0.001, kNafems);
    const double err = std::abs(lambda / kSs[0] - 1);
    std::printf("  %2dx%-2d lambda %.4f error %.3e", n, n, lambda, err);
    if (prev > 0) std::printf(" ratio %.2f", prev / err);
    std::printf("\n");
    if (prev > 0) {
      EXPECT_GT(prev / err, 3.0);
      EXPECT_LT(prev / err, 5.5);
    }
    prev = err;
  }
}

}  // namespace
}  // namespace tmdfe
