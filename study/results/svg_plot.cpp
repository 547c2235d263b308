/// \file SVG line plots and bar charts (svg_plot.h says why hand-written).
#include "study/results/svg_plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace tmdfe::study::svg {

namespace {

constexpr const char* kFont = "DejaVu Sans, Helvetica, Arial, sans-serif";
constexpr double kLeft = 78, kRight = 18, kTop = 30, kBottom = 46, kLegendRow = 18;

/// Coordinates with one decimal: plenty at screen scale and fixed text run to run.
std::string px(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.1f", v);
  return std::string(b) == "-0.0" ? "0.0" : b;
}

/// Heckbert's nice number: 1, 2, 5 or 10 × 10^k nearest x.
double nice(double x) {
  const double e = std::floor(std::log10(x));
  const double f = x / std::pow(10.0, e);
  return (f < 1.5 ? 1 : f < 3 ? 2 : f < 7 ? 5 : 10) * std::pow(10.0, e);
}

/// Axis range and ticks of the values `v` (finite; positive on a log axis).
struct Mapped {
  double lo = 0, hi = 1;
  bool log = false;
  std::vector<double> ticks;
  double t(double v) const {
    return log ? (std::log10(v) - std::log10(lo)) / (std::log10(hi) - std::log10(lo))
               : (v - lo) / (hi - lo);
  }
};

Mapped map_axis(const Axis& a, std::vector<double> v) {
  Mapped m;
  m.log = a.scale == Scale::log;
  std::erase_if(v, [&](double x) { return !std::isfinite(x) || (m.log && x <= 0); });
  double lo = std::isfinite(a.min) ? a.min : v.empty() ? (m.log ? 1 : 0) : *std::ranges::min_element(v);
  double hi = std::isfinite(a.max) ? a.max : v.empty() ? (m.log ? 10 : 1) : *std::ranges::max_element(v);
  if (m.log) {
    lo = std::max(lo, 1e-300);
    hi = std::max(hi, lo);
  }
  m.ticks = m.log ? log_ticks(lo, hi) : linear_ticks(lo, hi);
  // A range the case gave stays; one from the data extends to the outer ticks.
  m.lo = std::isfinite(a.min) ? a.min : m.ticks.front();
  m.hi = std::isfinite(a.max) ? a.max : m.ticks.back();
  if (!(m.hi > m.lo)) m.hi = m.log ? m.lo * 10 : m.lo + 1;
  // ticks outside a given range dropped (within rounding of its ends)
  std::erase_if(m.ticks, [&](double x) { return m.t(x) < -1e-9 || m.t(x) > 1 + 1e-9; });
  return m;
}

/// "10<tspan>k</tspan>" for an exact decade on a log axis, else the plain label.
std::string tick_text(double v, bool log) {
  if (log) {
    const double e = std::round(std::log10(v));
    if (std::abs(v / std::pow(10.0, e) - 1) < 1e-9 && e != 0 && e != 1) {
      return "10<tspan dy=\"-5\" font-size=\"9\">" + tick_label(e) + "</tspan>";
    }
  }
  return tick_label(v);
}

std::string text(double x, double y, const std::string& body, const char* anchor,
                 const std::string& extra = "") {
  return "<text x=\"" + px(x) + "\" y=\"" + px(y) + "\" text-anchor=\"" + anchor + "\"" + extra +
         ">" + body + "</text>\n";
}

std::string svg_open(const std::string& name, int w, double h, std::size_t curves,
                     const std::string& title) {
  const std::string id = safe_name(name);
  return "<svg xmlns=\"http://www.w3.org/2000/svg\" class=\"plot\" id=\"plot-" + id +
         "\" data-curves=\"" + std::to_string(curves) + "\" width=\"" + std::to_string(w) +
         "\" height=\"" + px(h) + "\" viewBox=\"0 0 " + std::to_string(w) + " " + px(h) +
         "\" font-family=\"" + kFont + "\" font-size=\"12\">\n<title>" + xml_escape(title) +
         "</title>\n<rect width=\"100%\" height=\"100%\" fill=\"#ffffff\"/>\n" +
         text(w / 2.0, 18, "<tspan font-weight=\"bold\">" + xml_escape(title) + "</tspan>", "middle",
              " font-size=\"13\"");
}

/// Legend entries left to right in rows under the title; returns the rows used.
struct LegendEntry {
  std::string name;
  int colour;
  bool dashed, marker, box;
};
int legend_rows(const std::vector<LegendEntry>& e, double width) {
  int rows = e.empty() ? 0 : 1;
  double x = kLeft;
  for (const auto& le : e) {
    const double w = 40 + 7.3 * static_cast<double>(le.name.size());
    if (x + w > width - kRight && x > kLeft) ++rows, x = kLeft;
    x += w;
  }
  return rows;
}
std::string legend(const std::vector<LegendEntry>& e, double width) {
  std::string s = "<g class=\"legend\">\n";
  double x = kLeft, y = kTop + 4;
  for (const auto& le : e) {
    const double w = 40 + 7.3 * static_cast<double>(le.name.size());
    if (x + w > width - kRight && x > kLeft) x = kLeft, y += kLegendRow;
    const std::string c = colour(le.colour);
    if (le.box) {
      s += "<rect x=\"" + px(x) + "\" y=\"" + px(y - 4) + "\" width=\"22\" height=\"9\" fill=\"" + c + "\"/>\n";
    } else {
      s += "<line x1=\"" + px(x) + "\" y1=\"" + px(y) + "\" x2=\"" + px(x + 22) + "\" y2=\"" + px(y) +
           "\" stroke=\"" + c + "\" stroke-width=\"2\"" +
           (le.dashed ? " stroke-dasharray=\"6 3\"" : "") + "/>\n";
      if (le.marker) s += "<circle cx=\"" + px(x + 11) + "\" cy=\"" + px(y) + "\" r=\"3\" fill=\"" + c + "\"/>\n";
    }
    s += text(x + 27, y + 4, xml_escape(le.name), "start");
    x += w;
  }
  return s + "</g>\n";
}

struct Frame {
  double x0, y0, w, h;  // plot area: left, top, width, height
};

/// Grid lines, ticks and labels of one axis (horizontal: the x axis).
std::string axis_svg(const Mapped& m, const Frame& f, bool horizontal, const std::string& label) {
  std::string s = "<g class=\"axis\">\n";
  auto pos = [&](double v) { return horizontal ? f.x0 + m.t(v) * f.w : f.y0 + f.h - m.t(v) * f.h; };
  auto grid = [&](double p, const char* c) {
    s += horizontal ? "<line x1=\"" + px(p) + "\" y1=\"" + px(f.y0) + "\" x2=\"" + px(p) + "\" y2=\"" + px(f.y0 + f.h)
                    : "<line x1=\"" + px(f.x0) + "\" y1=\"" + px(p) + "\" x2=\"" + px(f.x0 + f.w) + "\" y2=\"" + px(p);
    s += std::string("\" stroke=\"") + c + "\" stroke-width=\"1\"/>\n";
  };
  if (m.log && m.ticks.size() >= 2 && m.ticks[1] / m.ticks[0] > 9.99) {
    for (double d = m.ticks.front(); d < m.hi; d *= 10)  // minor lines at 2..9 × 10^k
      for (int k = 2; k <= 9; ++k)
        if (d * k > m.lo && d * k < m.hi) grid(pos(d * k), "#f0f0f0");
  }
  for (double v : m.ticks) {
    const double p = pos(v);
    grid(p, "#dddddd");
    s += horizontal ? text(p, f.y0 + f.h + 16, tick_text(v, m.log), "middle")
                    : text(f.x0 - 6, p + 4, tick_text(v, m.log), "end");
  }
  s += horizontal ? text(f.x0 + f.w / 2, f.y0 + f.h + 36, xml_escape(label), "middle")
                  : text(16, f.y0 + f.h / 2, xml_escape(label), "middle",
                         " transform=\"rotate(-90 16 " + px(f.y0 + f.h / 2) + ")\"");
  return s + "</g>\n";
}

std::string curve_svg(const Curve& c, int index, const Mapped& mx, const Mapped& my, const Frame& f) {
  const std::string col = colour(c.colour >= 0 ? c.colour : index);
  std::string d, dots;
  int n = 0;
  bool pen = false;
  for (std::size_t i = 0; i < c.x.size() && i < c.y.size(); ++i) {
    const double x = c.x[i], y = c.y[i];
    if (!std::isfinite(x) || !std::isfinite(y) || (mx.log && x <= 0) || (my.log && y <= 0)) {
      pen = false;
      continue;
    }
    const std::string sx = px(f.x0 + mx.t(x) * f.w), sy = px(f.y0 + f.h - my.t(y) * f.h);
    d += (pen ? " L" : (d.empty() ? "M" : " M")) + sx + " " + sy;
    dots += "<circle cx=\"" + sx + "\" cy=\"" + sy + "\" r=\"3\" fill=\"" + col + "\"/>";
    pen = true;
    ++n;
  }
  const bool line = c.style != Style::markers;
  std::string s = "<g class=\"curve\" data-name=\"" + xml_escape(c.name) + "\" data-kind=\"" +
                  (line ? "line" : "markers") + "\" data-points=\"" + std::to_string(n) + "\">";
  if (line) {
    s += "<path d=\"" + d + "\" fill=\"none\" stroke=\"" + col + "\" stroke-width=\"1.8\"" +
         (c.dashed ? " stroke-dasharray=\"6 3\"" : "") + " stroke-linejoin=\"round\"/>";
  }
  if (c.style != Style::line) {
    if (line) s += "<g class=\"marks\">" + dots + "</g>";  // counted by the path, not twice
    else s += dots;
  }
  return s + "</g>\n";
}

}  // namespace

