/// Tests of the SVG plot module: tick placement, log axes, point counts of the curves,
/// escaping of names, byte-identical output.
#include "study/results/svg_plot.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <regex>

namespace tmdfe::study::svg {
namespace {

int count(const std::string& s, const std::string& what) {
  int n = 0;
  for (std::size_t p = s.find(what); p != std::string::npos; p = s.find(what, p + 1)) ++n;
  return n;
}

/// The d attributes of the curves' paths.
std::vector<std::string> paths(const std::string& svg) {
  std::vector<std::string> out;
  const std::regex re("<g class=\"curve\"[^>]*><path d=\"([^\"]*)\"");
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), re); it != std::sregex_iterator(); ++it)
    out.push_back((*it)[1]);
  return out;
}

TEST(SvgTicks, LinearTicksAreNiceNumbersEnclosingTheRange) {
  EXPECT_EQ(linear_ticks(0, 1), (std::vector<double>{0, 0.2, 0.4, 0.6000000000000001, 0.8, 1}));
  const auto t = linear_ticks(5, 100);
  EXPECT_EQ(t.front(), 0);
  EXPECT_EQ(t.back(), 100);
  EXPECT_NEAR(t[1] - t[0], 20, 1e-12);
  const auto n = linear_ticks(-0.37, 0.81);
  EXPECT_LE(n.front(), -0.37);
  EXPECT_GE(n.back(), 0.81);
  EXPECT_NEAR(n[1] - n[0], 0.2, 1e-12);  // 1.18 / 6 → 0.2
  for (double v : n) EXPECT_NEAR(v / 0.2, std::round(v / 0.2), 1e-9);  // multiples of the step
  EXPECT_EQ(std::count(n.begin(), n.end(), 0.0), 1);                  // exact 0 among them
}

TEST(SvgTicks, LinearTicksOfOneValueSurroundIt) {
  const auto t = linear_ticks(47, 47);
  EXPECT_LT(t.front(), 47);
  EXPECT_GT(t.back(), 47);
  const auto z = linear_ticks(0, 0);
  EXPECT_LT(z.front(), 0);
  EXPECT_GT(z.back(), 0);
}

TEST(SvgTicks, LogTicksAreDecadesOverWideRanges) {
  const auto t = log_ticks(3.2e-7, 4.1e-4);
  ASSERT_EQ(t.size(), 5u);
  EXPECT_NEAR(t.front(), 1e-7, 1e-20);
  EXPECT_NEAR(t.back(), 1e-3, 1e-16);
  for (std::size_t i = 1; i < t.size(); ++i) EXPECT_NEAR(t[i] / t[i - 1], 10, 1e-9);
}

TEST(SvgTicks, LogTicksWithinADecadeAreOneTwoFive) {
  const auto t = log_ticks(3, 40);
  EXPECT_EQ(t, (std::vector<double>{2, 5, 10, 20, 50}));
  EXPECT_EQ(log_ticks(1, 10).front(), 1);
  EXPECT_EQ(log_ticks(1, 10).back(), 10);
}

TEST(SvgTicks, LabelsAreShortAndDecadesSuperscripted) {
  EXPECT_EQ(tick_label(0.30000000000000004), "0.3");
  EXPECT_EQ(tick_label(-0.0), "0");
  EXPECT_EQ(tick_label(1e-5), "1e-05");
  LinePlot p{.name = "frf", .title = "t", .x = {}, .y = {.label = "m", .scale = Scale::log}};
  p.curves.push_back({.name = "a", .x = {1, 2, 3}, .y = {1e-6, 1e-4, 1e-3}});
  const std::string s = render(p);
  EXPECT_NE(s.find("10<tspan dy=\"-5\" font-size=\"9\">-6</tspan>"), std::string::npos);
  EXPECT_NE(s.find(">10<tspan dy=\"-5\" font-size=\"9\">-3</tspan>"), std::string::npos);
}

TEST(SvgPlot, EachCurveIsOneGroupWithItsPointCount) {
  LinePlot p{.name = "two", .title = "Two curves"};
  std::vector<double> x, y;
  for (int i = 0; i < 96; ++i) x.push_back(5 + i), y.push_back(std::sin(0.1 * i));
  p.curves.push_back({.name = "sine", .x = x, .y = y});
  p.curves.push_back({.name = "dots", .x = {1, 2, 3}, .y = {0, 1, 0}, .style = Style::markers});
  const std::string s = render(p);
  EXPECT_NE(s.find("data-curves=\"2\""), std::string::npos);
  EXPECT_EQ(count(s, "class=\"curve\""), 2);
  EXPECT_NE(s.find("data-name=\"sine\" data-kind=\"line\" data-points=\"96\""), std::string::npos);
  EXPECT_NE(s.find("data-name=\"dots\" data-kind=\"markers\" data-points=\"3\""), std::string::npos);
  const auto d = paths(s);
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(count(d[0], "M") + count(d[0], "L"), 96);
  EXPECT_EQ(count(s, "<circle"), 3 + 1);  // the markers and the legend's sample
}

