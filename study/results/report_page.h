#pragma once
/// \file The HTML page of report.html being built: sections, tables, plots (kept for the
/// plots/NAME.svg files) and warnings (internal to study/results/).
#include <string>
#include <utility>
#include <vector>

#include "study/results/svg_plot.h"

namespace tmdfe::study::detail {

/// Escaped text for HTML content or attributes.
inline std::string esc(const std::string& s) { return svg::xml_escape(s); }

/// `v` with `digits` significant digits ("—" for NaN).
std::string num(double v, int digits = 4);

class ReportPage {
 public:
  /// A section heading (h2) listed in the contents; `id` made safe.
  void section(const std::string& id, const std::string& title, const std::string& type);
  void subheading(const std::string& title);
  /// A paragraph of already escaped HTML.
  void paragraph(const std::string& html);
  /// A table; cells are plain text (escaped here). Columns from the second on, numeric,
  /// are right-aligned.
  void table(const std::vector<std::string>& header,
             const std::vector<std::vector<std::string>>& rows, const std::string& caption = "");
  /// The plot inline in a figure with `caption`, and kept for plots/NAME.svg.
  void plot(const svg::LinePlot& p, const std::string& caption);
  void plot(const svg::BarChart& b, const std::string& caption);
  /// A warning line, shown in the warnings box at the top (prefixed by `analysis`).
  void warning(const std::string& analysis, const std::string& text);

  /// The whole page: title, contents, warnings, then the sections in the order added.
  std::string html(const std::string& title, const std::string& subtitle) const;
  /// (file stem, SVG text) of every plot, in page order.
  const std::vector<std::pair<std::string, std::string>>& plots() const { return plots_; }

 private:
  void figure(const std::string& name, std::string svg_text, const std::string& caption);
  std::string body_;
  std::vector<std::pair<std::string, std::string>> toc_;  // id, title
  std::vector<std::string> warnings_;
  std::vector<std::pair<std::string, std::string>> plots_;
};

}  // namespace tmdfe::study::detail