std::vector<double> linear_ticks(double lo, double hi, int target) {
  if (hi < lo) std::swap(lo, hi);
  if (hi - lo <= 1e-12 * std::max(std::abs(lo), std::abs(hi))) {
    const double pad = lo == 0 ? 1 : 0.5 * std::abs(lo);
    lo -= pad, hi += pad;
  }
  const double step = nice((hi - lo) / std::max(target, 1));
  const double k0 = std::floor(lo / step + 1e-9), k1 = std::ceil(hi / step - 1e-9);
  std::vector<double> t;
  for (double k = k0; k <= k1 + 0.5; ++k) t.push_back(k * step == 0 ? 0.0 : k * step);
  return t;
}

std::vector<double> log_ticks(double lo, double hi) {
  const double e0 = std::floor(std::log10(lo) + 1e-9), e1 = std::ceil(std::log10(hi) - 1e-9);
  std::vector<double> t;
  if (std::log10(hi / lo) >= 2) {
    for (double e = e0; e <= e1 + 0.5; ++e) t.push_back(std::pow(10.0, e));
    return t;
  }
  for (double e = e0 - 1; e <= e1 + 0.5; ++e) {
    for (double m : {1.0, 2.0, 5.0}) t.push_back(m * std::pow(10.0, e));
  }
  // keep the 1-2-5 ticks from the last one ≤ lo to the first one ≥ hi
  auto first = std::upper_bound(t.begin(), t.end(), lo * (1 + 1e-9));
  if (first != t.begin()) --first;
  auto last = std::lower_bound(t.begin(), t.end(), hi * (1 - 1e-9));
  if (last == t.end()) --last;
  return {first, last + 1};
}

