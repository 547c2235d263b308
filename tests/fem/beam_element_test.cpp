// Timoshenko beam element: properties, closed-form single-element values, shape-function
// integration, and dense cantilever frequencies against Euler–Bernoulli and Timoshenko theory.
#include "fem/beam_element.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

namespace tmdfe::fem {
namespace {

using Vec12 = Eigen::Matrix<double, 12, 1>;

const Material kSteel{210e9, 0.3, 7850.0};

Mat3 random_rotation(std::mt19937& gen) {
  std::normal_distribution<double> n(0.0, 1.0);
  return Eigen::Quaterniond(n(gen), n(gen), n(gen), n(gen)).normalized().toRotationMatrix();
}

Mat12 block_diag(const Mat3& Q) {
  Mat12 T = Mat12::Zero();
  for (int i = 0; i < 4; ++i) T.block<3, 3>(3 * i, 3 * i) = Q;
  return T;
}

// A skew member with a thick, non-square section, so Φ ≠ 0 in both planes and Φy ≠ Φz.
struct SkewBeam {
  Vec3 x1{0.1, -0.2, 0.3};
  Vec3 x2{0.9, 0.4, -0.1};
  Vec3 up{0.2, 0.1, 1.0};
  SectionProperties s = rectangle_section(0.04, 0.07, 0.3);
  double L() const { return (x2 - x1).norm(); }
};

Vec12 rigid_translation(const Vec3& d) {
  Vec12 q;
  q << d, Vec3::Zero(), d, Vec3::Zero();
  return q;
}

Vec12 rigid_rotation(const Vec3& w, const Vec3& c, const Vec3& x1, const Vec3& x2) {
  Vec12 q;
  q << w.cross(x1 - c), w, w.cross(x2 - c), w;
  return q;
}

TEST(BeamElement, FrameIsRightHandedWithZAlongUp) {
  const SkewBeam b;
  const Mat3 R = beam_frame(b.x1, b.x2, b.up);
  EXPECT_LT((R * R.transpose() - Mat3::Identity()).norm(), 1e-14);
  EXPECT_NEAR(R.determinant(), 1.0, 1e-14);
  EXPECT_LT((R.row(0).transpose() - (b.x2 - b.x1) / b.L()).norm(), 1e-14);
  EXPECT_GT(R.row(2).dot(b.up), 0.0);
  EXPECT_NEAR(R.row(1).dot(b.up), 0.0, 1e-14);
}

TEST(BeamElement, StiffnessAndMassAreSymmetric) {
  const SkewBeam b;
  Mat12 K, M;
  beam_stiffness(b.x1, b.x2, b.up, b.s, kSteel, K);
  beam_mass(b.x1, b.x2, b.up, b.s, kSteel, M);
  EXPECT_LT((K - K.transpose()).norm(), 1e-14 * K.norm());
  EXPECT_LT((M - M.transpose()).norm(), 1e-14 * M.norm());
  const Eigen::SelfAdjointEigenSolver<Mat12> eig(M);
  EXPECT_GT(eig.eigenvalues().minCoeff(), 0.0);
}

TEST(BeamElement, FreeStiffnessHasExactlySixZeroEigenvalues) {
  const SkewBeam b;
  Mat12 K;
  beam_stiffness(b.x1, b.x2, b.up, b.s, kSteel, K);
  const Eigen::SelfAdjointEigenSolver<Mat12> eig(K);
  const Vec12 lambda = eig.eigenvalues();
  for (int i = 0; i < 6; ++i) EXPECT_LT(std::abs(lambda(i)), 1e-12 * lambda(11)) << i;
  EXPECT_GT(lambda(6), 1e-5 * lambda(11));
}

TEST(BeamElement, RigidBodyMotionsProduceNoForce) {
  const SkewBeam b;
  Mat12 K;
  beam_stiffness(b.x1, b.x2, b.up, b.s, kSteel, K);
  const Vec3 c(-0.7, 1.3, 0.4);  // arbitrary point off the member
  for (int i = 0; i < 3; ++i) {
    const Vec12 t = rigid_translation(Vec3::Unit(i));
    const Vec12 r = rigid_rotation(Vec3::Unit(i), c, b.x1, b.x2);
    EXPECT_LT((K * t).norm(), 1e-12 * K.norm() * t.norm()) << "translation " << i;
    EXPECT_LT((K * r).norm(), 1e-12 * K.norm() * r.norm()) << "rotation " << i;
  }
  // ... and a pure bending deformation does produce force.
  Vec12 bend = Vec12::Zero();
  bend(4) = 1.0;
  EXPECT_GT((K * bend).norm(), 1e-3 * K.norm());
}

TEST(BeamElement, InvariantUnderRotation) {
  std::mt19937 gen(21);
  const SkewBeam b;
  Mat12 K, M, Kr, Mr;
  beam_stiffness(b.x1, b.x2, b.up, b.s, kSteel, K);
  beam_mass(b.x1, b.x2, b.up, b.s, kSteel, M);
  for (int trial = 0; trial < 3; ++trial) {
    const Mat3 Q = random_rotation(gen);
    const Vec3 shift(1.0, -2.0, 0.5);
    beam_stiffness(Q * b.x1 + shift, Q * b.x2 + shift, Q * b.up, b.s, kSteel, Kr);
    beam_mass(Q * b.x1 + shift, Q * b.x2 + shift, Q * b.up, b.s, kSteel, Mr);
    const Mat12 T = block_diag(Q);
    EXPECT_LT((Kr - T * K * T.transpose()).norm(), 1e-12 * K.norm());
    EXPECT_LT((Mr - T * M * T.transpose()).norm(), 1e-12 * M.norm());
  }
}

TEST(BeamElement, MassSumsToPhysicalMassInEachTranslation) {
  std::mt19937 gen(22);
  const SkewBeam b;
  Mat12 M;
  beam_mass(b.x1, b.x2, b.up, b.s, kSteel, M);
  const double mass = kSteel.rho * b.s.A * b.L();
  for (int i = 0; i < 3; ++i) {
    const Vec12 q = rigid_translation(Vec3::Unit(i));
    EXPECT_NEAR(q.dot(M * q), mass, 1e-12 * mass) << i;
  }
  const Vec3 d = random_rotation(gen).col(0);
  const Vec12 q = rigid_translation(d);
  EXPECT_NEAR(q.dot(M * q), mass, 1e-12 * mass);
}

TEST(BeamElement, RigidRotationsCarryTheExactInertia) {
  const SkewBeam b;
  Mat12 M;
  beam_mass(b.x1, b.x2, b.up, b.s, kSteel, M);
  const Mat3 R = beam_frame(b.x1, b.x2, b.up);
  const double L = b.L(), rho = kSteel.rho;
  // About the member axis: ρ(Iy+Iz)L.
  const Vec12 qx = rigid_rotation(R.row(0).transpose(), b.x1, b.x1, b.x2);
  EXPECT_NEAR(qx.dot(M * qx), rho * (b.s.Iy + b.s.Iz) * L, 1e-12 * rho * b.s.Iy * L);
  // About local y / z through the midpoint: ρAL³/12 + ρI L. The Φ-dependent shape functions
  // reproduce a rigid rotation exactly (no shear strain), so this holds for any Φ.
  const Vec3 mid = 0.5 * (b.x1 + b.x2);
  const Vec12 qy = rigid_rotation(R.row(1).transpose(), mid, b.x1, b.x2);
  const Vec12 qz = rigid_rotation(R.row(2).transpose(), mid, b.x1, b.x2);
  const double Jy = rho * (b.s.A * L * L * L / 12.0 + b.s.Iy * L);
  const double Jz = rho * (b.s.A * L * L * L / 12.0 + b.s.Iz * L);
  EXPECT_NEAR(qy.dot(M * qy), Jy, 1e-12 * Jy);
  EXPECT_NEAR(qz.dot(M * qz), Jz, 1e-12 * Jz);
}

TEST(BeamElement, AxialAndTorsionEntries) {
  const SectionProperties s = rectangle_section(0.03, 0.05, 0.3);
  const double L = 1.7;
  Mat12 K;
  beam_stiffness(Vec3::Zero(), Vec3(L, 0, 0), Vec3::UnitZ(), s, kSteel, K);
  EXPECT_NEAR(K(0, 0), kSteel.E * s.A / L, 1e-12 * K(0, 0));
  EXPECT_NEAR(K(0, 6), -kSteel.E * s.A / L, 1e-12 * K(0, 0));
  EXPECT_NEAR(K(6, 6), kSteel.E * s.A / L, 1e-12 * K(0, 0));
  EXPECT_NEAR(K(3, 3), kSteel.G() * s.J / L, 1e-12 * K(3, 3));
  EXPECT_NEAR(K(3, 9), -kSteel.G() * s.J / L, 1e-12 * K(3, 3));
  EXPECT_EQ(K(0, 1), 0.0);
  EXPECT_EQ(K(0, 3), 0.0);
  // Along global y with up = x: local x = +Y, so the axial term sits at uy.
  beam_stiffness(Vec3::Zero(), Vec3(0, L, 0), Vec3::UnitX(), s, kSteel, K);
  EXPECT_NEAR(K(1, 1), kSteel.E * s.A / L, 1e-9 * K(1, 1));
  EXPECT_NEAR(K(4, 4), kSteel.G() * s.J / L, 1e-9 * K(4, 4));
}

// Tip displacement and rotation of a one-element cantilever (node 1 clamped) under a tip
// force F (global), by solving K22 u2 = F.
Vec6 tip_response(const Vec3& x2, const Vec3& up, const SectionProperties& s, const Vec3& F) {
  Mat12 K;
  beam_stiffness(Vec3::Zero(), x2, up, s, kSteel, K);
  Vec6 f;
  f << F, Vec3::Zero();
  return K.bottomRightCorner<6, 6>().ldlt().solve(f);
}

TEST(BeamElement, EulerBernoulliCantileverTipDeflectionBothPlanes) {
  SectionProperties s = rectangle_section(0.02, 0.05, 0.3);
  s.Asy = s.Asz = 0.0;
  const double L = 1.3, P = 1000.0, E = kSteel.E;
  // Load along z: w = PL³/(3EIy), θy = −dw/dx = −PL²/(2EIy).
  Vec6 u = tip_response(Vec3(L, 0, 0), Vec3::UnitZ(), s, P * Vec3::UnitZ());
  EXPECT_NEAR(u(2), P * L * L * L / (3 * E * s.Iy), 1e-10 * u(2));
  EXPECT_NEAR(u(4), -P * L * L / (2 * E * s.Iy), 1e-10 * std::abs(u(4)));
  EXPECT_NEAR(u(1), 0.0, 1e-12 * u(2));
  // Load along y: v = PL³/(3EIz), θz = +dv/dx = +PL²/(2EIz).
  u = tip_response(Vec3(L, 0, 0), Vec3::UnitZ(), s, P * Vec3::UnitY());
  EXPECT_NEAR(u(1), P * L * L * L / (3 * E * s.Iz), 1e-10 * u(1));
  EXPECT_NEAR(u(5), P * L * L / (2 * E * s.Iz), 1e-10 * u(5));
  EXPECT_NEAR(u(2), 0.0, 1e-12 * u(1));
}

TEST(BeamElement, TimoshenkoCantileverTipDeflectionIsExact) {
  const SectionProperties s = rectangle_section(0.05, 0.12, 0.3);  // stubby: shear matters
  const double L = 0.4, P = 1000.0, E = kSteel.E, G = kSteel.G();
  // Skew member: the load is applied along the member's local z and y axes.
  const Vec3 x2 = L * Vec3(1.0, 2.0, -0.5).normalized();
  const Vec3 up(0.3, -0.2, 1.0);
  const Mat3 R = beam_frame(Vec3::Zero(), x2, up);
  const Vec6 uz = tip_response(x2, up, s, P * R.row(2).transpose());
  const double wz = P * L * L * L / (3 * E * s.Iy) + P * L / (G * s.Asz);
  EXPECT_NEAR(R.row(2).dot(uz.head<3>()), wz, 1e-10 * wz);
  EXPECT_NEAR(R.row(1).dot(uz.tail<3>()), -P * L * L / (2 * E * s.Iy), 1e-10 * wz / L);
  const Vec6 uy = tip_response(x2, up, s, P * R.row(1).transpose());
  const double wy = P * L * L * L / (3 * E * s.Iz) + P * L / (G * s.Asy);
  EXPECT_NEAR(R.row(1).dot(uy.head<3>()), wy, 1e-10 * wy);
  EXPECT_NEAR(R.row(2).dot(uy.tail<3>()), P * L * L / (2 * E * s.Iz), 1e-10 * wy / L);
  // The shear term is a real part of the answer here (> 5 %).
  EXPECT_GT(P * L / (G * s.Asz), 0.05 * wz);
}

// --- Two routes: closed forms vs Gauss integration of the Φ-dependent shape functions ----

// Friedman & Kosmatka (1993) interdependent shape functions for the x–y plane (v, θz), with
// ξ = x/L and μ = 1/(1+Φ): displacement N and bending rotation Ψ, and their x-derivatives.
struct PlaneShapes {
  std::array<double, 4> N, dN, P, dP;
};

PlaneShapes plane_shapes(double xi, double L, double phi) {
  const double mu = 1.0 / (1.0 + phi);
  PlaneShapes f;
  f.N = {mu * (2 * xi * xi * xi - 3 * xi * xi - phi * xi + 1 + phi),
         L * mu * (xi * xi * xi - (2 + phi / 2) * xi * xi + (1 + phi / 2) * xi),
         mu * (-2 * xi * xi * xi + 3 * xi * xi + phi * xi),
         L * mu * (xi * xi * xi - (1 - phi / 2) * xi * xi - phi / 2 * xi)};
  f.dN = {mu * (6 * xi * xi - 6 * xi - phi) / L, mu * (3 * xi * xi - (4 + phi) * xi + 1 + phi / 2),
          mu * (-6 * xi * xi + 6 * xi + phi) / L, mu * (3 * xi * xi - (2 - phi) * xi - phi / 2)};
  f.P = {6 * mu / L * (xi * xi - xi), mu * (3 * xi * xi - (4 + phi) * xi + 1 + phi),
         -6 * mu / L * (xi * xi - xi), mu * (3 * xi * xi - (2 - phi) * xi)};
  f.dP = {6 * mu / (L * L) * (2 * xi - 1), mu * (6 * xi - 4 - phi) / L,
          -6 * mu / (L * L) * (2 * xi - 1), mu * (6 * xi - 2 + phi) / L};
  return f;
}

TEST(BeamElement, MatchesShapeFunctionIntegration) {
  const SectionProperties s = rectangle_section(0.06, 0.1, 0.3);
  const double L = 0.2, E = kSteel.E, G = kSteel.G(), rho = kSteel.rho;
  const double phi_y = 12 * E * s.Iz / (G * s.Asy * L * L);
  const double phi_z = 12 * E * s.Iy / (G * s.Asz * L * L);
  ASSERT_GT(phi_z, 0.5);  // the Φ terms are exercised
  // 4-point Gauss–Legendre on [0, 1]: exact for the degree-6 integrands.
  const double gp[4] = {-0.8611363115940526, -0.3399810435848563, 0.3399810435848563,
                        0.8611363115940526};
  const double gw[4] = {0.3478548451374538, 0.6521451548625461, 0.6521451548625461,
                        0.3478548451374538};
  Mat12 Kq = Mat12::Zero(), Mq = Mat12::Zero();
  for (int g = 0; g < 4; ++g) {
    const double xi = 0.5 * (gp[g] + 1.0), w = 0.5 * gw[g] * L;
    // Row vectors mapping the 12 local DOFs to field values at xi.
    Vec12 u = Vec12::Zero(), du = Vec12::Zero(), tx = Vec12::Zero(), dtx = Vec12::Zero();
    u(0) = 1 - xi, u(6) = xi, du(0) = -1 / L, du(6) = 1 / L;
    tx(3) = 1 - xi, tx(9) = xi, dtx(3) = -1 / L, dtx(9) = 1 / L;
    // x–y plane: v and θz fields, DOFs (v1, θz1, v2, θz2) = (1, 5, 7, 11).
    const PlaneShapes fy = plane_shapes(xi, L, phi_y);
    Vec12 v = Vec12::Zero(), dv = Vec12::Zero(), tz = Vec12::Zero(), dtz = Vec12::Zero();
    const int dy[4] = {1, 5, 7, 11};
    for (int a = 0; a < 4; ++a) {
      v(dy[a]) = fy.N[a], dv(dy[a]) = fy.dN[a], tz(dy[a]) = fy.P[a], dtz(dy[a]) = fy.dP[a];
    }
    // x–z plane: θy = −(rotation of the x–y form), so the θy DOFs enter with a minus sign:
    // w = N0 w1 − N1 θy1 + N2 w2 − N3 θy2, θy = −(P0 w1 − P1 θy1 + P2 w2 − P3 θy2).
    const PlaneShapes fz = plane_shapes(xi, L, phi_z);
    Vec12 wv = Vec12::Zero(), dw = Vec12::Zero(), ty = Vec12::Zero(), dty = Vec12::Zero();
    const int dz[4] = {2, 4, 8, 10};
    const double sg[4] = {1, -1, 1, -1};
    for (int a = 0; a < 4; ++a) {
      wv(dz[a]) = sg[a] * fz.N[a], dw(dz[a]) = sg[a] * fz.dN[a];
      ty(dz[a]) = -sg[a] * fz.P[a], dty(dz[a]) = -sg[a] * fz.dP[a];
    }
    const Vec12 gxy = dv - tz;  // γxy = v' − θz
    const Vec12 gxz = dw + ty;  // γxz = w' + θy
    Kq += w * (E * s.A * du * du.transpose() + G * s.J * dtx * dtx.transpose() +
               E * s.Iz * dtz * dtz.transpose() + G * s.Asy * gxy * gxy.transpose() +
               E * s.Iy * dty * dty.transpose() + G * s.Asz * gxz * gxz.transpose());
    Mq += w * rho *
          (s.A * (u * u.transpose() + v * v.transpose() + wv * wv.transpose()) +
           (s.Iy + s.Iz) * tx * tx.transpose() + s.Iz * tz * tz.transpose() +
           s.Iy * ty * ty.transpose());
  }
  Mat12 K, M;
  beam_stiffness(Vec3::Zero(), Vec3(L, 0, 0), Vec3::UnitZ(), s, kSteel, K);
  beam_mass(Vec3::Zero(), Vec3(L, 0, 0), Vec3::UnitZ(), s, kSteel, M);
  EXPECT_LT((K - Kq).norm(), 1e-11 * K.norm());
  EXPECT_LT((M - Mq).norm(), 1e-11 * M.norm());
  // Φ = 0: the classical consistent mass ρAL/420 [156 22L 54 −13L; ...] in the x–y plane.
  SectionProperties eb = s;
  eb.Asy = eb.Asz = 0.0;
  eb.Iz = 0.0;  // no rotary inertia in this plane
  beam_mass(Vec3::Zero(), Vec3(L, 0, 0), Vec3::UnitZ(), eb, kSteel, M);
  const double c = rho * s.A * L / 420.0;
  EXPECT_NEAR(M(1, 1), 156 * c, 1e-12 * c);
  EXPECT_NEAR(M(1, 5), 22 * L * c, 1e-12 * c);
  EXPECT_NEAR(M(1, 7), 54 * c, 1e-12 * c);
  EXPECT_NEAR(M(1, 11), -13 * L * c, 1e-12 * c);
  EXPECT_NEAR(M(5, 5), 4 * L * L * c, 1e-12 * c);
  EXPECT_NEAR(M(5, 11), -3 * L * L * c, 1e-12 * c);
}

// --- Dense cantilever: frequencies against beam theory ----------------------------------

enum class Group { axial, torsion, bend_y, bend_z };  // bend_y: deflection v (uses Iz)

Group dof_group(int local) {
  switch (local) {
    case 0:
      return Group::axial;
    case 3:
      return Group::torsion;
    case 1:
    case 5:
      return Group::bend_y;
    default:
      return Group::bend_z;  // 2, 4
  }
}

struct PlaneFrequencies {
  std::vector<double> y, z;  // ω (rad/s), ascending
};

// n elements along global x, up = z (local = global axes), clamped at node 0. The mass uses
// `sm`, the stiffness `sk`. Each eigenvector is assigned to the DOF group that holds
// > 99.9 % of its kinetic energy (the groups decouple exactly for this straight member).
PlaneFrequencies cantilever_frequencies(int n, double L, const SectionProperties& sk,
                                        const SectionProperties& sm, bool drop_torsion) {
  const int nd = 6 * (n + 1);
  Matrix K = Matrix::Zero(nd, nd), M = Matrix::Zero(nd, nd);
  Mat12 Ke, Me;
  for (int e = 0; e < n; ++e) {
    const Vec3 a(L * e / n, 0, 0), b(L * (e + 1) / n, 0, 0);
    beam_stiffness(a, b, Vec3::UnitZ(), sk, kSteel, Ke);
    beam_mass(a, b, Vec3::UnitZ(), sm, kSteel, Me);
    K.block<12, 12>(6 * e, 6 * e) += Ke;
    M.block<12, 12>(6 * e, 6 * e) += Me;
  }
  std::vector<int> free;
  for (int d = 6; d < nd; ++d) {
    if (!(drop_torsion && d % 6 == 3)) free.push_back(d);
  }
  const int nf = static_cast<int>(free.size());
  Matrix Kf(nf, nf), Mf(nf, nf);
  for (int i = 0; i < nf; ++i) {
    for (int j = 0; j < nf; ++j) Kf(i, j) = K(free[i], free[j]), Mf(i, j) = M(free[i], free[j]);
  }
  const Eigen::GeneralizedSelfAdjointEigenSolver<Matrix> es(Kf, Mf);
  EXPECT_EQ(es.info(), Eigen::Success);
  PlaneFrequencies out;
  for (int m = 0; m < nf; ++m) {
    const Vector v = es.eigenvectors().col(m);
    double e_y = 0, e_z = 0, total = 0;
    for (int i = 0; i < nf; ++i) {
      for (int j = 0; j < nf; ++j) {
        const Group gi = dof_group(free[i] % 6), gj = dof_group(free[j] % 6);
        const double t = v(i) * Mf(i, j) * v(j);
        total += t;
        if (gi == gj && gi == Group::bend_y) e_y += t;
        if (gi == gj && gi == Group::bend_z) e_z += t;
      }
    }
    const double omega = std::sqrt(es.eigenvalues()(m));
    if (e_y > 0.999 * total) out.y.push_back(omega);
    if (e_z > 0.999 * total) out.z.push_back(omega);
  }
  return out;
}

constexpr std::array<double, 4> kBetaL = {1.8751040687, 4.6940911330, 7.8547574382, 10.995540735};

TEST(BeamElement, SlenderCantileverMatchesEulerBernoulli) {
  // Steel 10 (y) × 20 (z) mm, L = 1 m, 20 elements. Euler–Bernoulli theory has neither shear
  // deformation nor rotary inertia: shear areas 0 in the stiffness, Iy = Iz = 0 in the mass
  // (torsion then has no inertia, so the rx DOFs are left out; they decouple exactly).
  const double L = 1.0;
  SectionProperties sk = rectangle_section(0.01, 0.02, kSteel.nu);
  sk.Asy = sk.Asz = 0.0;
  SectionProperties sm = sk;
  sm.Iy = sm.Iz = 0.0;
  const PlaneFrequencies f = cantilever_frequencies(20, L, sk, sm, true);
  ASSERT_GE(f.y.size(), 4u);
  ASSERT_GE(f.z.size(), 4u);
  for (int i = 0; i < 4; ++i) {
    const double b2 = kBetaL[i] * kBetaL[i] / (L * L);
    const double wy = b2 * std::sqrt(kSteel.E * sk.Iz / (kSteel.rho * sk.A));
    const double wz = b2 * std::sqrt(kSteel.E * sk.Iy / (kSteel.rho * sk.A));
    std::printf("EB mode %d: plane y err %+.2e, plane z err %+.2e\n", i + 1, f.y[i] / wy - 1,
                f.z[i] / wz - 1);
    EXPECT_NEAR(f.y[i] / wy, 1.0, 1e-3) << "x-y plane mode " << i + 1;
    EXPECT_NEAR(f.z[i] / wz, 1.0, 1e-3) << "x-z plane mode " << i + 1;
  }
}

// Timoshenko clamped–free beam, exact frequencies below the cut-off ω_c = √(κGA/ρI)
// (Huang 1961; Han, Benaroya & Wei 1999, J. Sound Vib. 225(5), §4). With σ = ρAω²/κGA the
// solutions e^{μx} have μ² = p from (p + σ)(EI p + ρIω²) = ρAω², one root p = α² > 0 and one
// p = −β² < 0. w = C1 ch αx + C2 sh αx + C3 cos βx + C4 sin βx and the bending rotation
// ψ = (qα/α)(C1 sh + C2 ch) + (qβ/β)(C3 sin − C4 cos) with qα = α² + σ, qβ = σ − β².
// Clamped: w(0) = ψ(0) = 0. Free: EIψ'(L) = 0, κGA(w' − ψ)(L) = 0.
struct TimoshenkoBeam {
  double EI, kGA, rhoA, rhoI, L;
  double cutoff() const { return std::sqrt(kGA / rhoI); }
  double det(double omega) const {
    const double w2 = omega * omega;
    const double s = rhoA * w2 / kGA;
    // EI p² + (ρIω² + σ EI) p + σ(ρIω² − κGA) = 0
    const double a = EI, b = rhoI * w2 + s * EI, c = s * (rhoI * w2 - kGA);
    const double disc = std::sqrt(b * b - 4 * a * c);
    const double p1 = 2 * c / (-b - disc), p2 = (-b - disc) / (2 * a);  // no cancellation
    const double al = std::sqrt(p1), be = std::sqrt(-p2);
    const double qa = al * al + s, qb = s - be * be;
    const double ch = std::cosh(al * L), sh = std::sinh(al * L);
    const double co = std::cos(be * L), si = std::sin(be * L);
    Eigen::Matrix4d D;
    D << 1, 0, 1, 0,                          //
        0, qa / al, 0, -qb / be,              //
        qa * ch, qa * sh, qb * co, qb * si,   //
        sh / al, ch / al, si / be, -co / be;  // (w' − ψ)(L) / (−σ)
    return D.determinant() / (ch * ch);       // scaled against the cosh growth
  }
  /// The first n roots in (0, min(ω_max, ω_c)), by sign changes on a fine grid + bisection.
  std::vector<double> roots(int n, double omega_max) const {
    std::vector<double> out;
    const double top = std::min(omega_max, 0.999 * cutoff());
    const int steps = 20000;
    double lo = 1e-6 * top, flo = det(lo);
    for (int k = 1; k <= steps && static_cast<int>(out.size()) < n; ++k) {
      const double hi = top * k / steps, fhi = det(hi);
      if ((flo < 0) != (fhi < 0)) {
        double a = lo, b = hi, fa = flo;
        for (int it = 0; it < 200 && b - a > 1e-14 * b; ++it) {
          const double m = 0.5 * (a + b), fm = det(m);
          if ((fa < 0) == (fm < 0)) {
            a = m;
            fa = fm;
          } else {
            b = m;
          }
        }
        out.push_back(0.5 * (a + b));
      }
      lo = hi, flo = fhi;
    }
    return out;
  }
};

TEST(BeamElement, TimoshenkoRootFinderReproducesEulerBernoulliLimit) {
  // Guards the reference: with κGA → ∞ and ρI → 0 the roots are the βnL values.
  const double EI = 1.0, rhoA = 1.0, L = 1.0;
  const TimoshenkoBeam t{EI, 1e9, rhoA, 1e-10, L};
  const std::vector<double> w = t.roots(4, 200.0);
  ASSERT_EQ(w.size(), 4u);
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(std::sqrt(w[i]), kBetaL[i], 2e-6 * kBetaL[i]);
}

TEST(BeamElement, ThickCantileverMatchesTimoshenkoTheory) {
  // Steel 50 (y) × 100 (z) mm, L = 1 m (L/h = 10 and 20), 20 elements, Cowper κ, full section.
  const double L = 1.0;
  const SectionProperties s = rectangle_section(0.05, 0.1, kSteel.nu);
  const PlaneFrequencies f = cantilever_frequencies(20, L, s, s, false);
  const double E = kSteel.E, G = kSteel.G(), rho = kSteel.rho;
  const TimoshenkoBeam ty{E * s.Iz, G * s.Asy, rho * s.A, rho * s.Iz, L};
  const TimoshenkoBeam tz{E * s.Iy, G * s.Asz, rho * s.A, rho * s.Iy, L};
  const std::vector<double> ry = ty.roots(4, 1e5), rz = tz.roots(4, 1e5);
  ASSERT_EQ(ry.size(), 4u);
  ASSERT_EQ(rz.size(), 4u);
  ASSERT_GE(f.y.size(), 4u);
  ASSERT_GE(f.z.size(), 4u);
  for (int i = 0; i < 4; ++i) {
    const double b2 = kBetaL[i] * kBetaL[i] / (L * L);
    const double eb_z = b2 * std::sqrt(E * s.Iy / (rho * s.A));
    std::printf("Timoshenko mode %d: plane y err %+.2e, plane z err %+.2e (z: exact/EB %.4f)\n",
                i + 1, f.y[i] / ry[i] - 1, f.z[i] / rz[i] - 1, rz[i] / eb_z);
    EXPECT_NEAR(f.y[i] / ry[i], 1.0, 1e-2) << "x-y plane mode " << i + 1;
    EXPECT_NEAR(f.z[i] / rz[i], 1.0, 1e-2) << "x-z plane mode " << i + 1;
    // Conforming Rayleigh–Ritz (consistent mass, exact-stiffness shape functions): the
    // element frequencies bound the exact ones from above.
    EXPECT_GT(f.y[i], ry[i] * (1 - 1e-10));
    EXPECT_GT(f.z[i], rz[i] * (1 - 1e-10));
  }
  // The reference differs from Euler–Bernoulli by far more than the tolerance.
  const double eb3 = kBetaL[2] * kBetaL[2] * std::sqrt(E * s.Iy / (rho * s.A));
  EXPECT_LT(rz[2] / eb3, 0.9);
  // And the element converges to it: doubling the mesh cuts the mode-4 error at least 3×.
  const PlaneFrequencies f40 = cantilever_frequencies(40, L, s, s, false);
  ASSERT_GE(f40.z.size(), 4u);
  std::printf("Timoshenko mode 4, plane z, 40 elements: err %+.2e\n", f40.z[3] / rz[3] - 1);
  EXPECT_LT(f40.z[3] / rz[3] - 1, (f.z[3] / rz[3] - 1) / 3);
}

}  // namespace
}  // namespace tmdfe::fem
