#pragma once
/// \file Mean-square response to white-noise force (the H2 objective), exactly, from the
/// state-space Lyapunov equation, with its exact design gradient (adjoint Lyapunov equation).
#include <vector>

#include "absorber/adjoint.h"

namespace tmdfe::absorber {

/// Solution X of \f$ A X + X A^T + W = 0 \f$ (A real N×N with every eigenvalue in the open
/// left half-plane, W symmetric). Bartels–Stewart on the complex Schur form A = U T Uᴴ:
/// \f$ T Y + Y T^H = -U^H W U \f$ column by column from the last (triangular solves), then
/// X = Re(U Y Uᴴ); O(N³). Hand-written: Eigen has no Lyapunov solver and SLICOT is not a
/// dependency. Throws NumericalError when A is not stable (the H2 norm is infinite).
Matrix lyapunov_solve(const Matrix& A, const Matrix& W);

/// Same equation through the Kronecker form (I⊗A + A⊗I) vec X = −vec W, a dense (N²)² LU:
/// the independent check of lyapunov_solve for small N (tests).
Matrix lyapunov_solve_kronecker(const Matrix& A, const Matrix& W);

/// White-noise excitation and outputs for the H2 objective. Columns of forces (n_dofs × r)
/// are the force distributions of r independent unit white noises w(t) (E[w(t)w(t+τ)] =
/// δ(τ), i.e. two-sided PSD 1/(2π) per rad/s); outputs y_k = ℓ_kᵀq with weights.
struct WhiteNoiseLoad {
  Matrix forces;
  double spin = 0;  ///< rad/s, C + ΩG in the state matrix
};

/// \f$ J = \sum_k w_k E[y_k^2] = \sum_k w_k \frac{1}{2\pi}\int_{-\infty}^{\infty}
/// |H_k(\omega)|^2 d\omega = \sum_k w_k c_k P c_k^T \f$ (m²), P the controllability Gramian of
/// x = [q; q̇], ẋ = A x + B w, \f$ A = \begin{bmatrix}0 & I\\ -M^{-1}K & -M^{-1}C\end{bmatrix},
/// B = \begin{bmatrix}0\\ M^{-1}F\end{bmatrix} \f$: A P + P Aᵀ + B Bᵀ = 0. Gradient (if grad):
/// with Aᵀ Q + Q A + Σ w_k c_kᵀc_k = 0, dJ/dpᵢ = 2 tr(Q ∂A P) + 2 tr(Bᵀ Q ∂B). Dense: for
/// small models (state size 2·n_dofs). Throws InputError if the model has K_h (no time-domain
/// model) or a p-dependent output; NumericalError if unstable.
double h2_response(const DesignModel& model, const Vector& p, const WhiteNoiseLoad& load,
                   const std::vector<Output>& outputs, Vector* grad = nullptr);

}  // namespace tmdfe::absorber
