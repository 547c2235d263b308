/// \file Section library: area, second moments, torsion constant and Cowper shear areas.
#include "fem/section.h"

#include <algorithm>
#include <numbers>

namespace tmdfe::fem {

namespace {

/// Cowper (1966), Table 1, thin-walled box section, for shear parallel to the webs:
/// \f$\kappa = \frac{10(1+\nu)(1+3m)^2}{(12+72m+150m^2+90m^3) + \nu(11+66m+135m^2+90m^3)
///   + 10n^2((3+\nu)m + 3m^2)}\f$, with \f$m = b t_f/(h t_w)\f$ and \f$n = b/h\f$; b is the
/// flange (normal to the shear), h the web (along the shear), measured on the wall midline.
/// For a square tube (m = n = 1) it reduces to Cowper's 20(1+ν)/(48+39ν).
double cowper_box_kappa(double b, double h, double nu) {
  const double m = b / h;  // equal wall thickness: m = b t / (h t)
  const double n = b / h;
  const double m2 = m * m;
  const double m3 = m2 * m;
  const double num = 10.0 * (1.0 + nu) * (1.0 + 3.0 * m) * (1.0 + 3.0 * m);
  const double den = (12.0 + 72.0 * m + 150.0 * m2 + 90.0 * m3) +
                     nu * (11.0 + 66.0 * m + 135.0 * m2 + 90.0 * m3) +
                     10.0 * n * n * ((3.0 + nu) * m + 3.0 * m2);
  return num / den;
}

}  // namespace

/// A = bh, Iy = bh³/12, Iz = hb³/12. Torsion (Roark, Table 10.7 case 4, a ≥ c the long and
/// short sides): \f$J = a c^3 [1/3 - 0.21 (c/a)(1 - c^4/(12 a^4))]\f$.
/// Shear (Cowper 1966): \f$\kappa = 10(1+\nu)/(12+11\nu)\f$ in both directions.
SectionProperties rectangle_section(double b, double h, double nu) {
  SectionProperties s;
  s.A = b * h;
  s.Iy = b * h * h * h / 12.0;
  s.Iz = h * b * b * b / 12.0;
  const double a = std::max(b, h);
  const double c = std::min(b, h);
  const double r = c / a;
  s.J = a * c * c * c * (1.0 / 3.0 - 0.21 * r * (1.0 - r * r * r * r / 12.0));
  const double kappa = 10.0 * (1.0 + nu) / (12.0 + 11.0 * nu);
  s.Asy = kappa * s.A;
  s.Asz = kappa * s.A;
  return s;
}

/// A = πd²/4, I = πd⁴/64, J = πd⁴/32; Cowper (1966): \f$\kappa = 6(1+\nu)/(7+6\nu)\f$.
SectionProperties circle_section(double d, double nu) {
  constexpr double pi = std::numbers::pi;
  SectionProperties s;
  s.A = pi * d * d / 4.0;
  s.Iy = pi * d * d * d * d / 64.0;
  s.Iz = s.Iy;
  s.J = 2.0 * s.Iy;
  const double kappa = 6.0 * (1.0 + nu) / (7.0 + 6.0 * nu);
  s.Asy = kappa * s.A;
  s.Asz = kappa * s.A;
  return s;
}

/// A = π(ro² − ri²), I = π(ro⁴ − ri⁴)/4, J = 2I (polar moment). Cowper (1966), hollow
/// circle with \f$m = r_i/r_o\f$:
/// \f$\kappa = 6(1+\nu)(1+m^2)^2 / ((7+6\nu)(1+m^2)^2 + (20+12\nu)m^2)\f$.
SectionProperties tube_section(double d, double t, double nu) {
  constexpr double pi = std::numbers::pi;
  const double ro = 0.5 * d;
  const double ri = ro - t;
  SectionProperties s;
  s.A = pi * (ro * ro - ri * ri);
  s.Iy = pi * (ro * ro * ro * ro - ri * ri * ri * ri) / 4.0;
  s.Iz = s.Iy;
  s.J = 2.0 * s.Iy;
  const double m = ri / ro;
  const double p = (1.0 + m * m) * (1.0 + m * m);
  const double kappa = 6.0 * (1.0 + nu) * p / ((7.0 + 6.0 * nu) * p + (20.0 + 12.0 * nu) * m * m);
  s.Asy = kappa * s.A;
  s.Asz = kappa * s.A;
  return s;
}

/// Exact A, Iy, Iz of the b × h box (outer dimensions) with hole (b − 2t) × (h − 2t).
/// Torsion by Bredt on the midline (b − t) × (h − t):
/// \f$J = 4A_m^2/\oint ds/t = 2t\,((b-t)(h-t))^2/((b-t)+(h-t))\f$.
/// Shear areas with Cowper's thin-walled box κ (see cowper_box_kappa) on the midline.
SectionProperties rect_hollow_section(double b, double h, double t, double nu) {
  const double bi = b - 2.0 * t;
  const double hi = h - 2.0 * t;
  const double bm = b - t;
  const double hm = h - t;
  SectionProperties s;
  s.A = b * h - bi * hi;
  s.Iy = (b * h * h * h - bi * hi * hi * hi) / 12.0;
  s.Iz = (h * b * b * b - hi * bi * bi * bi) / 12.0;
  s.J = 2.0 * t * (bm * hm) * (bm * hm) / (bm + hm);
  s.Asz = cowper_box_kappa(bm, hm, nu) * s.A;  // shear along z: webs are the h walls
  s.Asy = cowper_box_kappa(hm, bm, nu) * s.A;  // shear along y: webs are the b walls
  return s;
}

/// Doubly symmetric I: A = 2 b tf + (h − 2tf) tw; Iy = (b h³ − (b − tw)(h − 2tf)³)/12;
/// Iz = (2 tf b³ + (h − 2tf) tw³)/12; J = (2 b tf³ + (h − 2tf) tw³)/3 (thin open walls).
/// Shear areas: along z the web h·tw (Cowper's thin-flange limit), along y (5/6)·2 b tf.
/// ν is not used (kept for a uniform signature with the other shapes).
SectionProperties i_section(double b, double h, double tw, double tf, double /*nu*/) {
  const double hw = h - 2.0 * tf;
  SectionProperties s;
  s.A = 2.0 * b * tf + hw * tw;
  s.Iy = (b * h * h * h - (b - tw) * hw * hw * hw) / 12.0;
  s.Iz = (2.0 * tf * b * b * b + hw * tw * tw * tw) / 12.0;
  s.J = (2.0 * b * tf * tf * tf + hw * tw * tw * tw) / 3.0;
  s.Asz = h * tw;
  s.Asy = 5.0 / 6.0 * 2.0 * b * tf;
  return s;
}

}  // namespace tmdfe::fem
