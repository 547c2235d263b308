/// \file Reduced design loop of the optimise analysis (see optimise_reduction.h).
#include "study/analyses/optimise/optimise_reduction.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "study/analyses/run_harmonic.h"

namespace tmdfe::study::detail {

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

/// Mean wall time of one forward + adjoint evaluation at every point, repeated until about
/// `budget` seconds have passed (at least once, at most `max_reps` times). The design is
/// nudged per repetition so that no cache could answer.
double time_per_evaluation(const absorber::DesignModel& model, const Vector& p,
                           const std::vector<absorber::ResponsePoint>& pts,
                           const std::vector<absorber::Output>& outs, double budget,
                           int max_reps) {
  const auto t0 = std::chrono::steady_clock::now();
  int reps = 0;
  do {
    const Vector pk = p * (1.0 + 1e-9 * reps);
    const absorber::HarmonicOutputs h = absorber::harmonic_outputs(model, pk, pts, outs, true);
    if (!std::isfinite(h.y.norm())) throw NumericalError("timing evaluation: non-finite response");
    ++reps;
  } while (reps < max_reps && seconds_since(t0) < budget);
  return seconds_since(t0) / reps;
}

}  // namespace

std::vector<Index> reduction_boundary(const OptimiseInputs& in, const DesignSetup& setup) {
  const BuiltModel& labels = *setup.labels;
  const fem::Model& model = labels.model;
  const std::vector<char> structural = structural_nodes(labels);
  const Index n_labels = model.mesh.n_nodes();
  std::vector<char> attached(static_cast<std::size_t>(n_labels), 0);
  auto mark = [&](Index n) {
    if (n >= 0 && n < n_labels) attached[static_cast<std::size_t>(n)] = 1;
  };
  auto mixed = [&](Index a, Index b) {
    return b >= 0 && structural[static_cast<std::size_t>(a)] != structural[static_cast<std::size_t>(b)];
  };
  // Springs a design parameter may touch (lumped absorbers) hold their nodes on the boundary;
  // a bar design's parameters touch only the bars (ReducedDesign checks it), so the mounts'
  // structure-side nodes stay interior (their statics are exact through the constraint modes,
  // and a mount scenario is reduced on its own model).
  for (const fem::Spring& s : model.springs) {
    if (setup.bar_design) break;
    mark(s.n1);
    mark(s.n2);
  }
  for (const fem::RigidLink& l : model.links) {
    if (mixed(l.master, l.slave)) {
      mark(l.master);
      mark(l.slave);
    }
  }
  for (const fem::Beam& b : model.beams) {
    if (mixed(b.n1, b.n2)) {
      mark(b.n1);
      mark(b.n2);
    }
  }
  for (const OutputDef& o : in.def->outputs) mark(resolve_node(labels, o.at));
  for (Index n : in.load_nodes) mark(n);
  if (setup.bar_design) {
    for (Index j = 0; j < setup.bar_design->n_bars(); ++j) {
      mark(setup.bar_design->bar_nodes(j).master);
    }
  }
  std::vector<Index> boundary;
  for (std::size_t r = 0; r < setup.full_dof.size(); ++r) {
    const Index node = setup.full_dof[r] / fem::kDofsPerNode;
    const bool interior = node < n_labels && structural[static_cast<std::size_t>(node)] &&
                          !attached[static_cast<std::size_t>(node)];
    if (!interior) boundary.push_back(static_cast<Index>(r));
  }
  return boundary;
}

std::vector<absorber::ResponsePoint> reduce_points(const absorber::ReducedDesign& red,
                                                   std::vector<absorber::ResponsePoint> pts) {
  for (absorber::ResponsePoint& pt : pts) pt.force = red.reduce(pt.force);
  return pts;
}

ReducedSetup reduce_setup(const OptimiseInputs& in, const DesignSetup& setup) {
  const OptimiseAnalysisDef::Reduction& r = *in.def->reduction;
  solver::CraigBamptonOptions opt;
  opt.cutoff_hz = r.cutoff_hz;
  opt.n_modes = r.modes;
  ReducedSetup out;
  try {
    out.model = std::make_unique<absorber::ReducedDesign>(*setup.model, setup.start,
                                                          reduction_boundary(in, setup), opt);
  } catch (const InputError& e) {
    std::string what = e.what();
    if (what.rfind("reduction: ", 0) == 0) what = what.substr(11);
    throw InputError(r.where, r.key_path, what);
  }
  const absorber::ReducedDesign& red = *out.model;
  auto outputs = [&](std::vector<absorber::Output> outs) {
    for (absorber::Output& o : outs)
      if (o.model_output < 0) o.ell = red.reduce(o.ell);
    return outs;
  };
  out.objective = setup.objective;
  out.objective.response.points = reduce_points(red, setup.objective.response.points);
  out.objective.response.outputs = outputs(setup.objective.response.outputs);
  out.objective.h2_outputs = outputs(setup.objective.h2_outputs);
  Matrix& forces = out.objective.noise.forces;
  if (forces.size() > 0) {
    Matrix reduced(red.n_dofs(), forces.cols());
    for (Index j = 0; j < forces.cols(); ++j) reduced.col(j) = red.reduce(Vector(forces.col(j)));
    forces = reduced;
  }
  out.constraints = setup.constraints;
  for (absorber::AmplitudeConstraint& a : out.constraints) {
    a.set.points = reduce_points(red, a.set.points);
    a.set.outputs = outputs(a.set.outputs);
  }
  return out;
}

