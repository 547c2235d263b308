// Flat shell elements (MITC4 quad, MITC3 triangle): one conformance suite run on every
// shell type — symmetry, exactly six zero-energy modes spanned by the rigid motions,
// invariance under rigid rotation, mass sums and linearity, positive semi-definiteness —
// plus the offset (rigid link) and pressure-load checks.
#include "fem/shell_element.h"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "fem/mass_element.h"

namespace tmdfe::fem {
namespace {

const Material kSteel{210e9, 0.3, 7850.0};
constexpr double kT = 0.05;  // m, on elements of size ~1 m: a thin but well-conditioned case

struct ShellCase {
  std::string name;
  std::vector<Vec3> x;
  double offset = 0.0;
};

std::vector<ShellCase> cases() {
  return {
      {"QuadRegular", {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}}},
      {"QuadDistorted", {{0.1, -0.2, 0.3}, {1.3, 0.1, 0.2}, {0.9, 1.2, 0.5}, {-0.2, 0.8, 0.4}}},
      // Out of plane by ±0.08 m on a ~1 m element: a visibly warped quad.
      {"QuadWarped", {{0, 0, 0.08}, {1.1, 0, -0.08}, {1, 0.9, 0.08}, {0.1, 1, -0.08}}},
      {"QuadOffset", {{0, 0, 0}, {1, 0.1, 0}, {0.9, 1, 0}, {0, 0.8, 0}}, 0.03},
      {"Triangle", {{0.1, 0.2, -0.1}, {1.2, 0.3, 0.2}, {0.4, 1.1, 0.3}}},
      {"TriangleOffset", {{0, 0, 0}, {1, 0, 0}, {0.3, 0.9, 0}}, -0.04},
  };
}

/// Element matrices as dynamic matrices, whichever the type.
Matrix stiffness(const std::vector<Vec3>& x, double offset, const Material& mat = kSteel,
                 const ShellOptions& o = {}) {
  if (x.size() == 4) {
    Mat24 K;
    shell_quad_stiffness({x[0], x[1], x[2], x[3]}, kT, mat, offset, K, o);
    return K;
  }
  Mat18 K;
  shell_tri_stiffness({x[0], x[1], x[2]}, kT, mat, offset, K, o);
  return K;
}

Matrix mass(const std::vector<Vec3>& x, double offset, const Material& mat = kSteel) {
  if (x.size() == 4) {
    Mat24 M;
    shell_quad_mass({x[0], x[1], x[2], x[3]}, kT, mat, offset, M);
    return M;
  }
  Mat18 M;
  shell_tri_mass({x[0], x[1], x[2]}, kT, mat, offset, M);
  return M;
}

/// Columns: unit translations x, y, z and unit rotations about x, y, z through the origin.
Matrix rigid_modes(const std::vector<Vec3>& x) {
  Matrix R = Matrix::Zero(6 * static_cast<Index>(x.size()), 6);
  for (std::size_t i = 0; i < x.size(); ++i) {
    for (int k = 0; k < 3; ++k) {
      R(6 * i + k, k) = 1.0;
      const Vec3 th = Vec3::Unit(k);
      R.block<3, 1>(6 * i, 3 + k) = th.cross(x[i]);
      R(6 * i + 3 + k, 3 + k) = 1.0;
    }
  }
  return R;
}

Mat3 random_rotation(std::mt19937& gen) {
  std::normal_distribution<double> n(0.0, 1.0);
  return Eigen::Quaterniond(n(gen), n(gen), n(gen), n(gen)).normalized().toRotationMatrix();
}

class ShellConformance : public ::testing::TestWithParam<ShellCase> {};

TEST_P(ShellConformance, StiffnessAndMassAreSymmetric) {
  const auto& c = GetParam();
  const Matrix K = stiffness(c.x, c.offset), M = mass(c.x, c.offset);
  EXPECT_LT((K - K.transpose()).norm(), 1e-13 * K.norm());
  EXPECT_LT((M - M.transpose()).norm(), 1e-13 * M.norm());
}

TEST_P(ShellConformance, ExactlySixZeroEnergyModesSpannedByRigidMotions) {
  const auto& c = GetParam();
  const Matrix K = stiffness(c.x, c.offset);
  const Eigen::SelfAdjointEigenSolver<Matrix> es(K);
  const Vector ev = es.eigenvalues();
  const double scale = ev.cwiseAbs().maxCoeff();
  for (int i = 0; i < 6; ++i) EXPECT_LT(std::abs(ev(i)), 1e-11 * scale) << c.name << " λ" << i;
  // The 7th is a genuine deformation mode: bending of a t/h = 0.05 element, ~1e-4 of the
  // membrane scale; spurious modes would sit at round-off level.
  EXPECT_GT(ev(6), 1e-6 * scale) << c.name;
  const Matrix R = rigid_modes(c.x);
  EXPECT_LT((K * R).norm(), 1e-11 * scale * R.norm()) << c.name;
}

TEST_P(ShellConformance, PositiveSemiDefinite) {
  const auto& c = GetParam();
  const Matrix K = stiffness(c.x, c.offset), M = mass(c.x, c.offset);
  const Vector ek = Eigen::SelfAdjointEigenSolver<Matrix>(K).eigenvalues();
  const Vector em = Eigen::SelfAdjointEigenSolver<Matrix>(M).eigenvalues();
  EXPECT_GT(ek.minCoeff(), -1e-11 * ek.maxCoeff());
  EXPECT_GT(em.minCoeff(), 0.0);  // consistent mass with rotary inertia: positive definite
}

TEST_P(ShellConformance, RotatedElementGivesRotatedMatrices) {
  const auto& c = GetParam();
  std::mt19937 gen(7);
  const Mat3 Q = random_rotation(gen);
  const Vec3 shift(0.4, -1.3, 2.2);
  std::vector<Vec3> y;
  for (const Vec3& p : c.x) y.push_back(Q * p + shift);
  const Index n = 6 * static_cast<Index>(c.x.size());
  Matrix B = Matrix::Zero(n, n);
  for (Index i = 0; i < n / 3; ++i) B.block<3, 3>(3 * i, 3 * i) = Q;
  const Matrix K = stiffness(c.x, c.offset), Ky = stiffness(y, c.offset);
  const Matrix M = mass(c.x, c.offset), My = mass(y, c.offset);
  EXPECT_LT((Ky - B * K * B.transpose()).norm(), 1e-12 * K.norm()) << c.name;
  EXPECT_LT((My - B * M * B.transpose()).norm(), 1e-12 * M.norm()) << c.name;
}

TEST_P(ShellConformance, TranslationalMassSumsToRhoTAAndIsLinearInRho) {
  const auto& c = GetParam();
  const Matrix M = mass(c.x, c.offset);
  const Matrix R = rigid_modes(c.x);
  const double m = kSteel.rho * kT * shell_area(c.x.data(), static_cast<int>(c.x.size()));
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(R.col(k).dot(M * R.col(k)), m, 1e-13 * m) << c.name << " dir " << k;
  }
  Material heavy = kSteel;
  heavy.rho *= 2.5;
  EXPECT_LT((mass(c.x, c.offset, heavy) - 2.5 * M).norm(), 1e-13 * M.norm());
  Material stiff = kSteel;
  stiff.E *= 3.0;
  const Matrix K = stiffness(c.x, c.offset);
  EXPECT_LT((stiffness(c.x, c.offset, stiff) - 3.0 * K).norm(), 1e-13 * K.norm());
}

