// The optimise analysis on the study's cases: closed-form optimum, two optimisers agreeing,
// the harmonic analysis agreeing with the optimiser's outputs, bar tuning, active and
// infeasible constraints.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iomanip>
#include <numbers>

#include "study/build/build_model.h"
#include "study/analyses/run_case.h"

namespace tmdfe::study {
namespace {

using ::testing::HasSubstr;

std::string case_file(const std::string& name) {
  return std::string(TMDFE_SOURCE_DIR) + "/cases/" + name;
}

const AnalysisDef& analysis(const Case& c, AnalysisType t) {
  for (const AnalysisDef& a : c.analyses)
    if (a.type() == t) return a;
  throw std::logic_error("no such analysis");
}

OptimiseRun optimise(const Case& c) {
  const BuiltModel m = build_model(c);
  const System s = build_system(c, m);
  return run_optimise(c, analysis(c, AnalysisType::optimise), m, s, {});
}

double design_value(const OptimiseRun& r, std::size_t method, const std::string& name) {
  for (std::size_t i = 0; i < r.variables.size(); ++i)
    if (r.variables[i] == name) return r.runs[method].result.design(static_cast<Index>(i));
  throw std::logic_error("no variable " + name);
}

class StudyAbsorbers : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    c_ = new Case(read_case(case_file("study_absorbers.yaml")));
    run_ = new OptimiseRun(optimise(*c_));
  }
  static void TearDownTestSuite() {
    delete run_;
    delete c_;
  }
  static Case* c_;
  static OptimiseRun* run_;
};
Case* StudyAbsorbers::c_ = nullptr;
OptimiseRun* StudyAbsorbers::run_ = nullptr;

TEST_F(StudyAbsorbers, SingleToneOptimumTunesEachDirectionTo47HzWithMinimumDamping) {
  // Closed form: for one tone the undamped absorber with k = m ω² cancels the motion of its
  // point; damping only spoils that, so c sits at its lower bound (0.01 N·s/m).
  const double m = 0.65, w = 2 * std::numbers::pi * 47.0, k_exact = m * w * w;
  ASSERT_EQ(run_->runs.size(), 2u);
  for (const char* d : {"x", "y", "z"}) {
    const double k = design_value(*run_, 0, std::string("tmd.k_") + d);
    const double c = design_value(*run_, 0, std::string("tmd.c_") + d);
    EXPECT_NEAR(k / k_exact - 1.0, 0.0, 1e-6) << d;
    EXPECT_NEAR(c, 0.01, 1e-9) << d;
  }
  for (const DesignTableRow& row : run_->table) EXPECT_NEAR(row.f_hz, 47.0, 47.0 * 1e-6);
  const auto& bounds = run_->runs[0].result.active_bounds;
  EXPECT_THAT(bounds, ::testing::Contains("tmd.c_x=lower"));
  // the response at the tone nearly vanishes: > 99 % reduction in every direction
  for (const OptimiseChannel& ch : run_->channels) EXPECT_GT(ch.reduction_percent, 99.0);
}

TEST_F(StudyAbsorbers, IpoptAndNelderMeadAgree) {
  ASSERT_EQ(run_->runs[0].method, "ipopt");
  ASSERT_EQ(run_->runs[1].method, "nelder_mead");
  const Vector& a = run_->runs[0].result.design;
  const Vector& b = run_->runs[1].result.design;
  for (Index i = 0; i < a.size(); i += 2) EXPECT_NEAR(b(i) / a(i) - 1.0, 0.0, 1e-6);  // k
  for (Index i = 1; i < a.size(); i += 2) EXPECT_NEAR(b(i) - a(i), 0.0, 1e-6);        // c
  EXPECT_NEAR(run_->runs[1].result.objective / run_->runs[0].result.objective - 1.0, 0.0, 1e-4);
}

