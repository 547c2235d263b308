/// \file report.html: the page head, model summary, modal, harmonic and static sections, the
/// bar absorbers, and the files (the other analyses' sections are in report_sections.cpp).
#include "study/results/write_report.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>

#include "common/format.h"

namespace tmdfe::study::detail {

namespace {

const char* unit_of(OutputDef::Quantity q, int direction) {
  const bool rot = direction >= 3;
  switch (q) {
    case OutputDef::Quantity::displacement: return rot ? "rad" : "m";
    case OutputDef::Quantity::velocity: return rot ? "rad/s" : "m/s";
    case OutputDef::Quantity::acceleration: return rot ? "rad/s²" : "m/s²";
  }
  return "";
}

const char* quantity_of(OutputDef::Quantity q) {
  switch (q) {
    case OutputDef::Quantity::displacement: return "displacement";
    case OutputDef::Quantity::velocity: return "velocity";
    case OutputDef::Quantity::acceleration: return "acceleration";
  }
  return "";
}

void report_model(const Case& c, const BuiltModel& m, const System& s, ReportPage& page) {
  page.section("model", "Model", "");
  const auto& md = m.model;
  page.table({"quantity", "value"},
             {{"nodes", std::to_string(md.mesh.n_nodes())},
              {"beam elements", std::to_string(md.beams.size())},
              {"shell elements", std::to_string(md.shells.size())},
              {"springs / mounts", std::to_string(md.springs.size())},
              {"point masses", std::to_string(md.masses.size())},
              {"rigid links", std::to_string(md.links.size())},
              {"DOFs (free)", std::to_string(s.constraints.n_full()) + " (" +
                                  std::to_string(s.constraints.n_reduced()) + ")"},
              {"total mass (kg)", num(s.mass.mass, 6)},
              {"centre of mass (m)", num(s.mass.centre(0)) + ", " + num(s.mass.centre(1)) + ", " +
                                         num(s.mass.centre(2))},
              {"absorbers in the case", std::to_string(c.absorbers.size())},
              {"analyses", std::to_string(c.analyses.size())}});
}

void report_modal(const RunResults& r, const System& s, ReportPage& page) {
  for (const ModalRun& run : r.modal) {
    const auto& res = run.result;
    page.section(run.name, "Modes: " + run.name, "modal");
    for (const auto& w : run.warnings) page.warning(run.name, w);
    page.paragraph(std::to_string(res.eigenvalues.size()) + " modes by " + esc(res.method) +
                   ". Sturm check: " + std::to_string(res.sturm_count) +
                   " eigenvalues below the shift, " + std::to_string(res.sturm_expected) +
                   " computed " + (res.sturm_count == res.sturm_expected
                                       ? "<span class=\"good\">(passed)</span>"
                                       : "<span class=\"bad\">(failed)</span>") +
                   "; largest relative residual " +
                   num(res.relative_residuals.size() ? res.relative_residuals.maxCoeff() : 0.0, 3) +
                   ", M-orthonormality error " + num(run.orthogonality_error, 3) + ".");
    svg::BarChart bars{.name = run.name + "_effective_mass", .title = "Effective mass per mode",
                       .categories = {}, .groups = {}, .y = {.label = "fraction of free mass (%)"},
                       .x_label = "mode (frequency)"};
    std::vector<std::vector<std::string>> rows;
    for (int d = 0; d < 6; ++d) bars.groups.push_back({direction_name(d), {}, d});
    for (Index i = 0; i < res.eigenvalues.size(); ++i) {
      std::vector<std::string> row{std::to_string(i + 1), num(res.frequencies_hz(i), 5)};
      bars.categories.push_back(std::to_string(i + 1) + ": " + num(res.frequencies_hz(i), 3) + " Hz");
      for (int d = 0; d < 6; ++d) {
        const double ref = s.mass.free_mass(d);
        const double pct = ref > 0 ? 100.0 * run.effective_mass(i, d) / ref : 0.0;
        bars.groups[static_cast<std::size_t>(d)].values.push_back(pct);
        row.push_back(format_number(pct, "%.1f"));
      }
      const bool rigid = static_cast<std::size_t>(i) < run.rigid_body.size() &&
                         run.rigid_body[static_cast<std::size_t>(i)];
      row.push_back(rigid ? "rigid body" : "");
      rows.push_back(row);
    }
    page.table({"mode", "frequency (Hz)", "x %", "y %", "z %", "rx %", "ry %", "rz %", ""}, rows,
               "Effective mass as a percentage of the free mass per direction (about the centre "
               "of mass)");
    page.plot(bars, "Effective mass fractions of " + run.name + " (modes_csv has the values).");
  }
}

void report_harmonic(const RunResults& r, ReportPage& page) {
  const std::vector<svg::Band> bands = design_bands(r);
  for (const HarmonicRun& run : r.harmonic) {
    if (run.frequencies_hz.empty()) continue;
    page.section(run.name, "Frequency response: " + run.name, "harmonic");
    for (const auto& w : run.warnings) page.warning(run.name, w);
    page.paragraph("Method " + esc(run.method) + " (" + esc(run.method_reason) + "); " +
                   std::to_string(run.frequencies_hz.size()) + " frequencies " +
                   num(run.frequencies_hz.front()) + "–" + num(run.frequencies_hz.back()) + " Hz" +
                   (run.spin_hz > 0 ? "; rotor spinning at " + num(run.spin_hz) + " Hz" : "") + ".");
    std::string unit = run.channels.empty() ? "" : unit_of(run.channels[0].quantity, run.channels[0].direction);
    for (const auto& ch : run.channels)
      if (unit_of(ch.quantity, ch.direction) != unit) unit = "SI";
    svg::LinePlot mag{.name = run.name + "_magnitude", .title = "Response magnitude",
                      .x = {.label = "frequency (Hz)"},
                      .y = {.label = "|response| (" + unit + ")", .scale = svg::Scale::log}};
    svg::LinePlot phase{.name = run.name + "_phase", .title = "Response phase",
                        .x = {.label = "frequency (Hz)"},
                        .y = {.label = "phase (°)", .scale = svg::Scale::linear, .min = -180, .max = 180}};
    mag.bands = phase.bands = bands;
    std::vector<std::vector<std::string>> rows;
    for (const HarmonicChannel& ch : run.channels) {
      const std::string label = ch.point + "." + direction_name(ch.direction);
      svg::Curve cm{.name = label, .x = run.frequencies_hz, .y = {}}, cp = cm;
      for (const Complex& v : ch.values) {
        cm.y.push_back(std::abs(v));
        cp.y.push_back(std::arg(v) * 180.0 / std::numbers::pi);
      }
      mag.curves.push_back(std::move(cm));
      phase.curves.push_back(std::move(cp));
      rows.push_back({label, quantity_of(ch.quantity), unit_of(ch.quantity, ch.direction),
                      num(ch.peak_hz), num(ch.peak), ch.rms_band >= 0 ? num(ch.rms_band) : ""});
    }
    page.table({"output", "quantity", "unit", "peak at (Hz)", "peak |value|", "band RMS"}, rows);
    const std::string shaded = bands.empty() ? "" : " Shaded: the design speed range.";
    page.plot(mag, "Magnitude of each output of " + run.name + "." + shaded);
    page.plot(phase, "Phase of each output of " + run.name + " (to the load phase)." + shaded);
  }
}

void report_static(const RunResults& r, ReportPage& page) {
  for (const StaticRun& run : r.statics) {
    page.section(run.name, "Static: " + run.name, "static");
    page.paragraph("Largest displacement " + num(run.max_displacement) + " m at node " +
                   esc(run.max_displacement_node) + "; equilibrium error " +
                   num(run.equilibrium_error, 3) + ".");
    std::vector<std::vector<std::string>> rows;
    for (const StaticOutput& o : run.outputs)
      rows.push_back({o.point + "." + direction_name(o.direction), num(o.value, 6), o.direction < 3 ? "m" : "rad"});
    if (!rows.empty()) page.table({"output", "value", "unit"}, rows);
  }
}

void report_bars(const RunResults& r, ReportPage& page) {
  if (r.bars.empty()) return;
  page.section("bar_absorbers", "Bar absorbers as built", "");
  std::vector<std::vector<std::string>> rows;
  for (const BarReport& b : r.bars) {
    rows.push_back({b.name, num(b.spec.length * 1e3), num(b.estimates.tip_mass, 4),
                    num(b.estimates.formula_hz_y), num(b.estimates.rayleigh_hz_y),
                    num(b.fe.bending_y), num(b.fe.bending_z), num(b.fe.torsion)});
  }
  page.table({"bar", "length (mm)", "tip mass (kg)", "formula y (Hz)", "Rayleigh y (Hz)",
              "FE bending y (Hz)", "FE bending z (Hz)", "FE torsion (Hz)"},
             rows, "Clamped on a rigid base: the study's formula, Rayleigh's estimate and the FE bar");
}

void write_text(const std::filesystem::path& p, const std::string& text) {
  std::ofstream f(p, std::ios::binary);
  f << text;
  f.close();
  if (!f) throw std::runtime_error("error writing " + p.filename().string());
}

}  // namespace

std::vector<svg::Band> design_bands(const RunResults& r) {
  std::vector<svg::Band> bands;
  for (const OptimiseRun& o : r.optimise) {
    if (o.frequencies_hz.empty()) continue;
    const auto [lo, hi] = std::ranges::minmax(o.frequencies_hz);
    bands.push_back({lo, hi, o.nominal_speed_hz ? "speed range (" + o.name + ")" : o.name + " band"});
  }
  return bands;
}

void write_report(const Case& c, const BuiltModel& m, const System& s, const RunResults& r,
                  AtomicOutput& out, std::vector<std::string>& names) {
  ReportPage page;
  report_model(c, m, s, page);
  report_modal(r, s, page);
  report_harmonic(r, page);
  report_static(r, page);
  report_measure(r, page);
  report_optimise(r, page);
  report_bars(r, page);
  report_update(r, page);
  report_sensitivity(r, page);
  report_campbell(r, page);
  const std::string subtitle = "case <code>" + esc(c.file) + "</code> · tmdfe " + TMDFE_VERSION +
                               " · SI units (m, kg, s, N, rad) · tables and plots of "
                               "<code>results.json</code>";
  write_text(out.path("report.html"), page.html(c.title.empty() ? c.file : c.title, subtitle));
  names.push_back("report.html");
  if (page.plots().empty()) return;
  std::filesystem::create_directories(out.path("plots"));
  for (const auto& [name, text] : page.plots()) {
    const std::string file = "plots/" + name + ".svg";
    write_text(out.path(file), "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n" + text);
    names.push_back(file);
  }
}

}  // namespace tmdfe::study::detail
