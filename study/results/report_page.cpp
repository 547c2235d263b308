/// \file report.html's page: layout, style sheet (inline: the page needs no other file),
/// tables and figures.
#include "study/results/report_page.h"

#include <cmath>

#include "common/format.h"

namespace tmdfe::study::detail {

namespace {

constexpr const char* kStyle = R"css(
:root { --ink: #1d2630; --muted: #5b6672; --rule: #d5dae0; --head: #24313f; --accent: #0072B2; }
* { box-sizing: border-box; }
body { margin: 0; font: 14px/1.45 "DejaVu Sans", Helvetica, Arial, sans-serif; color: var(--ink);
       background: #f4f6f8; }
header { background: var(--head); color: #fff; padding: 18px 32px 14px; }
header h1 { margin: 0 0 4px; font-size: 21px; font-weight: 600; }
header .meta { color: #c5ced8; font-size: 12.5px; }
nav { background: #fff; border-bottom: 1px solid var(--rule); padding: 8px 32px; font-size: 13px; }
nav a { color: var(--accent); text-decoration: none; margin-right: 16px; white-space: nowrap; }
nav a span { color: var(--muted); font-size: 11px; }
main { max-width: 1120px; margin: 0 auto; padding: 16px 24px 40px; }
section { background: #fff; border: 1px solid var(--rule); border-radius: 3px; margin: 16px 0;
          padding: 4px 22px 16px; }
h2 { font-size: 17px; margin: 14px 0 8px; padding-bottom: 6px; border-bottom: 2px solid var(--accent); }
h2 .type { font-weight: normal; color: var(--muted); font-size: 13px; margin-left: 8px; }
h3 { font-size: 14.5px; margin: 16px 0 6px; color: var(--head); }
p { margin: 6px 0; }
table { border-collapse: collapse; margin: 6px 0 10px; font-size: 12.5px;
        font-variant-numeric: tabular-nums; }
caption { caption-side: top; text-align: left; color: var(--muted); padding-bottom: 3px; }
th, td { border: 1px solid var(--rule); padding: 3px 9px; }
th { background: #eef1f4; font-weight: 600; text-align: left; }
td.n { text-align: right; white-space: nowrap; }
tbody tr:nth-child(even) { background: #fafbfc; }
figure { margin: 10px 0 14px; }
figure svg { max-width: 100%; height: auto; border: 1px solid var(--rule); }
figcaption { color: var(--muted); font-size: 12.5px; margin-top: 3px; }
.warnings { border-left: 4px solid #d55e00; background: #fff6ef; }
.warnings li { margin: 3px 0; }
.ok { border-left: 4px solid #009e73; background: #f1fbf7; }
.note { color: var(--muted); font-size: 12.5px; }
.bad { color: #b0300b; font-weight: 600; }
.good { color: #007a55; font-weight: 600; }
@media print { body { background: #fff; } section { border: none; } nav { display: none; } }
)css";

bool numeric(const std::string& s) {
  if (s.empty()) return false;
  for (char c : s)
    if (!((c >= '0' && c <= '9') || c == '.' || c == '-' || c == '+' || c == 'e' || c == '%' ||
          c == ' ' || c == ',' || c == 'E'))
      return false;
  return true;
}

}  // namespace

std::string num(double v, int digits) {
  if (std::isnan(v)) return "—";
  if (std::isinf(v)) return v > 0 ? "∞" : "−∞";
  return format_number(v == 0 ? 0.0 : v, digits);
}

void ReportPage::section(const std::string& id, const std::string& title, const std::string& type) {
  if (!body_.empty()) body_ += "</section>\n";
  const std::string sid = svg::safe_name(id);
  body_ += "<section id=\"" + sid + "\">\n<h2>" + esc(title) +
           (type.empty() ? "" : "<span class=\"type\">" + esc(type) + "</span>") + "</h2>\n";
  toc_.emplace_back(sid, title);
}

void ReportPage::subheading(const std::string& title) { body_ += "<h3>" + esc(title) + "</h3>\n"; }

void ReportPage::paragraph(const std::string& html) { body_ += "<p>" + html + "</p>\n"; }

void ReportPage::table(const std::vector<std::string>& header,
                       const std::vector<std::vector<std::string>>& rows,
                       const std::string& caption) {
  std::string t = "<table>\n";
  if (!caption.empty()) t += "<caption>" + esc(caption) + "</caption>\n";
  t += "<thead><tr>";
  for (const auto& h : header) t += "<th>" + esc(h) + "</th>";
  t += "</tr></thead>\n<tbody>\n";
  for (const auto& r : rows) {
    t += "<tr>";
    for (std::size_t i = 0; i < r.size(); ++i)
      t += (i > 0 && numeric(r[i]) ? "<td class=\"n\">" : "<td>") + esc(r[i]) + "</td>";
    t += "</tr>\n";
  }
  body_ += t + "</tbody>\n</table>\n";
}

void ReportPage::figure(const std::string& name, std::string svg_text, const std::string& caption) {
  body_ += "<figure>\n" + svg_text + "<figcaption>" + esc(caption) + " <a href=\"plots/" +
           svg::safe_name(name) + ".svg\">SVG</a></figcaption>\n</figure>\n";
  plots_.emplace_back(svg::safe_name(name), std::move(svg_text));
}

void ReportPage::plot(const svg::LinePlot& p, const std::string& caption) {
  figure(p.name, svg::render(p), caption);
}

void ReportPage::plot(const svg::BarChart& b, const std::string& caption) {
  figure(b.name, svg::render(b), caption);
}

void ReportPage::warning(const std::string& analysis, const std::string& text) {
  // The analyses' lines often start "NAME: warning: " already (as tmdfe run prints them).
  std::string t = text;
  for (const std::string& prefix : {analysis + ": ", std::string("warning: ")})
    if (!prefix.empty() && t.rfind(prefix, 0) == 0) t.erase(0, prefix.size());
  warnings_.push_back(analysis.empty() ? t : analysis + ": " + t);
}

std::string ReportPage::html(const std::string& title, const std::string& subtitle) const {
  std::string h = "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
                  "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n"
                  "<title>" + esc(title) + " — tmdfe report</title>\n<style>" + kStyle +
                  "</style>\n</head>\n<body>\n<header><h1>" + esc(title) + "</h1><div class=\"meta\">" +
                  subtitle + "</div></header>\n<nav>";
  h += "<a href=\"#warnings\">Warnings <span>(" + std::to_string(warnings_.size()) + ")</span></a>";
  for (const auto& [id, t] : toc_) h += "<a href=\"#" + id + "\">" + esc(t) + "</a>";
  h += "</nav>\n<main>\n";
  if (warnings_.empty()) {
    h += "<section id=\"warnings\" class=\"ok\"><h2>Warnings</h2><p>None: every self-check of "
         "every analysis is within its tolerance.</p></section>\n";
  } else {
    h += "<section id=\"warnings\" class=\"warnings\"><h2>Warnings (" +
         std::to_string(warnings_.size()) + ")</h2>\n<ul>\n";
    for (const auto& w : warnings_) h += "<li>" + esc(w) + "</li>\n";
    h += "</ul></section>\n";
  }
  h += body_;
  if (!body_.empty()) h += "</section>\n";
  return h + "</main>\n</body>\n</html>\n";
}

}  // namespace tmdfe::study::detail
