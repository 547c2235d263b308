// The optimise analysis' reduced design loop, rigid-frame comparison and placement on small
// rigs: the Craig–Bampton bar design against the full one (matrices, gradient, FRF), the
// FRF error falling with the cut-off, the rigid-frame model equal to the pump on its mounts
// to ground, placement by rank and by enumeration.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "solver/modal_solver.h"
#include "study/build/build_model.h"
#include "study/analyses/optimise/optimise_placement.h"
#include "study/analyses/optimise/optimise_reduction.h"
#include "study/analyses/run_case.h"

namespace tmdfe::study {
namespace {

std::string test_case(const std::string& name) {
  return std::string(TMDFE_SOURCE_DIR) + "/tests/cases/" + name;
}

const AnalysisDef& named(const Case& c, const std::string& name) {
  for (const AnalysisDef& a : c.analyses)
    if (a.name == name) return a;
  throw std::logic_error("no analysis " + name);
}

/// max over points and outputs of |y_red − y_full| / max_f |y_full| for the setup's outputs
/// at design p over `freqs`.
double frf_error(const detail::OptimiseInputs& in, const detail::DesignSetup& full,
                 const detail::ReducedSetup& red, const Vector& p,
                 const std::vector<double>& freqs) {
  const auto pts = detail::setup_points(in, full, freqs);
  const auto yf =
      absorber::harmonic_outputs(*full.model, p, pts, full.objective.response.outputs, false).y;
  const auto yr = absorber::harmonic_outputs(*red.model, p, detail::reduce_points(*red.model, pts),
                                             red.objective.response.outputs, false)
                      .y;
  double worst = 0;
  for (Index k = 0; k < yf.rows(); ++k) {
    worst = std::max(worst,
                     (yr.row(k) - yf.row(k)).cwiseAbs().maxCoeff() / yf.row(k).cwiseAbs().maxCoeff());
  }
  return worst;
}

std::vector<double> grid(double f1, double f2, int n) {
  std::vector<double> f;
  for (int j = 0; j < n; ++j) f.push_back(f1 + (f2 - f1) * j / (n - 1));
  return f;
}

class RigSmall : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    c_ = new Case(read_case(test_case("rig_small.yaml")));
    d_ = &named(*c_, "sizing").as<OptimiseAnalysisDef>();
    m_ = new BuiltModel(build_model(*c_));
    s_ = new System(build_system(*c_, *m_));
    in_ = new detail::OptimiseInputs(detail::optimise_inputs(*c_, *d_, *m_, *s_));
    setup_ = new detail::DesignSetup(detail::make_setup(*in_, in_->flexible, in_->specs));
  }
  static void TearDownTestSuite() {
    delete setup_;
    delete in_;
    delete s_;
    delete m_;
    delete c_;
  }
  static detail::ReducedSetup reduced(double cutoff_hz) {
    OptimiseAnalysisDef d = *d_;
    d.reduction->cutoff_hz = cutoff_hz;
    detail::OptimiseInputs in = *in_;
    in.def = &d;
    return detail::reduce_setup(in, *setup_);
  }
  static Vector other_design() {
    Vector p = setup_->start;
    for (Index i = 0; i < p.size(); ++i) p(i) *= 1.0 + 0.06 * std::sin(1.0 + i);
    return p;
  }
  static Case* c_;
  static const OptimiseAnalysisDef* d_;
  static BuiltModel* m_;
  static System* s_;
  static detail::OptimiseInputs* in_;
  static detail::DesignSetup* setup_;
};
Case* RigSmall::c_ = nullptr;
const OptimiseAnalysisDef* RigSmall::d_ = nullptr;
BuiltModel* RigSmall::m_ = nullptr;
System* RigSmall::s_ = nullptr;
detail::OptimiseInputs* RigSmall::in_ = nullptr;
detail::DesignSetup* RigSmall::setup_ = nullptr;

