/// \file Mounting-point choice of the optimise analysis (see optimise_placement.h).
#include "study/analyses/optimise/optimise_placement.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "study/analyses/absorber_design.h"

namespace tmdfe::study::detail {

Case placed_case(const Case& c, const Placement& at) {
  Case out = c;
  for (const auto& [bar, point] : at) {
    for (AbsorberDef& a : out.absorbers) {
      if (a.name != bar) continue;
      a.at.name = point;
    }
  }
  return out;
}

Vec3 working_direction(const AbsorberDef& a) {
  const Vec3 x = a.axis.normalized();
  const Vec3 y = (a.y_reference - a.y_reference.dot(x) * x).normalized();
  return a.tune_plane == 2 ? Vec3(x.cross(y)) : y;
}

PlacementReport rank_placement(const Case& c, const OptimiseAnalysisDef& d,
                               const DesignSetup& setup) {
  PlacementReport rep;
  rep.rule = "rank";
  const System& bs = *setup.base_sys;
  const FixedSystem base(solver::DynamicSystem{bs.K, bs.M, bs.C, bs.Kh, SparseMatrix()});
  const SparseMatrix& T = bs.constraints.T();
  const auto pts = baseline_points(c, d, setup);
  for (const OptimiseAnalysisDef::Placement& pl : d.placement) {
    const AbsorberDef& a = *std::find_if(c.absorbers.begin(), c.absorbers.end(),
                                         [&](const AbsorberDef& x) { return x.name == pl.absorber; });
    const Vec3 w = working_direction(a);
    std::vector<absorber::Output> outs;
    for (const PointRef& p : pl.candidates) {
      const Index node = resolve_node(*setup.base, p);
      Vector ell = Vector::Zero(T.cols());
      for (int k = 0; k < 3; ++k) ell += w(k) * Vector(Matrix(T.row(fem::dof_index(node, k))).transpose());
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

PlacementReport enumerate_placement(const Case& c, const OptimiseAnalysisDef& d,
                                    const std::function<double(const Case&)>& design,
                                    const Log& log, const std::string& name) {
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
      combo.objective = design(placed_case(c, at));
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
