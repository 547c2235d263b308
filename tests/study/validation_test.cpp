// The validation helpers of issue 18: the bounded edit distance behind "did you mean", the
// plausibility ranges, and the whole-document passes over results.json.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <string>

#include "common/error.h"
#include "study/case/read_case_yaml.h"
#include "study/results/result_json.h"

namespace tmdfe::study {
namespace {

using detail::edit_distance;

TEST(EditDistance, MatchesTheFullTableWithinTheLimit) {
  EXPECT_EQ(edit_distance("kitten", "sitting", 5), 3u);
  EXPECT_EQ(edit_distance("rho", "rh0", 2), 1u);
  EXPECT_EQ(edit_distance("abcd", "abdc", 2), 1u);    // a transposition is one edit
  EXPECT_EQ(edit_distance("Steel", "steel", 0), 0u);  // case-insensitive
  EXPECT_EQ(edit_distance("", "abc", 3), 3u);
  EXPECT_EQ(edit_distance("kitten", "sitting", 2), 3u);  // beyond the limit: limit + 1
  EXPECT_EQ(edit_distance("a", "abcdefgh", 3), 4u);
}

TEST(EditDistance, LongNamesCostLinearTime) {
  const std::string a(20000, 'x');
  std::string b = a;
  b[10000] = 'y';
  const auto t0 = std::chrono::steady_clock::now();
  EXPECT_EQ(edit_distance(a, b, 16), 1u);
  EXPECT_EQ(edit_distance(a, std::string(19000, 'x'), 16), 17u);
  const std::string hint = detail::did_you_mean(a, {b, "steel", std::string(20001, 'x')});
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 0.5);
  EXPECT_EQ(hint, "");  // two candidates at distance 1: no unique near miss
}

TEST(MagnitudeLimit, DependsOnTheUnit) {
  EXPECT_EQ(detail::magnitude_limit("Hz"), 1e6);
  EXPECT_EQ(detail::magnitude_limit("Pa"), 1e13);
  EXPECT_EQ(detail::magnitude_limit("something else"), 1e15);
}

TEST(ResultJson, TimingsMoveToADocumentOfTheSameShape) {
  nlohmann::json j = {
      {"model", {{"nodes", 3}, {"assembly_seconds", 0.5}}},
      {"opt", {{"designs", {{{"x", 1}, {"seconds", 2.0}}, {{"x", 2}}}}, {"speedup", 16.0}}},
      {"title", "no timings"}};
  const nlohmann::json t = detail::split_timings(j);
  EXPECT_EQ(j.dump(),
            R"({"model":{"nodes":3},"opt":{"designs":[{"x":1},{"x":2}]},"title":"no timings"})");
  EXPECT_EQ(
      t.dump(),
      R"({"model":{"assembly_seconds":0.5},"opt":{"designs":[{"seconds":2.0},null],"speedup":16.0}})");
}

TEST(ResultJson, ANaNAnywhereIsANumericalErrorNamingItsPath) {
  nlohmann::json j = {
      {"modal",
       {{"modes", {{{"relative_residual", 1e-12}}, {{"relative_residual", std::nan("")}}}}}}};
  try {
    detail::check_finite(j);
    FAIL();
  } catch (const NumericalError& e) {
    EXPECT_NE(std::string(e.what()).find("results.json: modal.modes[1].relative_residual is nan"),
              std::string::npos)
        << e.what();
  }
  j["modal"]["modes"][1]["relative_residual"] = std::numeric_limits<double>::infinity();
  EXPECT_THROW(detail::check_finite(j), NumericalError);
  j["modal"]["modes"][1]["relative_residual"] = nullptr;  // absent on purpose: fine
  EXPECT_NO_THROW(detail::check_finite(j));
}

}  // namespace
}  // namespace tmdfe::study
