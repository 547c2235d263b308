#pragma once
/// \file The contract between parameterised structures (lumped absorbers, cantilever-bar
/// absorbers, a platform with absorbers) and the design machinery (objectives, adjoint
/// gradients, Ipopt, Nelder–Mead). A DesignModel maps a parameter vector p to the matrices of
/// D(ω) = K + iK_h − ω²M + iωC on a fixed DOF set and a fixed sparsity pattern, and gives
/// their exact first derivatives. Matrices in, matrices out: no case file, no YAML.
#include <string>
#include <vector>

#include "common/types.h"
#include "solver/harmonic_solver.h"

namespace tmdfe::absorber {

/// One design variable: name (for reports, e.g. "bar_x.length"), SI unit, bounds and a
/// typical magnitude (for Ipopt's scaling).
struct ParameterInfo {
  std::string name;
  std::string unit;
  double lower = 0;
  double upper = 0;
  double typical = 1;
};

/// A constraint that is a closed-form function of p alone (bar length ≤ space, minimum
/// section, added mass ≤ budget): lower ≤ value(p) ≤ upper.
struct ExplicitConstraint {
  std::string name;
  double lower = -1e300;
  double upper = 1e300;
};

/// A linear output y = ℓ(p)ᵀ q of the complex response q (displacement of a point in a
/// direction, relative tip displacement of a bar, root bending stress of a bar, ...).
struct OutputFunctional {
  std::string name;
  std::string unit;
  Vector ell;  ///< n_dofs
};

class DesignModel {
 public:
  virtual ~DesignModel() = default;

  virtual Index n_dofs() const = 0;
  virtual const std::vector<ParameterInfo>& parameters() const = 0;
  Index n_parameters() const { return static_cast<Index>(parameters().size()); }

  /// K, M, C, K_h at p (every call on the same sparsity pattern; C or K_h may be 0×0 = zero).
  virtual void assemble(const Vector& p, solver::DynamicSystem& sys) const = 0;
  /// The part of the matrices that depends on p, A(p) − A_fixed with A_fixed the same for
  /// every p (e.g. the bars alone, without the machine and platform they sit on), on the same
  /// DOFs; false (sys untouched) when the model does not split its matrices. Lets a reduction
  /// update only what changes.
  virtual bool assemble_varying(const Vector& /*p*/, solver::DynamicSystem& /*sys*/) const {
    return false;
  }
  /// ∂K/∂pᵢ, ∂M/∂pᵢ, ∂C/∂pᵢ, ∂K_h/∂pᵢ at p, each n_dofs × n_dofs or 0×0 (= zero).
  virtual void derivative(const Vector& p, Index i, solver::DynamicSystem& d) const = 0;

  /// Closed-form constraints on p (default: none).
  virtual std::vector<ExplicitConstraint> explicit_constraints() const { return {}; }
  /// Their values at p (size = explicit_constraints().size()) and Jacobian (rows = constraints).
  virtual void explicit_constraint_values(const Vector& /*p*/, Vector& g, Matrix& jac) const {
    g.resize(0);
    jac.resize(0, n_parameters());
  }

  /// Outputs whose ℓ depends on p (a bar's root stress: ℓ follows its section). Default none.
  virtual std::vector<OutputFunctional> outputs(const Vector& /*p*/) const { return {}; }
  /// ∂ℓ/∂pᵢ of output k at p (n_dofs; zero vector when ℓ does not depend on pᵢ).
  virtual Vector output_derivative(const Vector& /*p*/, Index /*k*/, Index /*i*/) const {
    return Vector::Zero(n_dofs());
  }
};

}  // namespace tmdfe::absorber
