/// \file MITC4 quadrilateral and MITC3 triangle flat shells (formulation: shell_element.h).
/// Hand-written: no maintained C++ library offers shell element matrices on their own.
#include "fem/shell_element.h"

#include <algorithm>
#include <cmath>

#include "fem/mass_element.h"

namespace tmdfe::fem {

namespace {

template <int N>
using MatN = Eigen::Matrix<double, 6 * N, 6 * N>;
template <int N>
using VecN = Eigen::Matrix<double, 6 * N, 1>;
template <int N>
using Row3 = Eigen::Matrix<double, 3, 6 * N>;
template <int N>
using Row2 = Eigen::Matrix<double, 2, 6 * N>;
template <int N>
using Row1 = Eigen::Matrix<double, 1, 6 * N>;

// Local DOF components.
constexpr int kU = 0, kV = 1, kW = 2, kT1 = 3, kT2 = 4, kT3 = 5;

/// The flat element on the mean plane: local in-plane coordinates of the node projections
/// (m) and the rigid link node → mid-surface point dᵢ = (e − zᵢ) n (global, m).
template <int N>
struct Flat {
  Mat3 R;
  double x[N], y[N];
  Vec3 d[N];
};

template <int N>
Flat<N> flatten(const std::array<Vec3, N>& xg, double offset) {
  Flat<N> f;
  f.R = shell_frame(xg.data(), N);
  Vec3 c = Vec3::Zero();
  for (const Vec3& p : xg) c += p / N;
  const Vec3 n = f.R.row(2).transpose();
  for (int i = 0; i < N; ++i) {
    const Vec3 r = xg[i] - c;
    f.x[i] = f.R.row(0).dot(r);
    f.y[i] = f.R.row(1).dot(r);
    f.d[i] = (offset - r.dot(n)) * n;
  }
  return f;
}

/// q_local = T u_global: per node [R, −R skew(d); 0, R] (rigid link to the mid-surface point,
/// then rotation to the element frame).
template <int N>
MatN<N> transformation(const Flat<N>& f) {
  MatN<N> T = MatN<N>::Zero();
  for (int i = 0; i < N; ++i) {
    T.template block<3, 3>(6 * i, 6 * i) = f.R;
    T.template block<3, 3>(6 * i, 6 * i + 3) = -f.R * skew(f.d[i]);
    T.template block<3, 3>(6 * i + 3, 6 * i + 3) = f.R;
  }
  return T;
}

/// Plane-stress membrane rigidity E t/(1−ν²)[1 ν 0; ν 1 0; 0 0 (1−ν)/2] (N/m).
Mat3 membrane_rigidity(const Material& mat, double t) {
  const double nu = mat.nu;
  Mat3 D;
  D << 1.0, nu, 0.0, nu, 1.0, 0.0, 0.0, 0.0, 0.5 * (1.0 - nu);
  return mat.E * t / (1.0 - nu * nu) * D;
}

struct Rigidities {
  Mat3 Dm, Db;       // membrane (N/m), bending D_m t²/12 (N·m)
  double ds = 0.0;   // transverse shear 5/6 G t (N/m)
  double drill = 0.0;  // γ_d t (N/m)
};

Rigidities rigidities(const Material& mat, double t, const ShellOptions& opts) {
  Rigidities r;
  r.Dm = membrane_rigidity(mat, t);
  r.Db = r.Dm * (t * t / 12.0);
  r.ds = 5.0 / 6.0 * mat.G() * t;
  r.drill = opts.drilling_factor * mat.G() * t;
  return r;
}

/// Shape functions and Cartesian derivatives at one point.
template <int N>
struct Point {
  double N_[N], dx[N], dy[N];
};

template <int N>
Row3<N> membrane_b(const Point<N>& p) {
  Row3<N> B = Row3<N>::Zero();
  for (int i = 0; i < N; ++i) {
    B(0, 6 * i + kU) = p.dx[i];
    B(1, 6 * i + kV) = p.dy[i];
    B(2, 6 * i + kU) = p.dy[i];
    B(2, 6 * i + kV) = p.dx[i];
  }
  return B;
}

/// κ = (θ₂,₁, −θ₁,₂, θ₂,₂ − θ₁,₁).
template <int N>
Row3<N> bending_b(const Point<N>& p) {
  Row3<N> B = Row3<N>::Zero();
  for (int i = 0; i < N; ++i) {
    B(0, 6 * i + kT2) = p.dx[i];
    B(1, 6 * i + kT1) = -p.dy[i];
    B(2, 6 * i + kT2) = p.dy[i];
    B(2, 6 * i + kT1) = -p.dx[i];
  }
  return B;
}

/// Drilling strain θ₃ − ½(v,₁ − u,₂).
template <int N>
Row1<N> drilling_b(const Point<N>& p) {
  Row1<N> B = Row1<N>::Zero();
  for (int i = 0; i < N; ++i) {
    B(0, 6 * i + kT3) = p.N_[i];
    B(0, 6 * i + kV) = -0.5 * p.dx[i];
    B(0, 6 * i + kU) = 0.5 * p.dy[i];
  }
  return B;
}

/// γ = (w,₁ + θ₂, w,₂ − θ₁) straight from the interpolation (locks when thin).
template <int N>
Row2<N> direct_shear_b(const Point<N>& p) {
  Row2<N> B = Row2<N>::Zero();
  for (int i = 0; i < N; ++i) {
    B(0, 6 * i + kW) = p.dx[i];
    B(0, 6 * i + kT2) = p.N_[i];
    B(1, 6 * i + kW) = p.dy[i];
    B(1, 6 * i + kT1) = -p.N_[i];
  }
  return B;
}

/// Shear strain along the edge a→b per unit of the edge parameter: with the edge vector
/// (dx, dy) and s ∈ [0, 1], γ·(dx, dy) = (w_b − w_a) + (dx θ₂ − dy θ₁) at the midpoint,
/// i.e. linear w and the mean rotation. Scaled by `scale`.
template <int N>
Row1<N> edge_shear(const Flat<N>& f, int a, int b, double scale) {
  Row1<N> B = Row1<N>::Zero();
  const double dx = f.x[b] - f.x[a], dy = f.y[b] - f.y[a];
  B(0, 6 * a + kW) = -scale;
  B(0, 6 * b + kW) = scale;
  for (int i : {a, b}) {
    B(0, 6 * i + kT2) += 0.5 * dx * scale;
    B(0, 6 * i + kT1) -= 0.5 * dy * scale;
  }
  return B;
}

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

// ---------------------------------------------------------------- mass and loads
/// Local consistent mass from ∫NᵢNⱼ dA (m²) = `nn`.
template <int N>
MatN<N> local_mass(const Eigen::Matrix<double, N, N>& nn, double rho, double t) {
  MatN<N> M = MatN<N>::Zero();
  const double mt = rho * t, mr = rho * t * t * t / 12.0;
  for (int i = 0; i < N; ++i) {
    for (int j = 0; j < N; ++j) {
      for (int c = 0; c < 3; ++c) {
        M(6 * i + c, 6 * j + c) = mt * nn(i, j);
        M(6 * i + 3 + c, 6 * j + 3 + c) = mr * nn(i, j);
      }
    }
  }
  return M;
}

template <int N>
ShellResultants resultants(const Flat<N>& f, const Rigidities& r, const Point<N>& p,
                           const Row2<N>& Bs, const VecN<N>& u) {
  const VecN<N> q = transformation(f) * u;
  ShellResultants s;
  s.frame = f.R;
  s.N = r.Dm * (membrane_b(p) * q);
  s.M = r.Db * (bending_b(p) * q);
  s.Q = r.ds * (Bs * q);
  return s;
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