ReductionReport check_reduction(const OptimiseInputs& in, const DesignSetup& full,
                                const ReducedSetup& red, const Vector& p,
                                absorber::DesignProblem& full_problem,
                                absorber::DesignProblem& red_problem) {
  const OptimiseAnalysisDef& d = *in.def;
  const OptimiseAnalysisDef::Reduction& r = *d.reduction;
  const absorber::ReducedDesign& rm = *red.model;
  ReductionReport rep;
  rep.cutoff_hz = r.cutoff_hz;
  rep.requested_modes = r.modes;
  rep.n_full_dofs = full.model->n_dofs();
  rep.n_boundary = rm.n_boundary();
  rep.n_modes = rm.n_modes();
  const Vector fi = rm.interface_frequencies_hz();
  rep.highest_interface_mode_hz = fi.size() > 0 ? fi.maxCoeff() : 0.0;
  rep.reduction_seconds = rm.seconds();

  // Check band: as given, or the design frequencies' span (±20 % around a single tone).
  const auto [lo, hi] = std::minmax_element(in.frequencies_hz.begin(), in.frequencies_hz.end());
  std::array<double, 2> band = {*lo, *hi};
  if (r.band_hz) {
    band = *r.band_hz;
  } else if (*hi - *lo < 1e-9 * *hi) {
    band = {0.8 * *lo, 1.2 * *hi};
  }
  constexpr int kPoints = 41;
  std::vector<double> freqs;
  for (int j = 0; j < kPoints; ++j) freqs.push_back(band[0] + (band[1] - band[0]) * j / (kPoints - 1));
  for (double f : in.frequencies_hz)
    if (f >= band[0] && f <= band[1]) freqs.push_back(f);
  std::sort(freqs.begin(), freqs.end());
  rep.check_band_hz = band;
  rep.check_points = static_cast<int>(freqs.size());

  const auto full_pts = setup_points(in, full, freqs);
  const auto red_pts = reduce_points(rm, full_pts);
  const auto& full_outs = full.objective.response.outputs;
  const auto& red_outs = red.objective.response.outputs;
  const solver::ComplexMatrix yf =
      absorber::harmonic_outputs(*full.model, p, full_pts, full_outs, false).y;
  const solver::ComplexMatrix yr = absorber::harmonic_outputs(rm, p, red_pts, red_outs, false).y;
  for (Index k = 0; k < yf.rows(); ++k) {
    const double scale = yf.row(k).cwiseAbs().maxCoeff();
    if (!(scale > 0)) continue;
    for (Index j = 0; j < yf.cols(); ++j) {
      const double e = 100.0 * std::abs(yr(k, j) - yf(k, j)) / scale;
      if (e >= rep.frf_error_percent) {
        rep.frf_error_percent = e;
        rep.frf_error_frequency_hz = freqs[static_cast<std::size_t>(j)];
        rep.frf_error_output = full_outs[static_cast<std::size_t>(k)].name;
      }
    }
  }
  rep.frf_within_tolerance = rep.frf_error_percent < 1.0;
  rep.objective_reduced = red_problem.objective_at(p);
  rep.objective_full = full_problem.objective_at(p);

  rep.seconds_per_evaluation_reduced = time_per_evaluation(
      rm, p, red.objective.response.points, red_outs, 0.2, 50);
  // The full model's time is measured on at most two points and scaled to all of them (its
  // cost is per point: one sparse factorisation and its solves), so the check stays cheap.
  const auto& fp = full.objective.response.points;
  const std::vector<absorber::ResponsePoint> few(fp.begin(), fp.begin() + std::min<std::size_t>(2, fp.size()));
  rep.seconds_per_evaluation_full = time_per_evaluation(*full.model, p, few, full_outs, 0.2, 10) *
                                    static_cast<double>(fp.size()) / static_cast<double>(few.size());
  rep.speedup = rep.seconds_per_evaluation_full / rep.seconds_per_evaluation_reduced;
  return rep;
}

}  // namespace tmdfe::study::detail
