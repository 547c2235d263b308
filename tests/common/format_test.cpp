/// \file The one number formatter: printf's %g at a given precision, and join.
#include "common/format.h"

#include <gtest/gtest.h>

#include <sstream>

namespace tmdfe {
namespace {

TEST(Format, NumberIsPrintfG) {
  EXPECT_EQ(format_number(0.3), "0.3");
  EXPECT_EQ(format_number(1e6), "1e+06");
  EXPECT_EQ(format_number(2.5e-5), "2.5e-05");
  EXPECT_EQ(format_number(1.0 / 3.0, 10), "0.3333333333");
  EXPECT_EQ(format_number(-1.25, "%+.3f"), "-1.250");
}

TEST(Format, NumberMatchesAnOstreamAtThatPrecision) {
  for (double v : {0.1, 123456.789, 1e-300, -7.0, 6.02214076e23}) {
    for (int digits : {6, 10, 17}) {
      std::ostringstream s;
      s.precision(digits);
      s << v;
      EXPECT_EQ(format_number(v, digits), s.str());
    }
  }
}

TEST(Format, JoinSeparatesTheItems) {
  EXPECT_EQ(join({}), "");
  EXPECT_EQ(join({"a"}), "a");
  EXPECT_EQ(join({"a", "b", "c"}), "a, b, c");
  EXPECT_EQ(join({"x", "y"}, " | "), "x | y");
}

}  // namespace
}  // namespace tmdfe