TEST_F(RigSmall, BoundaryHoldsTheBodyAndTheBarsOnly) {
  // A bar design's parameters touch the bars only: the mounts' platform-side nodes are
  // interior (their statics exact through the constraint modes; ReducedDesign checks that no
  // parameter derivative leaves the boundary block).
  const std::vector<Index> b = detail::reduction_boundary(*in_, *setup_);
  const Index n = setup_->model->n_dofs();
  ASSERT_GT(n, 1000);
  // pump (6) + 3 bars × 4 free nodes × 6 = 78
  EXPECT_EQ(static_cast<Index>(b.size()), 6 + 3 * 4 * 6);
  const BuiltModel& base = *setup_->base;
  std::vector<char> in(static_cast<std::size_t>(n), 0);
  for (Index r : b) in[static_cast<std::size_t>(r)] = 1;
  for (std::size_t r = 0; r < setup_->full_dof.size(); ++r) {
    const Index node = setup_->full_dof[r] / fem::kDofsPerNode;
    if (node == *base.model.mesh.find("pump")) EXPECT_TRUE(in[r]) << r;
    if (node == *base.model.mesh.find("platform.m1") ||
        node == *base.model.mesh.find("platform.tip")) {
      EXPECT_FALSE(in[r]) << r;
    }
  }
}

TEST_F(RigSmall, ReducedBarMatricesAtAnotherDesignEqualTheExactProjection) {
  const detail::ReducedSetup red = reduced(150);
  const Vector p = other_design();
  solver::DynamicSystem r, f;
  red.model->assemble(p, r);
  setup_->model->assemble(p, f);
  const Matrix& T = red.model->T();
  const SparseMatrix* rs[4] = {&r.K, &r.M, &r.C, &r.Kh};
  const SparseMatrix* fs[4] = {&f.K, &f.M, &f.C, &f.Kh};
  for (int w = 0; w < 4; ++w) {
    if (fs[w]->rows() == 0) continue;
    const Matrix exact = T.transpose() * (*fs[w] * T);
    EXPECT_LT((Matrix(*rs[w]) - exact).norm(), 1e-11 * exact.norm()) << w;
  }
}

TEST_F(RigSmall, ReducedObjectiveGradientMatchesCentralDifferences) {
  const detail::ReducedSetup red = reduced(150);
  absorber::DesignProblem problem(*red.model, red.objective, red.constraints, setup_->start);
  const Vector p = other_design();
  const Vector g = problem.grad_f(p);
  for (Index i = 0; i < p.size(); ++i) {
    const double h = 1e-6 * p(i);
    Vector a = p, b = p;
    a(i) += h;
    b(i) -= h;
    const double fd = (problem.f(a) - problem.f(b)) / (2 * h);
    EXPECT_NEAR(g(i), fd, 1e-5 * std::abs(fd) + 1e-8 * std::abs(g.norm())) << i;
  }
}

TEST_F(RigSmall, FrfErrorFallsAsTheCutoffRisesAndIsBelowOnePercentInTheCheckBandAt150Hz) {
  const Vector p = other_design();
  // Convergence over a wide band (30–65 Hz, which reaches down to a lightly damped platform
  // resonance, where the relative error is largest); the < 1 % requirement over the
  // analysis' check band, 47 Hz ± 20 %.
  const std::vector<double> wide = grid(30.0, 65.0, 24);
  const std::vector<double> check = grid(0.8 * 47.0, 1.2 * 47.0, 41);
  double previous = 1e300;
  for (double cutoff : {60.0, 150.0, 300.0}) {
    const detail::ReducedSetup red = reduced(cutoff);
    const double e = frf_error(*in_, *setup_, red, p, wide);
    std::printf("cut-off %5.0f Hz: FRF error %.3e (30-65 Hz)\n", cutoff, e);
    EXPECT_LT(e, previous) << cutoff;
    if (cutoff == 150.0) {
      const double ec = frf_error(*in_, *setup_, red, p, check);
      std::printf("cut-off %5.0f Hz: FRF error %.3e (37.6-56.4 Hz)\n", cutoff, ec);
      EXPECT_LT(ec, 0.01);
    }
    previous = e;
  }
}