TEST_F(StudyAbsorbers, HarmonicAnalysisWithTheDesignReproducesTheOptimiserOutputs) {
  // Route 1: the optimiser's LumpedAbsorberDesign (case matrices + Δp ∂A/∂p, adjoint module).
  // Route 2: a fresh model built with the designed k, c and the ordinary harmonic analysis.
  Case c = *c_;
  AbsorberDef& a = c.absorbers[0];
  for (std::size_t i = 0; i < 3; ++i) {
    a.k[i] = run_->runs[0].result.design(static_cast<Index>(2 * i));
    a.c[i] = run_->runs[0].result.design(static_cast<Index>(2 * i + 1));
  }
  AnalysisDef h;
  h.name = "check";
  HarmonicAnalysisDef& hd = h.spec.emplace<HarmonicAnalysisDef>();
  hd.loads = {"unbalance_47hz"};
  hd.f_min_hz = 46;
  hd.f_max_hz = 48;
  hd.points = 3;
  hd.method = HarmonicAnalysisDef::Method::direct;
  hd.outputs = c.analyses[1].as<OptimiseAnalysisDef>().outputs;
  c.analyses = {h};
  const BuiltModel m = build_model(c);
  const System s = build_system(c, m);
  const HarmonicRun r = run_harmonic(c, c.analyses[0], m, s, {});
  ASSERT_EQ(r.frequencies_hz[1], 47.0);
  ASSERT_EQ(r.channels.size(), run_->channels.size());
  for (std::size_t k = 0; k < r.channels.size(); ++k) {
    const double fe = std::abs(r.channels[k].values[1]);
    EXPECT_NEAR(fe / run_->channels[k].after[0] - 1.0, 0.0, 1e-8) << k;
  }
}

TEST_F(StudyAbsorbers, BeforeResponseIsThePumpOnItsMounts) {
  // benchmarks.md: 3 N along x at 47 Hz on the 65 kg pump gives |x| = 5.69e-7 m; the study's
  // tones are decoupled (mounts in the CG plane), so the x channel alone is that value.
  EXPECT_NEAR(run_->channels[0].before[0], 5.69e-7, 0.005e-7);
}

TEST_F(StudyAbsorbers, BarSizingFollowsTheFormula) {
  // l = (3EI/k)^(1/3), I = b d³/12 (the study's Eq. 37) at the designed k; the FE bar with
  // its own mass and a real tip body must be shorter for the same frequency.
  for (const DesignTableRow& row : run_->table) {
    const double I = 0.006 * std::pow(0.006, 3) / 12.0;
    EXPECT_NEAR(row.length_formula / std::cbrt(3 * 200e9 * I / row.k) - 1.0, 0.0, 1e-9);
    EXPECT_LT(row.length_fe, row.length_formula);
    EXPECT_LT(row.tuning_error_percent, 0.0);  // the formula's bar is tuned too low
  }
}

// A 1-DOF primary (100 kg on 1e5 N/m along x, other DOFs supported) with a 1-DOF absorber
// of μ = 0.05 (form per_direction: a partial rigid link frees its x only).
std::string sdof_case(const std::string& objective, const std::string& frequencies) {
  return "bodies: {m: {mass: 100, cg: [0, 0, 0], inertia: [1, 1, 1]}}\n"
         "supports: [{nodes: [m], fix: [uy, uz, rx, ry, rz]}]\n"
         "mounts: [{between: [m, ground], k: [1.0e5, 0, 0]}]\n"
         "absorbers:\n"
         "  tmd: {type: lumped, at: m, mass: 5, directions: [x], k: [4.0e3], c: [30],\n"
         "        form: per_direction}\n"
         "loads: {f: [{type: force, at: m, force: [1, 0, 0]}]}\n"
         "analyses:\n"
         "  - type: optimise\n"
         "    loads: [f]\n"
         "    frequency_hz: " +
         frequencies +
         "\n"
         "    outputs: [{at: m, directions: [x]}]\n"
         "    objective: " +
         objective +
         "\n"
         "    variables:\n"
         "      - {absorber: tmd, parameter: k_x, lower: 1.0e3, upper: 1.0e4}\n"
         "      - {absorber: tmd, parameter: c_x, lower: 1, upper: 200}\n"
         "    method: both\n";
}

