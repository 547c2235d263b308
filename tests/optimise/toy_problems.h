#pragma once
/// \file Small Problems in closed form for the optimiser tests: a quadratic with an optional
/// linear constraint, and Rosenbrock's function with its exact Hessian.
#include <functional>
#include <string>
#include <vector>

#include "optimise/problem.h"

namespace tmdfe::optimise::test {

/// min Σᵢ wᵢ (xᵢ − cᵢ)² over a box, optionally s.t. lower ≤ aᵀx ≤ upper. Counts its
/// evaluations; `before_f` runs before every objective evaluation (to throw from it).
class Quadratic : public Problem {
 public:
  Quadratic(Vector centre, Vector weights, Vector lower, Vector upper, Vector start)
      : c_(std::move(centre)),
        w_(std::move(weights)),
        xl_(std::move(lower)),
        xu_(std::move(upper)),
        start_(std::move(start)) {
    xt_ = Vector::Ones(c_.size());
    for (Index i = 0; i < c_.size(); ++i) xn_.push_back("x" + std::to_string(i));
  }
  /// Adds the constraint lower ≤ aᵀx ≤ upper, named "linear".
  void constrain(Vector a, double lower, double upper) {
    a_ = std::move(a);
    gl_ = Vector::Constant(1, lower);
    gu_ = Vector::Constant(1, upper);
    gt_ = Vector::Ones(1);
    gn_ = {"linear"};
  }
  std::function<void(const Vector&)> before_f;
  Vector xt_;  ///< typical magnitudes, 1 unless a test sets them

  Index n_variables() const override { return c_.size(); }
  Index n_constraints() const override { return gl_.size(); }
  const Vector& x_lower() const override { return xl_; }
  const Vector& x_upper() const override { return xu_; }
  const Vector& g_lower() const override { return gl_; }
  const Vector& g_upper() const override { return gu_; }
  const Vector& start() const override { return start_; }
  const Vector& x_typical() const override { return xt_; }
  double f_typical() const override { return 1.0; }
  const Vector& g_typical() const override { return gt_; }
  const std::vector<std::string>& variable_names() const override { return xn_; }
  const std::vector<std::string>& constraint_names() const override { return gn_; }

  double f(const Vector& x) override {
    if (before_f) before_f(x);
    ++n_values_;
    return w_.dot((x - c_).cwiseAbs2());
  }
  Vector grad_f(const Vector& x) override {
    ++n_gradients_;
    return 2.0 * w_.cwiseProduct(x - c_);
  }
  Vector g(const Vector& x) override {
    return gl_.size() ? Vector::Constant(1, a_.dot(x)) : Vector();
  }
  Matrix jac_g(const Vector& x) override {
    return gl_.size() ? Matrix(a_.transpose()) : Matrix(0, x.size());
  }
  int n_value_evaluations() const override { return n_values_; }
  int n_gradient_evaluations() const override { return n_gradients_; }

 private:
  Vector c_, w_, xl_, xu_, start_, a_, gl_, gu_, gt_;
  std::vector<std::string> xn_, gn_;
  int n_values_ = 0, n_gradients_ = 0;
};

/// Rosenbrock's f = (1 − x₀)² + 100 (x₁ − x₀²)², minimum 0 at (1, 1), with its exact
/// Hessian; typical magnitudes as given (to test that the adapter scales the Hessian).
class Rosenbrock : public Problem {
 public:
  Rosenbrock(Vector typical, double f_typical) : xt_(std::move(typical)), ft_(f_typical) {}

  Index n_variables() const override { return 2; }
  Index n_constraints() const override { return 0; }
  const Vector& x_lower() const override { return xl_; }
  const Vector& x_upper() const override { return xu_; }
  const Vector& g_lower() const override { return none_; }
  const Vector& g_upper() const override { return none_; }
  const Vector& start() const override { return start_; }
  const Vector& x_typical() const override { return xt_; }
  double f_typical() const override { return ft_; }
  const Vector& g_typical() const override { return none_; }
  const std::vector<std::string>& variable_names() const override { return xn_; }
  const std::vector<std::string>& constraint_names() const override { return gn_; }

  double f(const Vector& x) override {
    const double a = 1 - x[0], b = x[1] - x[0] * x[0];
    return a * a + 100 * b * b;
  }
  Vector grad_f(const Vector& x) override {
    const double b = x[1] - x[0] * x[0];
    return Vector{{-2 * (1 - x[0]) - 400 * x[0] * b, 200 * b}};
  }
  Vector g(const Vector&) override { return Vector(); }
  Matrix jac_g(const Vector& x) override { return Matrix(0, x.size()); }
  bool has_hessian() const override { return true; }
  Matrix hessian(const Vector& x, double sigma, const Vector&) override {
    Matrix h(2, 2);
    h << 2 - 400 * (x[1] - 3 * x[0] * x[0]), -400 * x[0], -400 * x[0], 200;
    return sigma * h;
  }

 private:
  Vector xt_;
  double ft_;
  Vector xl_{{-5.0, -5.0}}, xu_{{5.0, 5.0}}, start_{{-1.2, 1.0}}, none_;
  std::vector<std::string> xn_{"x0", "x1"}, gn_;
};

}  // namespace tmdfe::optimise::test