TEST(RigidFrame, EqualsThePumpOnItsMountsToGround) {
  const Case c = read_case(test_case("rig_small.yaml"));
  std::vector<std::string> bars;
  for (const AbsorberDef& a : c.absorbers) bars.push_back(a.name);
  // Route 1: the rig with every platform DOF held.
  const BuiltModel rigid = detail::rigid_frame(build_model(c, bars));
  const System rs = build_system(c, rigid);
  // Route 2: the same pump with its mounts to ground and no platform.
  Case g = c;
  g.platforms.clear();
  g.absorbers.clear();
  g.analyses.clear();
  for (MountDef& m : g.mounts) m.b.reset();
  const BuiltModel ground = build_model(g);
  const System gs = build_system(g, ground);
  ASSERT_EQ(rs.K.rows(), 6);
  ASSERT_EQ(gs.K.rows(), 6);
  solver::ModalOptions o;
  o.n_modes = 6;
  const solver::ModalResult a = solver::solve_modes(rs.K, rs.M, o);
  const solver::ModalResult b = solver::solve_modes(gs.K, gs.M, o);
  for (Index i = 0; i < 6; ++i) {
    EXPECT_NEAR(a.frequencies_hz(i) / b.frequencies_hz(i) - 1.0, 0.0, 1e-9) << i;
  }
  EXPECT_GT(a.frequencies_hz(0), 5.0);  // a real suspension, not rigid-body zeros
}

class RigSmallRun : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    c_ = new Case(read_case(test_case("rig_small.yaml")));
    const BuiltModel m = build_model(*c_);
    const System s = build_system(*c_, m);
    run_ = new OptimiseRun(run_optimise(*c_, named(*c_, "sizing"), m, s, {}));
  }
  static void TearDownTestSuite() {
    delete run_;
    delete c_;
  }
  static Case* c_;
  static OptimiseRun* run_;
};
Case* RigSmallRun::c_ = nullptr;
OptimiseRun* RigSmallRun::run_ = nullptr;

void check_reduction(const OptimiseRun* run_);
void check_rigid_comparison(const OptimiseRun* run_);

// One test on the shared run (the analysis takes seconds; CTest runs each test in its own
// process, so two tests would run it twice).
TEST_F(RigSmallRun, FullModelCheckAgreesWithTheReducedLoopAndRigidFrameDesignIsCompared) {
  check_reduction(run_);
  check_rigid_comparison(run_);
}

void check_reduction(const OptimiseRun* run_) {
  ASSERT_TRUE(run_->reduction.has_value());
  const ReductionReport& r = *run_->reduction;
  std::printf("FRF error %.3e %% at %.2f Hz (%s); objective reduced %.6e full %.6e; "
              "eval %.3e s vs %.3e s; reduction %.3f s; %d boundary + %d modes of %d\n",
              r.frf_error_percent, r.frf_error_frequency_hz, r.frf_error_output.c_str(),
              r.objective_reduced, r.objective_full, r.seconds_per_evaluation_reduced,
              r.seconds_per_evaluation_full, r.reduction_seconds, r.n_boundary, r.n_modes,
              r.n_full_dofs);
  EXPECT_LT(r.frf_error_percent, 1.0);
  EXPECT_TRUE(r.frf_within_tolerance);
  // the objective is an RMS of the outputs: within the FRF error of the full one
  EXPECT_NEAR(r.objective_reduced / r.objective_full - 1.0, 0.0, 1e-2 * r.frf_error_percent + 1e-12);
  EXPECT_DOUBLE_EQ(r.objective_full, run_->objective_after);
  EXPECT_GT(r.seconds_per_evaluation_full, 0.0);
  EXPECT_GT(r.seconds_per_evaluation_reduced, 0.0);
  EXPECT_EQ(r.n_boundary, 78);  // the pump and the bars (BoundaryHoldsTheBodyAndTheBarsOnly)
}

