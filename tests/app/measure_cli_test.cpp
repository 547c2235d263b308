// End-to-end: tmdfe simulate, and tmdfe run on the identify/evaluate cases of cases/study_rig.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "cli_helpers.h"

namespace {

namespace fs = std::filesystem;
using tmdfe::test::CmdResult;
using tmdfe::test::slurp;
using tmdfe::test::tmdfe;
fs::path scratch(const std::string& name) {
  return tmdfe::test::scratch("tmdfe_measure_cli_", name);
}
using ::testing::HasSubstr;

std::string rig(const std::string& name) {
  return std::string(TMDFE_SOURCE_DIR) + "/cases/study_rig/" + name;
}

TEST(SimulateCommand, RegeneratesTheShippedBeforeRecord) {
  const fs::path d = scratch("simulate");
  const CmdResult r = tmdfe("simulate " + rig("rig_before.yaml") + " -o " + d.string(), d);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_THAT(r.err, HasSubstr("tmdfe: before: simulating 9 channels"));
  EXPECT_THAT(r.out, HasSubstr("before: simulated 20000 samples × 9 channels at 1000 Hz"));
  EXPECT_EQ(slurp(d / "before.csv"), slurp(rig("before.csv")));
  fs::remove_all(d);
}

TEST(SimulateCommand, CaseIncludingTheDesignSnippetRegeneratesTheAfterDesignedRecord) {
  // rig_after_designed.yaml builds its bars from bars_designed.yaml (`include:`)
  const fs::path d = scratch("simulate_designed");
  const CmdResult r =
      tmdfe("simulate " + rig("rig_after_designed.yaml") + " -o " + d.string(), d);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(slurp(d / "after_designed.csv"), slurp(rig("after_designed.csv")));
  fs::remove_all(d);
}

TEST(SimulateCommand, CaseWithoutSimulateIsAnInputError) {
  const fs::path d = scratch("nosim");
  const CmdResult r = tmdfe("simulate " + rig("identify.yaml") + " -o " + d.string(), d);
  EXPECT_EQ(r.code, 1);
  EXPECT_THAT(r.err, HasSubstr("no analysis of type simulate"));
  fs::remove_all(d);
}

TEST(RunCommand, IdentifyCaseWritesTonesAndASpectrumLoadTable) {
  const fs::path d = scratch("identify");
  const CmdResult r = tmdfe("run -q " + rig("identify.yaml") + " -o " + (d / "out").string(), d);
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(slurp(d / "out" / "results.json"));
  const auto& id = j.at("identify");
  EXPECT_EQ(id.at("type"), "identify");
  EXPECT_EQ(id.at("lines"), 1101);
  const double expected[3] = {3.0, 1.8, 2.0};
  ASSERT_EQ(id.at("tones").size(), 3u);
  for (const auto& t : id.at("tones")) {
    const int k = t.at("component") == "x" ? 0 : t.at("component") == "y" ? 1 : 2;
    EXPECT_NEAR(t.at("frequency_hz").get<double>(), 47.0, 0.05);
    EXPECT_NEAR(t.at("amplitude").get<double>(), expected[k], 0.02 * expected[k]);
  }
  const std::string loads = slurp(d / "out" / "identify_loads.csv");
  EXPECT_EQ(loads.substr(0, loads.find('\n')), "f_hz,Fx_re,Fx_im,Fy_re,Fy_im,Fz_re,Fz_im");
  EXPECT_TRUE(fs::exists(d / "out" / "identify_lines.csv"));
  fs::remove_all(d);
}

TEST(RunCommand, EvaluateCaseReportsReductions) {
  const fs::path d = scratch("evaluate");
  const CmdResult r = tmdfe("run -q " + rig("evaluate.yaml") + " -o " + (d / "out").string(), d);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("band 25–55 Hz (Butterworth order 3, forward), running 47 Hz"));
  const auto j = nlohmann::json::parse(slurp(d / "out" / "results.json"));
  const auto& ch = j.at("evaluate").at("channels");
  ASSERT_EQ(ch.size(), 9u);
  EXPECT_EQ(ch[0].at("channel"), "pump.top.x.acceleration");
  EXPECT_GT(ch[0].at("running_reduction_percent").get<double>(), 40);
  EXPECT_TRUE(fs::exists(d / "out" / "evaluate_spectra.csv"));
  fs::remove_all(d);
}

TEST(RunCommand, BadRecordExitsWith1AndWritesNothing) {
  const fs::path d = scratch("badcsv");
  std::string text = slurp(rig("identify.yaml"));
  std::ofstream(d / "identify.yaml") << text;
  std::string csv = slurp(rig("before.csv"));
  const std::size_t row3 = csv.find('\n', csv.find('\n', csv.find('\n') + 1) + 1) + 1;
  const std::size_t at = csv.find(',', row3) + 1;  // line 4, column 2 becomes non-numeric
  std::ofstream(d / "before.csv") << csv.substr(0, at) << 'x' << csv.substr(at);
  const CmdResult r =
      tmdfe("run -q " + (d / "identify.yaml").string() + " -o " + (d / "out").string(), d);
  EXPECT_EQ(r.code, 1);
  EXPECT_THAT(r.err, HasSubstr("before.csv:4:"));
  EXPECT_THAT(r.err, HasSubstr("top_x"));
  EXPECT_FALSE(fs::exists(d / "out"));
  fs::remove_all(d);
}

}  // namespace
