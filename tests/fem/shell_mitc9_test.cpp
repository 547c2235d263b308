// MITC9 flat shell quadrilateral: the conformance suite of the first-order shells (symmetry,
// exactly six zero-energy modes spanned by the rigid motions, rotation invariance, mass
// sums, linearity in E and ρ, pressure resultant) on regular, distorted, curved-edge, warped
// and offset elements; patch tests on a distorted 9-node patch; no shear locking at
// t/L = 1e-3 against the Kirchhoff closed form, while the untied element locks.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "fem/assembly.h"
#include "fem/loads.h"
#include "fem/mass_element.h"
#include "fem/shell_element.h"
#include "mesh/structured.h"

namespace tmdfe::fem {
namespace {

const Material kSteel{210e9, 0.3, 7850.0};
constexpr double kT = 0.05;

using X9 = std::array<Vec3, 9>;

/// 9-node element from its corners: mid-sides at the edge midpoints, centre at the mean.
X9 from_corners(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  return {a, b, c, d, (a + b) / 2, (b + c) / 2, (c + d) / 2, (d + a) / 2, (a + b + c + d) / 4};
}

struct Case9 {
  std::string name;
  X9 x;
  double offset = 0.0;
};

std::vector<Case9> cases() {
  X9 curved = from_corners({0, 0, 0}, {1.2, 0.1, 0}, {1.0, 1.1, 0}, {-0.1, 0.9, 0});
  curved[4] += Vec3(0.05, -0.12, 0);  // a curved (parabolic) edge 1–2, in plane
  curved[8] += Vec3(0.04, 0.03, 0);
  X9 warped = from_corners({0, 0, 0.08}, {1.1, 0, -0.08}, {1, 0.9, 0.08}, {0.1, 1, -0.08});
  warped[8].z() = 0.02;
  return {
      {"Regular", from_corners({0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0})},
      {"Distorted", from_corners({0.1, -0.2, 0.3}, {1.3, 0.1, 0.2}, {0.9, 1.2, 0.5},
                                 {-0.2, 0.8, 0.4})},
      {"CurvedEdge", curved},
      {"Warped", warped},
      {"Offset", from_corners({0, 0, 0}, {1, 0.1, 0}, {0.9, 1, 0}, {0, 0.8, 0}), 0.03},
  };
}

Matrix stiffness(const X9& x, double offset, const Material& mat = kSteel, double t = kT,
                 const ShellOptions& o = {}) {
  Mat54 K;
  shell_quad9_stiffness(x, t, mat, offset, K, o);
  return K;
}

Matrix mass(const X9& x, double offset, const Material& mat = kSteel) {
  Mat54 M;
  shell_quad9_mass(x, kT, mat, offset, M);
  return M;
}

Matrix rigid_modes(const X9& x) {
  Matrix R = Matrix::Zero(54, 6);
  for (int i = 0; i < 9; ++i) {
    for (int k = 0; k < 3; ++k) {
      R(6 * i + k, k) = 1.0;
      R.block<3, 1>(6 * i, 3 + k) = Vec3::Unit(k).cross(x[i]);
      R(6 * i + 3 + k, 3 + k) = 1.0;
    }
  }
  return R;
}

/// Flat area by 3×3 Gauss of |J| on the element's own interpolation (exact for these).
double area9(const X9& x) {
  Vec54 f;
  shell_quad9_pressure(x, 1.0, 0.0, f);
  const Vec3 n = shell_frame(x.data(), 4).row(2).transpose();
  Vec3 force = Vec3::Zero();
  for (int i = 0; i < 9; ++i) force += f.segment<3>(6 * i);
  return force.dot(n);
}

class Mitc9Conformance : public ::testing::TestWithParam<Case9> {};

TEST_P(Mitc9Conformance, StiffnessAndMassAreSymmetric) {
  const auto& c = GetParam();
  const Matrix K = stiffness(c.x, c.offset), M = mass(c.x, c.offset);
  EXPECT_LT((K - K.transpose()).norm(), 1e-13 * K.norm());
  EXPECT_LT((M - M.transpose()).norm(), 1e-13 * M.norm());
}

TEST_P(Mitc9Conformance, ExactlySixZeroEnergyModesSpannedByRigidMotions) {
  const auto& c = GetParam();
  const Matrix K = stiffness(c.x, c.offset);
  const Vector ev = Eigen::SelfAdjointEigenSolver<Matrix>(K).eigenvalues();
  const double scale = ev.cwiseAbs().maxCoeff();
  for (int i = 0; i < 6; ++i) EXPECT_LT(std::abs(ev(i)), 1e-11 * scale) << c.name << " λ" << i;
  // The 7th is genuine bending of a t/h = 0.05 element; a spurious mode sits at round-off.
  EXPECT_GT(ev(6), 1e-7 * scale) << c.name;
  const Matrix R = rigid_modes(c.x);
  EXPECT_LT((K * R).norm(), 1e-11 * scale * R.norm()) << c.name;
}

TEST_P(Mitc9Conformance, PositiveSemiDefiniteStiffnessPositiveDefiniteMass) {
  const auto& c = GetParam();
  const Vector ek = Eigen::SelfAdjointEigenSolver<Matrix>(stiffness(c.x, c.offset)).eigenvalues();
  const Vector em = Eigen::SelfAdjointEigenSolver<Matrix>(mass(c.x, c.offset)).eigenvalues();
  EXPECT_GT(ek.minCoeff(), -1e-11 * ek.maxCoeff());
  EXPECT_GT(em.minCoeff(), 0.0);
}

TEST_P(Mitc9Conformance, RotatedElementGivesRotatedMatrices) {
  const auto& c = GetParam();
  const Mat3 Q = Eigen::AngleAxisd(1.1, Vec3(0.3, -2, 1).normalized()).toRotationMatrix();
  const Vec3 shift(0.4, -1.3, 2.2);
  X9 y;
  for (int i = 0; i < 9; ++i) y[i] = Q * c.x[i] + shift;
  Matrix B = Matrix::Zero(54, 54);
  for (int i = 0; i < 18; ++i) B.block<3, 3>(3 * i, 3 * i) = Q;
  const Matrix K = stiffness(c.x, c.offset), M = mass(c.x, c.offset);
  EXPECT_LT((stiffness(y, c.offset) - B * K * B.transpose()).norm(), 1e-12 * K.norm());
  EXPECT_LT((mass(y, c.offset) - B * M * B.transpose()).norm(), 1e-12 * M.norm());
}

TEST_P(Mitc9Conformance, MassSumsToRhoTAAndMatricesAreLinearInRhoAndE) {
  const auto& c = GetParam();
  const Matrix M = mass(c.x, c.offset), R = rigid_modes(c.x);
  const double m = kSteel.rho * kT * area9(c.x);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(R.col(k).dot(M * R.col(k)), m, 1e-12 * m);
  Material heavy = kSteel, stiff = kSteel;
  heavy.rho *= 2.5;
  stiff.E *= 3.0;
  EXPECT_LT((mass(c.x, c.offset, heavy) - 2.5 * M).norm(), 1e-13 * M.norm());
  const Matrix K = stiffness(c.x, c.offset);
  EXPECT_LT((stiffness(c.x, c.offset, stiff) - 3.0 * K).norm(), 1e-13 * K.norm());
}

INSTANTIATE_TEST_SUITE_P(Mitc9, Mitc9Conformance, ::testing::ValuesIn(cases()),
                         [](const auto& info) { return info.param.name; });

// On a straight-sided element the area is the bilinear one: pressure resultant p·A·n.
TEST(Mitc9, PressureResultantOnStraightSidedElementIsPressureTimesArea) {
  const X9 x = from_corners({0.1, -0.2, 0.3}, {1.3, 0.1, 0.2}, {0.9, 1.2, 0.5}, {-0.2, 0.8, 0.4});
  EXPECT_NEAR(area9(x), shell_area(x.data(), 4), 1e-13);
}

// The rigid-link offset equals the plain element on the shifted plane (two routes).
TEST(Mitc9, OffsetEqualsPlainElementOnShiftedPlaneWithRigidLinks) {
  const X9 x = from_corners({0, 0, 0}, {1, 0.1, 0}, {0.9, 1, 0}, {0, 0.8, 0});
  const double e = 0.03;
  const Vec3 n = shell_frame(x.data(), 4).row(2).transpose();
  X9 y;
  for (int i = 0; i < 9; ++i) y[i] = x[i] + e * n;
  Matrix T = Matrix::Identity(54, 54);
  for (int i = 0; i < 9; ++i) T.block<3, 3>(6 * i, 6 * i + 3) = -skew(e * n);
  const Matrix K = stiffness(x, e), M = mass(x, e);
  EXPECT_LT((K - T.transpose() * stiffness(y, 0.0) * T).norm(), 1e-12 * K.norm());
  EXPECT_LT((M - T.transpose() * mass(y, 0.0) * T).norm(), 1e-12 * M.norm());
}

// ----------------------------------------------------------------- patch tests
const Material kPatchMat{1e6, 0.25, 1.0};  // MacNeal–Harder patch material

/// MacNeal–Harder (1985) distorted patch 0.24 × 0.12 as five 9-node quads (shared mid-side
/// nodes at the edge midpoints), optionally rotated into a general plane. Returns the model
/// and marks the boundary nodes (corners and outer mid-sides).
struct Patch9 {
  Model model;
  std::vector<char> boundary;
  Mat3 Q = Mat3::Identity();
  Vec3 shift = Vec3::Zero();
};

/// A patch of 9-node quads on corner points `c` (outer corners first: c[k] is on the
/// boundary iff k < n_outer) and corner quadruples `quads`, counter-clockwise.
Patch9 make_patch9_on(const std::vector<Vec3>& c, int n_outer,
                      const std::vector<std::array<int, 4>>& quads, bool rotated) {
  Patch9 p;
  if (rotated) {
    p.Q = Eigen::AngleAxisd(0.7, Vec3(1, 2, 3).normalized()).toRotationMatrix();
    p.shift = Vec3(0.3, -0.2, 0.5);
  }
  std::map<std::pair<int, int>, Index> mid;
  auto node = [&](const Vec3& x, bool on_boundary) {
    p.boundary.push_back(on_boundary ? 1 : 0);
    return p.model.mesh.add_node(p.Q * x + p.shift);
  };
  for (int i = 0; i < static_cast<int>(c.size()); ++i) node(c[i], i < n_outer);
  // An edge is on the boundary iff it belongs to one quad only.
  std::map<std::pair<int, int>, int> uses;
  for (const auto& q : quads) {
    for (int k = 0; k < 4; ++k) ++uses[std::minmax(q[k], q[(k + 1) % 4])];
  }
  for (const auto& q : quads) {
    Shell s;
    s.thickness = 0.001;
    s.material = kPatchMat;
    for (int k = 0; k < 4; ++k) s.nodes[k] = q[k];
    for (int k = 0; k < 4; ++k) {
      const int a = q[k], b = q[(k + 1) % 4];
      const std::pair<int, int> key = std::minmax(a, b);
      auto it = mid.find(key);
      if (it == mid.end()) it = mid.emplace(key, node((c[a] + c[b]) / 2, uses[key] == 1)).first;
      s.nodes[4 + k] = it->second;
    }
    s.nodes[8] = node((c[q[0]] + c[q[1]] + c[q[2]] + c[q[3]]) / 4, false);
    p.model.shells.push_back(s);
  }
  return p;
}

/// MacNeal–Harder (1985) distorted patch 0.24 × 0.12, interior corners (0.04,0.02),
/// (0.18,0.03), (0.16,0.08), (0.08,0.08): trapezoidal elements.
Patch9 make_patch9(bool rotated) {
  const double xy[8][2] = {{0, 0},       {0.24, 0},    {0.24, 0.12}, {0, 0.12},
                           {0.04, 0.02}, {0.18, 0.03}, {0.16, 0.08}, {0.08, 0.08}};
  std::vector<Vec3> c;
  for (const auto& q : xy) c.push_back(Vec3(q[0], q[1], 0));
  return make_patch9_on(c, 4, {{0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}, {4, 5, 6, 7}},
                        rotated);
}

/// Irregular parallelograms: grid lines x = 0, 0.09, 0.24 and y = 0, 0.05, 0.12 under the
/// affine map (x + 0.4 y, 0.2 x + y); the interior corner is node 8.
Patch9 make_parallelogram_patch9(bool rotated) {
  const double xs[3] = {0, 0.09, 0.24}, ys[3] = {0, 0.05, 0.12};
  // Outer corners first (counter-clockwise), the interior one last.
  const int order[9][2] = {{0, 0}, {1, 0}, {2, 0}, {2, 1}, {2, 2}, {1, 2}, {0, 2}, {0, 1}, {1, 1}};
  std::vector<Vec3> c;
  for (const auto& ij : order) {
    const double x = xs[ij[0]], y = ys[ij[1]];
    c.push_back(Vec3(x + 0.4 * y, 0.2 * x + y, 0));
  }
  return make_patch9_on(c, 8, {{0, 1, 8, 7}, {1, 2, 3, 8}, {8, 3, 4, 5}, {7, 8, 5, 6}}, rotated);
}

using Field = Vec6 (*)(double x, double y);

Vec6 membrane_field(double x, double y) {  // constant strain + rigid rotation (drilling)
  const double w = 2e-4;
  Vec6 u;
  u << 1e-3 * (x + y / 2) - w * y, 1e-3 * (y + x / 2) + w * x, 0, 0, 0, w;
  return u;
}

Vec6 bending_field(double x, double y) {  // constant curvature, no shear
  Vec6 u;
  u << 0, 0, 1e-3 * (x * x + x * y + y * y) / 2, 1e-3 * (y + x / 2), -1e-3 * (x + y / 2), 0;
  return u;
}

/// Boundary nodes take the exact field; returns the max interior error relative to the field.
double patch_error(const Patch9& p, Field field) {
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

// With a constant Jacobian the tied covariant in-plane strains of a constant strain field
// are exact and so are their virtual-work counterparts: the patch test holds exactly.
TEST(Mitc9Patch, MembraneConstantStrainReproducedOnParallelogramPatch) {
  for (bool rotated : {false, true}) {
    EXPECT_LT(patch_error(make_parallelogram_patch9(rotated), membrane_field), 1e-9)
        << "rotated " << rotated;
  }
}

// On trapezoids the published in-plane tying reproduces a constant strain inside each element
// (element energy exact), but its nodal forces differ from the compatible ones by a
// consistency error that vanishes with refinement: the membrane patch test is not passed
// exactly. This records its size on the MacNeal–Harder patch (interior displacement error
// relative to the field's largest value); a change in it means the tying changed.
TEST(Mitc9Patch, MembraneDistortedPatchErrorIsTheTyingConsistencyError) {
  const double e = patch_error(make_patch9(false), membrane_field);
  std::printf("  MITC9 membrane, MacNeal-Harder patch: interior error %.4f\n", e);
  EXPECT_GT(e, 0.1);
  EXPECT_LT(e, 0.3);
}

TEST(Mitc9Patch, BendingConstantCurvatureReproducedOnDistortedPatches) {
  for (bool rotated : {false, true}) {
    EXPECT_LT(patch_error(make_patch9(rotated), bending_field), 1e-9) << "rotated " << rotated;
    EXPECT_LT(patch_error(make_parallelogram_patch9(rotated), bending_field), 1e-9);
  }
}

TEST(Mitc9Patch, ResultantsOfConstantStatesAreTheirClosedForms) {
  const Patch9 p = make_patch9(false);
  const Shell& s = p.model.shells[0];  // first edge along x: element frame = global
  X9 x;
  Vec54 um, ub;
  for (int i = 0; i < 9; ++i) {
    x[i] = p.model.mesh.x(s.nodes[i]);
    um.segment<6>(6 * i) = membrane_field(x[i].x(), x[i].y());
    ub.segment<6>(6 * i) = bending_field(x[i].x(), x[i].y());
  }
  const double t = 0.001, nu = kPatchMat.nu;
  const double c = kPatchMat.E * t / (1 - nu * nu);
  const ShellResultants rm = shell_quad9_resultants(x, t, kPatchMat, 0.0, um);
  EXPECT_NEAR(rm.N(0), c * (1e-3 + nu * 1e-3), 1e-9 * c * 1e-3);
  EXPECT_NEAR(rm.N(2), c * (1 - nu) / 2 * 1e-3, 1e-9 * c * 1e-3);
  const ShellResultants rb = shell_quad9_resultants(x, t, kPatchMat, 0.0, ub);
  // κ = (θ₂,₁, −θ₁,₂, θ₂,₂ − θ₁,₁) = −1e-3 (1, 1, 1).
  const double d = c * t * t / 12;
  EXPECT_NEAR(rb.M(0), -d * (1 + nu) * 1e-3, 1e-9 * d * 1e-3);
  EXPECT_NEAR(rb.M(2), -d * (1 - nu) / 2 * 1e-3, 1e-9 * d * 1e-3);
  EXPECT_LT(rb.Q.norm(), 1e-9 * d * 1e-3 / 0.12);
}

// ----------------------------------------------------------------- locking
/// Centre deflection of a hard simply supported square plate a × a (t = a·ratio) under
/// uniform pressure p on an n × n MITC9 mesh, in units of the Kirchhoff (Navier) value
/// w = 0.00406235 p a⁴ / D (Timoshenko & Woinowsky-Krieger, table 8).
double ss_plate_deflection_ratio(int n, double ratio, const ShellOptions& o) {
  const double a = 1.0, t = ratio * a, p = 1.0;
  Model m;
  mesh::PlateOptions po;
  po.quadratic = true;
  const auto g = mesh::rectangular_plate(m.mesh, Vec3::Zero(), Vec3(a, 0, 0), Vec3(0, a, 0), n,
                                         n, po);
  for (const auto& q : g.quads9) {
    Shell s;
    s.nodes = q;
    s.thickness = t;
    s.material = kSteel;
    m.shells.push_back(s);
  }
  // Dense assembly here so that the element options reach the element.
  Matrix K = Matrix::Zero(m.n_dofs(), m.n_dofs());
  for (const auto& s : m.shells) {
    X9 x;
    for (int i = 0; i < 9; ++i) x[i] = m.mesh.x(s.nodes[i]);
    const Matrix ke = stiffness(x, 0.0, kSteel, t, o);
    for (int i = 0; i < 9; ++i) {
      for (int j = 0; j < 9; ++j) {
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

TEST(Mitc9Locking, ThinSimplySupportedPlateMatchesKirchhoffWithoutShearLocking) {
  // t/L = 1e-3 and 1e-4: the Reissner–Mindlin correction is ≤ 1e-5, so a locking-free
  // element lands on the Kirchhoff value whatever the thickness, converging at O(h⁴).
  // The untied (fully integrated Lagrange) element keeps only C¹-continuous deflections in
  // the thin limit: it converges, but an order of magnitude worse on the same mesh.
  ShellOptions untied;
  untied.mitc_shear = false;
  for (double ratio : {1e-3, 1e-4}) {
    double prev = 0;
    for (int n : {2, 4, 8}) {
      const double r = ss_plate_deflection_ratio(n, ratio, {}) - 1;
      const double u = ss_plate_deflection_ratio(n, ratio, untied) - 1;
      std::printf("  t/L = %.0e, %dx%d: MITC9 error %+.2e, untied %+.2e\n", ratio, n, n, r, u);
      if (n >= 4) {
        EXPECT_LT(std::abs(r), n == 4 ? 2e-3 : 1.5e-4) << ratio << " " << n;
        EXPECT_GT(std::abs(u), 8.0 * std::abs(r));
        EXPECT_GT(prev / r, 12.0);  // ≈ 16 = 2⁴
      }
      prev = r;
    }
  }
}

}  // namespace
}  // namespace tmdfe::fem
