/// \file Mounting-point choice of the optimise analysis (see optimise_placement.h).
#include "study/analyses/optimise/optimise_placement.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "common/format.h"

namespace tmdfe::study::detail {

namespace {

/// Unit vector of a bar's working direction: its tuned bending plane's tip motion.
Vec3 working_direction(const BuiltAbsorber& a) {
  return absorber::bar_frame(a.spec).row(a.def->tune_plane == 2 ? 2 : 1).transpose();
}

constexpr double kTwoPi = 6.283185307179586;

/// The untreated structure's apparent mass 1/(ω²|H|) at `node` along unit `w` at f (Hz).
double apparent_mass(const OptimiseInputs& in, Index node, const Vec3& w, double f) {
  const SparseMatrix& T = in.flexible.base_sys->constraints.T();
  Vector ell = Vector::Zero(T.cols());
  for (int k = 0; k < 3; ++k) ell += w(k) * t_row(T, fem::dof_index(node, k));
  const absorber::LumpedAbsorberDesign base = fixed_system(*in.flexible.base_sys);
  const double omega = kTwoPi * f;
  const absorber::ResponsePoint pt{omega, in.spin_follows ? omega : 0.0,
                                   ell.cast<Complex>(), 1.0, {}};
  const Matrix h = amplitudes(base, Vector(), {pt}, {{"driving point", ell, -1, 1.0}});
  return h(0, 0) > 0 ? 1.0 / (omega * omega * h(0, 0)) : std::numeric_limits<double>::infinity();
}

double nominal_frequency(const OptimiseInputs& in) {
  if (in.nominal_hz > 0) return in.nominal_hz;
  const auto [lo, hi] = std::minmax_element(in.frequencies_hz.begin(), in.frequencies_hz.end());
  return 0.5 * (*lo + *hi);
}

/// Den Hartog's H∞ optimum for an undamped primary: tuning ratio f = 1/(1 + μ) and the
/// absorber's own damping ratio ζ_a = c/(2 m ω_a) = √(3μ / (8(1 + μ))) (benchmarks.md).
std::pair<double, double> den_hartog(double mu) {
  return {1.0 / (1.0 + mu), std::sqrt(3.0 * mu / (8.0 * (1.0 + mu)))};
}

void set_named(const absorber::DesignModel& model, Vector& p, const std::string& name, double v) {
  const auto& info = model.parameters();
  for (std::size_t i = 0; i < info.size(); ++i) {
    if (info[i].name == name) p[static_cast<Index>(i)] = std::clamp(v, info[i].lower, info[i].upper);
  }
}

}  // namespace

Vector tuned_start(const OptimiseInputs& in, const DesignSetup& setup) {
  Vector p = setup.start;
  const double f_nom = nominal_frequency(in);
  if (setup.bar_design) {
    const absorber::BarAbsorberDesign& design = *setup.bar_design;
    for (Index j = 0; j < design.n_bars(); ++j) {
      const absorber::BarAbsorberSpec spec = design.spec_at(p, j);
      const BuiltAbsorber& a = built(*in.flexible.with, spec.name);
      const int plane = a.def->tune_plane == 2 ? 2 : 1;
      const double m_tip = absorber::bar_estimates(spec).tip_mass;
      const double mu = m_tip / apparent_mass(in, spec.mount_node, working_direction(a), f_nom);
      const auto [ratio, zeta] = den_hartog(mu);
      const double f_a = ratio * f_nom;
      set_named(design, p, spec.name + ".length",
                absorber::tune_bar_length(spec, f_a, plane).length_fe);
      set_named(design, p, spec.name + ".damper", 2.0 * zeta * m_tip * kTwoPi * f_a);
      set_named(design, p, spec.name + ".loss_factor", 2.0 * zeta);
    }
    return p;
  }
  for (const std::string& name : in.designed) {
    const BuiltAbsorber& b = built(*in.flexible.with, name);
    for (std::size_t i = 0; i < b.def->directions.size(); ++i) {
      const int dir = b.def->directions[i];
      const double m = b.def->mass;
      const double mu = m / apparent_mass(in, resolve_node(*in.flexible.base, b.def->at),
                                          Vec3::Unit(dir), f_nom);
      const auto [ratio, zeta] = den_hartog(mu);
      const double w_a = kTwoPi * ratio * f_nom;
      set_named(*setup.model, p, name + ".k_" + "xyz"[dir], m * w_a * w_a);
      set_named(*setup.model, p, name + ".c_" + "xyz"[dir], 2.0 * zeta * m * w_a);
    }
  }
  return p;
}

PlacementReport objective_placement(
    const OptimiseInputs& in,
    const std::function<double(const std::vector<absorber::BarAbsorberSpec>&)>& score,
    const Log& log, const std::string& name) {
  const OptimiseAnalysisDef& d = *in.def;
  PlacementReport rep;
  rep.rule = "objective";
  Placement at;
  std::vector<std::string> taken;
  for (const OptimiseAnalysisDef::Placement& pl : d.placement) {
    std::size_t best = rep.ranking.size();
    double best_value = std::numeric_limits<double>::infinity();
    for (const PointRef& cand : pl.candidates) {
      PlacementCandidate c;
      c.absorber = pl.absorber;
      c.point = cand.name;
      if (std::find(taken.begin(), taken.end(), cand.name) != taken.end()) {
        c.rms = std::numeric_limits<double>::quiet_NaN();  // another bar's point
      } else {
        Placement trial = at;
        trial.emplace_back(pl.absorber, cand.name);
        c.rms = score(placed_specs(in, trial));
        if (c.rms < best_value) {
          best_value = c.rms;
          best = rep.ranking.size();
        }
      }
      if (log) log(name + ": placement " + pl.absorber + " at " + cand.name + ": objective " + format_number(c.rms));
      rep.ranking.push_back(c);
    }
    if (!std::isfinite(best_value)) {
      throw InputError(pl.where, "placement." + pl.absorber,
                       "no free candidate point for '" + pl.absorber +
                           "' (two bars may not share a point)");
    }
    rep.ranking[best].chosen = true;
    at.emplace_back(pl.absorber, rep.ranking[best].point);
    taken.push_back(rep.ranking[best].point);
  }
  rep.chosen = at;
  return rep;
}

std::vector<absorber::BarAbsorberSpec> placed_specs(const OptimiseInputs& in, const Placement& at) {
  std::vector<absorber::BarAbsorberSpec> specs = in.specs;
  const BuiltModel& base = *in.flexible.base;
  for (const auto& [bar, point] : at) {
    const auto j = std::find(in.designed.begin(), in.designed.end(), bar) - in.designed.begin();
    absorber::BarAbsorberSpec& s = specs[static_cast<std::size_t>(j)];
    const BuiltAbsorber& a = built(*in.flexible.with, bar);
    PointRef ref = a.def->at;
    ref.name = point;
    s.mount_node = resolve_node(base, ref);
    s.root = a.def->root.value_or(base.model.mesh.x(s.mount_node));
  }
  return specs;
}

PlacementReport rank_placement(const OptimiseInputs& in) {
  const OptimiseAnalysisDef& d = *in.def;
  PlacementReport rep;
  rep.rule = "rank";
  const BuiltModel& base_model = *in.flexible.base;
  const absorber::LumpedAbsorberDesign base = fixed_system(*in.flexible.base_sys);
  const SparseMatrix& T = in.flexible.base_sys->constraints.T();
  const auto pts = baseline_points(in, in.flexible);
  for (const OptimiseAnalysisDef::Placement& pl : d.placement) {
    const Vec3 w = working_direction(built(*in.flexible.with, pl.absorber));
    std::vector<absorber::Output> outs;
    for (const PointRef& p : pl.candidates) {
      const Index node = resolve_node(base_model, p);
      Vector ell = Vector::Zero(T.cols());
      for (int k = 0; k < 3; ++k) ell += w(k) * t_row(T, fem::dof_index(node, k));
      outs.push_back({p.name, ell, -1, 1.0});
    }
    const Matrix y = amplitudes(base, Vector(), pts, outs);
    const std::size_t first = rep.ranking.size();
    std::size_t best = first;
    for (std::size_t i = 0; i < pl.candidates.size(); ++i) {
      PlacementCandidate cand;
      cand.absorber = pl.absorber;
      cand.point = pl.candidates[i].name;
      const Index k = static_cast<Index>(i);
      for (Index j = 0; j < y.cols(); ++j) cand.amplitude.push_back(y(k, j));
      cand.rms = std::sqrt(y.row(k).squaredNorm() / static_cast<double>(y.cols()));
      rep.ranking.push_back(cand);
      if (cand.rms > rep.ranking[best].rms) best = rep.ranking.size() - 1;
    }
    rep.ranking[best].chosen = true;
    rep.chosen.emplace_back(pl.absorber, rep.ranking[best].point);
  }
  return rep;
}

PlacementReport enumerate_placement(
    const OptimiseInputs& in,
    const std::function<double(const std::vector<absorber::BarAbsorberSpec>&)>& design,
    const Log& log, const std::string& name) {
  const OptimiseAnalysisDef& d = *in.def;
  PlacementReport rep;
  rep.rule = "enumerate";
  std::vector<std::size_t> index(d.placement.size(), 0);
  std::size_t best = 0;
  double best_value = std::numeric_limits<double>::infinity();
  while (true) {
    PlacementCombination combo;
    Placement at;
    for (std::size_t b = 0; b < d.placement.size(); ++b) {
      const std::string& point = d.placement[b].candidates[index[b]].name;
      combo.points.push_back(point);
      at.emplace_back(d.placement[b].absorber, point);
    }
    try {
      combo.objective = design(placed_specs(in, at));
    } catch (const NumericalError& e) {
      combo.objective = std::numeric_limits<double>::quiet_NaN();
      combo.message = e.what();
    }
    if (log) {
      std::string points;
      for (const std::string& p : combo.points) points += (points.empty() ? "" : ", ") + p;
      log(name + ": placement [" + points + "]: objective " +
          (combo.message.empty() ? std::to_string(combo.objective) : "failed"));
    }
    if (combo.message.empty() && combo.objective < best_value) {
      best_value = combo.objective;
      best = rep.combinations.size();
    }
    rep.combinations.push_back(combo);
    // next combination (odometer, first bar fastest)
    std::size_t b = 0;
    while (b < index.size() && ++index[b] == d.placement[b].candidates.size()) index[b++] = 0;
    if (b == index.size()) break;
  }
  if (!std::isfinite(best_value)) {
    throw NumericalError(name + ": placement: the design failed for every combination (first: " +
                         rep.combinations.front().message + ")");
  }
  rep.combinations[best].chosen = true;
  for (std::size_t b = 0; b < d.placement.size(); ++b)
    rep.chosen.emplace_back(d.placement[b].absorber, rep.combinations[best].points[b]);
  return rep;
}

}  // namespace tmdfe::study::detail
