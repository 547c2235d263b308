#pragma once
/// \file The patch and locking tools of the quadratic shell tests (shell_mitc6_test.cpp,
/// shell_mitc9_test.cpp) over the element traits of shell_conformance.h: the MacNeal–Harder
/// patch builder, the constant membrane and bending fields, the interior patch error, the
/// resultants of the constant states, and the thin simply supported plate of the locking
/// tests. Tolerances are the tests' own.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <map>
#include <utility>
#include <vector>

#include "fem/assembly.h"
#include "fem/loads.h"
#include "fem/shell_element.h"
#include "mesh/structured.h"
#include "shell_conformance.h"

namespace tmdfe::fem::shell_test {

inline const Material kPatchMat{1e6, 0.25, 1.0};  // MacNeal–Harder patch material

/// A patch of quadratic shells, optionally rotated into a general plane, with its boundary
/// nodes (outer corners and outer mid-sides) marked.
struct Patch {
  Model model;
  std::vector<char> boundary;
  Mat3 Q = Mat3::Identity();
  Vec3 shift = Vec3::Zero();
};

/// Quadratic shells on corner points `c` (c[k] on the boundary iff k < n_outer) and corner
/// tuples `cells` (K = 3: 6-node triangles; K = 4: 9-node quads with a centre node),
/// counter-clockwise; mid-side nodes at the edge midpoints, shared.
template <std::size_t K>
Patch make_patch(const std::vector<Vec3>& c, int n_outer,
                 const std::vector<std::array<int, K>>& cells, bool rotated) {
  Patch p;
  if (rotated) {
    p.Q = Eigen::AngleAxisd(0.7, Vec3(1, 2, 3).normalized()).toRotationMatrix();
    p.shift = Vec3(0.3, -0.2, 0.5);
  }
  auto node = [&](const Vec3& x, bool on_boundary) {
    p.boundary.push_back(on_boundary ? 1 : 0);
    return p.model.mesh.add_node(p.Q * x + p.shift);
  };
  for (int i = 0; i < static_cast<int>(c.size()); ++i) node(c[i], i < n_outer);
  std::map<std::pair<int, int>, int> uses;  // an edge of one cell only is on the boundary
  for (const auto& q : cells) {
    for (std::size_t k = 0; k < K; ++k) ++uses[std::minmax(q[k], q[(k + 1) % K])];
  }
  std::map<std::pair<int, int>, Index> mid;
  for (const auto& q : cells) {
    Shell s;
    s.thickness = 0.001;
    s.material = kPatchMat;
    for (std::size_t k = 0; k < K; ++k) {
      s.nodes[k] = q[k];
      const std::pair<int, int> key = std::minmax(q[k], q[(k + 1) % K]);
      auto it = mid.find(key);
      if (it == mid.end()) {
        it = mid.emplace(key, node((c[key.first] + c[key.second]) / 2, uses[key] == 1)).first;
      }
      s.nodes[K + k] = it->second;
    }
    if constexpr (K == 4) s.nodes[8] = node((c[q[0]] + c[q[1]] + c[q[2]] + c[q[3]]) / 4, false);
    p.model.shells.push_back(s);
  }
  return p;
}

/// The MacNeal–Harder (1985) distorted patch 0.24 × 0.12: outer corners, then the interior
/// ones (0.04,0.02), (0.18,0.03), (0.16,0.08), (0.08,0.08).
inline std::vector<Vec3> macneal_harder_corners() {
  const double xy[8][2] = {{0, 0},       {0.24, 0},    {0.24, 0.12}, {0, 0.12},
                           {0.04, 0.02}, {0.18, 0.03}, {0.16, 0.08}, {0.08, 0.08}};
  std::vector<Vec3> c;
  for (const auto& q : xy) c.push_back(Vec3(q[0], q[1], 0));
  return c;
}

using Field = Vec6 (*)(double x, double y);

inline Vec6 membrane_field(double x, double y) {  // constant strain + rigid rotation (drilling)
  const double w = 2e-4;
  Vec6 u;
  u << 1e-3 * (x + y / 2) - w * y, 1e-3 * (y + x / 2) + w * x, 0, 0, 0, w;
  return u;
}

inline Vec6 bending_field(double x, double y) {  // constant curvature, no shear
  Vec6 u;
  u << 0, 0, 1e-3 * (x * x + x * y + y * y) / 2, 1e-3 * (y + x / 2), -1e-3 * (x + y / 2), 0;
  return u;
}

/// Boundary nodes take the exact field; returns the max interior error relative to the field.
inline double patch_error(const Patch& p, Field field) {
  const Matrix K(assemble(p.model).K);
  const Index n = p.model.n_dofs();
  Vector exact(n);
  std::vector<Index> fr, bd;
  for (Index i = 0; i < p.model.mesh.n_nodes(); ++i) {
    const Vec3 local = p.Q.transpose() * (p.model.mesh.x(i) - p.shift);
    const Vec6 u = field(local.x(), local.y());
    exact.segment<3>(6 * i) = p.Q * u.head<3>();
    exact.segment<3>(6 * i + 3) = p.Q * u.tail<3>();
    for (int c = 0; c < 6; ++c) (p.boundary[i] ? bd : fr).push_back(6 * i + c);
  }
  const Index nf = static_cast<Index>(fr.size()), nb = static_cast<Index>(bd.size());
  Matrix Kff(nf, nf), Kfb(nf, nb);
  Vector ub(nb), ue(nf);
  for (Index a = 0; a < nf; ++a) {
    for (Index b = 0; b < nf; ++b) Kff(a, b) = K(fr[a], fr[b]);
    for (Index b = 0; b < nb; ++b) Kfb(a, b) = K(fr[a], bd[b]);
    ue(a) = exact(fr[a]);
  }
  for (Index b = 0; b < nb; ++b) ub(b) = exact(bd[b]);
  const Vector uf = Kff.ldlt().solve(-Kfb * ub);
  return (uf - ue).cwiseAbs().maxCoeff() / exact.cwiseAbs().maxCoeff();
}

/// The resultants of the constant membrane and bending fields on the patch's first element
/// (first edge along x: element frame = global) are their closed forms.
template <class E>
void expect_constant_state_resultants(const Patch& p) {
  const Shell& s = p.model.shells[0];
  typename E::X x;
  typename E::Vec um, ub;
  for (int i = 0; i < E::kNodes; ++i) {
    x[i] = p.model.mesh.x(s.nodes[i]);
    um.template segment<6>(6 * i) = membrane_field(x[i].x(), x[i].y());
    ub.template segment<6>(6 * i) = bending_field(x[i].x(), x[i].y());
  }
  const double t = 0.001, nu = kPatchMat.nu;
  const double c = kPatchMat.E * t / (1 - nu * nu);
  const ShellResultants rm = E::resultants(x, t, kPatchMat, 0.0, um);
  EXPECT_NEAR(rm.N(0), c * (1e-3 + nu * 1e-3), 1e-9 * c * 1e-3);
  EXPECT_NEAR(rm.N(2), c * (1 - nu) / 2 * 1e-3, 1e-9 * c * 1e-3);
  const ShellResultants rb = E::resultants(x, t, kPatchMat, 0.0, ub);
  // κ = (θ₂,₁, −θ₁,₂, θ₂,₂ − θ₁,₁) = −1e-3 (1, 1, 1).
  const double d = c * t * t / 12;
  EXPECT_NEAR(rb.M(0), -d * (1 + nu) * 1e-3, 1e-9 * d * 1e-3);
  EXPECT_NEAR(rb.M(2), -d * (1 - nu) / 2 * 1e-3, 1e-9 * d * 1e-3);
  EXPECT_LT(rb.Q.norm(), 1e-9 * d * 1e-3 / 0.12);
}

/// Centre deflection of a hard simply supported square plate a × a (t = a·ratio) under
/// uniform pressure p on an n × n grid of quadratic cells, each meshed by `cells(grid)` (the
/// element node arrays), in units of the Kirchhoff (Navier) value w = 0.00406235 p a⁴ / D
/// (Timoshenko & Woinowsky-Krieger, table 8).
template <class E, class Cells>
double ss_plate_deflection_ratio_of(int n, double ratio, const ShellOptions& o, Cells cells) {
  const double a = 1.0, t = ratio * a, p = 1.0;
  Model m;
  mesh::PlateOptions po;
  po.quadratic = true;
  const auto g = mesh::rectangular_plate(m.mesh, Vec3::Zero(), Vec3(a, 0, 0), Vec3(0, a, 0), n,
                                         n, po);
  for (const auto& nodes : cells(g)) {
    Shell s;
    s.nodes = nodes;
    s.thickness = t;
    s.material = kSteel;
    m.shells.push_back(s);
  }
  // Dense assembly here so that the element options reach the element.
  Matrix K = Matrix::Zero(m.n_dofs(), m.n_dofs());
  for (const auto& s : m.shells) {
    typename E::X x;
    for (int i = 0; i < E::kNodes; ++i) x[i] = m.mesh.x(s.nodes[i]);
    const Matrix ke = stiffness<E>(x, 0.0, kSteel, t, o);
    for (int i = 0; i < E::kNodes; ++i) {
      for (int j = 0; j < E::kNodes; ++j) {
        K.block<6, 6>(6 * s.nodes[i], 6 * s.nodes[j]) += ke.block<6, 6>(6 * i, 6 * j);
      }
    }
  }
  const Vector load = pressure_load(m, std::vector<double>(m.shells.size(), p));
  // Membrane and drilling fixed (flat plate: decoupled); edges w = 0 and the tangential
  // rotation 0 (hard support).
  std::vector<char> fixed(m.n_dofs(), 0);
  const int nl = 2 * n;
  for (int j = 0; j <= nl; ++j) {
    for (int i = 0; i <= nl; ++i) {
      const Index v = g.node(i, j);
      for (int c : {0, 1, 5}) fixed[6 * v + c] = 1;
      if (i == 0 || i == nl) fixed[6 * v + 2] = fixed[6 * v + 3] = 1;  // edge along y: θx
      if (j == 0 || j == nl) fixed[6 * v + 2] = fixed[6 * v + 4] = 1;  // edge along x: θy
    }
  }
  std::vector<Index> freed;
  for (Index d = 0; d < m.n_dofs(); ++d) {
    if (!fixed[d]) freed.push_back(d);
  }
  Matrix Kff(freed.size(), freed.size());
  Vector ff(freed.size());
  for (std::size_t r = 0; r < freed.size(); ++r) {
    for (std::size_t c = 0; c < freed.size(); ++c) Kff(r, c) = K(freed[r], freed[c]);
    ff(r) = load(freed[r]);
  }
  const Vector uf = Kff.ldlt().solve(ff);
  const Index centre = 6 * g.node(n, n) + 2;
  double wc = 0;
  for (std::size_t r = 0; r < freed.size(); ++r) {
    if (freed[r] == centre) wc = uf(r);
  }
  const double D = kSteel.E * t * t * t / (12 * (1 - kSteel.nu * kSteel.nu));
  return wc / (0.00406235 * p * std::pow(a, 4) / D);
}

}  // namespace tmdfe::fem::shell_test
