#include "optimise/variable_map.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "common/error.h"

namespace tmdfe::optimise {

namespace {

constexpr double kInternalInf = 2 * kNoBound;  // Ipopt treats |bound| ≥ 1e19 as none

std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

}  // namespace

VariableMap::VariableMap(std::vector<VariableTransform> transforms, Vector scale,
                         const Vector& lower, const std::vector<std::string>& names)
    : transforms_(std::move(transforms)), scale_(std::move(scale)) {
  if (transforms_.empty()) transforms_.assign(static_cast<size_t>(scale_.size()), {});
  TMDFE_ASSERT(static_cast<Index>(transforms_.size()) == scale_.size());
  TMDFE_ASSERT(lower.size() == scale_.size());
  for (Index i = 0; i < size(); ++i) {
    TMDFE_ASSERT(scale_[i] > 0);
    if (transform(i) == VariableTransform::log && !(lower[i] > 0)) {
      const std::string name = i < static_cast<Index>(names.size())
                                   ? names[static_cast<size_t>(i)]
                                   : "variable " + std::to_string(i);
      throw InputError("optimise: " + name + ": lower bound " + number(lower[i]) +
                       "; a log-transformed variable needs a lower bound > 0. Give it a "
                       "positive lower bound or pose it linearly.");
    }
  }
}

VariableMap::VariableMap(const Problem& problem, bool scale)
    : VariableMap(transforms_of(problem),
                  scale ? problem.x_typical() : Vector(Vector::Ones(problem.n_variables())),
                  problem.x_lower(), problem.variable_names()) {}

Vector VariableMap::to_internal(const Vector& x) const {
  Vector z(size());
  for (Index i = 0; i < size(); ++i) {
    z[i] = transform(i) == VariableTransform::log ? std::log(x[i] / scale_[i]) : x[i] / scale_[i];
  }
  return z;
}

Vector VariableMap::to_problem(const double* z, Index n) const {
  TMDFE_ASSERT(n == size());
  Vector x(n);
  for (Index i = 0; i < n; ++i) {
    x[i] = transform(i) == VariableTransform::log ? scale_[i] * std::exp(z[i]) : scale_[i] * z[i];
  }
  return x;
}

Vector VariableMap::dx_dz(const Vector& x) const {
  Vector d(size());
  for (Index i = 0; i < size(); ++i) {
    d[i] = transform(i) == VariableTransform::log ? x[i] : scale_[i];
  }
  return d;
}

Vector VariableMap::d2x_dz2(const Vector& x) const {
  Vector d(size());
  for (Index i = 0; i < size(); ++i) d[i] = transform(i) == VariableTransform::log ? x[i] : 0.0;
  return d;
}

double VariableMap::internal_bound(Index i, double b) const {
  if (b >= kNoBound) return kInternalInf;
  if (b <= -kNoBound) return -kInternalInf;
  const double z = transform(i) == VariableTransform::log ? std::log(b / scale_[i]) : b / scale_[i];
  return std::clamp(z, -kInternalInf, kInternalInf);
}

bool VariableMap::any_log() const {
  return std::any_of(transforms_.begin(), transforms_.end(),
                     [](VariableTransform t) { return t == VariableTransform::log; });
}

std::vector<VariableTransform> transforms_of(const Problem& problem) {
  std::vector<VariableTransform> t(static_cast<size_t>(problem.n_variables()));
  for (Index i = 0; i < problem.n_variables(); ++i)
    t[static_cast<size_t>(i)] = problem.transform(i);
  return t;
}

}  // namespace tmdfe::optimise
