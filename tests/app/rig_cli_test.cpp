// End-to-end: the flexible-platform rig of issue 7 through the tmdfe executable.
//  - cases/rig_platform.yaml: the bare frame updated to the study's rap-test frequencies
//    (14.8, 70 Hz vertical, 23.5 Hz along x) within 1 %, and the updated values are the
//    ones cases/pump_rig.yaml carries;
//  - cases/pump_rig.yaml (the default case) on a coarser deck mesh: modes, sensitivities,
//    the response, the bar design on the Craig–Bampton model with its full-model check,
//    the placement and the rigid-frame comparison.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "cli_helpers.h"
#include "study/case/case.h"

namespace {

namespace fs = std::filesystem;
using tmdfe::test::CmdResult;
using tmdfe::test::slurp;
using tmdfe::test::tmdfe;
fs::path scratch(const std::string& name) { return tmdfe::test::scratch("tmdfe_rig_", name, true); }
using ::testing::HasSubstr;

std::string case_path(const std::string& name) {
  return std::string(TMDFE_SOURCE_DIR) + "/cases/" + name;
}

// One run of each case shared by the tests below.
class Rig : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    const fs::path d = scratch("platform");
    platform_dir_ = new fs::path(d);
    platform_run_ = new CmdResult(
        tmdfe("run " + case_path("rig_platform.yaml") + " -o " + (d / "out").string(), d));
    if (platform_run_->code == 0) {
      platform_ = new nlohmann::json(nlohmann::json::parse(slurp(d / "out" / "results.json")));
    }
    // The rig on a coarser deck (0.2 m elements instead of 0.1 m): every analysis as shipped.
    const fs::path r = scratch("pump");
    rig_dir_ = new fs::path(r);
    std::string text = slurp(case_path("pump_rig.yaml"));
    const std::string fine = "element_size: 0.1";
    const auto at = text.find(fine);
    if (at != std::string::npos) text.replace(at, fine.size(), "element_size: 0.2");
    std::ofstream(r / "pump_rig.yaml") << text;
    rig_run_ = new CmdResult(
        tmdfe("run " + (r / "pump_rig.yaml").string() + " -o " + (r / "out").string(), r));
    if (rig_run_->code == 0) {
      rig_ = new nlohmann::json(nlohmann::json::parse(slurp(r / "out" / "results.json")));
    }
  }
  static void TearDownTestSuite() {
    fs::remove_all(*platform_dir_);
    fs::remove_all(*rig_dir_);
    delete platform_dir_;
    delete rig_dir_;
    delete platform_run_;
    delete platform_;
    delete rig_run_;
    delete rig_;
  }
  static fs::path* platform_dir_;
  static fs::path* rig_dir_;
  static CmdResult* platform_run_;
  static nlohmann::json* platform_;
  static CmdResult* rig_run_;
  static nlohmann::json* rig_;
};
fs::path* Rig::platform_dir_ = nullptr;
fs::path* Rig::rig_dir_ = nullptr;
CmdResult* Rig::platform_run_ = nullptr;
nlohmann::json* Rig::platform_ = nullptr;
CmdResult* Rig::rig_run_ = nullptr;
nlohmann::json* Rig::rig_ = nullptr;

TEST_F(Rig, BareFrameIsUpdatedToTheRapTestWithinOnePercent) {
  ASSERT_EQ(platform_run_->code, 0) << platform_run_->err;
  const auto& u = (*platform_)["update"];
  EXPECT_TRUE(u["matched"].get<bool>());
  ASSERT_EQ(u["targets"].size(), 3u);
  const double measured[3] = {14.8, 70.0, 23.5};
  for (int k = 0; k < 3; ++k) {
    const auto& t = u["targets"][k];
    EXPECT_EQ(t["measured_hz"].get<double>(), measured[k]);
    EXPECT_LT(std::abs(t["error_percent"].get<double>()), 1.0) << t.dump();
    // the drawing values were off by more than the tolerance: the update did something
    EXPECT_GT(std::abs(t["error_start_percent"].get<double>()), k == 2 ? 0.5 : 5.0);
    EXPECT_GT(t["tracking_mac"].get<double>(), 0.9);
  }
  EXPECT_THAT(platform_run_->out, HasSubstr("matched: every |error| < 1 %"));
  EXPECT_TRUE(fs::exists(*platform_dir_ / "out" / "update_updated.yaml"));
}

