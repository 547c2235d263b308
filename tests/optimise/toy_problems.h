#pragma once
/// \file Small Problems in closed form for the optimiser tests: a quadratic with an optional
/// linear constraint, Rosenbrock's function with its exact Hessian, a multimodal
/// Rastrigin-like function with a linear constraint, and an epigraph (min–max) problem.
#include <cmath>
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
  void constrain(Vector a, double lower, double upper, double typical = 1.0) {
    a_ = std::move(a);
    gl_ = Vector::Constant(1, lower);
    gu_ = Vector::Constant(1, upper);
    gt_ = Vector::Constant(1, typical);
    gn_ = {"linear"};
  }
  std::function<void(const Vector&)> before_f;
  Vector xt_;                                  ///< typical magnitudes, 1 unless a test sets them
  double ft_ = 1.0;                            ///< f_typical, 1 unless a test sets it
  std::vector<VariableTransform> transforms_;  ///< empty: all linear
  /// Every x at which f was evaluated, in order.
  std::vector<Vector> f_points;

  Index n_variables() const override { return c_.size(); }
  Index n_constraints() const override { return gl_.size(); }
  const Vector& x_lower() const override { return xl_; }
  const Vector& x_upper() const override { return xu_; }
  const Vector& g_lower() const override { return gl_; }
  const Vector& g_upper() const override { return gu_; }
  const Vector& start() const override { return start_; }
  const Vector& x_typical() const override { return xt_; }
  double f_typical() const override { return ft_; }
  const Vector& g_typical() const override { return gt_; }
  const std::vector<std::string>& variable_names() const override { return xn_; }
  const std::vector<std::string>& constraint_names() const override { return gn_; }
  VariableTransform transform(Index i) const override {
    return transforms_.empty() ? VariableTransform::linear : transforms_[static_cast<size_t>(i)];
  }

  double f(const Vector& x) override {
    if (before_f) before_f(x);
    f_points.push_back(x);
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
  /// On the box [lower, upper] from start, each variable posed by transforms[i].
  Rosenbrock(Vector typical, double f_typical, Vector lower, Vector upper, Vector start,
             std::vector<VariableTransform> transforms)
      : xt_(std::move(typical)),
        ft_(f_typical),
        xl_(std::move(lower)),
        xu_(std::move(upper)),
        start_(std::move(start)),
        transforms_(std::move(transforms)) {}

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
  VariableTransform transform(Index i) const override {
    return transforms_.empty() ? VariableTransform::linear : transforms_[static_cast<size_t>(i)];
  }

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
  std::vector<VariableTransform> transforms_;
  std::vector<std::string> xn_{"x0", "x1"}, gn_;
};

/// A multimodal toy: f = Σᵢ wᵢ xᵢ² + A Σᵢ (1 − cos 2πxᵢ) on [−2.5, 2.5]², w = (1, 1.5), A = 2,
/// a local minimum near every integer point, s.t. x₀ + x₁ ≥ 0.5 ("sum"), which cuts off the
/// unconstrained minimum at 0. The constrained global minimum is the interior local minimum
/// near (0.975, 0) (f ≈ 0.975); the one near (0, 1) is higher (w₁ > w₀), the points on the line
/// x₀ + x₁ = 0.5 higher still (≈ 4.2). Exact Hessian.
class Rastrigin : public Problem {
 public:
  explicit Rastrigin(Vector start) : start_(std::move(start)) {}

  static constexpr double kA = 2.0;
  Index n_variables() const override { return 2; }
  Index n_constraints() const override { return 1; }
  const Vector& x_lower() const override { return xl_; }
  const Vector& x_upper() const override { return xu_; }
  const Vector& g_lower() const override { return gl_; }
  const Vector& g_upper() const override { return gu_; }
  const Vector& start() const override { return start_; }
  const Vector& x_typical() const override { return ones_; }
  double f_typical() const override { return 1.0; }
  const Vector& g_typical() const override { return one_; }
  const std::vector<std::string>& variable_names() const override { return xn_; }
  const std::vector<std::string>& constraint_names() const override { return gn_; }

  /// Every x at which f was evaluated, in order.
  std::vector<Vector> f_points;