void check_rigid_comparison(const OptimiseRun* run_) {
  ASSERT_TRUE(run_->rigid.has_value());
  const RigidComparison& r = *run_->rigid;
  ASSERT_EQ(r.rows.size(), 3u);
  EXPECT_EQ(r.flexible_design, run_->runs[0].result.design);
  for (Index i = 0; i < r.rigid_design.size(); ++i)
    std::printf("%s: rigid %.5f flexible %.5f start %.5f\n", run_->variables[i].c_str(),
                r.rigid_design(i), r.flexible_design(i), run_->start(i));
  std::printf("objective before %.4e start %.4e after %.4e; rigid/rigid %.4e\n",
              run_->objective_before, run_->objective_start, run_->objective_after,
              r.objective_rigid_on_rigid);
  for (const RigidComparisonRow& row : r.rows) {
    std::printf("%s: rigid/rigid %.1f %%, rigid/flexible %.1f %%, flexible/flexible %.1f %%\n",
                row.output.c_str(), row.rigid_on_rigid, row.rigid_on_flexible,
                row.flexible_on_flexible);
  }
  std::printf("rigid design on flexible: violation %.3g (%zu constraints)\n",
              r.rigid_on_flexible_violation, r.rigid_on_flexible_violated.size());
  // Each design is feasible for its own model; on the flexible model the rigid-frame design
  // either breaks a constraint there or does no better than the flexible-frame one.
  if (r.rigid_on_flexible_violation == 0) {
    EXPECT_LE(r.objective_flexible_on_flexible, r.objective_rigid_on_flexible * (1 + 1e-6));
  } else {
    EXPECT_FALSE(r.rigid_on_flexible_violated.empty());
  }
  EXPECT_EQ(r.objective_flexible_on_flexible, run_->objective_after);
}

class Placement : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { c_ = new Case(read_case(test_case("placement_small.yaml"))); }
  static void TearDownTestSuite() { delete c_; }
  static OptimiseRun run(const std::string& name) {
    const BuiltModel m = build_model(*c_);
    const System s = build_system(*c_, m);
    return run_optimise(*c_, named(*c_, name), m, s, {});
  }
  static Case* c_;
};
Case* Placement::c_ = nullptr;

TEST_F(Placement, RankPicksTheCandidateWithTheLargestBaselineResponse) {
  const OptimiseRun r = run("ranked");
  ASSERT_TRUE(r.placement.has_value());
  const PlacementReport& p = *r.placement;
  std::vector<const PlacementCandidate*> y;
  for (const PlacementCandidate& c : p.ranking)
    if (c.absorber == "bar_y") y.push_back(&c);
  ASSERT_EQ(y.size(), 3u);  // near, mid, far
  // decoupled rotation about z: |u_y| = |θz|·x, so the responses scale as 0.05 : 0.15 : 0.30
  EXPECT_NEAR(y[1]->rms / y[0]->rms, 3.0, 1e-9);
  EXPECT_NEAR(y[2]->rms / y[0]->rms, 6.0, 1e-9);
  EXPECT_TRUE(y[2]->chosen);
  EXPECT_FALSE(y[0]->chosen || y[1]->chosen);
  EXPECT_THAT(p.chosen, ::testing::Contains(std::make_pair(std::string("bar_y"),
                                                           std::string("pump.far"))));
}

TEST_F(Placement, EnumerateKeepsTheBestOfAllCombinations) {
  const OptimiseRun r = run("enumerated");
  ASSERT_TRUE(r.placement.has_value());
  const PlacementReport& p = *r.placement;
  ASSERT_EQ(p.combinations.size(), 4u);
  double best = 1e300;
  int chosen = 0;
  for (const PlacementCombination& c : p.combinations) {
    ASSERT_TRUE(c.message.empty()) << c.message;
    best = std::min(best, c.objective);
    chosen += c.chosen;
  }
  EXPECT_EQ(chosen, 1);
  for (const PlacementCombination& c : p.combinations) {
    if (!c.chosen) continue;
    EXPECT_EQ(c.objective, best);
    // the final design on the placed case is the same design problem
    EXPECT_NEAR(r.objective_after / c.objective - 1.0, 0.0, 1e-9);
    EXPECT_EQ(p.chosen[0].second, c.points[0]);
    EXPECT_EQ(p.chosen[1].second, c.points[1]);
  }
  // the combinations differ: placement matters for this load
  double worst = 0;
  for (const PlacementCombination& c : p.combinations) worst = std::max(worst, c.objective);
  EXPECT_GT(worst, 1.5 * best);
}

}  // namespace
}  // namespace tmdfe::study
