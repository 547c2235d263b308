/// Design gradients: adjoint (harmonic) and adjoint-Lyapunov (H2) derivatives against central
/// finite differences at seeded random designs, for every parameter kind (mass, translational
/// and rotational k and c) and every objective and constraint kind; Ipopt's derivative
/// checker; the Lyapunov solver and H2 value against independent routes.
#include <gtest/gtest.h>

#include <cstdio>
#include <random>

#include "absorber/objective.h"
#include "design_fixtures.h"
#include "optimise/ipopt_adapter.h"

namespace tmdfe::absorber {
namespace {

/// Delegates to a LumpedAbsorberDesign and adds one p-dependent output: the spring force
/// k·(aᵀq − u) of the first absorber's first direction (N), ℓ(p) = k·T₀ᵀ, ∂ℓ/∂k = T₀ᵀ.
class SpringForceDesign : public DesignModel {
 public:
  explicit SpringForceDesign(LumpedAbsorberDesign d) : d_(std::move(d)) {}
  Index n_dofs() const override { return d_.n_dofs(); }
  const std::vector<ParameterInfo>& parameters() const override { return d_.parameters(); }
  void assemble(const Vector& p, solver::DynamicSystem& s) const override { d_.assemble(p, s); }
  void derivative(const Vector& p, Index i, solver::DynamicSystem& s) const override {
    d_.derivative(p, i, s);
  }
  std::vector<OutputFunctional> outputs(const Vector& p) const override {
    return {{"spring_force", "N", p[k_index()] * t0()}};
  }
  Vector output_derivative(const Vector&, Index, Index i) const override {
    return i == k_index() ? t0() : Vector(Vector::Zero(n_dofs()));
  }
  const LumpedAbsorberDesign& lumped() const { return d_; }

