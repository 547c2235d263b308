/// Tests of report.html's page builder: escaping, contents, warnings, the plot files' list.
#include "study/results/report_page.h"

#include <gtest/gtest.h>

namespace tmdfe::study::detail {
namespace {

bool has(const std::string& s, const std::string& what) { return s.find(what) != std::string::npos; }

TEST(ReportPage, SectionsAreListedInTheContentsWithSafeIds) {
  ReportPage p;
  p.section("my design", "Absorber design: my design", "optimise");
  p.section("modal", "Modes", "");
  const std::string h = p.html("T", "s");
  EXPECT_TRUE(has(h, "<section id=\"my_design\">"));
  EXPECT_TRUE(has(h, "<a href=\"#my_design\">Absorber design: my design</a>"));
  EXPECT_TRUE(has(h, "<a href=\"#modal\">Modes</a>"));
  EXPECT_EQ(h.rfind("<!DOCTYPE html>", 0), 0u);
  EXPECT_TRUE(has(h, "</section>\n</main>\n</body>\n</html>\n"));
}

TEST(ReportPage, TextIsEscapedAndNumbersRightAligned) {
  ReportPage p;
  p.section("s", "k < 5 & m", "");
  p.table({"name", "value"}, {{"<script>", "1.5e-07"}, {"a", "x&y"}}, "cap \"q\"");
  const std::string h = p.html("Rig <1>", "");
  EXPECT_TRUE(has(h, "<title>Rig &lt;1&gt; — tmdfe report</title>"));
  EXPECT_TRUE(has(h, "k &lt; 5 &amp; m"));
  EXPECT_TRUE(has(h, "<td>&lt;script&gt;</td><td class=\"n\">1.5e-07</td>"));
  EXPECT_TRUE(has(h, "<td>x&amp;y</td>"));
  EXPECT_TRUE(has(h, "<caption>cap &quot;q&quot;</caption>"));
  EXPECT_FALSE(has(h, "<script>"));
}

TEST(ReportPage, WarningsAreCountedAndTheirRepeatedPrefixDropped) {
  ReportPage none;
  EXPECT_TRUE(has(none.html("T", ""), "Warnings <span>(0)</span>"));
  EXPECT_TRUE(has(none.html("T", ""), "class=\"ok\""));
  ReportPage p;
  p.warning("design", "design: warning: the design amplifies at 45 Hz");
  p.warning("modal", "residual 1e-3 above 1e-6");
  const std::string h = p.html("T", "");
  EXPECT_TRUE(has(h, "Warnings (2)"));
  EXPECT_TRUE(has(h, "<li>design: the design amplifies at 45 Hz</li>"));
  EXPECT_TRUE(has(h, "<li>modal: residual 1e-3 above 1e-6</li>"));
}

TEST(ReportPage, EachPlotIsInlineAndKeptForItsFile) {
  ReportPage p;
  p.section("r", "R", "harmonic");
  svg::LinePlot a{.name = "r magnitude", .title = "A"};
  a.curves.push_back({.name = "c", .x = {1, 2}, .y = {1, 2}});
  svg::BarChart b{.name = "bars", .title = "B", .categories = {"1"}};
  b.groups.push_back({"g", {1.0}});
  p.plot(a, "first");
  p.plot(b, "second");
  ASSERT_EQ(p.plots().size(), 2u);
  EXPECT_EQ(p.plots()[0].first, "r_magnitude");
  EXPECT_EQ(p.plots()[1].first, "bars");
  const std::string h = p.html("T", "");
  EXPECT_TRUE(has(h, p.plots()[0].second));  // the same SVG text inline and in the file
  EXPECT_TRUE(has(h, "<a href=\"plots/r_magnitude.svg\">SVG</a>"));
}

}  // namespace
}  // namespace tmdfe::study::detail
