/// \file The designed absorbers of an optimise run as a case snippet (`absorbers:`), written
/// by hand (a few keys in flow style): yaml-cpp stays in study/case, and its emitter would
/// neither keep the key order of docs/case-format.md nor write numbers in shortest form.
#include "study/results/write_designed.h"

#include <algorithm>
#include <charconv>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>

#include "common/format.h"

namespace tmdfe::study::detail {

namespace {

/// The shortest decimal form that reads back to the same double (std::to_chars).
std::string exact(double v) {
  char buf[64];
  const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v);
  if (ec != std::errc()) throw std::logic_error("to_chars failed");
  return std::string(buf, end);
}

std::string exact(const Vec3& v) {
  std::string out = "[";
  out.append(exact(v.x())).append(", ").append(exact(v.y())).append(", ").append(exact(v.z()));
  return out.append("]");
}

const AbsorberDef& absorber_def(const Case& c, const std::string& name) {
  for (const AbsorberDef& a : c.absorbers) {
    if (a.name == name) return a;
  }
  throw std::logic_error("no absorber '" + name + "' in the case");
}

void write_tip(std::ostream& o, const absorber::TipBody& t) {
  if (t.shape == absorber::TipShape::cylinder) {
    o << "    tip: {cylinder: {diameter: " << exact(t.diameter) << ", length: " << exact(t.length)
      << ", density: " << exact(t.density)
      << "}, axis: " << (t.axis == absorber::TipCylinderAxis::across_bar ? "across" : "along")
      << ", offset: " << exact(t.offset) << "}\n";
    return;
  }
  o << "    tip:\n      mass: " << exact(t.mass) << "\n      inertia:\n";
  for (int i = 0; i < 3; ++i) {
    o << "        - [" << exact(t.inertia(i, 0)) << ", " << exact(t.inertia(i, 1)) << ", "
      << exact(t.inertia(i, 2)) << "]\n";
  }
  o << "      offset: " << exact(t.offset) << "\n";
}

void write_bar(std::ostream& o, const Case& c, const DesignedBar& bar) {
  const absorber::BarAbsorberSpec& s = bar.spec;
  const AbsorberDef& def = absorber_def(c, s.name);
  o << "  " << s.name << ":\n    type: bar\n    at: " << bar.at << "\n";
  if (def.root) o << "    root: " << exact(s.root) << "\n";
  o << "    axis: " << exact(s.axis) << "\n    y_reference: " << exact(s.y_reference) << "\n";
  if (s.section == absorber::BarSectionShape::round) {
    o << "    section: {diameter: " << exact(s.diameter) << "}\n";
  } else {
    o << "    section: {b: " << exact(s.b) << ", d: " << exact(s.d) << "}\n";
  }
  o << "    length: " << exact(s.length) << "\n    material: " << def.material << "\n";
  // The material's η unless the case set one or the design changed it.
  if (def.loss_factor >= 0 || s.loss_factor != c.materials.at(def.material).loss_factor) {
    o << "    loss_factor: " << exact(s.loss_factor) << "\n";
  }
  o << "    elements: " << s.n_elements << "\n";
  write_tip(o, s.tip);
  if (s.damper > 0) o << "    damper: " << exact(s.damper) << "\n";
  if (def.operating_amplitude > 0) {
    o << "    operating_amplitude: " << exact(def.operating_amplitude) << "\n";
  }
}

/// A lumped absorber with the k and c of the design table (one row per direction).
void write_lumped(std::ostream& o, const AbsorberDef& def, const OptimiseRun& run) {
  std::string dirs, k, c;
  for (std::size_t i = 0; i < def.directions.size(); ++i) {
    const std::string dir = direction_name(def.directions[i]);
    double ki = def.k[i], ci = def.c[i];
    for (const DesignTableRow& row : run.table) {
      if (row.absorber == def.name && row.direction == dir) ki = row.k, ci = row.c;
    }
    const std::string sep = i == 0 ? "" : ", ";
    dirs += sep + dir;
    k += sep + exact(ki);
    c += sep + exact(ci);
  }
  o << "  " << def.name << ":\n    type: lumped\n    at: " << def.at.name
    << "\n    form: " << (def.form == AbsorberDef::Form::shared ? "shared" : "per_direction")
    << "\n    mass: " << exact(def.mass) << "\n    directions: [" << dirs << "]\n    k: [" << k
    << "]\n    c: [" << c << "]\n";
}

/// The lumped absorbers of the design table, in their first row's order.
std::vector<const AbsorberDef*> designed_lumped(const Case& c, const OptimiseRun& run) {
  std::vector<const AbsorberDef*> out;
  for (const DesignTableRow& row : run.table) {
    const AbsorberDef& def = absorber_def(c, row.absorber);
    if (std::find(out.begin(), out.end(), &def) == out.end()) out.push_back(&def);
  }
  return out;
}

void write_header(std::ostream& o, const Case& c, const OptimiseRun& run,
                  const std::set<std::string>& points, const std::set<std::string>& materials) {
  const std::vector<double>& f = run.frequencies_hz;
  o << "# Absorbers designed by the optimise analysis '" << run.name << "' of " << c.file
    << ".\n# Objective (" << run.objective << " over ";
  if (f.size() == 1) {
    o << format_number(f.front()) << " Hz";
  } else {
    o << f.size() << " frequencies " << format_number(f.front()) << "-" << format_number(f.back())
      << " Hz";
  }
  o << "):\n#   no absorber " << format_number(run.objective_before) << ", start "
    << format_number(run.objective_start) << ", design " << format_number(run.objective_after)
    << ".\n# Reduction of each output's RMS over those frequencies:";
  for (std::size_t i = 0; i < run.channels.size(); ++i) {
    const OptimiseChannel& ch = run.channels[i];
    o << (i % 3 == 0 ? "\n#  " : ",") << " " << ch.point << "." << direction_name(ch.direction)
      << " " << format_number(ch.reduction_percent, "%.1f") << " %";
  }
  std::vector<std::string> names(points.begin(), points.end());
  names.insert(names.end(), materials.begin(), materials.end());
  o << "\n# Written by `tmdfe run`. A case that includes it (include: ["
    << designed_file_name(run.name) << "]) builds\n# these absorbers at the design; it must "
    << "define the points and materials they name:\n#   " << join(names) << "\n";
}

}  // namespace

