/// \file Reader for `type: update` analyses: parameters with bounds, measured target
/// frequencies (paired by dominant direction and order, or by a measured shape), tolerance.
#include <algorithm>
#include <cmath>
#include <set>

#include "study/case/case_keys.h"
#include "study/case/read_case_parts.h"

namespace tmdfe::study::detail {

namespace {

UpdateAnalysisDef::Target read_target(const Field& item, const CaseReader& r) {
  const MapField m(item,
                   "a target {frequency_hz, direction: x | y | z, order, weight} or "
                   "{frequency_hz, shape: [{at, direction, value}, ...], weight}");
  m.allow_only(keys::names("target"));
  UpdateAnalysisDef::Target t;
  t.where = item.where();
  t.frequency_hz = positive(m.require("frequency_hz"), "frequency_hz", "Hz");
  if (auto wf = m.find("weight")) t.weight = positive(*wf, "weight", "");
  const auto df = m.find("direction");
  const auto of = m.find("order");
  const auto sf = m.find("shape");
  if (sf) {
    if (df) {
      df->fail(df->shown() +
               " given with shape; expected either direction (with order) or shape (a target "
               "with a measured shape is paired by MAC)");
    }
    if (of) of->fail(of->shown() + " given with shape; order applies to direction only");
    const std::vector<Field> points =
        sf->items("a list of measured values [{at: POINT, direction: x | y | z, value}, ...]");
    if (points.size() < 2) {
      sf->fail(std::to_string(points.size()) +
               " measured value(s); expected at least 2 (the MAC of a single value is always 1)");
    }
    std::set<std::pair<std::string, int>> seen;
    bool nonzero = false;
    for (const Field& p : points) {
      const MapField pm(p, "a measured value {at: POINT, direction: x | y | z, value}");
      pm.allow_only(keys::names("measured_value"));
      PointRef at;
      r.names.resolve(pm.require("at"), RefUse::output, at);
      const Field dirf = pm.require("direction");
      const int dir = static_cast<int>(
          choice(dirf, keys::words("measured_value", "direction"), "a measured direction"));
      if (!seen.insert({at.name, dir}).second) {
        dirf.fail("'" + at.name + "' " + "xyz"[dir] +
                  " is listed twice in this shape; expected each point and direction once");
      }
      const double v = number(pm.require("value"), "");
      nonzero |= v != 0;
      t.shape_points.emplace_back(at, dir);
      t.shape_values.push_back(v);
    }
    if (!nonzero) sf->fail("all values zero; expected a mode shape (any scale, not all zero)");
    return t;
  }
  if (!df) {
    m.field().fail(
        "a target without direction or shape; expected direction: x | y | z (the order-th mode "
        "whose largest effective mass is along it) or shape: [{at, direction, value}, ...]");
  }
  t.direction = static_cast<int>(choice(*df, keys::words("target", "direction"), "a direction"));
  if (of) {
    t.order = integer(*of);
    if (t.order < 1) of->fail_expected("an integer >= 1 (1 = the lowest such mode)");
  }
  return t;
}

}  // namespace

void read_update(const MapField& m, UpdateAnalysisDef& d, const CaseReader& r) {
  const Field pf = m.require("parameters");
  d.parameters = read_parameters(pf, r, ParameterBounds::required);
  if (d.parameters.empty()) pf.fail("an empty list; expected at least one parameter to fit");
  // read_parameters has checked that lower and upper are given and lower < upper.
  for (const ParameterDef& p : d.parameters) {
    if (!(*p.lower > 0)) {
      throw InputError(p.where, p.key_path + ".lower",
                       fmt(*p.lower) + "; expected lower > 0 (updated parameters are positive "
                                       "physical quantities)");
    }
  }

  const Field tf = m.require("targets");
  const std::vector<Field> items =
      tf.items("a list of targets [{frequency_hz: 14.8, direction: z}, ...]");
  if (items.empty()) tf.fail("an empty list; expected at least one measured frequency");
  std::set<std::pair<int, int>> rules;
  for (const Field& item : items) {
    UpdateAnalysisDef::Target t = read_target(item, r);
    if (t.direction >= 0 && !rules.insert({t.direction, t.order}).second) {
      item.fail(std::string("a second target for the ") + "xyz"[t.direction] + " mode of order " +
                std::to_string(t.order) +
                "; expected each (direction, order) once (use order: 2 for the next one)");
    }
    d.targets.push_back(std::move(t));
  }
  // More unknowns than equations: the fit would not be unique (refused, not warned).
  if (d.parameters.size() > d.targets.size()) {
    pf.fail(std::to_string(d.parameters.size()) + " parameters for " +
            std::to_string(d.targets.size()) +
            " targets; expected at most as many parameters as target frequencies (the fit "
            "would not be unique)");
  }

  if (auto nf = m.find("modes")) {
    d.modes = integer(*nf);
    if (d.modes < static_cast<int>(d.targets.size())) {
      nf->fail_expected("an integer >= the number of targets (" +
                        std::to_string(d.targets.size()) + ")");
    }
  } else {
    d.modes = std::max(d.modes, static_cast<int>(d.targets.size()));
  }
  if (auto tol = m.find("tolerance_percent")) {
    d.tolerance_percent = positive(*tol, "tolerance_percent", "%");
  }
  if (auto it = m.find("max_iterations")) {
    d.max_iterations = integer(*it);
    if (d.max_iterations < 1) it->fail_expected("an integer >= 1");
  }
  if (auto mf = m.find("min_mac")) {
    d.min_mac = number(*mf, "");
    if (!(d.min_mac > 0 && d.min_mac < 1)) mf->fail_expected("0 < min_mac < 1");
  }
}

}  // namespace tmdfe::study::detail