Case read_text(const std::string& text, const std::string& name) {
  const std::string path = ::testing::TempDir() + "/tmdfe_optimise_" + name + ".yaml";
  std::ofstream(path) << text;
  return read_case(path);
}

TEST(OptimiseSdof, H2OptimumIsWarburtons) {
  // Warburton 1982 (benchmarks.md): white-noise force on an undamped primary, minimise E[x₁²]:
  // f = √(1 + μ/2)/(1 + μ), ζ_a = √(μ(1 + 3μ/4) / (4(1 + μ)(1 + μ/2))); μ = 0.05 gives
  // f = 0.964212, ζ_a = 0.109772.
  const Case c = read_text(sdof_case("h2", "{tones: [5]}"), "h2");
  const OptimiseRun r = optimise(c);
  const double mu = 0.05, m = 5, w1 = std::sqrt(1e5 / 100.0);
  const double f = std::sqrt(1 + mu / 2) / (1 + mu);
  const double zeta = std::sqrt(mu * (1 + 0.75 * mu) / (4 * (1 + mu) * (1 + mu / 2)));
  for (std::size_t i = 0; i < r.runs.size(); ++i) {
    const double k = design_value(r, i, "tmd.k_x"), cc = design_value(r, i, "tmd.c_x");
    const double wa = std::sqrt(k / m);
    EXPECT_NEAR(wa / w1, f, 1e-6) << r.runs[i].method;
    EXPECT_NEAR(cc / (2 * m * wa), zeta, 1e-6) << r.runs[i].method;
  }
}

TEST(OptimiseSdof, PeakOptimumIsTheMinimaxOfDenHartog) {
  // benchmarks.md, μ = 0.05: the true minimax peak of |x₁|/(F/K) is 6.408 (Den Hartog's
  // √(1 + 2/μ) = 6.403 is the approximation), at the tuning f = 1/(1+μ). Peak over 601
  // points in 3.5–6.5 Hz (ω₁/2π = 5.03 Hz), epigraph form; start at Den Hartog's design.
  std::string text = sdof_case("peak", "{from: 3.5, to: 6.5, points: 601}");
  text.replace(text.find("k: [4.0e3], c: [30]"), 19, "k: [4535.1], c: [38.35]");
  const OptimiseRun r = optimise(read_text(text, "peak"));
  const double mu = 0.05, m = 5, w1 = std::sqrt(1e5 / 100.0), x_static = 1.0 / 1e5;
  for (std::size_t i = 0; i < r.runs.size(); ++i) {
    EXPECT_NEAR(std::sqrt(r.runs[i].result.objective) / x_static, 6.408, 5e-4) << r.runs[i].method;
    EXPECT_NEAR(std::sqrt(design_value(r, i, "tmd.k_x") / m) / w1, 1 / (1 + mu), 1e-4);
  }
}

TEST(OptimiseSdof, LumpedMassOverBudgetIsInfeasible) {
  Case c = read_text(sdof_case("rms", "{tones: [5]}"), "budget");
  c.analyses[0].as<OptimiseAnalysisDef>().mass_budget = 4.0;  // the absorber has 5 kg
  EXPECT_THROW(
      {
        try {
          optimise(c);
        } catch (const NumericalError& e) {
          EXPECT_THAT(e.what(), HasSubstr("added_mass <= budget"));
          throw;
        }
      },
      NumericalError);
}

TEST(OptimiseSdof, PerDirectionAbsorberMassRidesAlongInTheOtherDirections) {
  // The x absorber follows its point in y: a y mount on the primary sees M + m.
  std::string text = sdof_case("rms", "{tones: [5]}");
  text.replace(text.find("fix: [uy, uz, rx, ry, rz]"), 25, "fix: [uz, rx, ry, rz]");
  text.replace(text.find("k: [1.0e5, 0, 0]"), 16, "k: [1.0e5, 2.0e5, 0]");
  text += "  - {type: modal, modes: 3}\n";
  const Case c = read_text(text, "ride");
  const BuiltModel m = build_model(c);
  const System s = build_system(c, m);
  const RunResults res = run_analyses(c, {}, m, s, {});
  const Vector& f = res.modal[0].result.frequencies_hz;
  const double fy = std::sqrt(2e5 / 105.0) / (2 * std::numbers::pi);
  bool found = false;
  for (Index i = 0; i < f.size(); ++i) found |= std::abs(f(i) / fy - 1) < 1e-9;
  EXPECT_TRUE(found) << f.transpose();
}

