#pragma once
/// \file Harmonic outputs y = ℓ(p)ᵀq, q = D(ω,p)⁻¹F, and their exact design derivatives by the
/// adjoint method: per frequency one factorisation of D, one forward solve, and one solve
/// with Dᵀ for the outputs (the transpose, not the conjugate transpose: D is complex
/// symmetric without gyroscopics, not Hermitian):
/// \f$ \frac{dy_k}{dp_i} = \frac{\partial\ell_k}{\partial p_i}^T q - \lambda_k^T
/// \frac{\partial D}{\partial p_i} q,\quad D^T\lambda_k = \ell_k,\quad
/// \frac{\partial D}{\partial p_i} = \partial K + i\,\partial K_h - \omega^2\partial M +
/// i\omega(\partial C + \Omega\,\partial G) \f$ (F does not depend on p).
#include <string>
#include <vector>

#include "absorber/design_model.h"

namespace tmdfe::absorber {

using solver::ComplexMatrix;
using solver::ComplexVector;

/// One excitation state: frequency omega (rad/s), spin Ω (rad/s, for G), complex force
/// amplitude F (N, n_dofs; q(t) = Re(Q e^{iωt})) and a weight (e.g. 1/N_points for a mean).
struct ResponsePoint {
  double omega = 0;
  double spin = 0;
  ComplexVector force;
  double weight = 1;
  /// Added to the outputs y (one entry per output, in order; empty: none): a part of them
  /// that no design changes, e.g. the base's own motion under base excitation.
  ComplexVector offset;
};

/// An output y = ℓᵀq (m, rad, Pa: whatever ℓ maps to) with a weight (for sums over outputs).
/// Either a fixed ℓ (n_dofs), or model_output ≥ 0: DesignModel::outputs(p)[model_output], whose
/// ℓ depends on p (∂ℓ/∂p from DesignModel::output_derivative).
struct Output {
  std::string name;
  Vector ell;
  Index model_output = -1;
  double weight = 1;
};

/// Linear algebra per frequency: dense LU (Eigen, small models), UMFPACK (sparse), or
/// automatic (dense up to dense_limit DOFs).
enum class LinearAlgebra { automatic, dense, sparse };

struct HarmonicOutputs {
  ComplexMatrix y;                ///< n_outputs × n_points
  std::vector<ComplexMatrix> dy;  ///< per point: dy/dp, n_outputs × n_parameters (if asked)
};

/// y at every point and, with gradient = true, dy/dp by adjoint solves. Throws NumericalError
/// naming the frequency when D(ω, p) is singular (e.g. an undamped resonance on the grid).
HarmonicOutputs harmonic_outputs(const DesignModel& model, const Vector& p,
                                 const std::vector<ResponsePoint>& points,
                                 const std::vector<Output>& outputs, bool gradient,
                                 LinearAlgebra algebra = LinearAlgebra::automatic,
                                 Index dense_limit = 400);

}  // namespace tmdfe::absorber