  double f(const Vector& x) override {
    ++n_values_;
    f_points.push_back(x);
    double v = 0;
    for (Index i = 0; i < 2; ++i) v += w_[i] * x[i] * x[i] + kA * (1 - std::cos(2 * kPi * x[i]));
    return v;
  }
  Vector grad_f(const Vector& x) override {
    ++n_gradients_;
    Vector g(2);
    for (Index i = 0; i < 2; ++i) g[i] = 2 * w_[i] * x[i] + 2 * kPi * kA * std::sin(2 * kPi * x[i]);
    return g;
  }
  Vector g(const Vector& x) override { return Vector::Constant(1, x[0] + x[1]); }
  Matrix jac_g(const Vector&) override { return Matrix::Ones(1, 2); }
  bool has_hessian() const override { return true; }
  Matrix hessian(const Vector& x, double sigma, const Vector&) override {
    Matrix h = Matrix::Zero(2, 2);
    for (Index i = 0; i < 2; ++i) {
      h(i, i) = sigma * (2 * w_[i] + 4 * kPi * kPi * kA * std::cos(2 * kPi * x[i]));
    }
    return h;
  }
  int n_value_evaluations() const override { return n_values_; }
  int n_gradient_evaluations() const override { return n_gradients_; }

 private:
  static constexpr double kPi = 3.14159265358979323846;
  Vector w_{{1.0, 1.5}}, xl_{{-2.5, -2.5}}, xu_{{2.5, 2.5}}, start_, ones_{{1.0, 1.0}};
  Vector gl_{{0.5}}, gu_{{1e20}}, one_{{1.0}};
  std::vector<std::string> xn_{"x0", "x1"}, gn_{"sum"};
  int n_values_ = 0, n_gradients_ = 0;
};

/// min over p ∈ [−2, 2] of max(r₀, r₁), r₀ = (p − 1)², r₁ = (p + 1)² / 4, posed by an epigraph
/// bound t: x = [p, t], f = t, rᵢ(p) − t ≤ 0 ("r0", "r1"). The minimum is where r₀ = r₁:
/// p = 1/3, t = 4/9. complete(p) sets t = max rᵢ(p); objective_at(p) = max rᵢ(p).
class MinMax : public Problem {
 public:
  explicit MinMax(double p0) : start_{{p0, 0.0}} { start_[1] = peak(p0); }

  static double peak(double p) { return std::max((p - 1) * (p - 1), (p + 1) * (p + 1) / 4); }
  Index n_variables() const override { return 2; }
  Index n_constraints() const override { return 2; }
  const Vector& x_lower() const override { return xl_; }
  const Vector& x_upper() const override { return xu_; }
  const Vector& g_lower() const override { return gl_; }
  const Vector& g_upper() const override { return gu_; }
  const Vector& start() const override { return start_; }
  const Vector& x_typical() const override { return ones_; }
  double f_typical() const override { return 1.0; }
  const Vector& g_typical() const override { return ones_; }
  const std::vector<std::string>& variable_names() const override { return xn_; }
  const std::vector<std::string>& constraint_names() const override { return gn_; }
  double f(const Vector& x) override { return x[1]; }
  Vector grad_f(const Vector&) override { return Vector{{0.0, 1.0}}; }
  Vector g(const Vector& x) override {
    const double p = x[0];
    return Vector{{(p - 1) * (p - 1) - x[1], (p + 1) * (p + 1) / 4 - x[1]}};
  }
  Matrix jac_g(const Vector& x) override {
    Matrix j(2, 2);
    j << 2 * (x[0] - 1), -1, (x[0] + 1) / 2, -1;
    return j;
  }
  Index n_solution_variables() const override { return 1; }
  Vector complete(const Vector& p) override { return Vector{{p[0], peak(p[0])}}; }
  double objective_at(const Vector& p) override {
    ++n_objective_at;
    return peak(p[0]);
  }
  int n_objective_at = 0;

 private:
  Vector xl_{{-2.0, 0.0}}, xu_{{2.0, 1e20}}, gl_{{-1e20, -1e20}}, gu_{{0.0, 0.0}};
  Vector start_, ones_{{1.0, 1.0}};
  std::vector<std::string> xn_{"p", "t"}, gn_{"r0", "r1"};
};

}  // namespace tmdfe::optimise::test
