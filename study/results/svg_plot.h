#pragma once
/// \file Small SVG plots for report.html and plots/NAME.svg: line plots (linear or log axes,
/// ticks at nice numbers, lines and markers, shaded bands, a legend) and grouped bar charts.
///
/// Hand-written on purpose (the report is one self-contained page, no network): the plotting
/// libraries a browser page could use (Plotly, Vega, Chart.js) are 0.3–3 MB of JavaScript to
/// vendor into every results folder, draw only when scripts run (no plot in a mail client, a
/// paper or a `--dump-dom`), and give no standalone vector file; gnuplot/matplotlib would be
/// a run-time program dependency. What the report needs — axes, ticks, polylines, rectangles,
/// text — is a few hundred lines of SVG text, byte-identical run to run (fixed formats, no
/// random ids, no dates).
///
/// Every curve is a `<g class="curve" data-name="..." data-kind="line|markers|bars"
/// data-points="N">` holding one `<path>` of N vertices (line), N `<circle>`s (markers) or N
/// `<rect class="bar">`s (bars), so a DOM test can count curves and points; the plot's root is
/// `<svg class="plot" id="plot-NAME" data-curves="K">`.
#include <limits>
#include <string>
#include <string_view>
#include <vector>

namespace tmdfe::study::svg {

enum class Scale { linear, log };

struct Axis {
  std::string label{};
  Scale scale = Scale::linear;
  /// Range; NaN: from the data (extended to the outer ticks).
  double min = std::numeric_limits<double>::quiet_NaN();
  double max = std::numeric_limits<double>::quiet_NaN();
};

enum class Style { line, markers, line_markers };

struct Curve {
  std::string name{};
  std::vector<double> x{}, y{};  ///< same length; non-finite points (and y ≤ 0 on a log axis) skipped
  Style style = Style::line;
  int colour = -1;  ///< palette index; −1: the curve's position in the plot
  bool dashed = false;
};

/// A shaded vertical band (a speed range, a design band), labelled at its top.
struct Band {
  double from = 0, to = 0;
  std::string label{};
};

struct LinePlot {
  std::string name{};  ///< file stem and element id: [A-Za-z0-9_-] (others become '_')
  std::string title{};
  Axis x{}, y{};
  std::vector<Curve> curves{};
  std::vector<Band> bands{};
  int width = 960, height = 380;
};

struct BarGroup {
  std::string name{};            ///< legend entry
  std::vector<double> values{};  ///< one per category
  int colour = -1;
};

/// Grouped vertical bars: per category one bar per group; the value axis includes 0.
struct BarChart {
  std::string name{}, title{};
  std::vector<std::string> categories{};
  std::vector<BarGroup> groups{};
  Axis y{};  ///< linear only
  std::string x_label{};
  int width = 960, height = 340;
};

/// The SVG element (with xmlns, so the same text is a standalone file after an XML prolog).
std::string render(const LinePlot& plot);
std::string render(const BarChart& chart);

/// Ticks at multiples of a step 1, 2 or 5 × 10^k near (hi − lo)/target (Heckbert, "Nice
/// numbers for graph labels", Graphics Gems I, 1990); the first and last tick enclose
/// [lo, hi]. lo == hi gives a range around the value.
std::vector<double> linear_ticks(double lo, double hi, int target = 6);

/// Log-axis ticks for 0 < lo ≤ hi: the decades 10^k enclosing [lo, hi] when hi/lo ≥ 100,
/// else 1, 2 and 5 × 10^k enclosing it.
std::vector<double> log_ticks(double lo, double hi);

/// Text for XML content and attribute values: & < > " ' as entities; control characters
/// other than tab and newline (not allowed in XML 1.0) dropped.
std::string xml_escape(std::string_view text);

/// A tick label: shortest of %g at up to 6 digits ("0.5", "100", "1e-05" → "1e-05").
std::string tick_label(double v);

/// `name` with characters other than [A-Za-z0-9_-] replaced by '_' (file stems, ids).
std::string safe_name(std::string_view name);

/// The palette colour `i` (modulo its size), "#rrggbb".
const char* colour(int i);

}  // namespace tmdfe::study::svg
