#pragma once
/// \file DesignModels on the reduced system of a case: the case's lumped absorbers with
/// chosen k and c per direction as parameters (exact: K and C are linear in them), and a
/// fixed system with no parameters (responses of a baseline through the same machinery).
#include <string>
#include <vector>

#include "absorber/design_model.h"
#include "study/build/system.h"

namespace tmdfe::study {

/// One lumped-absorber parameter: spring `spring` of the model, component 0..5, k or c.
struct SpringParameter {
  std::string name;  ///< "<absorber>.k_x"
  Index spring = -1;
  int component = 0;
  bool stiffness = true;
  double lower = 0, upper = 0;
};

/// A(p) = A(p₀) + Σᵢ (pᵢ − p₀ᵢ) ∂A/∂pᵢ with ∂K/∂k = Tᵀ K_spring(unit k) T (plus β of it in C
/// for global Rayleigh damping) and ∂C/∂c = Tᵀ K_spring(unit c) T; p₀ = the case's values.
class SpringAbsorberDesign : public absorber::DesignModel {
 public:
  SpringAbsorberDesign(const System& s, const fem::Model& model, double rayleigh_beta,
                       std::vector<SpringParameter> params);
  Index n_dofs() const override { return base_.K.rows(); }
  const std::vector<absorber::ParameterInfo>& parameters() const override { return info_; }
  void assemble(const Vector& p, solver::DynamicSystem& sys) const override;
  void derivative(const Vector& p, Index i, solver::DynamicSystem& d) const override;
  /// The case's values (the start design).
  const Vector& initial() const { return p0_; }

 private:
  solver::DynamicSystem base_;
  std::vector<SparseMatrix> dK_, dC_;
  Vector p0_;
  std::vector<absorber::ParameterInfo> info_;
};

/// Fixed matrices, no parameters.
class FixedSystem : public absorber::DesignModel {
 public:
  explicit FixedSystem(solver::DynamicSystem sys) : sys_(std::move(sys)) {}
  Index n_dofs() const override { return sys_.K.rows(); }
  const std::vector<absorber::ParameterInfo>& parameters() const override { return info_; }
  void assemble(const Vector&, solver::DynamicSystem& sys) const override { sys = sys_; }
  void derivative(const Vector&, Index, solver::DynamicSystem&) const override {}

 private:
  solver::DynamicSystem sys_;
  std::vector<absorber::ParameterInfo> info_;
};

}  // namespace tmdfe::study
