/// Optima against closed forms (Den Hartog H∞, Warburton H2, a single tone), an infeasible
/// problem reported as such, and the study's rig solved by Ipopt and by Nelder–Mead.
/// Damping convention reported: the absorber's own ζ_a = c / (2 m ω_a), ω_a = √(k/m).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

#include "absorber/classical_tuning.h"
#include "absorber/objective.h"
#include "design_fixtures.h"
#include "optimise/ipopt_adapter.h"
#include "optimise/nelder_mead.h"

namespace tmdfe::absorber {
namespace {

using test::two_pi;

std::vector<double> grid(double f0, double f1, int n) {
  std::vector<double> f;
  for (int i = 0; i < n; ++i) f.push_back(f0 + (f1 - f0) * i / (n - 1));
  return f;
}

struct Tuning {
  double f, zeta;
};
/// f = ω_a/ω₁ and ζ_a of a design p = (k, c) with absorber mass m, ω₁ = 1.
Tuning tuning_of(const Vector& p, double m) {
  const double wa = std::sqrt(p[0] / m);
  return {wa, p[1] / (2 * m * wa)};
}

/// M = K = 1 (ω₁ = 1 rad/s), μ = 0.05: the peak of |x₁| over ω ∈ [0.75, 1.25] (601 points)
/// minimised through the epigraph form lands on Den Hartog's tuning and damping.
TEST(DesignOptimum, PeakOfUndampedPrimaryGivesDenHartogWithinOnePercent) {
  const double mu = 0.05, m = mu;
  const AbsorberTuning start = tuning(m, 1.0, 0.9, 0.06);
  const LumpedAbsorberDesign d = test::sdof_with_tmd(1, 1, m, start.k, start.c, 0.3, 3.0);
  std::vector<double> fhz = grid(0.75 / two_pi(), 1.25 / two_pi(), 601);
  Objective obj;
  obj.kind = ObjectiveKind::peak;
  obj.response = {band_points(fhz, ComplexVector::Ones(1).replicate(2, 1).cwiseProduct(
                                       ComplexVector::Unit(2, 0))),
                  {{"x1", test::unit(2, 0)}}};
  DesignProblem prob(d, obj, {}, d.initial_design());
  const optimise::DesignResult r = optimise::solve_ipopt(prob);
  ASSERT_TRUE(r.ok()) << r.message;
  const Tuning t = tuning_of(r.design, m);
  const double f_dh = 1 / (1 + mu), z_dh = std::sqrt(3 * mu / (8 * (1 + mu)));
  std::printf(
      "[ measured ] H-inf: f = %.6f (Den Hartog %.6f, %+.3f %%), zeta_a = %.6f "
      "(%.6f, %+.3f %%), peak %.4f, %d iterations\n",
      t.f, f_dh, 100 * (t.f / f_dh - 1), t.zeta, z_dh, 100 * (t.zeta / z_dh - 1),
      std::sqrt(r.objective), r.iterations);
  EXPECT_NEAR(t.f, f_dh, 0.01 * f_dh);
  EXPECT_NEAR(t.zeta, z_dh, 0.01 * z_dh);
  // The true minimax peak (benchmarks.md: 6.408; Den Hartog's estimate √(1 + 2/μ) = 6.403).
  EXPECT_NEAR(std::sqrt(r.objective), 6.408, 0.002 * 6.408);
  // History: the last recorded objective is the final t (physical units).
  ASSERT_FALSE(r.history.empty());
  EXPECT_NEAR(r.history.back().objective, r.objective, 1e-6 * r.objective);
}

/// White-noise force on the undamped primary, minimise E[x₁²] (exact Lyapunov H2): Warburton.
TEST(DesignOptimum, WhiteNoiseH2GivesWarburtonWithinOnePercent) {
  const double mu = 0.05, m = mu;
  const AbsorberTuning start = tuning(m, 1.0, 1.1, 0.2);
  const LumpedAbsorberDesign d = test::sdof_with_tmd(1, 1, m, start.k, start.c, 0.3, 3.0);
  Objective obj;
  obj.kind = ObjectiveKind::h2;
  obj.noise.forces = test::unit(2, 0);
  obj.h2_outputs = {{"x1", test::unit(2, 0)}};
  DesignProblem prob(d, obj, {}, d.initial_design());
  const optimise::DesignResult r = optimise::solve_ipopt(prob);
  ASSERT_TRUE(r.ok()) << r.message;
  const Tuning t = tuning_of(r.design, m);
  const AbsorberTuning w = warburton(m, mu, 1.0);
  const Tuning tw = tuning_of((Vector(2) << w.k, w.c).finished(), m);
  std::printf("[ measured ] H2: f = %.6f (Warburton %.6f, %+.2e), zeta_a = %.6f (%.6f, %+.2e)\n",
              t.f, tw.f, t.f / tw.f - 1, t.zeta, tw.zeta, t.zeta / tw.zeta - 1);
  EXPECT_NEAR(tw.f, 0.964212, 1e-6);
  EXPECT_NEAR(tw.zeta, 0.109772, 1e-6);
  EXPECT_NEAR(t.f, tw.f, 0.01 * tw.f);
  EXPECT_NEAR(t.zeta, tw.zeta, 0.01 * tw.zeta);
  // Tighter than the brief asks: H2 is exact, so the optimum should be too.
  EXPECT_NEAR(t.f, tw.f, 1e-4 * tw.f);
  EXPECT_NEAR(t.zeta, tw.zeta, 1e-4 * tw.zeta);
}

/// One tone at 1.3 ω₁ on a lightly damped primary, fixed absorber mass: the optimum tunes
/// the absorber to the tone (k = m ω₀² up to O(ζ²)) and puts the damping at its lower bound.
TEST(DesignOptimum, SingleToneTunesToTheToneWithDampingAtLowerBound) {
  const double m = 0.05, w0 = 1.3;
  const double c_min = 1e-5;  // ζ_a ≈ 8e-5 at the tone
  LumpedAbsorber a = single_absorber("tmd", "x", Vector::Ones(1), m, 1.2 * m * w0 * w0, 0.01);
  a.directions[0].k_choice = {true, 0.3 * m * w0 * w0, 3 * m * w0 * w0, m * w0 * w0};
  a.directions[0].c_choice = {true, c_min, 0.1, 0.01};
  const LumpedAbsorberDesign d(test::sdof(1, 1, 0.02), {a});
  Objective obj;
  obj.response = {band_points({w0 / two_pi()}, test::unit(2, 0).cast<Complex>()),
                  {{"x1", test::unit(2, 0)}}};
  DesignProblem prob(d, obj, {}, d.initial_design());
  const optimise::DesignResult r = optimise::solve_ipopt(prob);
  ASSERT_TRUE(r.ok()) << r.message;
  const double k_tone = m * w0 * w0;
  std::printf("[ measured ] tone: k/(m w0^2) - 1 = %.2e, c = %.3e (lower bound %.1e)\n",
              r.design[0] / k_tone - 1, r.design[1], c_min);
  EXPECT_NEAR(r.design[0], k_tone, 1e-5 * k_tone);
  EXPECT_NEAR(r.design[1], c_min, 1e-6 * c_min);
  EXPECT_NE(std::find(r.active_bounds.begin(), r.active_bounds.end(), "tmd.c_x=lower"),
            r.active_bounds.end());
}

/// Bounds that keep the absorber mistuned and damped contradict a clearance limit on the
/// primary at the tone: reported infeasible with the constraint named, never as a design.
TEST(DesignOptimum, ContradictoryLimitIsReportedInfeasibleWithConstraintNamed) {
  const double m = 0.05, w0 = 1.3, k_tone = m * w0 * w0;
  LumpedAbsorber a = single_absorber("tmd", "x", Vector::Ones(1), m, 1.25 * k_tone, 0.015);
  a.directions[0].k_choice = {true, 1.2 * k_tone, 1.3 * k_tone, k_tone};
  a.directions[0].c_choice = {true, 0.01, 0.02, 0.015};
  const LumpedAbsorberDesign d(test::sdof(1, 1, 0.02), {a});
  const std::vector<ResponsePoint> tone =
      band_points({w0 / two_pi()}, test::unit(2, 0).cast<Complex>());
  Objective obj;
  obj.response = {
      band_points(grid(0.8 / two_pi(), 1.5 / two_pi(), 30), test::unit(2, 0).cast<Complex>()),
      {{"x1", test::unit(2, 0)}}};
  // Within the bounds |x₁(ω₀)| ≥ ~0.1; the limit asks for 1e-3.
  AmplitudeConstraint clearance{"clearance", {tone, {{"x1", test::unit(2, 0)}}}, 1e-3};
  DesignProblem prob(d, obj, {clearance}, d.initial_design());
  const optimise::DesignResult r = optimise::solve_ipopt(prob);
  std::printf("[ measured ] Ipopt: %s\n", r.message.c_str());
  EXPECT_EQ(r.status, optimise::DesignStatus::infeasible);
  EXPECT_EQ(r.design.size(), 0);
  EXPECT_NE(r.message.find("clearance[x1@"), std::string::npos) << r.message;
  EXPECT_THROW(r.require_design(), NumericalError);
  const optimise::DesignResult nm = optimise::solve_nelder_mead(prob);
  std::printf("[ measured ] Nelder-Mead: %s\n", nm.message.c_str());
  EXPECT_EQ(nm.status, optimise::DesignStatus::infeasible);
  EXPECT_NE(nm.message.find("clearance[x1@"), std::string::npos) << nm.message;
  EXPECT_THROW(nm.require_design(), NumericalError);
}

/// The study's rig: the 65 kg pump (6-DOF rigid body on four mounts) with three 1-DOF
/// absorbers at its CG along x, y, z, 0.65 kg each (mass ratio 0.01 per absorber: the study's
/// 12-DOF model gives the absorber mass m₂ = 0.65 kg in every direction, and each of the three
/// bars it built carries its own 0.65 kg mass), k and c designed; unbalance 3.0 / 1.8 (90°) /
/// 2.0 N, RMS over 25–55 Hz (the case's rms_band_hz). Ipopt and Nelder–Mead agree.
TEST(DesignOptimum, StudyRigIpoptAndNelderMeadReachTheSameOptimum) {
  const solver::DynamicSystem base = test::pump_on_mounts();
  const double m = 0.65, w = two_pi() * 47.0;
  std::vector<LumpedAbsorber> abs;
  const char* label[3] = {"x", "y", "z"};
  for (int d = 0; d < 3; ++d) {
    const AbsorberTuning t = tuning(m, w, 1.0, 0.05);
    LumpedAbsorber a =
        single_absorber(std::string("tmd_") + label[d], label[d], test::unit(6, d), m, t.k, t.c);
    a.directions[0].k_choice = {true, 0.2 * t.k, 5 * t.k, t.k};
    a.directions[0].c_choice = {true, 0.01 * t.c, 50 * t.c, t.c};
    abs.push_back(a);
  }
  const LumpedAbsorberDesign d(base, abs);
  ComplexVector f = ComplexVector::Zero(9);
  f[0] = 3.0;
  f[1] = Complex(0, 1.8);
  f[2] = 2.0;
  Objective obj;
  obj.response = {band_points(grid(25, 55, 61), f),
                  {{"x", d.base_output(test::unit(6, 0))},
                   {"y", d.base_output(test::unit(6, 1))},
                   {"z", d.base_output(test::unit(6, 2))}}};
  DesignProblem prob(d, obj, {}, d.initial_design());
  const optimise::DesignResult ip = optimise::solve_ipopt(prob);
  ASSERT_TRUE(ip.ok()) << ip.message;
  const optimise::DesignResult nm = optimise::solve_nelder_mead(prob);
  ASSERT_TRUE(nm.ok()) << nm.message;
  std::printf(
      "[ measured ] study rig: Ipopt %.9e m (%d it, %d f, %d grad), NM %.9e m (%d "
      "evals), rel. diff %.2e\n",
      ip.objective, ip.iterations, ip.n_objective_evaluations, ip.n_gradient_evaluations,
      nm.objective, nm.n_objective_evaluations,
      std::abs(ip.objective - nm.objective) / ip.objective);
  for (Index i = 0; i < 6; ++i) {
    std::printf("[ measured ]   %s: Ipopt %.6g, NM %.6g\n", prob.variable_names()[i].c_str(),
                ip.design[i], nm.design[i]);
  }
  EXPECT_NEAR(nm.objective, ip.objective, 1e-4 * ip.objective);
  EXPECT_LE(ip.objective, nm.objective * (1 + 1e-9));
  // Both improve on the start design.
  EXPECT_LT(ip.objective, prob.objective_at(d.initial_design()));
}

/// A DesignModel that throws InputError once its stiffness leaves a range: the exception
/// crosses neither Ipopt nor NLopt; both rethrow it after stopping.
class ThrowingDesign : public DesignModel {
 public:
  explicit ThrowingDesign(const LumpedAbsorberDesign& d) : d_(d) {}
  Index n_dofs() const override { return d_.n_dofs(); }
  const std::vector<ParameterInfo>& parameters() const override { return d_.parameters(); }
  void assemble(const Vector& p, solver::DynamicSystem& s) const override {
    if (p[0] > 1.01 * first_) throw InputError(SourceLocation{}, "k", "deliberate");
    d_.assemble(p, s);
  }
  void derivative(const Vector& p, Index i, solver::DynamicSystem& s) const override {
    d_.derivative(p, i, s);
  }
  double first_ = 0;