std::string xml_escape(std::string_view in) {
  std::string s;
  s.reserve(in.size());
  for (char ch : in) {
    switch (ch) {
      case '&': s += "&amp;"; break;
      case '<': s += "&lt;"; break;
      case '>': s += "&gt;"; break;
      case '"': s += "&quot;"; break;
      case '\'': s += "&#39;"; break;
      default:
        if (static_cast<unsigned char>(ch) >= 0x20 || ch == '\t' || ch == '\n') s += ch;
    }
  }
  return s;
}

std::string tick_label(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.6g", v == 0 ? 0.0 : v);
  return b;
}

std::string safe_name(std::string_view name) {
  std::string s(name);
  for (char& ch : s) {
    const bool ok = (ch >= 'a' && ch <= 'z') || (ch >= 'A' && ch <= 'Z') || (ch >= '0' && ch <= '9') ||
                    ch == '_' || ch == '-';
    if (!ok) ch = '_';
  }
  return s;
}

const char* colour(int i) {
  // Okabe–Ito colour-blind-safe palette (black moved last), then two greys.
  static const char* const p[] = {"#0072B2", "#D55E00", "#009E73", "#CC79A7", "#E69F00",
                                  "#56B4E9", "#F0E442", "#000000", "#7f7f7f", "#b0b0b0"};
  constexpr int n = sizeof p / sizeof p[0];
  return p[((i % n) + n) % n];
}

