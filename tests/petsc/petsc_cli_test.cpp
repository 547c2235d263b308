// tmdfe run --backend petsc end to end: the same files as the serial run, the same frequencies
// and static outputs; an analysis the backend does not solve is refused at its case position
// before anything is written.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>

#include "../app/cli_helpers.h"

namespace tmdfe::test {
namespace {

/// The platform case (beam-and-shell deck, pump on mounts) without its harmonic analysis.
fs::path modal_and_static_case(const fs::path& dir) {
  std::istringstream in(slurp(fs::path(TMDFE_SOURCE_DIR) / "cases/platform_modal.yaml"));
  std::ostringstream out;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("  - type: harmonic", 0) == 0) break;
    out << line << "\n";
  }
  const fs::path p = dir / "platform.yaml";
  std::ofstream(p) << out.str();
  return p;
}

std::vector<double> eigenvalues(const fs::path& modes_csv) {
  std::istringstream in(slurp(modes_csv));
  std::string line;
  std::getline(in, line);  // header: mode,frequency_hz,eigenvalue,...
  std::vector<double> v;
  while (std::getline(in, line)) {
    std::istringstream f(line);
    std::string cell;
    std::getline(f, cell, ',');
    std::getline(f, cell, ',');
    std::getline(f, cell, ',');
    v.push_back(std::stod(cell));
  }
  return v;
}

TEST(PetscCli, TwoRanksWriteWhatTheSerialRunWrites) {
  const fs::path dir = scratch("tmdfe_petsc_cli_", "run", true);
  const fs::path c = modal_and_static_case(dir);
  const CmdResult serial = tmdfe("run " + c.string() + " -q -o " + (dir / "serial").string(), dir);
  ASSERT_EQ(serial.code, 0) << serial.err;
  const CmdResult dist = tmdfe("run " + c.string() + " -q --backend petsc --ranks 2 -o " +
                                   (dir / "petsc").string(),
                               dir);
  ASSERT_EQ(dist.code, 0) << dist.err;
  EXPECT_NE(dist.out.find("on 2 MPI ranks"), std::string::npos) << dist.out;
  EXPECT_NE(dist.out.find("rank 1:"), std::string::npos) << dist.out;
  std::vector<std::string> a, b;
  for (const auto& e : fs::directory_iterator(dir / "serial")) a.push_back(e.path().filename());
  for (const auto& e : fs::directory_iterator(dir / "petsc")) b.push_back(e.path().filename());
  std::sort(a.begin(), a.end());
  std::sort(b.begin(), b.end());
  EXPECT_EQ(a, b);
  const std::vector<double> ls = eigenvalues(dir / "serial/modes.csv");
  const std::vector<double> lp = eigenvalues(dir / "petsc/modes.csv");
  ASSERT_EQ(ls.size(), 12u);
  ASSERT_EQ(lp.size(), ls.size());
  for (std::size_t i = 0; i < ls.size(); ++i) EXPECT_LT(std::abs(lp[i] / ls[i] - 1), 1e-9) << i;
  const auto js = nlohmann::json::parse(slurp(dir / "serial/results.json"));
  const auto jp = nlohmann::json::parse(slurp(dir / "petsc/results.json"));
  EXPECT_TRUE(jp["modal"]["sturm_check"]["passed"].get<bool>());
  EXPECT_EQ(jp["modal"]["sturm_check"]["eigenvalues_below_shift"],
            js["modal"]["sturm_check"]["eigenvalues_below_shift"]);
  EXPECT_NE(jp["modal"]["solver"]["method"].get<std::string>().find("SLEPc"), std::string::npos);
  // the ranks' figures in timings.json (they differ run to run), none in results.json
  EXPECT_FALSE(jp.contains("backend"));
  const auto tp = nlohmann::json::parse(slurp(dir / "petsc/timings.json"));
  ASSERT_TRUE(tp.contains("backend")) << tp.dump();
  ASSERT_EQ(tp["backend"].size(), 2u);  // the modal and the static solve
  for (const auto& solve : tp["backend"]) {
    ASSERT_EQ(solve["ranks"].size(), 2u);
    long long rows = 0;
    for (const auto& rank : solve["ranks"]) {
      EXPECT_GT(rank["peak_memory_bytes"].get<double>(), 1e6);
      rows += rank["rows"].get<long long>();
    }
    EXPECT_EQ(rows, js["model"]["free_dofs"].get<long long>()) << js["model"].dump();
  }
  EXPECT_FALSE(nlohmann::json::parse(slurp(dir / "serial/timings.json")).contains("backend"));
  const auto& os = js["dead_weight"]["outputs"];
  const auto& op = jp["dead_weight"]["outputs"];
  ASSERT_EQ(os.size(), 2u);
  for (std::size_t i = 0; i < os.size(); ++i) {
    const double s = os[i]["value"], p = op[i]["value"];
    EXPECT_LT(std::abs(p / s - 1), 1e-9) << i;
  }
}

TEST(PetscCli, AnAnalysisTheBackendDoesNotSolveIsRefusedAtItsPosition) {
  const fs::path dir = scratch("tmdfe_petsc_cli_", "refused", true);
  const fs::path out = dir / "out";
  const CmdResult r = tmdfe("run " + std::string(TMDFE_SOURCE_DIR) +
                                "/cases/platform_modal.yaml --backend petsc -o " + out.string(),
                            dir);
  EXPECT_EQ(r.code, 1) << r.err;
  EXPECT_NE(r.err.find("platform_modal.yaml:83:"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("'harmonic' is not solved by --backend petsc"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out / "results.json"));
}

TEST(PetscCli, ABadRankCountIsAUsageError) {
  const fs::path dir = scratch("tmdfe_petsc_cli_", "ranks", true);
  const CmdResult r = tmdfe("run " + std::string(TMDFE_SOURCE_DIR) +
                                "/cases/portal_frame.yaml --backend petsc --ranks 0",
                            dir);
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("--ranks"), std::string::npos) << r.err;
  // without the backend, --ranks would be ignored: refused instead
  const CmdResult serial = tmdfe("run " + std::string(TMDFE_SOURCE_DIR) +
                                     "/cases/portal_frame.yaml --ranks 2 -o " +
                                     (dir / "out").string(),
                                 dir);
  EXPECT_EQ(serial.code, 1);
  EXPECT_NE(serial.err.find("needs --backend petsc"), std::string::npos) << serial.err;
  EXPECT_FALSE(fs::exists(dir / "out"));
}

}  // namespace
}  // namespace tmdfe::test
