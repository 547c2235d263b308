/// \file Mounting-point choice of the optimise analysis (see optimise_placement.h).
#include "study/analyses/optimise/optimise_placement.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace tmdfe::study::detail {

namespace {

/// Unit vector of a bar's working direction: its tuned bending plane's tip motion.
Vec3 working_direction(const BuiltAbsorber& a) {
  return absorber::bar_frame(a.spec).row(a.def->tune_plane == 2 ? 2 : 1).transpose();
}

}  // namespace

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
