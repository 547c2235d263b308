// Section library against hand-computed values and closed-form limits.
#include "fem/section.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace tmdfe::fem {
namespace {

constexpr double kNu = 0.3;

void expect_rel(double actual, double expected, double tol) {
  EXPECT_NEAR(actual, expected, tol * std::abs(expected));
}

/// Exact Saint-Venant torsion constant of an a × c rectangle (a ≥ c), Timoshenko & Goodier
/// §109: J = a c³ [1/3 − (64/π⁵)(c/a) Σ_{n odd} tanh(nπa/(2c))/n⁵].
double rectangle_torsion_exact(double a, double c) {
  constexpr double pi = std::numbers::pi;
  double sum = 0.0;
  for (int n = 1; n < 400; n += 2) sum += std::tanh(n * pi * a / (2.0 * c)) / std::pow(n, 5);
  return a * c * c * c * (1.0 / 3.0 - 64.0 / std::pow(pi, 5) * (c / a) * sum);
}

TEST(Section, SquareBar6mmHandValues) {
  const SectionProperties s = rectangle_section(0.006, 0.006, kNu);
  expect_rel(s.A, 3.6e-5, 1e-12);
  expect_rel(s.Iy, 1.08e-10, 1e-12);
  expect_rel(s.Iz, 1.08e-10, 1e-12);
  // Roark: a⁴ (1/3 − 0.21 · 11/12) = 0.1408333 a⁴
  expect_rel(s.J, 1.8252e-10, 1e-12);
  const double kappa = 13.0 / 15.3;  // 10(1+ν)/(12+11ν) at ν = 0.3
  expect_rel(s.Asy, kappa * 3.6e-5, 1e-12);
  expect_rel(s.Asz, kappa * 3.6e-5, 1e-12);
}

TEST(Section, RectangleAxesFollowWidthAndHeight) {
  // b along y, h along z: Iy = b h³/12 (bending about y), Iz = h b³/12.
  const SectionProperties s = rectangle_section(0.01, 0.02, kNu);
  expect_rel(s.Iy, 0.01 * 8e-6 / 12.0, 1e-12);
  expect_rel(s.Iz, 0.02 * 1e-6 / 12.0, 1e-12);
  expect_rel(s.J, 4.5776041666666667e-9, 1e-12);
  const SectionProperties t = rectangle_section(0.02, 0.01, kNu);
  expect_rel(t.Iy, s.Iz, 1e-12);
  expect_rel(t.Iz, s.Iy, 1e-12);
  expect_rel(t.J, s.J, 1e-12);
}

TEST(Section, RectangleTorsionMatchesSaintVenantSeries) {
  // Roark's one-line formula is within 0.5 % of the exact series (worst near a/c ≈ 1.15).
  for (double ratio : {1.0, 1.15, 1.5, 2.0, 3.0, 5.0, 10.0}) {
    const SectionProperties s = rectangle_section(0.01, 0.01 * ratio, kNu);
    expect_rel(s.J, rectangle_torsion_exact(0.01 * ratio, 0.01), 5e-3);
  }
  expect_rel(rectangle_torsion_exact(1.0, 1.0), 0.140577, 1e-5);  // classic 0.1406 a⁴
}

TEST(Section, CowperKappaRectangleAndCircle) {
  const SectionProperties r0 = rectangle_section(0.01, 0.03, 0.0);
  const SectionProperties c0 = circle_section(0.02, 0.0);
  expect_rel(r0.Asz / r0.A, 5.0 / 6.0, 1e-12);
  expect_rel(c0.Asz / c0.A, 6.0 / 7.0, 1e-12);
  const SectionProperties r = rectangle_section(0.01, 0.03, kNu);
  const SectionProperties c = circle_section(0.02, kNu);
  expect_rel(r.Asy / r.A, 0.8496732026, 1e-9);
  expect_rel(c.Asy / c.A, 0.8863636364, 1e-9);
}

TEST(Section, CircleHandValues) {
  const SectionProperties s = circle_section(0.02, kNu);
  expect_rel(s.A, 3.14159265358979e-4, 1e-12);
  expect_rel(s.Iy, 7.85398163397448e-9, 1e-12);
  expect_rel(s.Iz, 7.85398163397448e-9, 1e-12);
  expect_rel(s.J, 1.570796326794897e-8, 1e-12);
}

TEST(Section, TubeHandValuesAndLimits) {
  const SectionProperties s = tube_section(0.06, 0.004, kNu);  // ro = 30 mm, ri = 26 mm
  expect_rel(s.A, 7.037167544041138e-4, 1e-12);
  expect_rel(s.Iy, 2.7726440123522074e-7, 1e-12);
  expect_rel(s.J, 2.0 * 2.7726440123522074e-7, 1e-12);
  expect_rel(s.Asz / s.A, 0.5349496621730878, 1e-12);
  // Wall = radius: the solid circle.
  const SectionProperties solid = tube_section(0.02, 0.01, kNu);
  const SectionProperties circle = circle_section(0.02, kNu);
  expect_rel(solid.A, circle.A, 1e-12);
  expect_rel(solid.J, circle.J, 1e-12);
  expect_rel(solid.Asy, circle.Asy, 1e-12);
  // Vanishing wall: Cowper's thin-walled tube κ = 2(1+ν)/(4+3ν).
  const SectionProperties thin = tube_section(0.1, 1e-6, kNu);
  expect_rel(thin.Asy / thin.A, 2.0 * 1.3 / 4.9, 1e-4);
}

TEST(Section, SquareHollow60x60x4HandValues) {
  const SectionProperties s = rect_hollow_section(0.06, 0.06, 0.004, kNu);
  expect_rel(s.A, 8.96e-4, 1e-12);
  expect_rel(s.Iy, 4.706986666666667e-7, 1e-12);
  expect_rel(s.Iz, 4.706986666666667e-7, 1e-12);
  // Bredt on the 56 mm midline square: 2 t (56²)² / 112 mm
  expect_rel(s.J, 7.02464e-7, 1e-12);
  // Cowper thin-walled square tube: κ = 20(1+ν)/(48+39ν)
  expect_rel(s.Asz / s.A, 26.0 / 59.7, 1e-12);
  expect_rel(s.Asy / s.A, 26.0 / 59.7, 1e-12);
}

TEST(Section, RectHollowShearAreaFollowsTheWebs) {
  // 50 (y) × 100 (z) × 5: shear along z runs in the two 100 mm walls.
  const SectionProperties s = rect_hollow_section(0.05, 0.1, 0.005, kNu);
  expect_rel(s.A, 1.4e-3, 1e-12);
  expect_rel(s.Asz, 8.966081109384526e-4, 1e-10);
  expect_rel(s.Asy, 3.192991410388146e-4, 1e-10);
  EXPECT_GT(s.Asz, 0.8 * 2 * 0.1 * 0.005);   // close to the web area
  EXPECT_LT(s.Asy, 1.0 * 2 * 0.05 * 0.005);  // below the (short) web area
  const SectionProperties t = rect_hollow_section(0.1, 0.05, 0.005, kNu);
  expect_rel(t.Asy, s.Asz, 1e-12);
  expect_rel(t.Iz, s.Iy, 1e-12);
}

TEST(Section, ISectionHandValues) {
  const SectionProperties s = i_section(0.1, 0.2, 0.006, 0.01, kNu);
  expect_rel(s.A, 3.08e-3, 1e-12);
  expect_rel(s.Iy, 2.0982666666666668e-5, 1e-12);
  expect_rel(s.Iz, 1.669906666666667e-6, 1e-12);
  expect_rel(s.J, 7.962666666666667e-8, 1e-12);
  expect_rel(s.Asz, 1.2e-3, 1e-12);
  expect_rel(s.Asy, 1.666666666666667e-3, 1e-12);
}

}  // namespace
}  // namespace tmdfe::fem