 private:
  Index k_index() const { return 1; }  // after the first absorber's mass
  Vector t0() const {
    Vector t = d_.base_output(d_.absorbers()[0].directions[0].attachment);
    t[d_.first_dof(0)] -= 1.0;
    return t;
  }
  LumpedAbsorberDesign d_;
};

/// Pump on mounts (+ spin-axis gyroscopics about z and, optionally, 2 % loss factor), a 1-DOF
/// absorber along x at a point (mass, k, c designed), a 3-direction absorber (k_y, c_z) and a
/// rigid absorber body (k_rx, c_ry, k_z). Parameters: 8.
SpringForceDesign test_model(bool hysteretic) {
  solver::DynamicSystem base = test::pump_on_mounts();
  Mat6 g = Mat6::Zero();
  g(3, 4) = 0.05;
  g(4, 3) = -0.05;
  base.G = g.sparseView();
  if (hysteretic) base.Kh = 0.02 * base.K;
  const auto pm = test::point_map(Vec3(0.1, -0.2, 0.25));
  LumpedAbsorber a = single_absorber("ax", "x", pm.row(0).transpose(), 0.65, 5.5e4, 15);
  a.mass_choice = {true, 0.3, 1.3, 0.65};
  a.directions[0].k_choice = {true, 1e4, 2e5, 5.5e4};
  a.directions[0].c_choice = {true, 1, 100, 15};
  Matrix a3(3, 6);
  a3 = test::point_map(Vec3(-0.1, 0.1, 0.3));
  LumpedAbsorber t = three_direction_absorber("tri", a3, 0.4, Vec3(3e4, 4e4, 5e4), Vec3(5, 6, 7));
  t.directions[1].k_choice = {true, 1e4, 2e5, 4e4};
  t.directions[2].c_choice = {true, 1, 100, 7};
  Matrix a6 = Matrix::Identity(6, 6);
  Mat6 body = Mat6::Zero();
  body.diagonal() << 0.5, 0.5, 0.5, 2e-3, 2e-3, 1e-3;
  Vec6 kb;
  kb << 4e4, 4e4, 6e4, 80, 90, 70;
  LumpedAbsorber rb = rigid_body_absorber("body", a6, body, kb, kb * 4e-4);
  rb.directions[3].k_choice = {true, 10, 500, 80};
  rb.directions[4].c_choice = {true, 1e-3, 1, 0.036};
  rb.directions[2].k_choice = {true, 1e4, 2e5, 6e4};
  return SpringForceDesign(LumpedAbsorberDesign(base, {a, t, rb}));
}

/// A well-conditioned 6-DOF base (unit masses, inertias 0.1, light damping, gyroscopic
/// coupling of rx, ry) with the same three absorber kinds tuned near its modes, so that every
/// parameter moves the white-noise response appreciably: the finite-difference reference for
/// the H2 gradient (the pump model's absorbers change its H2 by ~1e-3 relative, which leaves
/// central differences with too little signal over the Lyapunov solve's rounding).
SpringForceDesign h2_model() {
  solver::DynamicSystem base;
  Mat6 k = Mat6::Zero(), c = Mat6::Zero(), mm = Mat6::Zero(), g = Mat6::Zero();
  k.diagonal() << 1.0, 1.5, 2.0, 0.25, 0.3, 0.35;
  k(0, 4) = k(4, 0) = 0.05;
  c.diagonal() = 0.01 * k.diagonal();
  mm.diagonal() << 1, 1, 1, 0.1, 0.1, 0.1;
  g(3, 4) = 0.02;
  g(4, 3) = -0.02;
  base.K = k.sparseView();
  base.C = c.sparseView();
  base.M = mm.sparseView();
  base.G = g.sparseView();
  const auto pm = test::point_map(Vec3(0.1, -0.2, 0.25));
  LumpedAbsorber a = single_absorber("ax", "x", pm.row(0).transpose(), 0.05, 0.045, 0.01);
  a.mass_choice = {true, 0.01, 0.2, 0.05};
  a.directions[0].k_choice = {true, 1e-3, 1, 0.045};
  a.directions[0].c_choice = {true, 1e-4, 0.1, 0.01};
  Matrix a3 = test::point_map(Vec3(-0.1, 0.1, 0.3));
  LumpedAbsorber t =
      three_direction_absorber("tri", a3, 0.05, Vec3(0.05, 0.07, 0.09), Vec3(0.01, 0.012, 0.014));
  t.directions[1].k_choice = {true, 1e-3, 1, 0.07};
  t.directions[2].c_choice = {true, 1e-4, 0.1, 0.014};
  Mat6 body = Mat6::Zero();
  body.diagonal() << 0.05, 0.05, 0.05, 0.005, 0.005, 0.005;
  Vec6 kb;
  kb << 0.05, 0.07, 0.09, 0.012, 0.014, 0.016;
  LumpedAbsorber rb = rigid_body_absorber("body", Matrix::Identity(6, 6), body, kb, kb * 0.2);
  rb.directions[3].k_choice = {true, 1e-3, 1, 0.012};
  rb.directions[4].c_choice = {true, 1e-4, 0.1, 0.0028};
  rb.directions[2].k_choice = {true, 1e-3, 1, 0.09};
  return SpringForceDesign(LumpedAbsorberDesign(base, {a, t, rb}));
}

/// Random design inside [0.5, 1.5]·start (seeded).
Vector random_design(const DesignModel& m, const Vector& start, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.5, 1.5);
  Vector p = start;
  for (Index i = 0; i < p.size(); ++i) p[i] *= u(rng);
  (void)m;
  return p;
}

/// ‖a − b‖∞ / ‖b‖∞ (b the finite difference).
double rel(const Vector& a, const Vector& b) {
  return (a - b).lpNorm<Eigen::Infinity>() / b.lpNorm<Eigen::Infinity>();
}

/// Central difference of a vector function with steps 1e-5·typical_i... relative to pᵢ.
template <class F>
Matrix central_jacobian(F&& f, const Vector& p, double fd_step = 1e-5) {
  const Vector f0 = f(p);
  Matrix j(f0.size(), p.size());
  for (Index i = 0; i < p.size(); ++i) {
    const double h = fd_step * std::abs(p[i]);
    Vector pp = p, pm = p;
    pp[i] += h;
    pm[i] -= h;
    j.col(i) = (f(pp) - f(pm)) / (2 * h);
  }
  return j;
}

ComplexVector pump_force(Index n) {
  ComplexVector f = ComplexVector::Zero(n);
  f[0] = 3.0;
  f[1] = Complex(0, 1.8);
  f[2] = 2.0;
  f[5] = 0.1;
  return f;
}

std::vector<Output> pump_outputs(const SpringForceDesign& m) {
  const auto& l = m.lumped();
  const auto pm = test::point_map(Vec3(0.15, 0.15, 0.1));
  return {{"x", l.base_output(pm.row(0).transpose()), -1, 1.0},
          {"y", l.base_output(pm.row(1).transpose()), -1, 0.5},
          {"z", l.base_output(pm.row(2).transpose()), -1, 2.0},
          {"absorber", l.absorber_dof(0, 0), -1, 0.1},
          {"spring_force", Vector(), 0, 1e-10}};
}

std::vector<double> grid(double f0, double f1, int n) {
  std::vector<double> f;
  for (int i = 0; i < n; ++i) f.push_back(f0 + (f1 - f0) * i / (n - 1));
  return f;
}

void check_rms_gradient(const SpringForceDesign& m, const ResponseSet& set, LinearAlgebra la,
                        const char* what) {
  const Vector start = m.lumped().initial_design();
  for (unsigned seed : {1u, 2u, 3u}) {
    const Vector p = random_design(m, start, seed);
    Vector grad;
    rms_response(m, p, set, &grad, la);
    const Matrix fd = central_jacobian(
        [&](const Vector& x) { return Vector::Constant(1, rms_response(m, x, set, nullptr, la)); },
        p);
    const double e = rel(grad, fd.row(0).transpose());
    EXPECT_LT(e, 1e-6) << what << " seed " << seed;
    std::printf("[ measured ] %s seed %u: rel. error %.2e\n", what, seed, e);
  }
}

TEST(DesignGradient, RmsOverBandMatchesFiniteDifferencesDenseAndSparse) {
  const SpringForceDesign m = test_model(true);
  ResponseSet set{band_points(grid(10, 60, 26), pump_force(m.n_dofs())), pump_outputs(m)};
  // Spin on the band points: G enters D, so Dᵀ ≠ D and the transposed solve is exercised.
  for (ResponsePoint& pt : set.points) pt.spin = 300.0;
  check_rms_gradient(m, set, LinearAlgebra::dense, "rms_dense");
  check_rms_gradient(m, set, LinearAlgebra::sparse, "rms_sparse");
  // Two routes for the value: dense LU and UMFPACK.
  const Vector p = m.lumped().initial_design();
  const double vd = rms_response(m, p, set, nullptr, LinearAlgebra::dense);
  const double vs = rms_response(m, p, set, nullptr, LinearAlgebra::sparse);
  EXPECT_NEAR(vd, vs, 1e-12 * vd);
}

TEST(DesignGradient, SpeedRangeWithGyroscopicsMatchesFiniteDifferences) {
  const SpringForceDesign m = test_model(false);
  ComplexVector u = ComplexVector::Zero(m.n_dofs());
  u[0] = 1e-4;
  u[1] = Complex(0, 1e-4);  // a rotating unbalance of 1e-4 kg·m
  ResponseSet set{speed_range_points(grid(30, 55, 21), u, true), pump_outputs(m)};
  check_rms_gradient(m, set, LinearAlgebra::dense, "speed_range_dense");
  check_rms_gradient(m, set, LinearAlgebra::sparse, "speed_range_sparse");
}

TEST(DesignGradient, LoadSpectrumMatchesFiniteDifferences) {
  const SpringForceDesign m = test_model(true);
  const std::vector<double> f = grid(20, 70, 15);
  std::mt19937 rng(11);
  std::normal_distribution<double> n01;
  ComplexMatrix forces(m.n_dofs(), static_cast<Index>(f.size()));
  forces.setZero();
  for (Index j = 0; j < forces.cols(); ++j) {
    for (Index i = 0; i < 6; ++i) forces(i, j) = Complex(n01(rng), n01(rng));
  }
  ResponseSet set{spectrum_points(f, forces), pump_outputs(m)};
  check_rms_gradient(m, set, LinearAlgebra::dense, "spectrum");
}

TEST(DesignGradient, SquaredAmplitudesForPeakConstraintsMatchFiniteDifferences) {
  const SpringForceDesign m = test_model(true);
  ResponseSet set{band_points(grid(15, 60, 10), pump_force(m.n_dofs())), pump_outputs(m)};
  for (unsigned seed : {4u, 5u}) {
    const Vector p = random_design(m, m.lumped().initial_design(), seed);
    Matrix jac;
    squared_amplitudes(m, p, set, &jac);
    const Matrix fd =
        central_jacobian([&](const Vector& x) { return squared_amplitudes(m, x, set); }, p);
    double worst = 0;
    for (Index r = 0; r < jac.rows(); ++r) {
      worst = std::max(worst, rel(jac.row(r).transpose(), fd.row(r).transpose()));
    }
    EXPECT_LT(worst, 1e-6) << seed;
    std::printf("[ measured ] |y|^2 Jacobian seed %u: rel. error %.2e\n", seed, worst);
  }
}

/// DesignProblem's constraint Jacobian: epigraph rows (|y|² − t, with the t column), amplitude
/// constraints with a p-dependent output (spring force), all against differences of g(x).
TEST(DesignGradient, ProblemJacobianWithEpigraphAndAmplitudeConstraints) {
  const SpringForceDesign m = test_model(true);
  const Index n = m.n_dofs();
  Objective obj;
  obj.kind = ObjectiveKind::peak;
  obj.response = {band_points(grid(40, 55, 6), pump_force(n)), {pump_outputs(m)[0]}};
  AmplitudeConstraint force_limit{
      "spring", {band_points({47.0}, pump_force(n)), {{"spring_force", Vector(), 0, 1.0}}}, 5.0};
  AmplitudeConstraint abs_limit{
      "clearance",
      {band_points({45.0, 47.0}, pump_force(n)), {{"absorber", m.lumped().absorber_dof(1, 2)}}},
      1e-4};
  DesignProblem prob(m, obj, {force_limit, abs_limit}, m.lumped().initial_design());
  ASSERT_EQ(prob.n_variables(), m.n_parameters() + 1);
  ASSERT_EQ(prob.n_constraints(), 6 + 1 + 2);
  EXPECT_EQ(prob.constraint_names()[6], "spring[spring_force@47 Hz]");
  Vector x = prob.start();
  x.head(m.n_parameters()) = random_design(m, x.head(m.n_parameters()), 9);
  x[m.n_parameters()] *= 1.3;
  const Matrix jac = prob.jac_g(x);
  const Matrix fd = central_jacobian([&](const Vector& z) { return prob.g(z); }, x);
  double worst = 0;
  for (Index r = 0; r < jac.rows(); ++r) {
    worst = std::max(worst, rel(jac.row(r).transpose(), fd.row(r).transpose()));
  }
  EXPECT_LT(worst, 1e-6);
  std::printf("[ measured ] problem Jacobian rel. error %.2e\n", worst);
}

TEST(DesignGradient, H2MatchesFiniteDifferencesWithGyroscopics) {
  const SpringForceDesign m = h2_model();
  WhiteNoiseLoad load;
  // Third input on the first absorber's DOF: makes ∂B/∂mass ≠ 0, so that term is checked.
  load.forces = Matrix::Zero(m.n_dofs(), 3);
  load.forces(0, 0) = 1.0;
  load.forces(2, 1) = 0.5;
  load.forces(5, 1) = 0.1;
  load.forces(m.lumped().first_dof(0), 2) = 0.05;
  load.spin = 2.0;
  std::vector<Output> outs = pump_outputs(m);
  outs.pop_back();  // the p-dependent output is not allowed for H2
  for (unsigned seed : {6u, 7u, 8u}) {
    const Vector p = random_design(m, m.lumped().initial_design(), seed);
    Vector grad;
    h2_response(m, p, load, outs, &grad);
    const Matrix fd = central_jacobian(
        [&](const Vector& x) { return Vector::Constant(1, h2_response(m, x, load, outs)); }, p);
    const double e = rel(grad, fd.row(0).transpose());
    EXPECT_LT(e, 1e-6) << seed;
    std::printf("[ measured ] H2 gradient seed %u: rel. error %.2e\n", seed, e);
  }
  EXPECT_THROW(h2_response(test_model(true), m.lumped().initial_design(), load, outs), InputError);
}

TEST(Lyapunov, BartelsStewartMatchesKroneckerForm) {
  std::mt19937 rng(3);
  std::normal_distribution<double> n01;
  const Index N = 12;
  Matrix A(N, N), B(N, 2);
  for (Index i = 0; i < N; ++i) {
    for (Index j = 0; j < N; ++j) A(i, j) = n01(rng);
    B(i, 0) = n01(rng);
    B(i, 1) = n01(rng);
  }
  // Shift to stability: A − (max Re λ + 1) I.
  const double shift = Eigen::EigenSolver<Matrix>(A).eigenvalues().real().maxCoeff() + 1.0;
  A.diagonal().array() -= shift;
  const Matrix W = B * B.transpose();
  const Matrix X = lyapunov_solve(A, W);
  const Matrix Xk = lyapunov_solve_kronecker(A, W);
  EXPECT_LT((X - Xk).norm(), 1e-11 * Xk.norm());
  EXPECT_LT((A * X + X * A.transpose() + W).norm(), 1e-12 * W.norm() * 10);
  A.diagonal().array() += shift + 1.0;  // now unstable
  EXPECT_THROW(lyapunov_solve(A, W), NumericalError);
}

/// SDOF m ẍ + c ẋ + k x = w, E[w(t)w(t+τ)] = δ(τ): E[x²] = 1/(2kc) (closed form).
TEST(H2Response, SdofMeanSquareIsOneOverTwoKc) {
  const double m = 2.0, k = 800.0, c = 3.0;
  struct Bare : DesignModel {
    solver::DynamicSystem s;
    std::vector<ParameterInfo> info;
    Index n_dofs() const override { return 1; }
    const std::vector<ParameterInfo>& parameters() const override { return info; }
    void assemble(const Vector&, solver::DynamicSystem& out) const override { out = s; }
    void derivative(const Vector&, Index, solver::DynamicSystem&) const override {}
  } bare;
  bare.s = test::sdof(m, k, c);
  WhiteNoiseLoad load{Matrix::Ones(1, 1), 0.0};
  const double j = h2_response(bare, Vector(), load, {{"x", Vector::Ones(1)}});
  EXPECT_NEAR(j, 1.0 / (2 * k * c), 1e-12 / (2 * k * c));
}

/// E[x₁²] = (1/2π)∫|H(ω)|²dω = (1/π)∫₀^∞|H|²dω by composite Simpson (fine grid, tail ∫ 1/(M²ω⁴)):
/// the Lyapunov route and the frequency route agree.
TEST(H2Response, EqualsFrequencyIntegralOfSquaredFrf) {
  const double M = 1, K = 1, mu = 0.05, m = mu * M;
  const double k = m * 0.95 * 0.95, c = 2 * 0.1 * m * 0.95;
  const LumpedAbsorberDesign d = test::sdof_with_tmd(M, K, m, k, c);
  WhiteNoiseLoad load{Matrix::Zero(2, 1), 0.0};
  load.forces(0, 0) = 1.0;
  const double j = h2_response(d, d.initial_design(), load, {{"x1", test::unit(2, 0)}});
  const auto h2 = [&](double w) {
    const Complex num(k - m * w * w, w * c);
    const Complex den((K - M * w * w) * (k - m * w * w) - m * k * w * w,
                      w * c * (K - M * w * w - m * w * w));
    return std::norm(num / den);
  };
  const double wmax = 40.0;
  const int n = 400000;
  const double h = wmax / n;
  double s = h2(0) + h2(wmax);
  for (int i = 1; i < n; ++i) s += (i % 2 ? 4.0 : 2.0) * h2(i * h);
  const double integral = s * h / 3.0 + 1.0 / (3.0 * M * M * wmax * wmax * wmax);
  EXPECT_NEAR(j, integral / std::numbers::pi, 1e-8 * j);
}

/// Ipopt's own first-order derivative checker, at the start point, on an RMS problem with
/// amplitude constraints and on an epigraph (peak) problem: no errors reported.
TEST(DesignGradient, IpoptDerivativeCheckerReportsNoErrors) {
  const SpringForceDesign m = test_model(true);
  const Index n = m.n_dofs();
  Objective rms;
  rms.response = {band_points(grid(30, 60, 16), pump_force(n)), pump_outputs(m)};
  AmplitudeConstraint limit{
      "spring", {band_points({47.0}, pump_force(n)), {{"spring_force", Vector(), 0, 1.0}}}, 5.0};
  Objective peak;
  peak.kind = ObjectiveKind::peak;
  peak.response = {band_points(grid(40, 55, 8), pump_force(n)), {pump_outputs(m)[0]}};
  for (const Objective& obj : {rms, peak}) {
    DesignProblem prob(m, obj, {limit}, random_design(m, m.lumped().initial_design(), 12));
    optimise::IpoptOptions o;
    o.derivative_test = optimise::IpoptDerivativeTest::first_order;
    o.capture_output = true;
    o.max_iter = 0;
    const optimise::DesignResult r = optimise::solve_ipopt(prob, o);
    EXPECT_NE(r.log.find("Starting derivative checker"), std::string::npos) << r.log;
    EXPECT_NE(r.log.find("No errors detected by derivative checker."), std::string::npos) << r.log;
  }
}

}  // namespace
}  // namespace tmdfe::absorber
