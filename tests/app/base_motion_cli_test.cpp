// End-to-end: cases/base_motion.yaml through the tmdfe executable (check, then run): the
// absolute and relative outputs agree with each other, the one-foot motion differs from the
// uniform one, and the design tunes the absorber into the band of the wall motion.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <nlohmann/json.hpp>
#include <numbers>

#include "cli_helpers.h"

namespace {

namespace fs = std::filesystem;
using tmdfe::test::CmdResult;
using tmdfe::test::slurp;
using tmdfe::test::tmdfe;

std::complex<double> at(const nlohmann::json& out, std::size_t k) {
  return {out["real"][k].get<double>(), out["imag"][k].get<double>()};
}

TEST(BaseMotionCli, ShippedCaseChecksRunsAndTunesTheAbsorber) {
  const fs::path dir = tmdfe::test::scratch("tmdfe_cli_", "base_motion");
  const std::string file = std::string(TMDFE_SOURCE_DIR) + "/cases/base_motion.yaml";
  CmdResult r = tmdfe("check " + file, dir);
  ASSERT_EQ(r.code, 0) << r.err;
  r = tmdfe("run -q " + file + " -o " + (dir / "out").string(), dir);
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(slurp(dir / "out" / "results.json"));
  const auto& wall = j["wall"];
  const auto f = wall["frequencies_hz"].get<std::vector<double>>();
  const auto it = std::find(f.begin(), f.end(), 47.0);
  ASSERT_NE(it, f.end());
  const auto k47 = static_cast<std::size_t>(it - f.begin());
  ASSERT_EQ(wall["outputs"].size(), 4u);
  EXPECT_EQ(wall["outputs"][2]["motion"], "relative");
  EXPECT_EQ(wall["outputs"][0]["motion"], "absolute");
  // absolute acceleration = −ω² × relative displacement + the wall's 0.05 m/s²
  for (std::size_t k = 0; k < f.size(); k += 7) {
    const double w = 2 * std::numbers::pi * f[k];
    const std::complex<double> a = at(wall["outputs"][1], k), z = at(wall["outputs"][2], k);
    EXPECT_LT(std::abs(a - (-w * w * z + 0.05)), 1e-9 * std::abs(a)) << f[k] << " Hz";
  }
  // above the mounts' resonances (7-12 Hz) the pump is isolated from the wall at 47 Hz
  EXPECT_LT(std::abs(at(wall["outputs"][1], k47)), 0.5 * 0.05);
  // one moving foot rocks the pump about x; the uniform motion does not (symmetric frame)
  EXPECT_GT(j["foot"]["outputs"][1]["peak"]["magnitude"].get<double>(), 1e-3);
  // the design over 45-49 Hz: better than the untreated pump, the absorber tuned in the band
  const auto& d = j["design"];
  EXPECT_LT(d["objective_after"].get<double>(), 0.8 * d["objective_before"].get<double>());
  const double k = d["methods"][0]["design"]["tmd.k_z"].get<double>();
  const double fa = std::sqrt(k / 2.0) / (2 * std::numbers::pi);
  EXPECT_GT(fa, 45.0);
  EXPECT_LT(fa, 49.0);
}

}  // namespace
