#pragma once
/// \file The internal variables an optimiser sees, \f$ z = T(x) \f$ per variable:
/// \f$ z = x / s \f$ (VariableTransform::linear) or \f$ z = \ln(x / s) \f$ (log), s the
/// variable's typical magnitude (1 unscaled), with the first and second derivatives of the
/// inverse map \f$ x(z) \f$ for the chain rule. Shared by the Ipopt adapter, the NLopt global
/// methods and the space-filling starts, so that all of them search the same space.
#include <string>
#include <vector>

#include "common/types.h"
#include "optimise/problem.h"

namespace tmdfe::optimise {

/// A bound of magnitude ≥ this is no bound (Ipopt's convention, 1e19).
constexpr double kNoBound = 1e19;

class VariableMap {
 public:
  /// Per variable: transforms[i] (linear when transforms is empty) and scale[i] > 0. Throws
  /// InputError naming names[i] when a log variable has a lower bound ≤ 0.
  VariableMap(std::vector<VariableTransform> transforms, Vector scale, const Vector& lower,
              const std::vector<std::string>& names);
  /// The problem's transforms; scale = x_typical when `scale`, else 1.
  VariableMap(const Problem& problem, bool scale);

  Index size() const { return scale_.size(); }
  VariableTransform transform(Index i) const { return transforms_[static_cast<size_t>(i)]; }
  const Vector& scale() const { return scale_; }

  /// z = T(x).
  Vector to_internal(const Vector& x) const;
  /// x = T⁻¹(z).
  Vector to_problem(const double* z, Index n) const;
  Vector to_problem(const Vector& z) const { return to_problem(z.data(), z.size()); }
  /// dx/dz at x: s (linear) or x (log).
  Vector dx_dz(const Vector& x) const;
  /// d²x/dz² at x: 0 (linear) or x (log).
  Vector d2x_dz2(const Vector& x) const;
  /// A bound b of variable i in z; ±2·kNoBound (no bound) when |b| ≥ kNoBound.
  double internal_bound(Index i, double b) const;
  /// Whether any variable is log-transformed.
  bool any_log() const;

 private:
  std::vector<VariableTransform> transforms_;
  Vector scale_;
};

/// transform(i) for every variable of the problem.
std::vector<VariableTransform> transforms_of(const Problem& problem);

}  // namespace tmdfe::optimise
