// fem::HarmonicLoads: each kind of load against its closed form at a few frequencies.
#include "fem/loads.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace tmdfe::fem {
namespace {

using std::numbers::pi;

TEST(HarmonicLoads, UnbalanceRotatesWithMeOmegaSquaredInThePlaneNormalToItsAxis) {
  HarmonicLoads loads(12);
  loads.add_unbalance(1, 0.02, 0.0, Vec3::UnitZ());
  const double omega = 2 * pi * 47;
  const Eigen::VectorXcd f = loads.at(omega);
  // Re{F e^{iωt}} = m e ω² (cos ωt, sin ωt, 0): F = m e ω² (1, −i, 0) at node 1.
  const double a = 0.02 * omega * omega;
  EXPECT_NEAR(std::abs(f(6) - Complex(a, 0)), 0.0, 1e-12 * a);
  EXPECT_NEAR(std::abs(f(7) - Complex(0, -a)), 0.0, 1e-12 * a);
  EXPECT_EQ(f(8), Complex(0, 0));
  EXPECT_EQ(f.head(6).norm(), 0.0);
  EXPECT_NEAR(std::abs(loads.at(2 * omega)(6)), 4 * a, 1e-12 * a);
  EXPECT_EQ(loads.point_nodes(), std::vector<Index>{1});
}

TEST(HarmonicLoads, SpectrumIsInterpolatedLinearlyAndZeroOutsideItsTable) {
  HarmonicLoads loads(6);
  std::array<Complex, 6> lo{}, hi{};
  lo[2] = Complex(1, 0);
  hi[2] = Complex(3, 2);
  loads.add_spectrum(0, {10.0, 20.0}, {lo, hi});
  EXPECT_EQ(loads.at(2 * pi * 10)(2), lo[2]);
  EXPECT_NEAR(std::abs(loads.at(2 * pi * 15)(2) - Complex(2, 1)), 0.0, 1e-12);
  EXPECT_EQ(loads.at(2 * pi * 25)(2), Complex(0, 0));
}

TEST(HarmonicLoads, FixedPartIsThePhasorsOfForcesMomentsAndVectors) {
  HarmonicLoads loads(12);
  Vec6 amplitude, phase;
  amplitude << 100, 0, 0, 0, 0, 5;
  phase << 90, 0, 0, 0, 0, 0;
  loads.add_point(1, amplitude, phase);
  Vector pressure = Vector::Zero(12);
  pressure(2) = 4.0;
  loads.add_vector(pressure, 180.0);
  for (double omega : {0.0, 10.0, 1e3}) {
    const Eigen::VectorXcd f = loads.at(omega);
    EXPECT_NEAR(std::abs(f(6) - Complex(0, 100)), 0.0, 1e-12);
    EXPECT_EQ(f(11), Complex(5, 0));
    EXPECT_NEAR(std::abs(f(2) - Complex(-4, 0)), 0.0, 1e-12);
  }
}

}  // namespace
}  // namespace tmdfe::fem