class StudyBars : public ::testing::Test {
 protected:
  void SetUp() override { c_ = read_case(case_file("study_bars_ipopt.yaml")); }
  Case c_;
};

TEST_F(StudyBars, TunedBarHasTheTargetFeFrequency) {
  const BuiltModel m = build_model(c_);
  const std::vector<BarReport> bars = bar_reports(m);
  ASSERT_EQ(bars.size(), 3u);
  for (const BarReport& b : bars) {
    ASSERT_TRUE(b.tuning.has_value());
    EXPECT_NEAR(b.fe.bending_y / 47.0 - 1.0, 0.0, 1e-9) << b.name;
    // the study's formula with the tip mass alone: l = (3EI/(M ω²))^(1/3)
    const double I = 0.006 * std::pow(0.006, 3) / 12.0, w = 2 * std::numbers::pi * 47.0;
    EXPECT_NEAR(
        b.tuning->length_formula / std::cbrt(3 * 200e9 * I / (b.estimates.tip_mass * w * w)) - 1.0,
        0.0, 1e-9);
  }
}

TEST_F(StudyBars, FreeOptimumRespectsLimitsAndReducesTheResponse) {
  const OptimiseRun r = optimise(c_);
  ASSERT_TRUE(r.runs[0].result.ok());
  EXPECT_LT(r.objective_after, r.objective_start);
  EXPECT_LT(r.objective_after, 0.25 * r.objective_before);
  for (const DesignTableRow& row : r.table) {
    EXPECT_LE(row.length_fe, 0.10);
    EXPECT_LE(row.root_stress, 125e6 * (1 + 1e-6));
  }
}

TEST_F(StudyBars, LengthLimitShorterThanFreeOptimumIsActive) {
  const OptimiseRun free = optimise(c_);
  const double l_free = design_value(free, 0, "bar_x.length");
  const double space = l_free - 0.5e-3;
  c_.analyses[1].as<OptimiseAnalysisDef>().space["bar_x"] = space;
  const OptimiseRun r = optimise(c_);
  const double l = design_value(r, 0, "bar_x.length");
  // Ipopt meets constraints to its tolerance: 1e-8 relative here (0.8 nm on 78 mm)
  EXPECT_LE(l, space * (1 + 1e-7)) << std::setprecision(17) << l << " " << space;
  EXPECT_GT(l, space * (1 - 1e-6));
  EXPECT_THAT(r.runs[0].result.active_constraints,
              ::testing::Contains(HasSubstr("bar_x.length <= available")));
  EXPECT_GE(r.objective_after, free.objective_after * (1 - 1e-9));
}

TEST_F(StudyBars, MassBudgetBelowTheTipMassesIsInfeasible) {
  // three tips of 0.64 kg each: a 1.5 kg budget cannot be met by changing the lengths
  c_.analyses[1].as<OptimiseAnalysisDef>().mass_budget = 1.5;
  try {
    optimise(c_);
    ADD_FAILURE() << "an infeasible design was accepted";
  } catch (const NumericalError& e) {
    EXPECT_THAT(e.what(), HasSubstr("added_mass <= budget"));
  }
}

TEST_F(StudyBars, InfeasibleStressLimitIsANumericalErrorNamingIt) {
  c_.analyses[1].as<OptimiseAnalysisDef>().allowable_stress = 1e3;  // 1 kPa: no bar can meet it
  try {
    optimise(c_);
    ADD_FAILURE() << "an infeasible design was accepted";
  } catch (const NumericalError& e) {
    EXPECT_THAT(e.what(), HasSubstr("sizing: ipopt"));
    EXPECT_THAT(e.what(), HasSubstr("root_stress"));
  }
}

}  // namespace
}  // namespace tmdfe::study
