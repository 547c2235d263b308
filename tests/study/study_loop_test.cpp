// The study's loop closed with the bars tmdfe designs (cases/study_rig, scripts/study-loop.sh):
// the committed design snippet rebuilds design.yaml's design model at its design, the
// committed after record is what rig_after_designed.yaml simulates, and evaluating it as the
// study does (3rd-order Butterworth 25–55 Hz) reproduces the reductions the design predicts.
// The optimiser itself is not rerun (about two minutes): the design point is read back from
// the committed snippet and checked against the objective the snippet's header records.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>
#include <sstream>

#include "signal/butterworth.h"
#include "study/analyses/optimise/optimise_setup.h"
#include "study/analyses/run_case.h"
#include "study/build/build_model.h"
#include "study/results/write_records.h"

namespace tmdfe::study {
namespace {

namespace fs = std::filesystem;

std::string rig(const std::string& name) {
  return std::string(TMDFE_SOURCE_DIR) + "/cases/study_rig/" + name;
}

std::string slurp(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

/// The design objective the snippet's header records ("..., design 8.98789e-07.").
double recorded_objective(const std::string& snippet) {
  const std::size_t at = snippet.find(", design ");
  if (at == std::string::npos) throw std::logic_error("no objective in the snippet header");
  return std::stod(snippet.substr(at + 9));
}

/// The value of design variable `name` ("bar_x.length") in the built bars of `m`.
double variable_value(const BuiltModel& m, const std::string& name) {
  const std::size_t dot = name.find('.');
  const std::string bar = name.substr(0, dot), param = name.substr(dot + 1);
  for (const BuiltAbsorber& b : m.absorbers) {
    if (b.name != bar) continue;
    for (auto k : {absorber::BarParameter::width, absorber::BarParameter::depth,
                   absorber::BarParameter::diameter, absorber::BarParameter::length,
                   absorber::BarParameter::tip_mass, absorber::BarParameter::tip_length,
                   absorber::BarParameter::loss_factor, absorber::BarParameter::damper}) {
      if (param == absorber::parameter_name(k)) return absorber::parameter_value(b.spec, k);
    }
  }
  throw std::logic_error("no variable " + name);
}

double relative_difference(const SparseMatrix& a, const SparseMatrix& b) {
  return (a - b).norm() / b.norm();
}

/// 100 (1 − ‖after‖/‖before‖) over the entries of `idx`.
double combined_reduction(const std::vector<double>& before, const std::vector<double>& after,
                          const std::vector<std::size_t>& idx) {
  double b = 0, a = 0;
  for (std::size_t i : idx) b += before[i] * before[i], a += after[i] * after[i];
  return 100.0 * (1.0 - std::sqrt(a / b));
}

class StudyLoop : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    design_case_ = std::make_unique<Case>(read_case(rig("design.yaml")));
    design_model_ = std::make_unique<BuiltModel>(build_model(*design_case_));
    design_sys_ = std::make_unique<System>(build_system(*design_case_, *design_model_));
    const AnalysisDef& a = design_case_->analyses.at(0);
    def_ = &a.as<OptimiseAnalysisDef>();
    in_ = std::make_unique<detail::OptimiseInputs>(
        detail::optimise_inputs(*design_case_, *def_, *design_model_, *design_sys_));
    setup_ =
        std::make_unique<detail::DesignSetup>(detail::make_setup(*in_, in_->flexible, in_->specs));
    after_case_ = std::make_unique<Case>(read_case(rig("rig_after_designed.yaml")));
    after_model_ = std::make_unique<BuiltModel>(build_model(*after_case_));
    after_sys_ = std::make_unique<System>(build_system(*after_case_, *after_model_));
    const auto& params = setup_->model->parameters();
    p_.resize(static_cast<Index>(params.size()));
    for (std::size_t i = 0; i < params.size(); ++i) {
      p_(static_cast<Index>(i)) = variable_value(*after_model_, params[i].name);
    }
  }
  static void TearDownTestSuite() {
    setup_.reset();
    in_.reset();
    design_sys_.reset();
    design_model_.reset();
    design_case_.reset();
    after_sys_.reset();
    after_model_.reset();
    after_case_.reset();
  }
  static std::unique_ptr<Case> design_case_, after_case_;
  static std::unique_ptr<BuiltModel> design_model_, after_model_;
  static std::unique_ptr<System> design_sys_, after_sys_;
  static const OptimiseAnalysisDef* def_;
  static std::unique_ptr<detail::OptimiseInputs> in_;
  static std::unique_ptr<detail::DesignSetup> setup_;
  static Vector p_;  ///< the design, as the committed snippet gives it
};
std::unique_ptr<Case> StudyLoop::design_case_, StudyLoop::after_case_;
std::unique_ptr<BuiltModel> StudyLoop::design_model_, StudyLoop::after_model_;
std::unique_ptr<System> StudyLoop::design_sys_, StudyLoop::after_sys_;
const OptimiseAnalysisDef* StudyLoop::def_ = nullptr;
std::unique_ptr<detail::OptimiseInputs> StudyLoop::in_;
std::unique_ptr<detail::DesignSetup> StudyLoop::setup_;
Vector StudyLoop::p_;

TEST_F(StudyLoop, CommittedSnippetIsDesignYamlsDesign) {
  // Route 1: design.yaml's design model (BarAbsorberDesign) at p. Route 2: the ordinary model
  // of rig_after_designed.yaml, which includes bars_designed.yaml.
  solver::DynamicSystem sys;
  setup_->bar_design->assemble(p_, sys);
  ASSERT_EQ(sys.K.rows(), after_sys_->K.rows());
  EXPECT_LT(relative_difference(after_sys_->K, sys.K), 1e-12);
  EXPECT_LT(relative_difference(after_sys_->M, sys.M), 1e-12);
  EXPECT_LT(relative_difference(after_sys_->Kh, sys.Kh), 1e-12);
  // ... and p is the design the optimiser reported: its objective is the one the snippet's
  // header records (6 digits). A stale snippet (design.yaml changed) fails here.
  absorber::DesignProblem problem(*setup_->model, setup_->objective, setup_->constraints,
                                  setup_->start);
  const double recorded = recorded_objective(slurp(rig("bars_designed.yaml")));
  EXPECT_NEAR(problem.objective_at(p_) / recorded - 1.0, 0.0, 1e-5);
  EXPECT_LT(problem.objective_at(p_), problem.objective_at(setup_->start));
}

TEST_F(StudyLoop, CommittedAfterRecordIsWhatItsCaseSimulates) {
  const fs::path dir = fs::path(::testing::TempDir()) / "tmdfe_study_loop";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const auto files =
      write_records(run_simulations(*after_case_, *after_model_, *after_sys_, {}), dir);
  ASSERT_EQ(files.size(), 1u);
  EXPECT_EQ(files[0].filename(), "after_designed.csv");
  EXPECT_EQ(slurp(files[0]), slurp(rig("after_designed.csv")))
      << "regenerate with scripts/study-loop.sh (cases/study_rig/README.md)";
  fs::remove_all(dir);
}

TEST_F(StudyLoop, EvaluatedReductionsReproduceTheDesignsPrediction) {
  // Predicted: the design's displacements at the sensors at the 47 Hz tone, with and without
  // the bars (the identified forces). Evaluated: evaluate_designed.yaml on the records
  // (the true forces, flow forces 10–20 Hz, sensor noise). For one tone the acceleration
  // ratio is the displacement ratio.
  const auto& f = def_->frequencies_hz;
  const auto i47 = static_cast<Index>(std::find(f.begin(), f.end(), 47.0) - f.begin());
  ASSERT_LT(i47, static_cast<Index>(f.size()));
  const Matrix before = detail::baseline_amplitudes(*in_, in_->flexible);
  const Matrix after = detail::amplitudes(*setup_->model, p_, setup_->objective.response.points,
                                          setup_->objective.response.outputs);
  const Case ev_case = read_case(rig("evaluate_designed.yaml"));
  const MeasurementRecords records = load_measurements(ev_case);
  const EvaluateRun e = run_evaluate(ev_case, ev_case.analyses.at(0), records, {});
  ASSERT_EQ(static_cast<Index>(e.labels.size()), before.rows());
  // The band-pass passes the tone with gain g; what else passes (flow forces leaking through
  // the filter skirt, noise) is left unchanged by bars tuned near 48 Hz, so its power R², the
  // before record's band power less its tone's, predicts the after record's band RMS too.
  const auto bp = signal::butterworth_band_pass(3, 25, 55, 1000);
  const double g = std::abs(signal::frequency_response(bp, 47));
  std::vector<double> pb, pa, eb, ea, bb, ba;  // per channel: predicted, evaluated tone, band
  for (Index c = 0; c < before.rows(); ++c) {
    const std::string& out = setup_->objective.response.outputs[static_cast<std::size_t>(c)].name;
    ASSERT_EQ(e.labels[static_cast<std::size_t>(c)], out + ".acceleration");  // same sensor
    const double predicted = 100.0 * (1.0 - after(c, i47) / before(c, i47));
    const double tone_rms = g * e.tone_before(c) / std::sqrt(2.0);
    const double power = e.rms_before(c) * e.rms_before(c);
    // (≈ 0 along x: the x flow forces barely pass the filter; the tone estimate is good to
    // about 1e-3 of the band power)
    EXPECT_GT(power - tone_rms * tone_rms, -1e-3 * power) << e.labels[c];
    const double rest = std::max(0.0, power - tone_rms * tone_rms);
    const double band_after = std::sqrt(std::pow(tone_rms * (1 - predicted / 100), 2) + rest);
    const double predicted_band = 100.0 * (1.0 - band_after / e.rms_before(c));
    std::printf(
        "    %-30s predicted %5.1f %%  evaluated at 47 Hz %5.1f %%  band %5.1f %% (%5.1f)\n",
        e.labels[static_cast<std::size_t>(c)].c_str(), predicted, e.tone_reduction_percent(c),
        e.rms_reduction_percent(c), predicted_band);
    EXPECT_NEAR(e.tone_reduction_percent(c), predicted, 2.0) << e.labels[c];
    EXPECT_NEAR(e.rms_reduction_percent(c), predicted_band, 2.0) << e.labels[c];
    pb.push_back(before(c, i47)), pa.push_back(after(c, i47));
    eb.push_back(e.tone_before(c)), ea.push_back(e.tone_after(c));
    bb.push_back(e.rms_before(c)), ba.push_back(e.rms_after(c));
  }
  // Per direction over the three sensors, as scripts/study-loop.sh prints them.
  for (int d = 0; d < 3; ++d) {
    const std::vector<std::size_t> idx{std::size_t(d), std::size_t(d + 3), std::size_t(d + 6)};
    const double p = combined_reduction(pb, pa, idx), t = combined_reduction(eb, ea, idx);
    std::printf("    %s: predicted %.1f %%, evaluated at 47 Hz %.1f %%, band-pass RMS %.1f %%\n",
                direction_name(d), p, t, combined_reduction(bb, ba, idx));
    EXPECT_NEAR(t, p, 2.0) << direction_name(d);
  }
}

}  // namespace
}  // namespace tmdfe::study
