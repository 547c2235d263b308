#pragma once
/// \file Complex (damped, gyroscopic) modes of the modally reduced system, the Campbell
/// table over spin speed, its modes tracked from speed to speed, and the speeds where they
/// cross excitation-order lines. State space of
/// \f$ \ddot y + (C_r + \Omega G_r)\dot y + (\Lambda + iK_{h,r}) y = 0 \f$ with
/// \f$ C_r = \Phi^T C\Phi + \mathrm{diag}(2\zeta_i\omega_i) \f$.
#include <memory>
#include <vector>

#include "common/types.h"
#include "solver/harmonic_solver.h"

namespace tmdfe::solver {

/// Two components q_a = aᵀq and q_b = bᵀq of the system's coordinates (a, b of size n) such
/// that a → b is a positive rotation about the spin axis, e.g. the rotations about two axes
/// normal to an oblique spin axis through the constraint rows. Scale them by √mass (√m for
/// translations, √J for rotations) to weigh several planes by kinetic energy.
struct WhirlPlane {
  Vector a, b;
};

/// How whirl is judged: either the two DOFs dof_a → dof_b (a positive rotation about the spin
/// axis: spin about z: a = rx, b = ry; about x: ry, rz; about y: rz, rx), or, when `planes`
/// is not empty, the sum over its planes. Whirl is the sense in which the point (q_a, q_b)
/// travels round its ellipse, relative to the spin sense.
struct WhirlOptions {
  Index dof_a = -1;
  Index dof_b = -1;
  /// |Σ Im(q_a q̄_b)| below tolerance·Σ(|q_a|² + |q_b|²)/2 is "no whirl" (planar or no motion).
  double tolerance = 1e-3;
  std::vector<WhirlPlane> planes{};
  /// Σ(|q_a|² + |q_b|²) at or below this is "no whirl" (the mode hardly moves in the planes).
  /// Modal coordinates have |y| = 1, so with √mass-scaled planes and a mass-normalised basis
  /// this is the share of the mode's kinetic-energy norm yᴴy = xᴴMx in the planes.
  double min_size = 0.0;
};

struct ComplexMode {
  Complex s;                        ///< eigenvalue (1/s); motion ∝ e^{st}
  double frequency_hz;              ///< damped frequency Im(s)/2π (0 for overdamped roots)
  double undamped_frequency_hz;     ///< undamped-equivalent |s|/2π
  double damping_ratio;             ///< ζ = −Re(s)/|s| (0 for s = 0)
  int whirl;                        ///< +1 forward, −1 backward, 0 none / not judged
  ComplexVector modal_coordinates;  ///< y (size m, |y| = 1): the physical shape is Φ·y
};

/// The complex modes of the system reduced on the kept modes Φ (n × m, mass-normalised) with
/// eigenvalues λ: ΦᵀCΦ, ΦᵀK_hΦ, ΦᵀGΦ and the whirl components are projected once, then
/// solve() takes any spin speed (a 2m×2m dense eigenproblem each).
class ComplexModeSolver {
 public:
  /// modal_damping_ratios: optional ζᵢ (size m or empty). Nothing is kept by reference.
  ComplexModeSolver(const DynamicSystem& sys, const Matrix& modes, const Vector& eigenvalues,
                    const WhirlOptions* whirl = nullptr,
                    const Vector& modal_damping_ratios = Vector());
  ~ComplexModeSolver();
  ComplexModeSolver(ComplexModeSolver&&) noexcept;
  ComplexModeSolver& operator=(ComplexModeSolver&&) noexcept;

  /// The state-space eigenproblem at spin speed `spin` (rad/s): Eigen ComplexEigenSolver,
  /// diagonally scaled by √λᵢ for balance. Of each conjugate pair only the root with
  /// Im(s) > 0 is returned; real (overdamped) roots are all returned. Sorted by frequency_hz,
  /// then |s|. Kh enters as the frequency-independent i·Kh (exact only on s = iω; an
  /// approximation of hysteretic damping elsewhere). Whirl is judged only when whirl options
  /// were given, G is present and spin ≠ 0. Throws NumericalError if the eigensolver fails.
  std::vector<ComplexMode> solve(double spin) const;
  Index n_modes() const;

 private:
  struct Data;
  std::unique_ptr<Data> d_;
};

/// complex_modes at one spin speed (rad/s) by a ComplexModeSolver.
std::vector<ComplexMode> complex_modes(const DynamicSystem& sys, const Matrix& modes,
                                       const Vector& eigenvalues, double spin,
                                       const WhirlOptions* whirl = nullptr,
                                       const Vector& modal_damping_ratios = Vector());

/// complex_modes at each spin speed (rad/s) in spins.
struct CampbellTable {
  std::vector<double> spins;
  std::vector<std::vector<ComplexMode>> modes;  ///< modes[k]: at spins[k]
};
CampbellTable campbell_table(const ComplexModeSolver& solver, const std::vector<double>& spins);
CampbellTable campbell_table(const DynamicSystem& sys, const Matrix& modes,
                             const Vector& eigenvalues, const std::vector<double>& spins,
                             const WhirlOptions* whirl = nullptr,
                             const Vector& modal_damping_ratios = Vector());

/// The oscillatory modes (Im s > 0) of a Campbell table followed from speed to speed: the
/// curves are those at spins[0] in frequency order; at each next speed every curve takes the
/// distinct mode of largest MAC |y_prevᴴ y|² / (|y_prev|²|y|²) with its modal coordinates at
/// the previous speed (greedy, solver::pair_by_mac), so that curves cross where frequencies
/// cross instead of swapping. In a mass-normalised basis this MAC is the mass-weighted MAC of
/// the physical shapes.
struct CampbellCurves {
  std::vector<double> spins;                     ///< rad/s
  std::vector<std::vector<ComplexMode>> curves;  ///< curves[i][k]: curve i at spins[k]
  /// Per curve, the smallest MAC of a step. Where the curve's frequency at the earlier speed
  /// is repeated (e.g. a forward/backward pair at rest, whose shapes are any combination) the
  /// MAC is summed over that cluster's shapes (capped at 1): the share of the new shape in
  /// their span.
  std::vector<double> min_mac;
};
/// Throws NumericalError when a speed has fewer oscillatory modes than spins[0] (a mode has
/// become overdamped).
CampbellCurves track_modes(const CampbellTable& table);

/// A speed where a curve's damped frequency crosses an excitation-order line ω = order·Ω.
struct CampbellCrossing {
  Index curve = 0;
  double order = 1;
  double spin = 0;          ///< rad/s
  double frequency_hz = 0;  ///< the curve's damped frequency there (= order·spin/2π)
  double damping_ratio = 0;
  int whirl = 0;
  /// Root refined on the solver (regula falsi on Im(s(Ω)) − order·Ω, the mode followed by
  /// MAC); false: linear interpolation between the bracketing grid speeds.
  bool refined = false;
};

/// Every crossing of every curve with every order's line (order > 0), found as a sign change
/// of Im(s) − order·Ω between consecutive grid speeds, placed by linear interpolation and, with
/// `solver` (the one that made the table), refined to rounding level. Sorted by spin, then
/// curve.
std::vector<CampbellCrossing> crossings(const CampbellCurves& curves,
                                        const std::vector<double>& orders,
                                        const ComplexModeSolver* solver = nullptr);

}  // namespace tmdfe::solver
