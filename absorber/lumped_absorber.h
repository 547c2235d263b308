#pragma once
/// \file Lumped absorbers (mass, springs, dashpots) and the one lumped-absorber DesignModel
/// (tests, benchmarks and the optimise analysis). The absorbers are either appended as extra
/// DOFs to a base DynamicSystem — the 1-DOF absorber of the study, a 3-direction absorber (one
/// mass, k and c per direction), a 6-DOF absorber body on a 6-component spring (the study's
/// 12-DOF two-body form) — or already in the system (the case's, built as FE components).
/// Parameters among k, c per direction and the mass: K, C are linear in k, c and M in the
/// mass, so the derivatives are exact.
#include <string>
#include <vector>

#include "absorber/design_model.h"

namespace tmdfe::absorber {

/// Whether a scalar (a stiffness, a damping coefficient, a mass) is a design variable, with
/// its bounds and typical magnitude (SI, same unit as the value).
struct ParameterChoice {
  bool design = false;
  double lower = 0;
  double upper = 0;
  double typical = 0;  ///< 0: |value| (or upper when value = 0)
};

/// One direction d of an absorber: relative motion \f$ r_d = a_d^T q - u_d \f$ between the
/// attachment (a_d over the base DOFs: a unit vector picks a node DOF, a row of a rigid-body
/// point transformation picks a point on a body) and the absorber DOF u_d; a spring k_d (N/m
/// or N·m/rad) and a dashpot c_d (N·s/m or N·m·s/rad) act on r_d.
struct AbsorberDirection {
  std::string label;  ///< "x", "y", "rz", ...
  Vector attachment;  ///< a_d: base n_dofs
  double k = 0;
  double c = 0;
  ParameterChoice k_choice;
  ParameterChoice c_choice;
};

/// One absorber body: n_dir ≤ 6 DOFs with mass matrix mass · M̂ (M̂ = unit_mass_matrix,
/// n_dir × n_dir, symmetric positive definite; the identity for a point mass), and one
/// spring–dashpot per DOF.
struct LumpedAbsorber {
  std::string name;
  std::vector<AbsorberDirection> directions;
  double mass = 0;          ///< kg
  Matrix unit_mass_matrix;  ///< M̂ per kg of mass (n_dir × n_dir)
  ParameterChoice mass_choice;
};

/// 1-DOF absorber of mass m (kg) along a (base n_dofs).
LumpedAbsorber single_absorber(const std::string& name, const std::string& label,
                               const Vector& attachment, double mass, double k, double c);
/// Point-mass absorber moving along three directions; rows of a (3 × base n_dofs) are the
/// attachment vectors for x, y, z. k, c per direction.
LumpedAbsorber three_direction_absorber(const std::string& name, const Matrix& attachment,
                                        double mass, const Vec3& k, const Vec3& c);
/// Rigid absorber body (6 DOFs: translations and small rotations of its reference point)
/// with body mass matrix body_mass (6×6, kg and kg·m², at the reference point), on a
/// 6-component spring (k, c: 3 translational, 3 rotational) to the attachment whose 6
/// motions are the rows of a (6 × base n_dofs). The mass parameter scales body_mass.
LumpedAbsorber rigid_body_absorber(const std::string& name, const Matrix& attachment,
                                   const Mat6& body_mass, const Vec6& k, const Vec6& c);

/// A design parameter the matrices are linear in (a spring rate, a dashpot rate, a mass):
/// its value in the system it was taken from and ∂K, ∂M, ∂C, ∂K_h (each n_dofs × n_dofs, or
/// 0×0 where the matrix does not depend on it; G is not used).
struct LinearParameter {
  ParameterInfo info;
  double value = 0;
  solver::DynamicSystem derivative;
};

/// The lumped-absorber design: a system holding the absorbers at p₀ and parameters it is
/// linear in, A(p) = A(p₀) + Σᵢ (pᵢ − p₀ᵢ) ∂A/∂pᵢ (exact; the pattern of A(p₀) and the
/// derivatives is fixed). Made either by appending LumpedAbsorbers to a base system as new
/// DOFs, or from a system that already holds them (the case's absorbers, built as FE masses,
/// links and springs) with each parameter's derivative. With no parameters it is a fixed
/// system (a baseline's responses through the same machinery).
class LumpedAbsorberDesign : public DesignModel {
 public:
  /// Base system + absorbers. DOFs: the n base DOFs, then each absorber's n_dir DOFs in
  /// order. Parameters in order of absorbers, per absorber the mass (if chosen), then per
  /// direction k then c (if chosen); named "<absorber>.mass", "<absorber>.k_<label>",
  /// "<absorber>.c_<label>". Throws InputError for a wrong attachment size, a non-square or
  /// indefinite M̂, a chosen parameter with lower > upper, or a non-positive mass.
  LumpedAbsorberDesign(solver::DynamicSystem base, std::vector<LumpedAbsorber> absorbers);
  /// A system that holds the absorbers at the parameters' values.
  LumpedAbsorberDesign(solver::DynamicSystem system, std::vector<LinearParameter> parameters);

  Index n_dofs() const override { return system_.K.rows(); }
  const std::vector<ParameterInfo>& parameters() const override { return info_; }
  void assemble(const Vector& p, solver::DynamicSystem& sys) const override;
  void derivative(const Vector& p, Index i, solver::DynamicSystem& d) const override;

  /// p₀: the parameters' values in the system (a start design, e.g. Den Hartog's).
  const Vector& initial_design() const { return p0_; }
  /// DOFs before the appended absorbers (all of them for a system that holds its absorbers).
  Index n_base_dofs() const { return n_base_dofs_; }
  /// First DOF of appended absorber j in the full system.
  Index first_dof(Index j) const { return first_dof_[static_cast<size_t>(j)]; }
  /// ℓ for the absorber DOF u_d of appended absorber j (n_dofs).
  Vector absorber_dof(Index j, Index d) const;
  /// ℓ for a base output extended by zeros over the absorber DOFs.
  Vector base_output(const Vector& ell_base) const;
  /// The appended absorbers (none for a system that holds its absorbers).
  const std::vector<LumpedAbsorber>& absorbers() const { return absorbers_; }

 private:
  void set_parameters(std::vector<LinearParameter> params);

  solver::DynamicSystem system_;  ///< at p₀
  std::vector<solver::DynamicSystem> derivatives_;
  Vector p0_;
  std::vector<ParameterInfo> info_;
  std::vector<LumpedAbsorber> absorbers_;
  std::vector<Index> first_dof_;
  Index n_base_dofs_ = 0;
};

}  // namespace tmdfe::absorber
