/// \file Reader for `absorbers:`: lumped absorbers (mass, k and c per direction) and
/// cantilever-bar absorbers (section, length or tuning, material, tip body).
#include <algorithm>
#include <cmath>

#include "study/case/case_keys.h"
#include "study/case/read_case_parts.h"

namespace tmdfe::study::detail {

namespace {

/// A list of distinct translational directions x, y, z.
std::vector<int> read_directions(const Field& f) {
  const std::string rule = "a list of x, y, z (translations along global axes)";
  const std::vector<Field> items = f.items(rule);
  if (items.empty()) f.fail("an empty list; expected " + rule);
  std::vector<int> out;
  for (const Field& item : items) {
    const int d = static_cast<int>(
        choice(item, keys::words("absorber.lumped", "directions"), "a direction x, y or z"));
    if (std::find(out.begin(), out.end(), d) != out.end()) {
      item.fail("'" + text(item, "") + "' is listed twice; expected each direction once");
    }
    out.push_back(d);
  }
  return out;
}

/// A list of one non-negative (or positive) value per direction.
std::vector<double> per_direction(const Field& f, std::size_t n, bool strictly_positive,
                                  std::string_view symbol, std::string_view unit) {
  const std::vector<Field> items = f.items("a list of one value per direction");
  if (items.size() != n) {
    f.fail("a list of " + std::to_string(items.size()) + " values; expected " + std::to_string(n) +
           " (one per listed direction)");
  }
  std::vector<double> out;
  for (const Field& item : items) {
    out.push_back(strictly_positive ? positive(item, symbol, unit)
                                    : non_negative(item, symbol, unit));
  }
  return out;
}

void read_lumped(const MapField& m, AbsorberDef& d) {
  m.allow_only(keys::names("absorber.lumped"));
  d.mass = positive(m.require("mass"), "mass", "kg");
  d.directions = read_directions(m.require("directions"));
  d.k = per_direction(m.require("k"), d.directions.size(), true, "k", "N/m");
  if (auto cf = m.find("c")) {
    d.c = per_direction(*cf, d.directions.size(), false, "c", "N s/m");
  } else {
    d.c.assign(d.directions.size(), 0.0);
  }
  if (auto ff = m.find("form")) {
    d.form = static_cast<AbsorberDef::Form>(choice(*ff, keys::words("absorber.lumped", "form"),
                                                   "an absorber form (shared or per_direction)"));
  }
}

void read_section(const Field& f, AbsorberDef& d) {
  const MapField m(f, "a bar section {b: m, d: m} or {diameter: m}");
  m.allow_only(keys::names("bar_section"));
  if (auto df = m.find("diameter")) {
    if (m.find("b") || m.find("d")) {
      df->fail("given together with b or d; expected {b, d} (rectangle) or {diameter} (round)");
    }
    d.round = true;
    d.diameter = positive(*df, "diameter", "m");
    return;
  }
  d.b = positive(m.require("b"), "b", "m");
  d.d = positive(m.require("d"), "d", "m");
}

void read_tip(const Field& f, AbsorberDef& d) {
  const MapField m(f, "a tip body {mass, inertia, offset} or {cylinder: {diameter, length}}");
  m.allow_only(keys::names("tip"));
  if (auto of = m.find("offset")) d.tip_offset = non_negative(*of, "offset", "m");
  if (auto cf = m.find("cylinder")) {
    if (m.find("mass") || m.find("inertia")) {
      cf->fail(
          "given together with mass or inertia; expected either a cylinder (its mass "
          "follows from its size) or a mass with an inertia");
    }
    const MapField c(*cf, "a cylinder {diameter: m, length: m, density: kg/m^3}");
    c.allow_only(keys::names("cylinder"));
    d.tip_cylinder = true;
    d.tip_diameter = positive(c.require("diameter"), "diameter", "m");
    d.tip_length = positive(c.require("length"), "length", "m");
    if (auto rf = c.find("density")) d.tip_density = positive(*rf, "density", "kg/m^3");
    if (auto af = m.find("axis")) {
      d.tip_across =
          choice(*af, keys::words("tip", "axis"), "a cylinder axis (along or across)") == 1;
    }
    return;
  }
  if (auto af = m.find("axis"))
    af->fail("given without a cylinder; expected axis only with cylinder");
  d.tip_mass = positive(m.require("mass"), "mass", "kg");
  if (auto inf = m.find("inertia")) d.tip_inertia = read_inertia(*inf);
}

/// A damping element the designer fits at the tip: `damper: c` (a dashpot, N·s/m) or
/// `damper: {type: dashpot | elastomer_pad, c: N·s/m}`. Without it the bar's only damping is
/// its loss factor, and `damper` is not a design variable.
void read_damper(const Field& f, AbsorberDef& d) {
  if (!f.is_map()) {
    d.damper = non_negative(f, "damper", "N s/m");
    d.damper_kind = "dashpot";
    return;
  }
  const MapField m(f, "a damper {type: dashpot | elastomer_pad, c: N s/m}");
  m.allow_only(keys::names("damper"));
  const std::vector<std::string>& kinds = keys::words("damper", "type");
  d.damper_kind = kinds[choice(m.require("type"), kinds, "a damper type")];
  d.damper = non_negative(m.require("c"), "c", "N s/m");
}

void read_bar(const MapField& m, AbsorberDef& d, const CaseReader& r) {
  m.allow_only(keys::names("absorber.bar"));
  read_section(m.require("section"), d);
  d.material = reference(m.require("material"), r.material_names, "material");
  d.axis = direction(m.require("axis"), "the bar axis [x, y, z] (root to tip)").normalized();
  const Field yf = m.require("y_reference");
  d.y_reference = direction(yf, "the section's width direction [x, y, z]").normalized();
  if (d.axis.cross(d.y_reference).norm() < 1e-6) {
    yf.fail_expected("a direction not parallel to the bar axis " + fmt(d.axis));
  }
  if (auto rf = m.find("root")) d.root = vec3(*rf, "the root position [x, y, z]", "m");
  const auto lf = m.find("length");
  const auto tf = m.find("tune");
  if (lf && tf) tf->fail("given together with length; expected either length or tune");
  if (!lf && !tf) m.field().fail("a bar without length or tune; expected one of them");
  if (lf) d.length = positive(*lf, "length", "m");
  if (tf) {
    const MapField t(*tf, "a tuning {frequency_hz, plane: y | z, by: fe | formula}");
    t.allow_only(keys::names("tuning"));
    d.tune_hz = positive(t.require("frequency_hz"), "frequency_hz", "Hz");
    if (auto pf = t.find("plane"))
      d.tune_plane = 1 + static_cast<int>(choice(*pf, keys::words("tuning", "plane"), "y or z"));
    if (auto bf = t.find("by"))
      d.tune_by_formula = choice(*bf, keys::words("tuning", "by"), "fe or formula") == 1;
  }
  if (auto ef = m.find("elements")) {
    d.elements = integer(*ef);
    if (d.elements < 2) ef->fail_expected("an integer >= 2");
  }
  read_tip(m.require("tip"), d);
  if (auto ef = m.find("loss_factor")) d.loss_factor = non_negative(*ef, "loss_factor", "");
  if (auto cf = m.find("damper")) read_damper(*cf, d);
  if (auto af = m.find("operating_amplitude")) {
    d.operating_amplitude = positive(*af, "operating_amplitude", "m");
  }
}

}  // namespace

void read_absorbers(const Field& f, CaseReader& r) {
  if (f.is_null()) return;
  const MapField all(f, "a mapping of absorber names to absorbers {type: lumped | bar, ...}");
  for (const auto& e : all.entries()) {
    check_name(all.key(e), e.key, "absorber");
    const MapField m(e.value, "an absorber {type: lumped | bar, at, ...}");
    AbsorberDef d;
    d.where = e.value.where();
    d.name = e.key;
    d.kind = static_cast<AbsorberDef::Kind>(
        choice(m.require("type"), keys::types("absorber"), "an absorber type (lumped or bar)"));
    const NameInfo* at = r.names.resolve(m.require("at"), RefUse::point_mass, d.at);
    const std::string path = "absorbers." + e.key;
    if (d.kind == AbsorberDef::Kind::lumped) {
      read_lumped(m, d);
      if (d.form == AbsorberDef::Form::shared) {
        r.names.add(e.key, {NameKind::node, at ? at->x : Vec3::Zero(), "", e.key_where, path});
      } else {
        for (int dir : d.directions) {
          const std::string node = e.key + "_" + "xyz"[dir];
          r.names.add(node, {NameKind::node, at ? at->x : Vec3::Zero(), "", e.key_where, path});
        }
      }
    } else {
      read_bar(m, d, r);
      r.names.add(e.key, {NameKind::body, Vec3::Zero(), e.key, e.key_where, path});
      r.names.add_body_point(e.key, "tip", Vec3::Zero(), e.key_where, path + ".tip");
      r.names.add_body_point(e.key, "root", Vec3::Zero(), e.key_where, path + ".root");
      // The bar's inner nodes NAME.1 ... NAME.(elements − 1), for loads and outputs.
      for (int i = 1; i < d.elements; ++i) {
        r.names.add_body_point(e.key, std::to_string(i), Vec3::Zero(), e.key_where,
                               path + "." + std::to_string(i));
      }
    }
    r.c.absorbers.push_back(std::move(d));
  }
}

}  // namespace tmdfe::study::detail