std::string designed_file_name(const std::string& analysis_name) {
  return analysis_name + "_designed.yaml";
}

std::string designed_snippet(const Case& c, const OptimiseRun& run) {
  std::set<std::string> points, materials;
  const std::vector<const AbsorberDef*> lumped =
      run.designed_bars.empty() ? designed_lumped(c, run) : std::vector<const AbsorberDef*>{};
  for (const DesignedBar& b : run.designed_bars) {
    points.insert(b.at);
    materials.insert(absorber_def(c, b.spec.name).material);
  }
  for (const AbsorberDef* a : lumped) points.insert(a->at.name);
  std::ostringstream o;
  write_header(o, c, run, points, materials);
  o << "absorbers:\n";
  for (const DesignedBar& b : run.designed_bars) write_bar(o, c, b);
  for (const AbsorberDef* a : lumped) write_lumped(o, *a, run);
  return o.str();
}

void write_designed_snippets(const Case& c, const RunResults& r, AtomicOutput& out,
                             nlohmann::json& j, std::vector<std::string>& names) {
  for (const OptimiseRun& run : r.optimise) {
    const std::string name = designed_file_name(run.name);
    std::ofstream f(out.path(name), std::ios::binary);
    f << designed_snippet(c, run);
    if (!f) throw std::runtime_error("error writing " + name);
    names.push_back(name);
    j[run.name]["files"]["designed_yaml"] = name;
  }
}

}  // namespace tmdfe::study::detail
