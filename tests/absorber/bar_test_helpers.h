#pragma once
// Closed forms for the cantilever-bar absorber tests, written independently of the FE code.
#include <cmath>
#include <functional>
#include <numbers>

#include "absorber/bar_absorber.h"
#include "fem/assembly.h"
#include "fem/constraints.h"

namespace tmdfe::testing {

/// First root of f on (a, b) by scanning n steps for a sign change, then bisection.
inline double first_root(const std::function<double(double)>& f, double a, double b, int n) {
  double lo = a, f_lo = f(a);
  for (int i = 1; i <= n; ++i) {
    double hi = a + (b - a) * i / n;
    if (f_lo * f(hi) <= 0.0) {
      for (int k = 0; k < 200 && hi - lo > 1e-15 * hi; ++k) {
        const double mid = 0.5 * (lo + hi), f_mid = f(mid);
        if (f_lo * f_mid <= 0.0) {
          hi = mid;
        } else {
          lo = mid;
          f_lo = f_mid;
        }
      }
      return 0.5 * (lo + hi);
    }
    lo = hi;
    f_lo = f(hi);
  }
  return std::nan("");
}

/// Euler–Bernoulli cantilever (EI, ρA, length l) with a rigid tip body: mass M, rotary
/// inertia J about its CG, CG a distance e beyond the bar end on the axis. Clamped root;
/// Hamilton's principle gives at x = l:
///   EI w''' = −ω² M (w + e w'),   EI w'' = ω² (M e (w + e w') + J w').
/// With w = A(cosh βx − cos βx) + B(sinh βx − sin βx), β⁴ = ω² ρA/EI, the 2×2 determinant in
/// (A, B) vanishes at the natural frequencies. Returns the first, in Hz.
inline double eb_tip_body_hz(double EI, double rhoA, double l, double M, double J, double e) {
  auto det = [&](double beta) {
    const double x = beta * l;
    const double ch = std::cosh(x), sh = std::sinh(x), c = std::cos(x), s = std::sin(x);
    const double w[2] = {ch - c, sh - s};
    const double w1[2] = {beta * (sh + s), beta * (ch - c)};
    const double w2[2] = {beta * beta * (ch + c), beta * beta * (sh + s)};
    const double w3[2] = {beta * beta * beta * (sh - s), beta * beta * beta * (ch + c)};
    const double om2 = beta * beta * beta * beta * EI / rhoA;
    double a[2][2];
    for (int k = 0; k < 2; ++k) {
      const double cg = w[k] + e * w1[k];
      a[0][k] = EI * w3[k] + om2 * M * cg;
      a[1][k] = EI * w2[k] - om2 * (M * e * cg + J * w1[k]);
    }
    return (a[0][0] * a[1][1] - a[0][1] * a[1][0]) / (ch * ch);
  };
  const double beta = first_root(det, 1e-3 / l, 2.0 / l, 4000);
  return beta * beta * std::sqrt(EI / rhoA) / (2.0 * std::numbers::pi);
}

/// λ₁ of the tip-mass cantilever, 1 + cos λ cosh λ + nλ(cos λ sinh λ − sin λ cosh λ) = 0.
inline double tip_mass_lambda(double n) {
  return first_root(
      [n](double x) {
        return (1.0 + std::cos(x) * std::cosh(x) +
                n * x * (std::cos(x) * std::sinh(x) - std::sin(x) * std::cosh(x))) /
               std::cosh(x);
      },
      0.05, 1.9, 2000);
}

/// Massless Timoshenko cantilever (EI, κGA, l) carrying a rigid body at its end (mass M,
/// inertia J about the CG, CG offset e along the axis): lowest root of det(K − ω² M₂) = 0 with
/// K = F⁻¹, F = [[l³/3EI + l/κGA, l²/2EI], [l²/2EI, l/EI]], M₂ = [[M, Me], [Me, J + Me²]]. Hz.
inline double massless_bar_tip_body_hz(double EI, double kGA, double l, double M, double J,
                                       double e) {
  Eigen::Matrix2d F;
  F << l * l * l / (3 * EI) + l / kGA, l * l / (2 * EI), l * l / (2 * EI), l / EI;
  Eigen::Matrix2d Mb;
  Mb << M, M * e, M * e, J + M * e * e;
  const Eigen::Matrix2d K = F.inverse();
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::Matrix2d> es(K, Mb);
  return std::sqrt(es.eigenvalues()(0)) / (2.0 * std::numbers::pi);
}

/// Static displacement (full vector) of a model under a full-size load.
inline Vector static_solve(const fem::Model& m, const Vector& f_full) {
  const fem::GlobalMatrices g = fem::assemble(m);
  const fem::Constraints con(m);
  const Matrix K = Matrix(con.reduce(g.K));
  const Vector u = K.ldlt().solve(Vector(con.reduce_rhs(f_full)));
  return con.expand(u);
}

/// Steel (the study's E), 6×6 mm bar on the ground along global x, section y = global y.
inline absorber::BarAbsorberSpec steel_bar(double l, int n = 8) {
  absorber::BarAbsorberSpec s;
  s.length = l;
  s.n_elements = n;
  s.material = {200e9, 0.3, 7850};
  s.tip.shape = absorber::TipShape::lumped;
  s.tip.mass = 0.0;
  return s;
}

}  // namespace tmdfe::testing
