/// \file Reader for the named load sets: force, unbalance and spectrum loads.
#include <algorithm>
#include <complex>
#include <numbers>
#include <utility>

#include "study/case/case_keys.h"
#include "study/case/read_case_parts.h"

namespace tmdfe::study::detail {

namespace {

/// The keys of each load type (tables "load.<type>").
const KeysByType& load_keys() { return keys::by_type("load"); }

/// An amplitude vector and its optional phases (degrees); phases without amplitudes are an
/// error.
void read_phasor(const MapField& m, const char* key, const char* phase_key, const char* unit,
                 Vec3& amplitude, Vec3& phase_deg) {
  const auto af = m.find(key);
  const auto pf = m.find(phase_key);
  if (af) amplitude = vec3(*af, std::string("the ") + key + " [x, y, z]", unit);
  if (pf) {
    if (!af) {
      pf->fail(std::string("given without ") + key + "; expected " + phase_key + " only with " +
               key + " amplitudes");
    }
    phase_deg = vec3(*pf, "the phases [x, y, z]", "deg");
  }
}

void read_force(const MapField& m, LoadDef& d) {
  read_phasor(m, "force", "force_phase_deg", "N", d.force, d.force_phase_deg);
  read_phasor(m, "moment", "moment_phase_deg", "N*m", d.moment, d.moment_phase_deg);
  const auto ff = m.find("force"), mf = m.find("moment");
  if (!ff && !mf) {
    m.field().fail(
        "a force load without force or moment; expected force: [Fx, Fy, Fz] (N), "
        "moment: [Mx, My, Mz] (N*m), or both");
  }
  if (d.force.isZero(0) && d.moment.isZero(0)) {
    (ff ? *ff : *mf)
        .fail(
            "all zero; expected at least one non-zero force or moment component (a zero "
            "load excites nothing)");
  }
}

/// The directions of a base motion ("x" ... "rz", each once).
std::vector<int> motion_directions(const Field& df) {
  static const std::vector<std::string> known = {"x", "y", "z", "rx", "ry", "rz"};
  const std::vector<Field> items = df.items("a list of x, y, z, rx, ry, rz");
  if (items.empty()) df.fail("an empty list; expected at least one of x, y, z, rx, ry, rz");
  std::vector<int> out;
  for (const Field& f : items) {
    const int d = static_cast<int>(choice(f, known, "a direction (x, y, z, rx, ry, rz)"));
    if (std::find(out.begin(), out.end(), d) != out.end())
      f.fail("'" + known[static_cast<std::size_t>(d)] + "' is listed twice; expected each once");
    out.push_back(d);
  }
  return out;
}

/// type: base_motion (fem/base_motion.h): supports (all, or names), quantity, directions with
/// one amplitude (and phase) each, the rotation centre.
void read_base_motion(const MapField& m, LoadDef& d, const CaseReader& r) {
  d.kind = LoadDef::Kind::base_motion;
  if (auto sf = m.find("supports")) {
    if (!(sf->is_scalar() && text(*sf, "") == "all")) {
      const std::vector<Field> items =
          sf->items("all, or a list of supported nodes and node sets");
      if (items.empty()) sf->fail("an empty list; expected all or at least one name");
      for (const Field& f : items) {
        PointRef ref;
        r.names.resolve(f, RefUse::support, ref);
        d.supports.push_back(ref);
      }
    }
  }
  d.motion_quantity = static_cast<LoadDef::Motion>(choice(
      m.require("quantity"), {"displacement", "velocity", "acceleration"}, "a motion quantity"));
  const std::vector<int> dirs = motion_directions(m.require("directions"));
  const std::size_t n = dirs.size();
  const char* unit = d.motion_quantity == LoadDef::Motion::displacement ? "m"
                     : d.motion_quantity == LoadDef::Motion::velocity   ? "m/s"
                                                                        : "m/s^2";
  const Field af = m.require("amplitude");
  const std::vector<double> amp = numbers(af, {n}, "one amplitude per direction", unit);
  std::vector<double> phase(n, 0.0);
  if (auto pf = m.find("phase_deg")) phase = numbers(*pf, {n}, "one phase per direction", "deg");
  bool moving = false;
  for (std::size_t i = 0; i < n; ++i) {
    d.motion[static_cast<std::size_t>(dirs[i])] =
        std::polar(amp[i], phase[i] * std::numbers::pi / 180.0);
    moving = moving || amp[i] != 0;
  }
  if (!moving) af.fail("all zero; expected a non-zero amplitude (a base at rest excites nothing)");
  if (auto cf = m.find("about")) d.about = vec3(*cf, "the rotation centre [x, y, z]", "m");
}

LoadDef read_load(const Field& item, const CaseReader& r) {
  const MapField m(item,
                   "a load {type: force | unbalance | spectrum, at: POINT, ...}, "
                   "{type: pressure, on: REGION, pressure: Pa} or {type: base_motion, ...}");
  LoadDef d;
  d.where = item.where();
  const Field type = m.require("type");
  const std::string t = text(type, "a load type");
  const std::vector<std::string>& types = keys::types("load");
  if (std::find(types.begin(), types.end(), t) == types.end()) {
    type.fail("'" + t + "'; expected one of: force, unbalance, spectrum, pressure, base_motion." +
              did_you_mean(t, types));
  }
  allow_only_for_type(m, t, load_keys());
  if (t == "pressure") {
    d.kind = LoadDef::Kind::pressure;
    r.names.resolve(m.require("on"), RefUse::shells, d.on);
    const Field pf = m.require("pressure");
    d.pressure = number(pf, "Pa");
    if (d.pressure == 0) {
      pf.fail("0; expected a non-zero pressure (Pa; a zero load excites nothing)");
    }
    if (auto ph = m.find("phase_deg")) d.phase_deg = number(*ph, "deg");
    return d;
  }
  if (t == "base_motion") {
    read_base_motion(m, d, r);
    return d;
  }
  r.names.resolve(m.require("at"), RefUse::load, d.at);
  if (t == "force") {
    d.kind = LoadDef::Kind::force;
    read_force(m, d);
  } else if (t == "unbalance") {
    d.kind = LoadDef::Kind::unbalance;
    d.mass_eccentricity = positive(m.require("mass_eccentricity"), "m*e", "kg*m");
    d.axis = direction(m.require("axis"), "the spin axis [x, y, z]").normalized();
    if (auto pf = m.find("phase_deg")) d.phase_deg = number(*pf, "deg");
  } else {
    d.kind = LoadDef::Kind::spectrum;
    read_spectrum(m.require("file"), d);
  }
  return d;
}

}  // namespace

void read_loads(const Field& f, CaseReader& r) {
  const MapField all(f, "a mapping of load set names to lists of loads", true);
  for (const auto& e : all.entries()) {
    check_name(all.key(e), e.key, "load set");
    const std::vector<Field> items =
        e.value.items("a list of loads, e.g. [{type: force, at: pump, force: [0, 0, 100]}]");
    if (items.empty()) e.value.fail("an empty list; expected at least one load");
    std::vector<LoadDef> loads;
    for (const Field& item : items) loads.push_back(read_load(item, r));
    r.c.loads.emplace(e.key, std::move(loads));
    r.load_set_names.push_back(e.key);
  }
}

}  // namespace tmdfe::study::detail