std::string render(const LinePlot& plot) {
  std::vector<double> xs, ys;
  for (const Curve& c : plot.curves) {
    xs.insert(xs.end(), c.x.begin(), c.x.end());
    ys.insert(ys.end(), c.y.begin(), c.y.end());
  }
  for (const Band& b : plot.bands) xs.insert(xs.end(), {b.from, b.to});
  const Mapped mx = map_axis(plot.x, xs), my = map_axis(plot.y, ys);
  std::vector<LegendEntry> entries;
  for (std::size_t i = 0; i < plot.curves.size(); ++i) {
    const Curve& c = plot.curves[i];
    if (!c.name.empty()) {
      entries.push_back({c.name, c.colour >= 0 ? c.colour : static_cast<int>(i), c.dashed,
                         c.style != Style::line, false});
    }
  }
  const int rows = legend_rows(entries, plot.width);
  const double top = kTop + rows * kLegendRow + 6;
  const Frame f{kLeft, top, plot.width - kLeft - kRight, plot.height - kTop - kBottom};
  const std::string clip = "clip-" + safe_name(plot.name);
  std::string s = svg_open(plot.name, plot.width, f.y0 + f.h + kBottom, plot.curves.size(), plot.title);
  s += legend(entries, plot.width);
  s += "<defs><clipPath id=\"" + clip + "\"><rect x=\"" + px(f.x0) + "\" y=\"" + px(f.y0) +
       "\" width=\"" + px(f.w) + "\" height=\"" + px(f.h) + "\"/></clipPath></defs>\n";
  for (const Band& b : plot.bands) {
    const double a = f.x0 + std::clamp(mx.t(b.from), 0.0, 1.0) * f.w;
    const double e = f.x0 + std::clamp(mx.t(b.to), 0.0, 1.0) * f.w;
    s += "<rect class=\"band\" data-from=\"" + tick_label(b.from) + "\" data-to=\"" +
         tick_label(b.to) + "\" x=\"" + px(a) + "\" y=\"" + px(f.y0) + "\" width=\"" +
         px(std::max(e - a, 1.0)) + "\" height=\"" + px(f.h) + "\" fill=\"#f2c14e\" fill-opacity=\"0.25\"/>\n";
    s += text((a + e) / 2, f.y0 + 13, xml_escape(b.label), "middle", " fill=\"#7a5f12\" font-size=\"11\" stroke=\"#ffffff\" stroke-width=\"3\" paint-order=\"stroke\"");
  }
  s += axis_svg(mx, f, true, plot.x.label) + axis_svg(my, f, false, plot.y.label);
  s += "<g clip-path=\"url(#" + clip + ")\">\n";
  for (std::size_t i = 0; i < plot.curves.size(); ++i)
    s += curve_svg(plot.curves[i], static_cast<int>(i), mx, my, f);
  s += "</g>\n<rect x=\"" + px(f.x0) + "\" y=\"" + px(f.y0) + "\" width=\"" + px(f.w) + "\" height=\"" +
       px(f.h) + "\" fill=\"none\" stroke=\"#444444\"/>\n";
  return s + "</svg>\n";
}

