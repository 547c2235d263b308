/// \file Two-node 3D Timoshenko beam: local stiffness and mass, rotation to global axes.
#include "fem/beam_element.h"

namespace tmdfe::fem {

namespace {

// Local DOF positions (node 1; node 2 is +6).
constexpr int kU = 0, kV = 1, kW = 2, kRx = 3, kRy = 4, kRz = 5;

/// A_global = Tᵀ A_local T with T = diag(R, R, R, R), R = beam_frame (u_local = R u_global).
void to_global(const Mat3& R, Mat12& A) {
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < 4; ++j) {
      A.block<3, 3>(3 * i, 3 * j) = R.transpose() * A.block<3, 3>(3 * i, 3 * j) * R;
    }
  }
}

/// Adds a symmetric 4×4 bending block (v1, θ1, v2, θ2) for one plane into the local matrix.
/// `s` = +1 in the x–y plane (θz = +dv/dx), −1 in the x–z plane (θy = −dw/dx): flipping the
/// sign of the rotation DOFs flips the sign of every translation–rotation coupling term.
void add_plane(const double b[4][4], int v, int r, double s, Mat12& A) {
  const int dof[4] = {v, r, v + 6, r + 6};
  const double sign[4] = {1.0, s, 1.0, s};
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < 4; ++j) A(dof[i], dof[j]) += sign[i] * sign[j] * b[i][j];
  }
}

/// Przemieniecki (1968) §5.6: bending stiffness of one plane, shear parameter Φ.
void bending_stiffness(double EI, double L, double phi, double b[4][4]) {
  const double k = EI / ((1.0 + phi) * L * L * L);
  const double t[4][4] = {{12.0, 6.0 * L, -12.0, 6.0 * L},
                          {6.0 * L, (4.0 + phi) * L * L, -6.0 * L, (2.0 - phi) * L * L},
                          {-12.0, -6.0 * L, 12.0, -6.0 * L},
                          {6.0 * L, (2.0 - phi) * L * L, -6.0 * L, (4.0 + phi) * L * L}};
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < 4; ++j) b[i][j] = k * t[i][j];
  }
}

/// Przemieniecki (1968) §11.6 / Friedman & Kosmatka (1993, Comput. Struct. 47(3)): the
/// consistent mass of one plane from the Φ-dependent (interdependent) shape functions,
/// translational part ρA L/(1+Φ)² [...] plus rotary part ρI/((1+Φ)² L) [...].
void bending_mass(double rhoA, double rhoI, double L, double phi, double b[4][4]) {
  const double p = phi, p2 = phi * phi;
  const double ct = rhoA * L / ((1.0 + p) * (1.0 + p));
  const double cr = rhoI / ((1.0 + p) * (1.0 + p) * L);
  const double t11 = 13.0 / 35.0 + 7.0 * p / 10.0 + p2 / 3.0;
  const double t12 = (11.0 / 210.0 + 11.0 * p / 120.0 + p2 / 24.0) * L;
  const double t13 = 9.0 / 70.0 + 3.0 * p / 10.0 + p2 / 6.0;
  const double t14 = -(13.0 / 420.0 + 3.0 * p / 40.0 + p2 / 24.0) * L;
  const double t22 = (1.0 / 105.0 + p / 60.0 + p2 / 120.0) * L * L;
  const double t24 = -(1.0 / 140.0 + p / 60.0 + p2 / 120.0) * L * L;
  const double r11 = 6.0 / 5.0;
  const double r12 = (1.0 / 10.0 - p / 2.0) * L;
  const double r22 = (2.0 / 15.0 + p / 6.0 + p2 / 3.0) * L * L;
  const double r24 = (-1.0 / 30.0 - p / 6.0 + p2 / 6.0) * L * L;
  const double t[4][4] = {
      {t11, t12, t13, t14},
      {t12, t22, -t14, t24},
      {t13, -t14, t11, -t12},
      {t14, t24, -t12, t22},
  };
  const double r[4][4] = {
      {r11, r12, -r11, r12},
      {r12, r22, -r12, r24},
      {-r11, -r12, r11, -r12},
      {r12, r24, -r12, r22},
  };
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < 4; ++j) b[i][j] = ct * t[i][j] + cr * r[i][j];
  }
}

