#pragma once
/// \file Lumped absorbers (mass, springs, dashpots) appended as extra DOFs to a base
/// DynamicSystem: the 1-DOF absorber of the study, a 3-direction absorber (one mass, k and c
/// per direction) and a 6-DOF absorber body on a 6-component spring (the study's 12-DOF
/// two-body form). A DesignModel whose parameters are chosen among k, c per direction and the
/// mass; K, C are linear in k, c, M linear in the mass, so the derivatives are exact.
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

/// Base system + absorbers. DOFs: the n base DOFs, then each absorber's n_dir DOFs in order.
/// Parameters in order of absorbers, per absorber the mass (if chosen), then per direction
/// k then c (if chosen); named "<absorber>.mass", "<absorber>.k_<label>", "<absorber>.c_<label>".
class LumpedAbsorberDesign : public DesignModel {
 public:
  /// Throws InputError for a wrong attachment size, a non-square or indefinite M̂, a chosen
  /// parameter with lower > upper, or a non-positive mass.
  LumpedAbsorberDesign(solver::DynamicSystem base, std::vector<LumpedAbsorber> absorbers);

  Index n_dofs() const override { return n_dofs_; }
  const std::vector<ParameterInfo>& parameters() const override { return info_; }
  void assemble(const Vector& p, solver::DynamicSystem& sys) const override;
  void derivative(const Vector& p, Index i, solver::DynamicSystem& d) const override;

  /// The stored values of the chosen parameters (a start design, e.g. Den Hartog's).
  Vector initial_design() const;
  Index n_base_dofs() const { return base_.n_dofs(); }
  /// First DOF of absorber j in the full system.
  Index first_dof(Index j) const { return first_dof_[static_cast<size_t>(j)]; }
  /// ℓ for the absorber DOF u_d of absorber j (n_dofs).
  Vector absorber_dof(Index j, Index d) const;
  /// ℓ for a base output extended by zeros over the absorber DOFs.
  Vector base_output(const Vector& ell_base) const;
  const std::vector<LumpedAbsorber>& absorbers() const { return absorbers_; }

 private:
  enum class Kind { mass, k, c };
  struct Slot {
    Index absorber;
    Index direction;  ///< -1 for mass
    Kind kind;
  };
  /// Triplets of T_dᵀ T_d (T_d = [a_d, −e_u]) scaled by s, on the full DOF set.
  void add_direction(Index j, Index d, double s, std::vector<Triplet>& t) const;
  void add_mass(Index j, double mass, std::vector<Triplet>& t) const;
  double value(const Vector& p, Index j, Index d, Kind kind) const;

  solver::DynamicSystem base_;
  std::vector<LumpedAbsorber> absorbers_;
  std::vector<Index> first_dof_;
  Index n_dofs_ = 0;
  std::vector<ParameterInfo> info_;
  std::vector<Slot> slots_;
  std::vector<Index> mass_param_;                      ///< [absorber] → parameter index or -1
  std::vector<std::vector<Index>> k_param_, c_param_;  ///< [absorber][direction] → idem
};

}  // namespace tmdfe::absorber