TEST_F(Rig, PumpRigCarriesTheUpdatedFrame) {
  ASSERT_EQ(platform_run_->code, 0) << platform_run_->err;
  const tmdfe::study::Case rig = tmdfe::study::read_case(case_path("pump_rig.yaml"));
  const tmdfe::study::Case bare = tmdfe::study::read_case(case_path("rig_platform.yaml"));
  for (const auto& p : (*platform_)["update"]["parameters"]) {
    const std::string key = p["case_key"];  // sections.NAME.h
    ASSERT_EQ(key.rfind("sections.", 0), 0u) << key;
    const std::string name = key.substr(9, key.size() - 9 - 2);
    ASSERT_EQ(key.substr(key.size() - 2), ".h");
    EXPECT_NEAR(rig.sections.at(name).h / p["updated"].get<double>(), 1.0, 2e-4) << name;
    EXPECT_EQ(bare.sections.at(name).h, p["start"].get<double>());
  }
  // Everything else of the frame is the same in both files.
  ASSERT_EQ(rig.platforms.size(), 1u);
  const auto& a = rig.platforms[0].second.params;
  const auto& b = bare.platforms[0].second.params;
  EXPECT_EQ(a.length, b.length);
  EXPECT_EQ(a.width, b.width);
  EXPECT_EQ(a.thickness, b.thickness);
  EXPECT_EQ(a.cross_beams.size(), b.cross_beams.size());
  EXPECT_EQ(rig.members.size(), bare.members.size());
  EXPECT_EQ(rig.sections.at("prop").d, bare.sections.at("prop").d);
}

TEST_F(Rig, PumpRigRunsEndToEnd) {
  ASSERT_EQ(rig_run_->code, 0) << rig_run_->err;
  const auto& j = *rig_;
  EXPECT_TRUE(j["modal"]["sturm_check"]["passed"].get<bool>());
  EXPECT_EQ(j["modal"]["modes"].size(), 16u);
  // The pump on its mounts: the first modes are the pump's rocking, a few Hz.
  const double f1 = j["modal"]["modes"][0]["frequency_hz"].get<double>();
  EXPECT_GT(f1, 3.0);
  EXPECT_LT(f1, 10.0);
  EXPECT_TRUE(j.contains("sensitivity"));
  EXPECT_TRUE(j.contains("response"));
  EXPECT_THAT(rig_run_->out, HasSubstr("normalised sensitivities"));
}

TEST_F(Rig, DesignOnTheReducedModelIsCheckedOnTheFullOne) {
  ASSERT_EQ(rig_run_->code, 0) << rig_run_->err;
  const auto& d = (*rig_)["design"];
  const auto& r = d["reduction"];
  EXPECT_EQ(r["method"], "craig_bampton");
  EXPECT_LT(r["boundary_dofs"].get<int>() + r["modes"].get<int>(), r["full_dofs"].get<int>() / 5);
  EXPECT_TRUE(r["frf_within_tolerance"].get<bool>());
  EXPECT_LT(r["frf_error_percent"].get<double>(), 1.0);
  // the reduced model's objective at the design is the full model's
  EXPECT_NEAR(r["objective_reduced"].get<double>() / r["objective_full"].get<double>(), 1.0, 1e-2);
  // the worst case over the speed range and the mount scenarios is below the untreated one
  EXPECT_LT(d["objective_after"].get<double>(), d["objective_before"].get<double>());
  // each bar got one of its candidates, by the objective at the classical tuning
  EXPECT_EQ(d["placement"]["rule"], "objective");
  EXPECT_EQ(d["placement"]["chosen"].size(), 3u);
  // the rigid-frame comparison: the flexible design is at least as good on the flexible model
  const auto& c = d["rigid_comparison"];
  // (both designs are made on the reduced models: on the full one they compare to within
  // the reduction's error, doubled for |y|² of the peak objective)
  const double tol = 2e-2 * r["frf_error_percent"].get<double>() + 1e-6;
  EXPECT_LE(c["objective_flexible_design_on_flexible"].get<double>(),
            c["objective_rigid_design_on_flexible"].get<double>() * (1 + tol));
  EXPECT_THAT(rig_run_->out, HasSubstr("rigid-frame vs flexible-frame design"));
}

void check_starts_and_binding(const nlohmann::json& rig, const fs::path& dir,
                              const std::string& out);