TEST_P(ShellConformance, PressureLoadSumsToPressureTimesAreaAlongNormal) {
  const auto& c = GetParam();
  const int n = static_cast<int>(c.x.size());
  const double p = 1234.0;
  Vector f;
  if (n == 4) {
    Vec24 f24;
    shell_quad_pressure({c.x[0], c.x[1], c.x[2], c.x[3]}, p, c.offset, f24);
    f = f24;
  } else {
    Vec18 f18;
    shell_tri_pressure({c.x[0], c.x[1], c.x[2]}, p, c.offset, f18);
    f = f18;
  }
  const Matrix R = rigid_modes(c.x);
  const Vec3 normal = shell_frame(c.x.data(), n).row(2).transpose();
  const double area = shell_area(c.x.data(), n);
  // Resultant force p·A·n (work against rigid translations).
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(R.col(k).dot(f), p * area * normal(k), 1e-10 * p * area);
}

INSTANTIATE_TEST_SUITE_P(AllShells, ShellConformance, ::testing::ValuesIn(cases()),
                         [](const auto& test_info) { return test_info.param.name; });

// The offset element equals the plain element on the shifted plane joined to the nodes by
// rigid links (u_mid = u + θ × e n): the offset route vs the explicit rigid-link route.
TEST(ShellOffset, EqualsPlainElementOnShiftedPlaneWithRigidLinks) {
  const std::vector<Vec3> x = {{0, 0, 0}, {1, 0.1, 0}, {0.9, 1, 0}, {0, 0.8, 0}};
  const double e = 0.03;
  const Vec3 n = shell_frame(x.data(), 4).row(2).transpose();
  std::vector<Vec3> y;
  for (const Vec3& p : x) y.push_back(p + e * n);
  Matrix T = Matrix::Identity(24, 24);
  for (int i = 0; i < 4; ++i) T.block<3, 3>(6 * i, 6 * i + 3) = -skew(e * n);
  const Matrix K = stiffness(x, e), Ky = stiffness(y, 0.0);
  const Matrix M = mass(x, e), My = mass(y, 0.0);
  EXPECT_LT((K - T.transpose() * Ky * T).norm(), 1e-12 * K.norm());
  EXPECT_LT((M - T.transpose() * My * T).norm(), 1e-12 * M.norm());
  // And the offset does change K (membrane–bending coupling).
  EXPECT_GT((K - stiffness(x, 0.0)).norm(), 1e-3 * K.norm());
}

