/// \file MITC4 quadrilateral and MITC3 triangle flat shells (formulation: shell_element.h).
/// Hand-written: no maintained C++ library offers shell element matrices on their own.
#include "fem/shell_element.h"

#include <algorithm>
#include <cmath>

#include "fem/mass_element.h"
#include "fem/shell_detail.h"

namespace tmdfe::fem {

namespace {

using namespace shell_detail;

// ---------------------------------------------------------------- quadrilateral
constexpr double kXi[4] = {-1.0, 1.0, 1.0, -1.0};
constexpr double kEta[4] = {-1.0, -1.0, 1.0, 1.0};
const double kGauss = 1.0 / std::sqrt(3.0);

struct QuadPoint : Point<4> {
  Eigen::Matrix2d Jinv;
  double detJ = 0.0;
  double xi = 0.0, eta = 0.0;
};

QuadPoint quad_point(const Flat<4>& f, double xi, double eta) {
  QuadPoint p;
  p.xi = xi;
  p.eta = eta;
  double dxi[4], deta[4];
  Eigen::Matrix2d J = Eigen::Matrix2d::Zero();  // [x,ξ y,ξ; x,η y,η]
  for (int i = 0; i < 4; ++i) {
    p.N_[i] = 0.25 * (1.0 + xi * kXi[i]) * (1.0 + eta * kEta[i]);
    dxi[i] = 0.25 * kXi[i] * (1.0 + eta * kEta[i]);
    deta[i] = 0.25 * kEta[i] * (1.0 + xi * kXi[i]);
    J(0, 0) += dxi[i] * f.x[i];
    J(0, 1) += dxi[i] * f.y[i];
    J(1, 0) += deta[i] * f.x[i];
    J(1, 1) += deta[i] * f.y[i];
  }
  p.detJ = J.determinant();
  p.Jinv = J.inverse();
  for (int i = 0; i < 4; ++i) {
    p.dx[i] = p.Jinv(0, 0) * dxi[i] + p.Jinv(0, 1) * deta[i];
    p.dy[i] = p.Jinv(1, 0) * dxi[i] + p.Jinv(1, 1) * deta[i];
  }
  return p;
}

/// MITC4 (Bathe & Dvorkin 1986, eqs. 3–4): covariant γ_ξ tied at A (0,−1), C (0,+1), γ_η at
/// D (−1,0), B (+1,0); on an edge the covariant strain is edge_shear with scale ½ (x,ξ is
/// half the edge vector). Cartesian γ = J⁻¹ (γ_ξ, γ_η).
Row2<4> mitc4_shear_b(const Flat<4>& f, const QuadPoint& p) {
  const Row1<4> gA = edge_shear(f, 0, 1, 0.5), gC = edge_shear(f, 3, 2, 0.5);
  const Row1<4> gD = edge_shear(f, 0, 3, 0.5), gB = edge_shear(f, 1, 2, 0.5);
  Row2<4> cov;
  cov.row(0) = 0.5 * (1.0 - p.eta) * gA + 0.5 * (1.0 + p.eta) * gC;
  cov.row(1) = 0.5 * (1.0 - p.xi) * gD + 0.5 * (1.0 + p.xi) * gB;
  return p.Jinv * cov;
}

Row2<4> quad_shear_b(const Flat<4>& f, const QuadPoint& p, const ShellOptions& opts) {
  return opts.mitc_shear ? mitc4_shear_b(f, p) : direct_shear_b<4>(p);
}

template <typename F>
void for_quad_gauss(const Flat<4>& f, F&& fn) {
  for (double eta : {-kGauss, kGauss}) {
    for (double xi : {-kGauss, kGauss}) fn(quad_point(f, xi, eta));
  }
}

// ---------------------------------------------------------------- triangle
struct TriGeom {
  double area = 0.0;
  double dx[3], dy[3];
  double xc = 0.0, yc = 0.0;
};

TriGeom tri_geom(const Flat<3>& f) {
  TriGeom g;
  const double a2 = (f.x[1] - f.x[0]) * (f.y[2] - f.y[0]) - (f.x[2] - f.x[0]) * (f.y[1] - f.y[0]);
  g.area = 0.5 * a2;
  for (int i = 0; i < 3; ++i) {
    const int j = (i + 1) % 3, k = (i + 2) % 3;
    g.dx[i] = (f.y[j] - f.y[k]) / a2;
    g.dy[i] = (f.x[k] - f.x[j]) / a2;
  }
  g.xc = (f.x[0] + f.x[1] + f.x[2]) / 3.0;
  g.yc = (f.y[0] + f.y[1] + f.y[2]) / 3.0;
  return g;
}

/// Point at barycentric coordinates L.
Point<3> tri_point(const TriGeom& g, const std::array<double, 3>& L) {
  Point<3> p;
  for (int i = 0; i < 3; ++i) {
    p.N_[i] = L[i];
    p.dx[i] = g.dx[i];
    p.dy[i] = g.dy[i];
  }
  return p;
}

/// Shear stabilisation constant α of the triangle (see shell_tri_stiffness).
constexpr double kTriShearAlpha = 0.1;

/// The edge-midpoint rule (exact for quadratics), weights A/3.
constexpr std::array<std::array<double, 3>, 3> kTriPoints = {
    {{0.5, 0.5, 0.0}, {0.0, 0.5, 0.5}, {0.5, 0.0, 0.5}}};

/// MITC3 shear (Lee & Bathe 2004): the field γ = (α₁ − α₃(y − y_c), α₂ + α₃(x − x_c)) whose
/// tangential component along each edge is constant and equal to the edge's tied value.
/// Returns the 3×18 map u → α.
Eigen::Matrix<double, 3, 18> mitc3_alpha(const Flat<3>& f, const TriGeom& g) {
  Eigen::Matrix<double, 3, 18> G;
  Mat3 E;
  for (int k = 0; k < 3; ++k) {
    const int a = k, b = (k + 1) % 3;
    const double dx = f.x[b] - f.x[a], dy = f.y[b] - f.y[a];
    const double L = std::hypot(dx, dy);
    const double tx = dx / L, ty = dy / L;
    const double mx = 0.5 * (f.x[a] + f.x[b]) - g.xc, my = 0.5 * (f.y[a] + f.y[b]) - g.yc;
    G.row(k) = edge_shear(f, a, b, 1.0 / L);
    E.row(k) << tx, ty, ty * mx - tx * my;
  }
  return E.inverse() * G;
}

Row2<3> tri_shear_b(const Flat<3>& f, const TriGeom& g, const Eigen::Matrix<double, 3, 18>& A,
                    const Point<3>& p, const ShellOptions& opts) {
  if (!opts.mitc_shear) return direct_shear_b<3>(p);
  double x = 0, y = 0;
  for (int i = 0; i < 3; ++i) {
    x += p.N_[i] * f.x[i];
    y += p.N_[i] * f.y[i];
  }
  Eigen::Matrix<double, 2, 3> P;
  P << 1.0, 0.0, -(y - g.yc), 0.0, 1.0, x - g.xc;
  return P * A;
}

}  // namespace

Mat3 shell_frame(const Vec3* x, int n) {
  const Vec3 normal =
      (n == 4 ? (x[2] - x[0]).cross(x[3] - x[1]) : (x[1] - x[0]).cross(x[2] - x[0])).normalized();
  const Vec3 s = x[1] - x[0];
  const Vec3 e1 = (s - s.dot(normal) * normal).normalized();
  Mat3 R;
  R.row(0) = e1.transpose();
  R.row(1) = normal.cross(e1).transpose();
  R.row(2) = normal.transpose();
  return R;
}

double shell_area(const Vec3* x, int n) {
  return 0.5 * (n == 4 ? (x[2] - x[0]).cross(x[3] - x[1]) : (x[1] - x[0]).cross(x[2] - x[0])).norm();
}

void shell_quad_stiffness(const std::array<Vec3, 4>& x, double t, const Material& mat,
                          double offset, Mat24& K, const ShellOptions& opts) {
  const Flat<4> f = flatten<4>(x, offset);
  const Rigidities r = rigidities(mat, t, opts);
  Mat24 Kl = Mat24::Zero();
  for_quad_gauss(f, [&](const QuadPoint& p) {
    const Row3<4> Bm = membrane_b<4>(p), Bb = bending_b<4>(p);
    const Row2<4> Bs = quad_shear_b(f, p, opts);
    const Row1<4> Bd = drilling_b<4>(p);
    Kl.noalias() += p.detJ * (Bm.transpose() * r.Dm * Bm + Bb.transpose() * r.Db * Bb +
                              r.ds * Bs.transpose() * Bs + r.drill * Bd.transpose() * Bd);
  });
  const Mat24 T = transformation(f);
  K.noalias() = T.transpose() * Kl * T;
}

void shell_quad_mass(const std::array<Vec3, 4>& x, double t, const Material& mat,
                     double offset, Mat24& M) {
  const Flat<4> f = flatten<4>(x, offset);
  Eigen::Matrix4d nn = Eigen::Matrix4d::Zero();
  for_quad_gauss(f, [&](const QuadPoint& p) {
    const Eigen::Map<const Eigen::Vector4d> N(p.N_);
    nn.noalias() += p.detJ * N * N.transpose();
  });
  const Mat24 T = transformation(f);
  M.noalias() = T.transpose() * local_mass<4>(nn, mat.rho, t) * T;
}

void shell_quad_pressure(const std::array<Vec3, 4>& x, double p, double offset, Vec24& fg) {
  const Flat<4> f = flatten<4>(x, offset);
  Vec24 fl = Vec24::Zero();
  for_quad_gauss(f, [&](const QuadPoint& q) {
    for (int i = 0; i < 4; ++i) fl(6 * i + kW) += p * q.N_[i] * q.detJ;
  });
  fg.noalias() = transformation(f).transpose() * fl;
}

ShellResultants shell_quad_resultants(const std::array<Vec3, 4>& x, double t,
                                      const Material& mat, double offset, const Vec24& u) {
  const Flat<4> f = flatten<4>(x, offset);
  const QuadPoint p = quad_point(f, 0.0, 0.0);
  const ShellOptions opts;
  return resultants<4>(f, rigidities(mat, t, opts), p, quad_shear_b(f, p, opts), u);
}

void shell_tri_stiffness(const std::array<Vec3, 3>& x, double t, const Material& mat,
                         double offset, Mat18& K, const ShellOptions& opts) {
  const Flat<3> f = flatten<3>(x, offset);
  const TriGeom g = tri_geom(f);
  Rigidities r = rigidities(mat, t, opts);
  const Eigen::Matrix<double, 3, 18> A = mitc3_alpha(f, g);
  // Stabilised shear (Lyly, Stenberg & Vihinen 1993; Pitkäranta 1988): κGt · t²/(t² + α h²)
  // with h the longest edge. Linear rotations with the MITC3 shear field alone still lock
  // partly in the thin limit; the factor removes that and tends to 1 for thick plates.
  double h2 = 0.0;
  for (int k = 0; k < 3; ++k) {
    const int b = (k + 1) % 3;
    h2 = std::max(h2, std::pow(f.x[b] - f.x[k], 2) + std::pow(f.y[b] - f.y[k], 2));
  }
  if (opts.mitc_shear) r.ds *= t * t / (t * t + kTriShearAlpha * h2);
  // Membrane and bending strains are constant; shear and drilling take the 3-point rule.
  const Point<3> c = tri_point(g, {1.0 / 3, 1.0 / 3, 1.0 / 3});
  const Row3<3> Bm = membrane_b<3>(c), Bb = bending_b<3>(c);
  Mat18 Kl = g.area * (Bm.transpose() * r.Dm * Bm + Bb.transpose() * r.Db * Bb);
  for (const auto& L : kTriPoints) {
    const Point<3> p = tri_point(g, L);
    const Row2<3> Bs = tri_shear_b(f, g, A, p, opts);
    const Row1<3> Bd = drilling_b<3>(p);
    Kl.noalias() += g.area / 3.0 * (r.ds * Bs.transpose() * Bs + r.drill * Bd.transpose() * Bd);
  }
  const Mat18 T = transformation(f);
  K.noalias() = T.transpose() * Kl * T;
}

void shell_tri_mass(const std::array<Vec3, 3>& x, double t, const Material& mat, double offset,
                    Mat18& M) {
  const Flat<3> f = flatten<3>(x, offset);
  const double area = tri_geom(f).area;
  // ∫NᵢNⱼ dA = A(1 + δᵢⱼ)/12.
  const Mat3 nn = area / 12.0 * (Mat3::Ones() + Mat3::Identity());
  const Mat18 T = transformation(f);
  M.noalias() = T.transpose() * local_mass<3>(nn, mat.rho, t) * T;
}

void shell_tri_pressure(const std::array<Vec3, 3>& x, double p, double offset, Vec18& fg) {
  const Flat<3> f = flatten<3>(x, offset);
  const double area = tri_geom(f).area;
  Vec18 fl = Vec18::Zero();
  for (int i = 0; i < 3; ++i) fl(6 * i + kW) = p * area / 3.0;
  fg.noalias() = transformation(f).transpose() * fl;
}

ShellResultants shell_tri_resultants(const std::array<Vec3, 3>& x, double t,
                                     const Material& mat, double offset, const Vec18& u) {
  const Flat<3> f = flatten<3>(x, offset);
  const TriGeom g = tri_geom(f);
  const ShellOptions opts;
  const Point<3> c = tri_point(g, {1.0 / 3, 1.0 / 3, 1.0 / 3});
  return resultants<3>(f, rigidities(mat, t, opts), c, tri_shear_b(f, g, mitc3_alpha(f, g), c, opts),
                       u);
}

}  // namespace tmdfe::fem
