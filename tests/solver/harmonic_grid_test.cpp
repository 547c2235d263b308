#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "common/error.h"
#include "solver/frequency_grid.h"

namespace tmdfe::solver {
namespace {

bool contains(const std::vector<double>& f, double x) {
  return std::any_of(f.begin(), f.end(), [x](double y) { return std::abs(y - x) <= 1e-12 * x; });
}

TEST(FrequencyGrid, LinearHasExactBoundsAndEvenSpacing) {
  const auto f = frequency_grid(2.0, 12.0, 11, false);
  ASSERT_EQ(f.size(), 11u);
  EXPECT_EQ(f.front(), 2.0);
  EXPECT_EQ(f.back(), 12.0);
  for (size_t i = 1; i < f.size(); ++i) EXPECT_NEAR(f[i] - f[i - 1], 1.0, 1e-12);
}

TEST(FrequencyGrid, LogHasConstantRatio) {
  const auto f = frequency_grid(1.0, 1000.0, 31, true);
  ASSERT_EQ(f.size(), 31u);
  EXPECT_EQ(f.front(), 1.0);
  EXPECT_EQ(f.back(), 1000.0);
  const double ratio = std::pow(1000.0, 1.0 / 30.0);
  for (size_t i = 1; i < f.size(); ++i) EXPECT_NEAR(f[i] / f[i - 1], ratio, 1e-12);
}

TEST(FrequencyGrid, ClusteredPointsArePresentSortedUniqueAndInBand) {
  const double zeta = 0.02;
  const std::vector<double> res = {10.0, 47.0, 99.5, 150.0 /* outside */, 0.5 /* outside */};
  const auto f = frequency_grid(5.0, 100.0, 20, false, res, 7, zeta);
  EXPECT_TRUE(std::is_sorted(f.begin(), f.end()));
  EXPECT_EQ(std::adjacent_find(f.begin(), f.end()), f.end());
  EXPECT_GE(f.front(), 5.0);
  EXPECT_LE(f.back(), 100.0);
  for (const double fr : {10.0, 47.0}) {
    for (int k = -3; k <= 3; ++k) EXPECT_TRUE(contains(f, fr * (1 + k * zeta))) << fr << " " << k;
  }
  // 99.5 Hz: only the cluster points that stay inside the band.
  for (int k = -3; k <= 3; ++k) {
    const double x = 99.5 * (1 + k * zeta);
    EXPECT_EQ(contains(f, x), x <= 100.0) << k;
  }
  EXPECT_FALSE(contains(f, 150.0));
  EXPECT_FALSE(contains(f, 0.5));
  // 20 base points (5, 10, ..., 100), 7 + 7 cluster points, 4 of 99.5 Hz's (k = −3..0) in
  // band; 10 Hz is both a base and a cluster point and is kept once.
  EXPECT_EQ(f.size(), 20u + 7u + 7u + 4u - 1u);
}

TEST(FrequencyGrid, RejectsBadInput) {
  EXPECT_THROW(frequency_grid(0.0, 10.0, 10, true), InputError);
  EXPECT_THROW(frequency_grid(10.0, 1.0, 10, false), InputError);
  EXPECT_THROW(frequency_grid(1.0, 10.0, 0, false), InputError);
  EXPECT_THROW(frequency_grid(1.0, 10.0, 5, false, {2.0}, -1), InputError);
  EXPECT_EQ(frequency_grid(3.0, 3.0, 1, false).size(), 1u);
}

}  // namespace
}  // namespace tmdfe::solver