TEST(SvgPlot, LogAxisSkipsNonPositiveAndNonFinitePointsAndBreaksTheLine) {
  LinePlot p{.name = "gap", .title = "gap", .x = {}, .y = {.label = "", .scale = Scale::log}};
  const double nan = std::numeric_limits<double>::quiet_NaN();
  p.curves.push_back({.name = "c", .x = {1, 2, 3, 4, 5, 6}, .y = {1, 2, 0, 4, nan, 6}});
  const std::string s = render(p);
  EXPECT_NE(s.find("data-points=\"4\""), std::string::npos);
  const auto d = paths(s);
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(count(d[0], "M"), 3);  // 1-2, 4, 6: three pieces
  EXPECT_EQ(count(d[0], "L"), 1);
}

TEST(SvgPlot, LogXAxisPlacesDecadesEvenly) {
  LinePlot p{.name = "logx", .title = "", .x = {.label = "", .scale = Scale::log}};
  p.curves.push_back({.name = "c", .x = {1, 10, 100}, .y = {0, 1, 2}});
  const auto d = paths(render(p));
  ASSERT_EQ(d.size(), 1u);
  std::smatch m;
  const std::regex num("[ML]([0-9.]+) ");
  std::vector<double> xs;
  for (auto it = std::sregex_iterator(d[0].begin(), d[0].end(), num); it != std::sregex_iterator(); ++it)
    xs.push_back(std::stod((*it)[1]));
  ASSERT_EQ(xs.size(), 3u);
  EXPECT_NEAR(xs[1] - xs[0], xs[2] - xs[1], 0.11);  // equal steps per decade (0.1 px rounding)
}

TEST(SvgPlot, NamesAreEscapedInTextAndAttributes) {
  EXPECT_EQ(xml_escape("a<b & \"c\" 'd'>"), "a&lt;b &amp; &quot;c&quot; &#39;d&#39;&gt;");
  EXPECT_EQ(xml_escape(std::string("x\x01y\tz")), "xy\tz");
  LinePlot p{.name = "bad name/<x>", .title = "k < 5 & \"m\""};
  p.curves.push_back({.name = "pump.x <\"before\">", .x = {1, 2}, .y = {1, 2}});
  const std::string s = render(p);
  EXPECT_NE(s.find("id=\"plot-bad_name__x_\""), std::string::npos);
  EXPECT_NE(s.find("data-name=\"pump.x &lt;&quot;before&quot;&gt;\""), std::string::npos);
  EXPECT_NE(s.find("k &lt; 5 &amp; &quot;m&quot;"), std::string::npos);
  EXPECT_EQ(s.find("<\"before"), std::string::npos);
  EXPECT_EQ(s.find("k < 5"), std::string::npos);
}

TEST(SvgPlot, BandsAreShadedWithinTheAxis) {
  LinePlot p{.name = "band", .title = ""};
  p.curves.push_back({.name = "c", .x = {40, 50}, .y = {1, 2}});
  p.bands.push_back({45.12, 48.88, "speed range"});
  const std::string s = render(p);
  EXPECT_NE(s.find("class=\"band\" data-from=\"45.12\" data-to=\"48.88\""), std::string::npos);
  EXPECT_NE(s.find(">speed range</text>"), std::string::npos);
}

TEST(SvgBars, GroupsCountTheirBarsAndNegativeBarsHangBelowZero) {
  BarChart b{.name = "sens", .title = "Sensitivity", .categories = {"mode 1", "mode 2", "mode 3"}};
  b.groups.push_back({"k_z", {0.5, -0.25, 0.1}});
  b.groups.push_back({"mass", {-0.5, -0.1, 0.0}});
  const std::string s = render(b);
  EXPECT_NE(s.find("data-curves=\"2\""), std::string::npos);
  EXPECT_NE(s.find("data-name=\"k_z\" data-kind=\"bars\" data-points=\"3\""), std::string::npos);
  EXPECT_EQ(count(s, "class=\"bar\""), 6);
  // the bars of ±0.5 have the same height, one above and one below the zero line
  const std::regex re("data-value=\"(-?0\\.5)\" x=\"[0-9.]+\" y=\"([0-9.]+)\" width=\"[0-9.]+\" height=\"([0-9.]+)\"");
  std::vector<std::pair<double, double>> yh;
  for (auto it = std::sregex_iterator(s.begin(), s.end(), re); it != std::sregex_iterator(); ++it)
    yh.emplace_back(std::stod((*it)[2]), std::stod((*it)[3]));
  ASSERT_EQ(yh.size(), 2u);
  EXPECT_NEAR(yh[0].second, yh[1].second, 0.11);
  EXPECT_NEAR(yh[0].first + yh[0].second, yh[1].first, 0.11);  // the top bar ends where the lower starts
}

TEST(SvgPlot, OutputIsTheSameTextEveryTime) {
  LinePlot p{.name = "same", .title = "same"};
  p.curves.push_back({.name = "c", .x = {1, 2, 3}, .y = {3, 1, 2}, .style = Style::line_markers});
  EXPECT_EQ(render(p), render(p));
  EXPECT_EQ(render(p).rfind("<svg xmlns=\"http://www.w3.org/2000/svg\"", 0), 0u);
}

}  // namespace
}  // namespace tmdfe::study::svg
