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
/// matrices is then Tᵀ (∂A/∂p) T. A setter may move nodes (e.g. a bar's length) only if no
/// rigid link or support involves the moved nodes' positions.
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
  /// Reads p back from a model (empty: `value` is taken as the current value).
  std::function<double(const Model&)> get;
  /// The entries of the model whose matrices depend on p (indices into Model::beams, shells,
  /// masses, springs).
  std::vector<Index> beams, shells, masses, springs;
  bool linear = false;  ///< K, M, C, K_h affine in p on the listed entries
};

/// ∂K/∂p, ∂M/∂p, ∂C/∂p, ∂K_h/∂p (full, unconstrained, n_dofs × n_dofs) at the model's
/// current value of p (G is left empty). The model is not modified.
GlobalMatrices parameter_derivative(const Model& model, const ModelParameter& p);
/// The same at an explicitly given current value (for parameters without a getter, e.g.
/// section dimensions, on a model whose value differs from p.value).
GlobalMatrices parameter_derivative(const Model& model, const ModelParameter& p, double value);

/// The model with p set to `value` (a copy).
Model with_parameter(const Model& model, const ModelParameter& p, double value);

/// The current value of p in `model` (p.get, or p.value when there is no getter).
double parameter_value(const Model& model, const ModelParameter& p);

/// The sub-model of the entries p lists (same nodes, no links, supports or rotors): what
/// parameter_derivative assembles.
Model parameter_submodel(const Model& model, const ModelParameter& p);

// Common parameters. Each takes its current value from the first listed entry and throws
// std::invalid_argument when the list is empty or the entries do not share one value (the
// study layer adds the case-file position). `name` goes into ModelParameter::name.

/// Young's modulus E (Pa) of the listed beams and shells (G = E/2(1+ν) follows; ν fixed).
/// Linear: K, K_h (η K) and C (β K) are affine in E.
ModelParameter youngs_modulus_parameter(const Model& model, const std::vector<Index>& beams,
                                        const std::vector<Index>& shells, std::string name);
/// Density ρ (kg/m³) of the listed beams and shells. Linear (M, α M).
ModelParameter density_parameter(const Model& model, const std::vector<Index>& beams,
                                 const std::vector<Index>& shells, std::string name);
/// Thickness t (m) of the listed shells. The mid-surface offset moves by
/// offset_per_thickness·Δt: 0 for nodes on the mid-surface, 0.5 for nodes on the underside
/// (a deck on the tops of its beams, Shell::offset = +t/2: the underside stays on the beams).
ModelParameter shell_thickness_parameter(const Model& model, const std::vector<Index>& shells,
                                         double offset_per_thickness, std::string name);
/// Section properties of beams as a function of one dimension (m), e.g. the height h of a
/// rect_hollow: `recompute(beam_index, value)` returns the beam's new SectionProperties
/// (it may use the beam's own material, e.g. ν for the shear areas). `value` is the
/// dimension's current value (sections carry no dimensions).
ModelParameter section_parameter(const Model& model, const std::vector<Index>& beams, double value,
                                 std::function<SectionProperties(Index, double)> recompute,
                                 std::string name);
/// Local stiffness component k(component) of the listed springs (0..2: N/m, 3..5: N·m/rad).
/// Linear (K and K_h = η K).
ModelParameter spring_parameter(const Model& model, const std::vector<Index>& springs,
                                int component, std::string name);
/// Mass (kg) of the listed point masses (inertia and offset fixed). Linear.
ModelParameter mass_parameter(const Model& model, const std::vector<Index>& masses,
                              std::string name);
/// Diagonal inertia I_aa (kg·m², about the CG, global axis `axis` 0..2) of one point mass.
/// Linear.
ModelParameter inertia_parameter(const Model& model, Index mass, int axis, std::string name);

}  // namespace tmdfe::fem