 private:
  const LumpedAbsorberDesign& d_;
};

TEST(DesignOptimum, CallbackExceptionIsRethrownAfterTheSolve) {
  const double m = 0.05;
  const AbsorberTuning start = tuning(m, 1.0, 0.8, 0.1);  // mistuned low: k must grow
  const LumpedAbsorberDesign d = test::sdof_with_tmd(1, 1, m, start.k, start.c, 0.3, 3.0);
  ThrowingDesign t(d);
  t.first_ = start.k;
  Objective obj;
  obj.response = {
      band_points(grid(0.8 / two_pi(), 1.2 / two_pi(), 20), test::unit(2, 0).cast<Complex>()),
      {{"x1", test::unit(2, 0)}}};
  DesignProblem prob(t, obj, {}, d.initial_design());
  EXPECT_THROW(optimise::solve_ipopt(prob), InputError);
  EXPECT_THROW(optimise::solve_nelder_mead(prob), InputError);
}

/// An iteration limit is a failure with Ipopt's reason, not a design; the history has one
/// record per iteration (0..max_iter) with the physical objective.
TEST(DesignOptimum, IterationLimitIsAFailureNotADesign) {
  const double m = 0.05;
  const AbsorberTuning start = tuning(m, 1.0, 0.8, 0.1);
  const LumpedAbsorberDesign d = test::sdof_with_tmd(1, 1, m, start.k, start.c, 0.3, 3.0);
  Objective obj;
  obj.response = {
      band_points(grid(0.8 / two_pi(), 1.2 / two_pi(), 20), test::unit(2, 0).cast<Complex>()),
      {{"x1", test::unit(2, 0)}}};
  DesignProblem prob(d, obj, {}, d.initial_design());
  optimise::IpoptOptions o;
  o.max_iter = 2;
  o.accept_best_feasible = false;  // the strict mode: a limit is a failure, never a design
  const optimise::DesignResult r = optimise::solve_ipopt(prob, o);
  EXPECT_EQ(r.status, optimise::DesignStatus::failed);
  EXPECT_NE(r.message.find("maximum number of iterations"), std::string::npos) << r.message;
  EXPECT_EQ(r.design.size(), 0);
  ASSERT_EQ(r.history.size(), 3u);
  EXPECT_NEAR(r.history[0].objective, prob.objective_at(d.initial_design()),
              1e-12 * r.history[0].objective);
  optimise::NelderMeadOptions no;
  no.max_evaluations = 5;
  EXPECT_EQ(optimise::solve_nelder_mead(prob, no).status, optimise::DesignStatus::failed);
}

}  // namespace
}  // namespace tmdfe::absorber
