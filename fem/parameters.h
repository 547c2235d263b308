#pragma once
/// \file Scalar model parameters (E or ρ of a region, shell thickness, a section dimension,
/// a mount stiffness, a body's mass or inertia, ...) and the derivatives of the global
/// matrices with respect to them, for eigenvalue sensitivities (solver/modal_sensitivity.h)
/// and model updating. Plain data in, matrices out: no case file.
///
/// A parameter is a setter that writes p into a Model plus the list of elements whose
/// matrices depend on p. Its derivative is assembled from those elements only:
///   - `linear` parameters (E → K, ρ → M, a spring rate, a mass or inertia): the element
///     matrices are affine in p, so A(p+1·s) − A(p) over the listed elements divided by s is
///     exact (to rounding);
///   - the others (thickness, section dimensions: t and t³ terms, shear factors) by the
///     semi-analytic route of structural optimisation: a fourth-order central difference of
///     the listed elements' matrices only, step h = 1e-3·|p| (truncation ~1e-12 relative).
/// The constraint map (fem/constraints.h) must not depend on p; the derivative of the reduced
/// matrices is then Tᵀ (∂A/∂p) T.
#include <functional>
#include <string>
#include <vector>

#include "common/types.h"
#include "fem/assembly.h"
#include "fem/model.h"

namespace tmdfe::fem {

struct ModelParameter {
  std::string name;  ///< for reports, e.g. "platform.deck.thickness", "mounts.k_z", "pump.mass"
  std::string unit;  ///< SI unit, e.g. "m", "Pa", "kg/m^3", "N/m", "kg", "kg*m^2"
  double value = 0;  ///< p in the model the parameter was resolved on
  /// Writes p into `model` (every element, spring or mass listed below that depends on it).
  std::function<void(Model&, double)> set;
  /// The entries of the model whose matrices depend on p (indices into Model::beams, shells,
  /// masses, springs).
  std::vector<Index> beams, shells, masses, springs;
  bool linear = false;  ///< K, M, C, K_h affine in p on the listed entries
};

/// ∂K/∂p, ∂M/∂p, ∂C/∂p, ∂K_h/∂p (full, unconstrained, n_dofs × n_dofs) at the model's
/// current value of p (G is left empty). The model is not modified.
GlobalMatrices parameter_derivative(const Model& model, const ModelParameter& p);

/// The model with p set to `value` (a copy).
Model with_parameter(const Model& model, const ModelParameter& p, double value);

}  // namespace tmdfe::fem
