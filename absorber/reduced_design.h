#pragma once
/// \file A DesignModel on a Craig–Bampton reduction (solver/craig_bampton.h) of another
/// DesignModel: the design loop's fast stand-in for a large structure. The full model is
/// reduced once, at the start design p₀, to a boundary DOF set that holds every DOF any
/// design parameter touches, plus fixed-interface modes; u = T [u_b; η].
///
/// Because the boundary rows of T are unit rows (u_b = E [u_b; η], E = [I 0]), a change of
/// the matrices confined to the boundary block projects exactly:
///   \f$ A_{red}(p) = T^T A(p_0) T + E^T (A(p) - A(p_0))_{bb} E, \quad
///       \partial A_{red}/\partial p_i = E^T (\partial A/\partial p_i)_{bb} E \f$
/// for A ∈ {K, M, C, K_h, G}, and outputs map as ℓ_red = Tᵀℓ(p), ∂ℓ_red/∂p = Tᵀ ∂ℓ/∂p.
///
/// What is exact: everything the parameters change (the boundary block, hence the design
/// derivatives), statics at the boundary DOFs (constraint modes), and the reduced model's
/// objective gradient as the gradient of the reduced objective. What is approximated: the
/// interior dynamics, represented by the kept fixed-interface modes only (the error falls as
/// the cut-off rises; the usual cut-off is 1.5–2× the top design frequency), and the
/// interior's damping (C, K_h projected by T, i.e. in the kept shapes).
///
/// Cost per evaluation: the full model's assemble() (sparse, no solve) plus dense work of
/// size n_boundary + n_modes; the solves use dense LU on the reduced matrices.
#include <array>
#include <string>
#include <vector>

#include "absorber/adjoint.h"
#include "absorber/design_model.h"
#include "solver/craig_bampton.h"

namespace tmdfe::absorber {

class ReducedDesign : public DesignModel {
 public:
  /// Reduces `full` (which must outlive this object) at p0 to `boundary` (DOF indices of
  /// full, kept in the given order as the first reduced DOFs) plus fixed-interface modes.
  /// Throws InputError naming the parameter (full.parameters()[i].name) and one DOF when a
  /// parameter's derivative at p0 has a non-zero entry outside the boundary block, or for an
  /// empty/repeated/out-of-range boundary DOF; NumericalError when the interior with the
  /// boundary held is not positive definite or its modes fail.
  ReducedDesign(const DesignModel& full, const Vector& p0, std::vector<Index> boundary,
                const solver::CraigBamptonOptions& options);

  Index n_dofs() const override { return n_reduced_; }
  const std::vector<ParameterInfo>& parameters() const override { return full_.parameters(); }

  void assemble(const Vector& p, solver::DynamicSystem& sys) const override;
  void derivative(const Vector& p, Index i, solver::DynamicSystem& d) const override;

  std::vector<ExplicitConstraint> explicit_constraints() const override {
    return full_.explicit_constraints();
  }
  void explicit_constraint_values(const Vector& p, Vector& g, Matrix& jac) const override {
    full_.explicit_constraint_values(p, g, jac);
  }

  /// The full model's outputs with ℓ → Tᵀℓ.
  std::vector<OutputFunctional> outputs(const Vector& p) const override;
  Vector output_derivative(const Vector& p, Index k, Index i) const override;

  /// Tᵀ v of a full-size vector (a load F or an output ℓ; n_dofs of the full model).
  Vector reduce(const Vector& v) const;
  ComplexVector reduce(const ComplexVector& v) const;
  /// q = T q_red (full-size responses, one per column).
  ComplexMatrix expand(const ComplexMatrix& q_red) const;

  const DesignModel& full() const { return full_; }
  const Vector& p0() const { return p0_; }
  const std::vector<Index>& boundary() const { return boundary_; }
  Index n_boundary() const { return static_cast<Index>(boundary_.size()); }
  /// Kept fixed-interface modes and their frequencies (Hz).
  Index n_modes() const { return n_reduced_ - n_boundary(); }
  Vector interface_frequencies_hz() const;
  /// n_full × n_dofs() transformation T.
  const Matrix& T() const { return T_; }
  /// Wall time of the construction (derivative check, reduction, projection), s.
  double seconds() const { return seconds_; }

 private:
  /// Dense bb blocks of K, M, C, K_h, G (0×0 where the full matrix is absent).
  std::array<Matrix, 5> boundary_blocks(const solver::DynamicSystem& s) const;

  const DesignModel& full_;
  Vector p0_;
  std::vector<Index> boundary_;
  std::vector<Index> position_;  ///< full DOF → boundary position, −1 for interior
  Index n_reduced_ = 0;
  Matrix T_;
  std::array<Matrix, 5> reduced0_;   ///< Tᵀ A(p₀) T (dense), 0×0 when absent
  std::array<Matrix, 5> block0_;     ///< A(p₀)_bb
  std::array<Matrix, 5> varying0_;   ///< V(p₀)_bb of DesignModel::assemble_varying (if split)
  std::array<bool, 5> present_{};    ///< matrix present in the reduced model
  SparseMatrix dense_pattern_;       ///< n_reduced² pattern (values overwritten)
  SparseMatrix block_pattern_;       ///< n_reduced × n_reduced, pattern of the bb block
  double seconds_ = 0;
};

}  // namespace tmdfe::absorber