// Closed form: a rectangular element a × b under a uniform membrane stretch ε_x has strain
// energy ½ (E t/(1−ν²)) ε² a b; the MITC4 membrane is exact for constant strain.
TEST(ShellQuad, ConstantMembraneStrainEnergyMatchesClosedForm) {
  const double a = 0.7, b = 0.4, eps = 1e-3;
  const std::vector<Vec3> x = {{0, 0, 0}, {a, 0, 0}, {a, b, 0}, {0, b, 0}};
  Vector u = Vector::Zero(24);
  for (int i = 0; i < 4; ++i) u(6 * i) = eps * x[i].x();
  const double energy = 0.5 * u.dot(stiffness(x, 0.0) * u);
  const double exact = 0.5 * kSteel.E * kT / (1 - kSteel.nu * kSteel.nu) * eps * eps * a * b;
  EXPECT_NEAR(energy, exact, 1e-12 * exact);
}

// Closed form: uniform curvature κ_x (w = −κx²/2 ... with θ₂ = −w,x = κ x) gives energy
// ½ D κ² a b with D = E t³/(12(1−ν²)), and no shear: the tied shear strains vanish exactly.
TEST(ShellQuad, ConstantCurvatureEnergyMatchesClosedFormWithoutShear) {
  const double a = 0.7, b = 0.4, kappa = 1e-2;
  for (const bool tri : {false, true}) {
    std::vector<Vec3> x = {{0, 0, 0}, {a, 0, 0}, {a, b, 0}, {0, b, 0}};
    if (tri) x.pop_back();
    Vector u = Vector::Zero(6 * static_cast<Index>(x.size()));
    for (std::size_t i = 0; i < x.size(); ++i) {
      u(6 * i + 2) = -0.5 * kappa * x[i].x() * x[i].x();
      u(6 * i + 4) = kappa * x[i].x();
    }
    const double area = tri ? 0.5 * a * b : a * b;
    const double energy = 0.5 * u.dot(stiffness(x, 0.0) * u);
    const double D = kSteel.E * kT * kT * kT / (12 * (1 - kSteel.nu * kSteel.nu));
    const double exact = 0.5 * D * kappa * kappa * area;
    EXPECT_NEAR(energy, exact, 1e-10 * exact) << (tri ? "triangle" : "quad");
  }
}