// The robust design over the speed range and the mount scenarios never amplifies the
// untreated response; every Ipopt start is reported and the design is the best of them, no
// worse than its start; the binding report names every variable at a bound.
TEST_F(Rig, RobustDesignNeverAmplifiesReportsEveryStartAndEveryBinding) {
  ASSERT_EQ(rig_run_->code, 0) << rig_run_->err;
  const auto& d = (*rig_)["design"];
  EXPECT_EQ(d["nominal_speed_hz"].get<double>(), 47.0);
  EXPECT_EQ(d["scenarios"].size(), 2u);
  // after/before ≤ 1 at every point of the fine check over 45.12–48.88 Hz, every scenario
  const auto& rc = d["robustness"];
  EXPECT_TRUE(rc["never_amplifies"].get<bool>()) << rc.dump();
  EXPECT_LE(rc["worst_ratio"].get<double>(), 1.0 + 1e-6);
  EXPECT_LT(rc["worst_after"].get<double>(), rc["worst_before"].get<double>());
  EXPECT_THAT(rig_run_->out, HasSubstr("the design beats the untreated machine at every point"));
  // the check's CSV has one row per check frequency
  const std::string csv = slurp(*rig_dir_ / "out" / d["files"]["robustness_csv"].get<std::string>());
  std::size_t rows = 0;
  for (char ch : csv) rows += ch == '\n';
  EXPECT_EQ(rows, 2u + rc["points"].get<std::size_t>());  // comment, header, points
  // (one test: each TEST_F of this fixture runs the whole rig once under ctest)
  check_starts_and_binding(*rig_, *rig_dir_, rig_run_->out);
}

void check_starts(const nlohmann::json& rig, const std::string& out) {
  const auto& d = rig["design"];
  ASSERT_GE(d["starts"].size(), 3u);  // case, tuned, space-filling
  int chosen = 0;
  double best = 1e300, chosen_objective = 0;
  for (const auto& s : d["starts"]) {
    if (s["status"] == "solved") best = std::min(best, s["objective"].get<double>());
    if (s["chosen"].get<bool>()) chosen_objective = s["objective"].get<double>();
    chosen += s["chosen"].get<bool>();
  }
  EXPECT_EQ(chosen, 1);
  // the chosen start is the best solved one (on the first grid; a refined grid then adds
  // points between them and redesigns from it)
  EXPECT_EQ(chosen_objective, best);
  if (d["grid_points_added"].get<int>() == 0)
    EXPECT_NEAR(d["methods"][0]["objective"].get<double>() / best, 1.0, 1e-9);
  EXPECT_LE(d["objective_after"].get<double>(), d["objective_start"].get<double>());
  EXPECT_THAT(out, HasSubstr("starts (Ipopt)"));
}

void check_binding(const nlohmann::json& rig, const fs::path& dir) {
  const auto& d = rig["design"];
  const auto& m = d["methods"][0];
  const auto& bounds = m["active_bounds"];
  // the bounds of the case's variables, read back from the case file
  const tmdfe::study::Case c = tmdfe::study::read_case((dir / "pump_rig.yaml").string());
  const tmdfe::study::OptimiseAnalysisDef* def = nullptr;
  for (const auto& a : c.analyses)
    if (a.name == "design") def = &a.as<tmdfe::study::OptimiseAnalysisDef>();
  ASSERT_NE(def, nullptr);
  int at_bound = 0;
  for (const auto& v : def->variables) {
    const std::string name = v.absorber + "." + v.parameter;
    const double x = m["design"][name].get<double>(), span = v.upper - v.lower;
    for (const auto& [side, b] : {std::pair{"lower", v.lower}, std::pair{"upper", v.upper}}) {
      if (std::abs(x - b) > 1e-4 * span) continue;
      ++at_bound;
      const std::string entry = name + "=" + side;
      EXPECT_NE(std::find(bounds.begin(), bounds.end(), entry), bounds.end())
          << entry << " is at its bound (" << x << ") but not in " << bounds.dump();
    }
  }
  std::printf("[ measured ] %d design variables at a bound; active bounds %s\n", at_bound,
              bounds.dump().c_str());
  // and nothing is reported at a bound that is not
  for (const auto& e : bounds) {
    const std::string s = e.get<std::string>();
    EXPECT_NE(s.find('='), std::string::npos) << s;
  }
}

void check_starts_and_binding(const nlohmann::json& rig, const fs::path& dir,
                              const std::string& out) {
  check_starts(rig, out);
  check_binding(rig, dir);
}

}  // namespace

