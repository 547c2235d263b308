/// \file report.html sections of the optimise, update, sensitivity, Campbell and measurement
/// analyses.
#include <algorithm>
#include <cmath>
#include <numbers>

#include "common/format.h"
#include "study/results/write_report.h"

namespace tmdfe::study::detail {

namespace {

std::string pct(double v) { return format_number(v, "%.1f"); }

void optimise_tables(const OptimiseRun& o, ReportPage& page) {
  const optimise::DesignResult& res = o.runs.front().result;
  std::vector<std::vector<std::string>> vars;
  for (std::size_t i = 0; i < o.variables.size(); ++i) {
    const Index k = static_cast<Index>(i);
    vars.push_back({o.variables[i], o.units[i], num(o.start(k), 5),
                    k < res.design.size() ? num(res.design(k), 5) : ""});
  }
  page.table({"variable", "unit", "start", "design"}, vars, "Design variables");
  std::vector<std::vector<std::string>> rows;
  for (const DesignTableRow& t : o.table) {
    rows.push_back({t.absorber, t.direction, num(t.mass, 4), num(t.f_hz, 5), num(t.zeta, 3),
                    t.length_fe > 0 ? num(1e3 * t.length_fe, 4) : "", num(1e3 * t.relative_amplitude, 3),
                    num(1e-6 * t.root_stress, 3)});
  }
  page.table({"absorber", "direction", "mass (kg)", "f (Hz)", "ζ", "length (mm)",
              "stroke (mm)", "root stress (MPa)"},
             rows, "Designed absorbers; added mass " + num(o.added_mass, 4) + " kg");
  std::vector<std::vector<std::string>> bind;
  for (const optimise::BindingEntry& b : res.binding) {
    bind.push_back({b.name, b.kind, num(b.value, 5), num(b.bound, 5), num(b.slack, 3),
                    num(b.multiplier, 3)});
  }
  if (bind.empty()) {
    page.paragraph("No constraint or bound is binding at the design.");
  } else {
    page.table({"binding constraint or bound", "side", "value", "bound", "slack", "multiplier"},
               bind, "Binding at the design: relaxing a bound by δ lowers the objective by about "
                     "multiplier·δ");
  }
}

void optimise_channels(const OptimiseRun& o, const std::vector<svg::Band>& bands, ReportPage& page) {
  std::vector<std::vector<std::string>> rows;
  svg::LinePlot p{.name = o.name + "_design_grid", .title = "Response at the design frequencies",
                  .x = {.label = "frequency (Hz)"},
                  .y = {.label = "|displacement| (m)", .scale = svg::Scale::log}};
  p.bands = bands;
  for (std::size_t i = 0; i < o.channels.size(); ++i) {
    const OptimiseChannel& ch = o.channels[i];
    const std::string label = ch.point + "." + direction_name(ch.direction);
    const int col = static_cast<int>(i);
    p.curves.push_back({.name = label + " before", .x = o.frequencies_hz, .y = ch.before,
                        .style = svg::Style::line_markers, .colour = col, .dashed = true});
    p.curves.push_back({.name = label + " after", .x = o.frequencies_hz, .y = ch.after,
                        .style = svg::Style::line_markers, .colour = col, .dashed = false});
    rows.push_back({label, num(ch.before_rms), num(ch.after_rms), pct(ch.reduction_percent)});
  }
  page.table({"output", "RMS before (m)", "RMS after (m)", "reduction %"}, rows,
             "Outputs over the design frequencies, without the designed absorbers and with them");
  page.plot(p, "Before (dashed) and after (solid) at the design grid of " + o.name + ".");
  if (!o.robustness || o.robustness->before.empty()) return;
  const RobustnessCheck& rc = *o.robustness;
  svg::LinePlot q{.name = o.name + "_robustness", .title = "Between the grid points: nominal model",
                  .x = {.label = "frequency (Hz)"},
                  .y = {.label = "|displacement| (m)", .scale = svg::Scale::log}};
  q.bands = bands;
  for (std::size_t k = 0; k < rc.outputs.size(); ++k) {
    std::vector<double> b, a;
    for (Index f = 0; f < rc.before[0].cols(); ++f) {
      b.push_back(rc.before[0](static_cast<Index>(k), f));
      a.push_back(rc.after[0](static_cast<Index>(k), f));
    }
    q.curves.push_back({.name = rc.outputs[k] + " before", .x = rc.frequencies_hz, .y = b,
                        .style = svg::Style::line, .colour = static_cast<int>(k), .dashed = true});
    q.curves.push_back({.name = rc.outputs[k] + " after", .x = rc.frequencies_hz, .y = a,
                        .style = svg::Style::line, .colour = static_cast<int>(k), .dashed = false});
  }
  page.plot(q, "Fine grid over the design band, before (dashed) and after (solid). Worst |y| " +
                   num(rc.worst_before) + " → " + num(rc.worst_after) + " m over " +
                   std::to_string(rc.scenarios.size()) + " scenarios; largest after/before " +
                   num(rc.worst_ratio) + " at " + num(rc.worst_ratio_hz) + " Hz (" +
                   rc.worst_ratio_scenario + ")" +
                   (rc.never_amplifies ? ": never amplifies." : ": AMPLIFIES somewhere."));
}

void optimise_variants(const OptimiseRun& o, ReportPage& page) {
  if (o.placement) {
    std::vector<std::vector<std::string>> rows;
    for (const PlacementCandidate& c : o.placement->ranking)
      rows.push_back({c.absorber, c.point, num(c.rms), c.chosen ? "chosen" : ""});
    for (const PlacementCombination& c : o.placement->combinations)
      rows.push_back({"", join(c.points), std::isfinite(c.objective) ? num(c.objective) : c.message,
                      c.chosen ? "chosen" : ""});
    page.table({"absorber", "candidate", o.placement->rule == "rank" ? "baseline RMS (m)" : "objective", ""},
               rows, "Placement (" + o.placement->rule + ")");
  }
  if (o.reduction) {
    const ReductionReport& r = *o.reduction;
    page.paragraph("Designed on a Craig–Bampton model: " + std::to_string(r.n_full_dofs) + " → " +
                   std::to_string(r.n_boundary + r.n_modes) + " DOF (" + std::to_string(r.n_boundary) +
                   " boundary + " + std::to_string(r.n_modes) + " modes up to " +
                   num(r.highest_interface_mode_hz) + " Hz); FRF error against the full model " +
                   num(r.frf_error_percent, 3) + " % (" +
                   (r.frf_within_tolerance ? "<span class=\"good\">within 1 %</span>"
                                           : "<span class=\"bad\">above 1 %</span>") +
                   "); objective reduced " + num(r.objective_reduced) + ", full " +
                   num(r.objective_full) + ".");
  }
  if (o.rigid) {
    std::vector<std::vector<std::string>> rows;
    for (const RigidComparisonRow& r : o.rigid->rows)
      rows.push_back({r.output, pct(r.rigid_on_rigid), pct(r.rigid_on_flexible), pct(r.flexible_on_flexible)});
    page.table({"output", "rigid design on rigid frame %", "rigid design on flexible frame %",
                "flexible design on flexible frame %"},
               rows, "RMS reduction of the rigid-frame design and the flexible-frame design");
  }
  std::vector<std::vector<std::string>> starts;
  for (const OptimiseStart& s : o.starts)
    starts.push_back({s.label, s.status, num(s.start_objective), num(s.objective),
                      std::to_string(s.iterations), s.chosen ? "chosen" : ""});
  if (!starts.empty())
    page.table({"start", "status", "objective at start", "objective at end", "iterations", ""}, starts,
               "Optimiser starts");
}

void curve_spectrum(svg::LinePlot& p, const Vector& f, const Matrix& v, Index col,
                    const std::string& name, int colour, bool dashed) {
  svg::Curve c{.name = name, .x = {}, .y = {}, .style = svg::Style::line, .colour = colour, .dashed = dashed};
  for (Index k = 0; k < f.size(); ++k) {
    c.x.push_back(f(k));
    c.y.push_back(v(k, col));
  }
  p.curves.push_back(std::move(c));
}

}  // namespace

void report_optimise(const RunResults& r, ReportPage& page) {
  const std::vector<svg::Band> bands = design_bands(r);
  for (const OptimiseRun& o : r.optimise) {
    if (o.runs.empty()) continue;  // no design: the run stopped with a NumericalError
    page.section(o.name, "Absorber design: " + o.name, "optimise");
    for (const auto& w : o.warnings) page.warning(o.name, w);
    for (const auto& m : o.runs)
      for (const auto& w : m.result.warnings) page.warning(o.name + " (" + m.method + ")", w);
    page.paragraph("Objective <b>" + esc(o.objective) + "</b> over " +
                   std::to_string(o.frequencies_hz.size()) + " frequencies" +
                   (o.nominal_speed_hz ? " around the nominal speed " + num(*o.nominal_speed_hz) + " Hz" : "") +
                   (o.scenario_names.empty() ? "" : ", in " + std::to_string(o.scenario_names.size() + 1) +
                                                        " scenarios") +
                   ": without the absorbers " + num(o.objective_before) + ", at the start " +
                   num(o.objective_start) + ", at the design <b>" + num(o.objective_after) + "</b> (" +
                   esc(o.runs.front().method) + ", " + esc(o.runs.front().result.message) + ").");
    optimise_tables(o, page);
    optimise_channels(o, bands, page);
    optimise_variants(o, page);
  }
}

void report_update(const RunResults& r, ReportPage& page) {
  for (const UpdateRun& u : r.updates) {
    page.section(u.name, "Model updating: " + u.name, "update");
    page.paragraph(std::string("Every target within ") + num(u.tolerance_percent) + " %: " +
                   (u.matched ? "<span class=\"good\">yes</span>" : "<span class=\"bad\">no</span>") + ".");
    std::vector<std::vector<std::string>> rows;
    for (std::size_t i = 0; i < u.parameters.size(); ++i)
      rows.push_back({u.definitions[i], u.units[i], num(u.lower(static_cast<Index>(i))),
                      num(u.upper(static_cast<Index>(i)))});
    page.table({"parameter", "unit", "lower", "upper"}, rows, "Parameters (values in the snippet file)");
  }
}

void report_sensitivity(const RunResults& r, ReportPage& page) {
  for (const SensitivityRun& s : r.sensitivity) {
    page.section(s.name, "Sensitivities: " + s.name, "sensitivity");
    for (const auto& w : s.warnings) page.warning(s.name, w);
    svg::BarChart b{.name = s.name + "_normalised", .title = "Normalised sensitivities (p/f) ∂f/∂p",
                    .categories = {}, .groups = {}, .y = {.label = "(p/f) ∂f/∂p"}, .x_label = "mode (frequency)"};
    for (Index i = 0; i < s.frequencies_hz.size(); ++i)
      b.categories.push_back(std::to_string(i + 1) + ": " + num(s.frequencies_hz(i), 3) + " Hz");
    std::vector<std::string> header{"mode", "f (Hz)"};
    for (std::size_t p = 0; p < s.parameters.size(); ++p) {
      svg::BarGroup g{s.parameters[p], {}, static_cast<int>(p)};
      for (Index i = 0; i < s.normalised.rows(); ++i) g.values.push_back(s.normalised(i, static_cast<Index>(p)));
      b.groups.push_back(std::move(g));
      header.push_back(s.parameters[p]);
    }
    std::vector<std::vector<std::string>> rows;
    for (Index i = 0; i < s.normalised.rows(); ++i) {
      std::vector<std::string> row{std::to_string(i + 1), num(s.frequencies_hz(i), 5)};
      for (Index p = 0; p < s.normalised.cols(); ++p) row.push_back(format_number(s.normalised(i, p), "%.3f"));
      rows.push_back(row);
    }
    page.plot(b, "A value of 0.5 means +1 % in the parameter raises the mode's frequency by 0.5 %.");
    page.table(header, rows, "Normalised sensitivities (the CSV file has the raw ∂f/∂p)");
  }
}

void report_campbell(const RunResults& r, ReportPage& page) {
  for (const CampbellRun& c : r.campbell) {
    page.section(c.name, "Campbell diagram: " + c.name, "campbell");
    for (const auto& w : c.warnings) page.warning(c.name, w);
    svg::LinePlot p{.name = c.name + "_campbell", .title = "Campbell diagram (rotor " + c.rotor_body + ")",
                    .x = {.label = "spin speed (Hz)"}, .y = {.label = "damped natural frequency (Hz)"}};
    for (std::size_t i = 0; i < c.curves.size(); ++i) {
      const CampbellCurve& k = c.curves[i];
      const bool fw = std::count(k.whirl.begin(), k.whirl.end(), 1) >= std::count(k.whirl.begin(), k.whirl.end(), -1);
      p.curves.push_back({.name = "mode " + std::to_string(i + 1) + (fw ? " (fw)" : " (bw)"), .x = c.speeds_hz,
                          .y = k.frequency_hz, .style = svg::Style::line, .colour = static_cast<int>(i % 7),
                          .dashed = !fw});
    }
    double top = 0;
    for (const auto& k : c.curves)
      for (double f : k.frequency_hz) top = std::max(top, f);
    for (double order : c.orders) {
      if (c.speeds_hz.empty()) break;
      svg::Curve line{.name = num(order) + "× speed", .x = {}, .y = {}, .style = svg::Style::line, .colour = 8,
                      .dashed = true};
      for (double v : {c.speeds_hz.front(), c.speeds_hz.back()}) line.x.push_back(v), line.y.push_back(order * v);
      p.curves.push_back(std::move(line));
    }
    p.y.max = top > 0 ? svg::linear_ticks(0, top).back() : std::numeric_limits<double>::quiet_NaN();
    p.y.min = 0;
    svg::Curve crit{.name = "critical speeds", .x = {}, .y = {}, .style = svg::Style::markers, .colour = 7};
    std::vector<std::vector<std::string>> rows;
    for (const CriticalSpeed& x : c.critical_speeds) {
      crit.x.push_back(x.speed_hz);
      crit.y.push_back(x.frequency_hz);
      rows.push_back({num(x.order), std::to_string(x.mode + 1), num(x.speed_hz, 5), num(60 * x.speed_hz, 5),
                      num(x.damping_ratio, 3), whirl_name(x.whirl)});
    }
    p.curves.push_back(std::move(crit));
    page.plot(p, "Modes over the spin speed (dashed: backward whirl), the excitation orders (grey) and "
                 "the critical speeds (black dots).");
    page.table({"order", "mode", "speed (Hz)", "speed (rpm)", "ζ", "whirl"}, rows, "Critical speeds");
  }
}

namespace {

void report_identify(const IdentifyRun& id, ReportPage& page) {
  page.section(id.name, "Force identification: " + id.name, "identify");
  svg::LinePlot p{.name = id.name + "_loads", .title = "Identified load spectrum at " + id.point,
                  .x = {.label = "frequency (Hz)"}, .y = {.label = "|F| (N, N·m)", .scale = svg::Scale::log}};
  static const char* fn[] = {"Fx", "Fy", "Fz", "Mx", "My", "Mz"};
  for (Index i = 0; i < id.spectrum.n_inputs(); ++i) {
    svg::Curve c{.name = fn[id.directions[static_cast<std::size_t>(i)]], .x = id.spectrum.frequency_hz, .y = {}};
    for (Index k = 0; k < id.spectrum.n_lines(); ++k) c.y.push_back(std::abs(id.spectrum.inputs(i, k)));
    p.curves.push_back(std::move(c));
  }
  page.plot(p, "Flat-top amplitude spectra of the identified loads (" + id.method + " regularisation).");
  std::vector<std::vector<std::string>> rows;
  for (const inverse::Tone& t : id.tones)
    rows.push_back({fn[id.directions[static_cast<std::size_t>(t.input)]], num(t.frequency_hz, 5),
                    num(t.amplitude), num(t.phase * 180 / std::numbers::pi, 4)});
  page.table({"input", "frequency (Hz)", "amplitude", "phase (°)"}, rows, "Dominant tones");
}

/// One plot per measured point (its directions before and after), over the pass band and a
/// little beyond, down to 1e-5 of the largest amplitude: the rest is noise.
void evaluate_plots(const EvaluateRun& e, const std::vector<std::string>& points, ReportPage& page) {
  if (e.spectrum_before.values.size() == 0 || e.spectrum_after.values.size() == 0) return;
  const double top = std::max(e.spectrum_before.values.maxCoeff(), e.spectrum_after.values.maxCoeff());
  for (const std::string& point : points) {
    svg::LinePlot p{.name = e.name + "_spectra_" + point, .title = "Band-passed spectra at " + point,
                    .x = {.label = "frequency (Hz)", .scale = svg::Scale::linear, .min = 0,
                          .max = std::min(e.spectrum_before.frequency.maxCoeff(), 2.5 * e.f_high_hz)},
                    .y = {.label = "amplitude (SI)", .scale = svg::Scale::log, .min = 1e-5 * top}};
    p.height = 300;
    p.bands.push_back({e.f_low_hz, e.f_high_hz, "pass band"});
    int colour = -1;
    for (std::size_t c = 0; c < e.labels.size(); ++c) {
      if (e.labels[c].rfind(point + ".", 0) != 0) continue;
      const std::string label = e.labels[c].substr(point.size() + 1);
      ++colour;
      curve_spectrum(p, e.spectrum_before.frequency, e.spectrum_before.values, static_cast<Index>(c),
                     label + " before", colour, true);
      curve_spectrum(p, e.spectrum_after.frequency, e.spectrum_after.values, static_cast<Index>(c),
                     label + " after", colour, false);
    }
    page.plot(p, "Welch amplitude spectra of " + e.before + " (dashed) and " + e.after + " (solid) at " +
                     point + " after the band-pass " + num(e.f_low_hz) + "–" + num(e.f_high_hz) + " Hz.");
  }
}

void report_evaluate(const EvaluateRun& e, ReportPage& page) {
  page.section(e.name, "Before / after: " + e.name, "evaluate");
  std::vector<std::string> points;  // "<point>" of the labels "<point>.<direction>.<quantity>"
  std::vector<std::vector<std::string>> rows;
  for (std::size_t c = 0; c < e.labels.size(); ++c) {
    const Index k = static_cast<Index>(c);
    const std::string& l = e.labels[c];
    const std::size_t q = l.rfind('.');
    const std::string point = q == std::string::npos || q == 0 ? l : l.substr(0, l.rfind('.', q - 1));
    if (std::ranges::find(points, point) == points.end()) points.push_back(point);
    rows.push_back({l, e.units[c], num(e.rms_before(k)), num(e.rms_after(k)), pct(e.rms_reduction_percent(k)),
                    num(e.tone_before(k)), num(e.tone_after(k)), pct(e.tone_reduction_percent(k))});
  }
  evaluate_plots(e, points, page);
  page.table({"channel", "unit", "band RMS before", "after", "reduction %", "tone before", "after",
              "reduction %"},
             rows, "Band RMS and the running-speed tone (" + num(e.running_hz) + " Hz)");
}

}  // namespace

void report_measure(const RunResults& r, ReportPage& page) {
  for (const SimulateRun& s : r.simulations) {
    page.section(s.name, "Simulated record: " + s.name, "simulate");
    page.paragraph("Record " + esc(s.measurement) + " (" + std::to_string(s.record.n_samples()) +
                   " samples) written to " + esc(s.file) + ".");
  }
  for (const IdentifyRun& id : r.identifications) report_identify(id, page);
  for (const EvaluateRun& e : r.evaluations) report_evaluate(e, page);
}

}  // namespace tmdfe::study::detail