std::string render(const BarChart& chart) {
  std::vector<double> vs{0.0};
  std::vector<LegendEntry> entries;
  for (std::size_t g = 0; g < chart.groups.size(); ++g) {
    const BarGroup& b = chart.groups[g];
    vs.insert(vs.end(), b.values.begin(), b.values.end());
    entries.push_back({b.name, b.colour >= 0 ? b.colour : static_cast<int>(g), false, false, true});
  }
  Axis ya = chart.y;
  ya.scale = Scale::linear;
  const Mapped my = map_axis(ya, vs);
  const int rows = legend_rows(entries, chart.width);
  std::size_t longest = 0;
  for (const auto& c : chart.categories) longest = std::max(longest, c.size());
  const double n_cat = static_cast<double>(std::max<std::size_t>(chart.categories.size(), 1));
  const double band = (chart.width - kLeft - kRight) / n_cat;
  const bool slanted = 6.6 * static_cast<double>(longest) > band - 4;
  const double below = slanted ? 6.0 * static_cast<double>(longest) * 0.7 : 0;
  const Frame f{kLeft, kTop + rows * kLegendRow + 6, chart.width - kLeft - kRight,
                chart.height - kTop - kBottom};
  std::string s = svg_open(chart.name, chart.width, f.y0 + f.h + kBottom + below,
                           chart.groups.size(), chart.title);
  s += legend(entries, chart.width) + axis_svg(my, f, false, chart.y.label);
  const double zero = f.y0 + f.h - my.t(0) * f.h;
  const double bw = band * 0.8 / static_cast<double>(std::max<std::size_t>(chart.groups.size(), 1));
  for (std::size_t g = 0; g < chart.groups.size(); ++g) {
    const BarGroup& b = chart.groups[g];
    s += "<g class=\"curve\" data-name=\"" + xml_escape(b.name) + "\" data-kind=\"bars\" data-points=\"" +
         std::to_string(b.values.size()) + "\" fill=\"" + colour(b.colour >= 0 ? b.colour : static_cast<int>(g)) + "\">";
    for (std::size_t k = 0; k < b.values.size(); ++k) {
      const double v = std::isfinite(b.values[k]) ? std::clamp(b.values[k], my.lo, my.hi) : 0.0;
      const double y = f.y0 + f.h - my.t(v) * f.h;
      s += "<rect class=\"bar\" data-value=\"" + tick_label(b.values[k]) + "\" x=\"" +
           px(f.x0 + band * (static_cast<double>(k) + 0.1) + bw * static_cast<double>(g)) + "\" y=\"" +
           px(std::min(y, zero)) + "\" width=\"" + px(bw) + "\" height=\"" + px(std::abs(zero - y)) + "\"/>";
    }
    s += "</g>\n";
  }
  for (std::size_t k = 0; k < chart.categories.size(); ++k) {
    const double x = f.x0 + band * (static_cast<double>(k) + 0.5);
    const std::string y = px(f.y0 + f.h + 15);
    s += slanted ? text(x, f.y0 + f.h + 15, xml_escape(chart.categories[k]), "end",
                        " transform=\"rotate(-35 " + px(x) + " " + y + ")\"")
                 : text(x, f.y0 + f.h + 15, xml_escape(chart.categories[k]), "middle");
  }
  s += text(f.x0 + f.w / 2, f.y0 + f.h + 36 + below, xml_escape(chart.x_label), "middle");
  s += "<line x1=\"" + px(f.x0) + "\" y1=\"" + px(zero) + "\" x2=\"" + px(f.x0 + f.w) + "\" y2=\"" +
       px(zero) + "\" stroke=\"#444444\"/>\n<rect x=\"" + px(f.x0) + "\" y=\"" + px(f.y0) +
       "\" width=\"" + px(f.w) + "\" height=\"" + px(f.h) + "\" fill=\"none\" stroke=\"#444444\"/>\n";
  return s + "</svg>\n";
}

}  // namespace tmdfe::study::svg
