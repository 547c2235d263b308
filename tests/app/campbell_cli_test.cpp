// End-to-end: `tmdfe run` on the shipped Campbell case writes the CSV and the critical speeds.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "cli_helpers.h"

namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using tmdfe::test::CmdResult;
using tmdfe::test::slurp;

std::vector<std::string> split(const std::string& line, char sep) {
  std::vector<std::string> out;
  std::stringstream s(line);
  for (std::string item; std::getline(s, item, sep);) out.push_back(item);
  return out;
}

TEST(CampbellCli, RotorCaseWritesTheDiagramAndCriticalSpeeds) {
  const fs::path dir = tmdfe::test::scratch("tmdfe_campbell_cli_", "rotor");
  const std::string case_file = std::string(TMDFE_SOURCE_DIR) + "/cases/rotor_campbell.yaml";
  const CmdResult r = tmdfe::test::tmdfe("run " + case_file + " -o " + (dir / "out").string(), dir);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("campbell: Campbell diagram of rotor 'fan'"));
  EXPECT_THAT(r.out, HasSubstr("critical speeds:"));

  // CSV: a header and one row per speed (121), 1 + 3 per mode (6) + 1 per order (2) columns
  const fs::path csv = dir / "out" / "campbell_campbell.csv";
  ASSERT_TRUE(fs::exists(csv));
  std::stringstream text(slurp(csv));
  std::string line;
  std::getline(text, line);
  const std::vector<std::string> header = split(line, ',');
  ASSERT_EQ(header.size(), 1u + 3u * 6u + 2u);
  EXPECT_EQ(header[0], "speed_hz");
  EXPECT_EQ(header[1], "mode_1.frequency_hz");
  EXPECT_EQ(header[3], "mode_1.whirl");
  EXPECT_EQ(header[19], "order_1.frequency_hz");
  EXPECT_EQ(header[20], "order_2.frequency_hz");
  int rows = 0;
  std::vector<std::string> last;
  for (; std::getline(text, line); ++rows) last = split(line, ',');
  EXPECT_EQ(rows, 121);
  ASSERT_EQ(last.size(), header.size());
  EXPECT_DOUBLE_EQ(std::stod(last[0]), 60.0);
  EXPECT_DOUBLE_EQ(std::stod(last[20]), 120.0);

  // results.json: at rest the curves are the modal analysis' modes (damped: slightly lower);
  // every critical speed lies on its order's line and in the range; the split pair whirls
  const auto j = nlohmann::json::parse(slurp(dir / "out" / "results.json"));
  const auto& cd = j["campbell"];
  EXPECT_EQ(cd["type"], "campbell");
  EXPECT_EQ(cd["rotor_body"], "fan");
  EXPECT_EQ(cd["files"]["campbell_csv"], "campbell_campbell.csv");
  ASSERT_EQ(cd["curves"].size(), 6u);
  for (std::size_t i = 0; i < 6; ++i) {
    const double f0 = cd["curves"][i]["frequency_hz"][0].get<double>();
    const double fm = j["modal"]["modes"][i]["frequency_hz"].get<double>();
    EXPECT_LT(f0, fm);
    EXPECT_GT(f0, 0.99 * fm);
  }
  ASSERT_FALSE(cd["critical_speeds"].empty());
  int forward = 0, backward = 0;
  for (const auto& x : cd["critical_speeds"]) {
    const double n = x["speed_hz"].get<double>();
    EXPECT_NEAR(x["frequency_hz"].get<double>(), x["order"].get<double>() * n, 1e-9 * n);
    EXPECT_GT(n, 0.0);
    EXPECT_LT(n, 60.0);
    EXPECT_TRUE(x["refined"].get<bool>());
    forward += x["whirl"] == "forward";
    backward += x["whirl"] == "backward";
  }
  EXPECT_GT(forward, 0);
  EXPECT_GT(backward, 0);
  EXPECT_TRUE(cd["warnings"].empty());
}

}  // namespace