// Mutation check built in: without the MITC tying the same state costs shear energy
// (w quadratic, θ linear: the interpolated γ is not zero inside the element).
TEST(ShellQuad, WithoutShearTyingConstantCurvatureCostsShearEnergy) {
  const double a = 0.7, b = 0.4, kappa = 1e-2;
  const std::vector<Vec3> x = {{0, 0, 0}, {a, 0, 0}, {a, b, 0}, {0, b, 0}};
  Vector u = Vector::Zero(24);
  for (int i = 0; i < 4; ++i) {
    u(6 * i + 2) = -0.5 * kappa * x[i].x() * x[i].x();
    u(6 * i + 4) = kappa * x[i].x();
  }
  ShellOptions locked;
  locked.mitc_shear = false;
  const double D = kSteel.E * kT * kT * kT / (12 * (1 - kSteel.nu * kSteel.nu));
  const double exact = 0.5 * D * kappa * kappa * a * b;
  EXPECT_GT(0.5 * u.dot(stiffness(x, 0.0, kSteel, locked) * u), 1.5 * exact);
}

TEST(ShellResultants, ConstantStatesGiveTheirResultants) {
  const std::vector<Vec3> x = {{0, 0, 0}, {1.0, 0.1, 0}, {0.9, 1, 0}, {0, 0.8, 0}};
  const double ex = 1e-3, ey = -4e-4, kx = 2e-2;
  Vec24 u = Vec24::Zero();
  for (int i = 0; i < 4; ++i) {
    u(6 * i) = ex * x[i].x();
    u(6 * i + 1) = ey * x[i].y();
    u(6 * i + 2) = -0.5 * kx * x[i].x() * x[i].x();
    u(6 * i + 4) = kx * x[i].x();
  }
  const auto r = shell_quad_resultants({x[0], x[1], x[2], x[3]}, kT, kSteel, 0.0, u);
  // The frame's e1 is along x2 − x1, so rotate the global plane strain into it.
  const double c = r.frame(0, 0), s = r.frame(0, 1);
  const double e11 = ex * c * c + ey * s * s, e22 = ex * s * s + ey * c * c;
  const double e12 = 2 * (ey - ex) * s * c;
  const double A = kSteel.E * kT / (1 - kSteel.nu * kSteel.nu);
  EXPECT_NEAR(r.N(0), A * (e11 + kSteel.nu * e22), 1e-9 * A * ex);
  EXPECT_NEAR(r.N(1), A * (e22 + kSteel.nu * e11), 1e-9 * A * ex);
  EXPECT_NEAR(r.N(2), A * 0.5 * (1 - kSteel.nu) * e12, 1e-9 * A * ex);
  const double D = A * kT * kT / 12;
  const double k11 = kx * c * c, k22 = kx * s * s;
  EXPECT_NEAR(r.M(0), D * (k11 + kSteel.nu * k22), 1e-9 * D * kx);
  EXPECT_NEAR(r.M(1), D * (k22 + kSteel.nu * k11), 1e-9 * D * kx);
  EXPECT_NEAR(r.Q.norm(), 0.0, 1e-9 * D * kx);
}

}  // namespace
}  // namespace tmdfe::fem
