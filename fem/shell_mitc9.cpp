/// \file MITC9 flat shell quadrilateral (Bucalem & Bathe 1993, "Higher-order MITC general
/// shell elements", IJNME 36; tying as restated in Bathe, Lee & Ko 2000, "Insight into an
/// MITC9 shell element"). Formulation and conventions: shell_element.h.
/// Hand-written: no maintained C++ library offers shell element matrices on their own.
#include <cmath>

#include "fem/shell_detail.h"
#include "fem/shell_element.h"

namespace tmdfe::fem {

namespace {

using namespace shell_detail;

constexpr int kN = 9;
/// Node positions in (ξ, η), Gmsh order: corners, mid-sides 12 23 34 41, centre.
constexpr double kXi9[kN] = {-1, 1, 1, -1, 0, 1, 0, -1, 0};
constexpr double kEta9[kN] = {-1, -1, 1, 1, -1, 0, 1, 0, 0};
const double kA = 1.0 / std::sqrt(3.0);  // tying abscissa of the linear direction
const double kB = std::sqrt(0.6);        // tying abscissae ±b of the quadratic direction
const double kG3[3] = {-std::sqrt(0.6), 0.0, std::sqrt(0.6)};  // 3-point Gauss
constexpr double kW3[3] = {5.0 / 9.0, 8.0 / 9.0, 5.0 / 9.0};

/// 1-D quadratic Lagrange functions through −1, 0, 1 at the node abscissa `c` and derivative.
double lag2(double c, double s) {
  return c == 0.0 ? 1.0 - s * s : 0.5 * s * (s + c);
}
double dlag2(double c, double s) { return c == 0.0 ? -2.0 * s : s + 0.5 * c; }

/// Linear Lagrange through ±a (k = 0: −a, 1: +a) and quadratic through −b, 0, b (k = 0, 1, 2).
double lin_a(int k, double s) { return 0.5 * (1.0 + (k == 0 ? -s : s) / kA); }
double quad_b(int k, double s) {
  if (k == 1) return 1.0 - s * s / (kB * kB);
  return 0.5 * s * (s + (k == 0 ? -kB : kB)) / (kB * kB);
}

struct Quad9Point : Point<kN> {
  double dxi[kN], deta[kN];
  Eigen::Matrix2d J, Jinv;  // J = [x,ξ y,ξ; x,η y,η]
  double detJ = 0.0;
};

Quad9Point quad9_point(const Flat<kN>& f, double xi, double eta) {
  Quad9Point p;
  p.J.setZero();
  for (int i = 0; i < kN; ++i) {
    const double lx = lag2(kXi9[i], xi), ly = lag2(kEta9[i], eta);
    p.N_[i] = lx * ly;
    p.dxi[i] = dlag2(kXi9[i], xi) * ly;
    p.deta[i] = lx * dlag2(kEta9[i], eta);
    p.J(0, 0) += p.dxi[i] * f.x[i];
    p.J(0, 1) += p.dxi[i] * f.y[i];
    p.J(1, 0) += p.deta[i] * f.x[i];
    p.J(1, 1) += p.deta[i] * f.y[i];
  }
  p.detJ = p.J.determinant();
  p.Jinv = p.J.inverse();
  for (int i = 0; i < kN; ++i) {
    p.dx[i] = p.Jinv(0, 0) * p.dxi[i] + p.Jinv(0, 1) * p.deta[i];
    p.dy[i] = p.Jinv(1, 0) * p.dxi[i] + p.Jinv(1, 1) * p.deta[i];
  }
  return p;
}

/// Covariant strains at a point straight from the interpolation, rows: e_ξξ, e_ηη, 2e_ξη,
/// γ_ξ, γ_η, with e_αβ = ½(g_α·u,β + g_β·u,α) and γ_α = w,α + x,α θ₂ − y,α θ₁.
Eigen::Matrix<double, 5, 6 * kN> covariant_rows(const Quad9Point& p) {
  Eigen::Matrix<double, 5, 6 * kN> B = Eigen::Matrix<double, 5, 6 * kN>::Zero();
  const double xr = p.J(0, 0), yr = p.J(0, 1), xs = p.J(1, 0), ys = p.J(1, 1);
  for (int i = 0; i < kN; ++i) {
    const int c = 6 * i;
    B(0, c + kU) = xr * p.dxi[i];
    B(0, c + kV) = yr * p.dxi[i];
    B(1, c + kU) = xs * p.deta[i];
    B(1, c + kV) = ys * p.deta[i];
    B(2, c + kU) = xr * p.deta[i] + xs * p.dxi[i];
    B(2, c + kV) = yr * p.deta[i] + ys * p.dxi[i];
    B(3, c + kW) = p.dxi[i];
    B(3, c + kT2) = xr * p.N_[i];
    B(3, c + kT1) = -yr * p.N_[i];
    B(4, c + kW) = p.deta[i];
    B(4, c + kT2) = xs * p.N_[i];
    B(4, c + kT1) = -ys * p.N_[i];
  }
  return B;
}

/// The tied covariant strains sampled once per element: family r (e_ξξ, γ_ξ) at (±a, {−b,0,b}),
/// family s (e_ηη, γ_η) at ({−b,0,b}, ±a), e_ξη at (±a, ±a).
struct Tying {
  Row1<kN> err[2][3], grt[2][3];  // [ξ index][η index]
  Row1<kN> ess[3][2], gst[3][2];  // [ξ index][η index]
  Row1<kN> ers[2][2];
};

Tying tying(const Flat<kN>& f) {
  Tying t;
  const double lin[2] = {-kA, kA}, quad[3] = {-kB, 0.0, kB};
  for (int i = 0; i < 2; ++i) {
    for (int j = 0; j < 3; ++j) {
      const auto r = covariant_rows(quad9_point(f, lin[i], quad[j]));
      t.err[i][j] = r.row(0);
      t.grt[i][j] = r.row(3);
      const auto s = covariant_rows(quad9_point(f, quad[j], lin[i]));
      t.ess[j][i] = s.row(1);
      t.gst[j][i] = s.row(4);
    }
    for (int j = 0; j < 2; ++j) t.ers[i][j] = covariant_rows(quad9_point(f, lin[i], lin[j])).row(2);
  }
  return t;
}

/// Membrane (ε_xx, ε_yy, γ_xy) and shear (γ_x, γ_y) rows at p from the tied covariant strains:
/// ε = J⁻¹ E J⁻ᵀ, γ = J⁻¹ (γ_ξ, γ_η).
void mitc9_rows(const Tying& t, const Quad9Point& p, double xi, double eta, Row3<kN>& Bm,
                Row2<kN>& Bs) {
  Row1<kN> err = Row1<kN>::Zero(), ess = err, ers = err, grt = err, gst = err;
  for (int i = 0; i < 2; ++i) {
    for (int j = 0; j < 3; ++j) {
      const double wr = lin_a(i, xi) * quad_b(j, eta), ws = quad_b(j, xi) * lin_a(i, eta);
      err += wr * t.err[i][j];
      grt += wr * t.grt[i][j];
      ess += ws * t.ess[j][i];
      gst += ws * t.gst[j][i];
    }
    for (int j = 0; j < 2; ++j) ers += lin_a(i, xi) * lin_a(j, eta) * t.ers[i][j];
  }
  const double a = p.Jinv(0, 0), b = p.Jinv(0, 1), c = p.Jinv(1, 0), d = p.Jinv(1, 1);
  // ers holds 2e_ξη: E₁₂ = ers/2.
  Bm.row(0) = a * a * err + a * b * ers + b * b * ess;
  Bm.row(1) = c * c * err + c * d * ers + d * d * ess;
  Bm.row(2) = 2.0 * a * c * err + (a * d + b * c) * ers + 2.0 * b * d * ess;
  Bs.row(0) = a * grt + b * gst;
  Bs.row(1) = c * grt + d * gst;
}

template <typename F>
void for_quad9_gauss(const Flat<kN>& f, F&& fn) {
  for (int j = 0; j < 3; ++j) {
    for (int i = 0; i < 3; ++i) {
      const Quad9Point p = quad9_point(f, kG3[i], kG3[j]);
      fn(p, kG3[i], kG3[j], kW3[i] * kW3[j] * p.detJ);
    }
  }
}

}  // namespace

void shell_quad9_stiffness(const std::array<Vec3, 9>& x, double t, const Material& mat,
                           double offset, Mat54& K, const ShellOptions& opts) {
  const Flat<kN> f = flatten<kN>(x, offset);
  const Rigidities r = rigidities(mat, t, opts);
  const Tying ty = tying(f);
  Mat54 Kl = Mat54::Zero();
  for_quad9_gauss(f, [&](const Quad9Point& p, double xi, double eta, double w) {
    Row3<kN> Bm;
    Row2<kN> Bs;
    if (opts.mitc_shear) {
      mitc9_rows(ty, p, xi, eta, Bm, Bs);
    } else {
      Bm = membrane_b<kN>(p);
      Bs = direct_shear_b<kN>(p);
    }
    const Row3<kN> Bb = bending_b<kN>(p);
    const Row1<kN> Bd = drilling_b<kN>(p);
    Kl.noalias() += w * (Bm.transpose() * r.Dm * Bm + Bb.transpose() * r.Db * Bb +
                         r.ds * Bs.transpose() * Bs + r.drill * Bd.transpose() * Bd);
  });
  const Mat54 T = transformation(f);
  K.noalias() = T.transpose() * Kl * T;
}

void shell_quad9_mass(const std::array<Vec3, 9>& x, double t, const Material& mat,
                      double offset, Mat54& M) {
  const Flat<kN> f = flatten<kN>(x, offset);
  Eigen::Matrix<double, kN, kN> nn = Eigen::Matrix<double, kN, kN>::Zero();
  for_quad9_gauss(f, [&](const Quad9Point& p, double, double, double w) {
    const Eigen::Map<const Eigen::Matrix<double, kN, 1>> N(p.N_);
    nn.noalias() += w * N * N.transpose();
  });
  const Mat54 T = transformation(f);
  M.noalias() = T.transpose() * local_mass<kN>(nn, mat.rho, t) * T;
}

void shell_quad9_pressure(const std::array<Vec3, 9>& x, double p, double offset, Vec54& fg) {
  const Flat<kN> f = flatten<kN>(x, offset);
  Vec54 fl = Vec54::Zero();
  for_quad9_gauss(f, [&](const Quad9Point& q, double, double, double w) {
    for (int i = 0; i < kN; ++i) fl(6 * i + kW) += p * q.N_[i] * w;
  });
  fg.noalias() = transformation(f).transpose() * fl;
}

ShellResultants shell_quad9_resultants(const std::array<Vec3, 9>& x, double t,
                                       const Material& mat, double offset, const Vec54& u) {
  const Flat<kN> f = flatten<kN>(x, offset);
  const Quad9Point p = quad9_point(f, 0.0, 0.0);
  Row3<kN> Bm;
  Row2<kN> Bs;
  mitc9_rows(tying(f), p, 0.0, 0.0, Bm, Bs);
  const VecN<kN> q = transformation(f) * u;
  const Rigidities r = rigidities(mat, t, ShellOptions{});
  ShellResultants s;
  s.frame = f.R;
  s.N = r.Dm * (Bm * q);
  s.M = r.Db * (bending_b<kN>(p) * q);
  s.Q = r.ds * (Bs * q);
  return s;
}

}  // namespace tmdfe::fem
