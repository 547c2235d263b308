#pragma once
/// \file Complex (damped, gyroscopic) modes of the modally reduced system, and the Campbell
/// table over spin speed. State space of \f$ \ddot y + (C_r + \Omega G_r)\dot y + (\Lambda +
/// iK_{h,r}) y = 0 \f$ with \f$ C_r = \Phi^T C\Phi + \mathrm{diag}(2\zeta_i\omega_i) \f$ etc.
#include <vector>

#include "common/types.h"
#include "solver/harmonic_solver.h"

namespace tmdfe::solver {

/// Two rotation (or translation) DOFs a, b such that a → b is a positive rotation about the
/// spin axis (spin about z: a = rx, b = ry; about x: ry, rz; about y: rz, rx). Whirl is the
/// sense in which the point (q_a, q_b) travels round its ellipse, relative to the spin sense.
struct WhirlOptions {
  Index dof_a = -1;
  Index dof_b = -1;
  /// |Im(q_a q̄_b)| below tolerance·(|q_a|² + |q_b|²)/2 is "no whirl" (planar or no motion).
  double tolerance = 1e-3;
};

struct ComplexMode {
  Complex s;                        ///< eigenvalue (1/s); motion ∝ e^{st}
  double frequency_hz;              ///< damped frequency Im(s)/2π (0 for overdamped roots)
  double undamped_frequency_hz;     ///< undamped-equivalent |s|/2π
  double damping_ratio;             ///< ζ = −Re(s)/|s| (0 for s = 0)
  int whirl;                        ///< +1 forward, −1 backward, 0 none / not judged
  ComplexVector modal_coordinates;  ///< y (size m): the physical shape is Φ·y
};

/// Complex modes of the system reduced on the kept modes Φ (n × m, mass-normalised) with
/// eigenvalues λ, at spin speed spin (rad/s): the 2m×2m state-space eigenproblem (Eigen
/// ComplexEigenSolver, diagonally scaled by √λᵢ for balance). Of each conjugate pair only the
/// root with Im(s) > 0 is returned; real (overdamped) roots are all returned. Sorted by
/// frequency_hz, then |s|. Kh enters as the frequency-independent i·Kh (exact only on
/// s = iω; an approximation of hysteretic damping elsewhere). Whirl is judged only when whirl
/// is given, G is present and spin ≠ 0. modal_damping_ratios: optional ζᵢ (size m or empty).
std::vector<ComplexMode> complex_modes(const DynamicSystem& sys, const Matrix& modes,
                                       const Vector& eigenvalues, double spin,
                                       const WhirlOptions* whirl = nullptr,
                                       const Vector& modal_damping_ratios = Vector());

/// complex_modes at each spin speed (rad/s) in spins.
struct CampbellTable {
  std::vector<double> spins;
  std::vector<std::vector<ComplexMode>> modes;  ///< modes[k]: at spins[k]
};
CampbellTable campbell_table(const DynamicSystem& sys, const Matrix& modes,
                             const Vector& eigenvalues, const std::vector<double>& spins,
                             const WhirlOptions* whirl = nullptr,
                             const Vector& modal_damping_ratios = Vector());

}  // namespace tmdfe::solver