/// Φ = 12 E I/(G As L²); 0 (Euler–Bernoulli) when the shear area is 0.
double shear_parameter(double EI, double G, double As, double L) {
  return As > 0.0 ? 12.0 * EI / (G * As * L * L) : 0.0;
}

}  // namespace

Mat3 beam_frame(const Vec3& x1, const Vec3& x2, const Vec3& up) {
  const Vec3 ex = (x2 - x1).normalized();
  const Vec3 ez = (up - up.dot(ex) * ex).normalized();
  const Vec3 ey = ez.cross(ex);
  Mat3 R;
  R.row(0) = ex.transpose();
  R.row(1) = ey.transpose();
  R.row(2) = ez.transpose();
  return R;
}

/// Local matrix (Przemieniecki 1968, §5.6): axial EA/L, torsion GJ/L, and the
/// shear-deformable bending blocks with Φy = 12 E Iz/(G Asy L²) (x–y plane: v, θz) and
/// Φz = 12 E Iy/(G Asz L²) (x–z plane: w, θy). Then K = Tᵀ K_local T.
void beam_stiffness(const Vec3& x1, const Vec3& x2, const Vec3& up, const SectionProperties& s,
                    const Material& mat, Mat12& K) {
  const double L = (x2 - x1).norm();
  const double E = mat.E;
  const double G = mat.G();
  K.setZero();
  const double ka = E * s.A / L;
  const double kt = G * s.J / L;
  K(kU, kU) = K(kU + 6, kU + 6) = ka;
  K(kU, kU + 6) = K(kU + 6, kU) = -ka;
  K(kRx, kRx) = K(kRx + 6, kRx + 6) = kt;
  K(kRx, kRx + 6) = K(kRx + 6, kRx) = -kt;

  double b[4][4];
  bending_stiffness(E * s.Iz, L, shear_parameter(E * s.Iz, G, s.Asy, L), b);
  add_plane(b, kV, kRz, 1.0, K);
  bending_stiffness(E * s.Iy, L, shear_parameter(E * s.Iy, G, s.Asz, L), b);
  add_plane(b, kW, kRy, -1.0, K);

  to_global(beam_frame(x1, x2, up), K);
}

/// Local consistent mass: axial ρAL [1/3 1/6; 1/6 1/3], torsion ρ(Iy+Iz)L [1/3 1/6; 1/6 1/3],
/// bending blocks with Φ-dependent shape functions and rotary inertia (Przemieniecki §11.6,
/// Friedman & Kosmatka 1993), the x–z block with ρIy and Φz, the x–y block with ρIz and Φy.
/// Φ uses the stiffness values of the same section so that K and M share the shape functions.
void beam_mass(const Vec3& x1, const Vec3& x2, const Vec3& up, const SectionProperties& s,
               const Material& mat, Mat12& M) {
  const double L = (x2 - x1).norm();
  const double rho = mat.rho;
  const double G = mat.G();
  M.setZero();
  const double ma = rho * s.A * L;
  const double mt = rho * (s.Iy + s.Iz) * L;
  M(kU, kU) = M(kU + 6, kU + 6) = ma / 3.0;
  M(kU, kU + 6) = M(kU + 6, kU) = ma / 6.0;
  M(kRx, kRx) = M(kRx + 6, kRx + 6) = mt / 3.0;
  M(kRx, kRx + 6) = M(kRx + 6, kRx) = mt / 6.0;

  double b[4][4];
  bending_mass(rho * s.A, rho * s.Iz, L, shear_parameter(mat.E * s.Iz, G, s.Asy, L), b);
  add_plane(b, kV, kRz, 1.0, M);
  bending_mass(rho * s.A, rho * s.Iy, L, shear_parameter(mat.E * s.Iy, G, s.Asz, L), b);
  add_plane(b, kW, kRy, -1.0, M);

  to_global(beam_frame(x1, x2, up), M);
}

}  // namespace tmdfe::fem
