/// \file One optimise design problem on one model variant (see optimise_setup.h).
#include "study/analyses/optimise/optimise_setup.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "absorber/ipopt_problem.h"
#include "absorber/nelder_mead.h"
#include "study/analyses/absorber_design.h"
#include "study/analyses/run_harmonic.h"

namespace tmdfe::study::detail {

namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;


absorber::BarParameter bar_parameter(const std::string& p) {
  using P = absorber::BarParameter;
  if (p == "width") return P::width;
  if (p == "depth") return P::depth;
  if (p == "diameter") return P::diameter;
  if (p == "length") return P::length;
  if (p == "tip_mass") return P::tip_mass;
  if (p == "tip_length") return P::tip_length;
  if (p == "loss_factor") return P::loss_factor;
  return P::damper;
}

/// Response points: the load sets at each frequency, taken to reduced coordinates by T.
/// The loads live on the first n_model full DOFs of T (bars come after).
std::vector<absorber::ResponsePoint> response_points(const Case& c, const OptimiseAnalysisDef& d,
                                                     const BuiltModel& loads_model,
                                                     const SparseMatrix& T,
                                                     const std::vector<double>& freqs) {
  std::vector<absorber::ResponsePoint> pts;
  const SparseMatrix Tt = T.transpose();
  const fem::HarmonicLoads loads = resolve_loads(c, d.loads, loads_model);
  for (double f : freqs) {
    const double omega = kTwoPi * f;
    Eigen::VectorXcd F = Eigen::VectorXcd::Zero(T.rows());
    F.head(loads_model.model.n_dofs()) = loads.at(omega);
    pts.push_back({omega, 0.0, Tt * F, 1.0 / static_cast<double>(freqs.size())});
  }
  return pts;
}

/// The analysis outputs as ℓ rows of T (node indices of `labels` are those of T's model).
std::vector<absorber::Output> outputs_for(const OptimiseAnalysisDef& d, const BuiltModel& labels,
                                          const SparseMatrix& T) {
  std::vector<absorber::Output> out;
  for (std::size_t i = 0; i < d.outputs.size(); ++i) {
    const Index node = resolve_node(labels, d.outputs[i].at);
    for (int dir : d.outputs[i].directions) {
      out.push_back({d.outputs[i].at.name + "." + direction_name(dir),
                     t_row(T, fem::dof_index(node, dir)), -1, d.output_weights[i]});
    }
  }
  return out;
}

/// White noises with the load sets' force distributions at the first frequency (real and
/// imaginary parts as independent unit noises).
absorber::WhiteNoiseLoad noise_of(const std::vector<absorber::ResponsePoint>& pts) {
  std::vector<Vector> cols;
  const Eigen::VectorXcd& F = pts.front().force;
  if (F.real().norm() > 0) cols.push_back(F.real());
  if (F.imag().norm() > 0) cols.push_back(F.imag());
  absorber::WhiteNoiseLoad w;
  w.forces.resize(F.size(), static_cast<Index>(cols.size()));
  for (std::size_t i = 0; i < cols.size(); ++i) w.forces.col(static_cast<Index>(i)) = cols[i];
  return w;
}

}  // namespace

Vector t_row(const SparseMatrix& T, Index full_dof) { return Matrix(T.row(full_dof)).transpose(); }

const BuiltAbsorber& built(const BuiltModel& m, const std::string& name) {
  for (const BuiltAbsorber& b : m.absorbers)
    if (b.name == name) return b;
  throw std::logic_error("absorber '" + name + "' was not built");
}

std::vector<char> structural_nodes(const BuiltModel& m) {
  std::vector<char> s(static_cast<std::size_t>(m.model.mesh.n_nodes()), 0);
  for (std::size_t n = 0; n < s.size() && n < m.origins.size(); ++n) {
    const std::string& k = m.origins[n].key_path;
    s[n] = k.rfind("bodies.", 0) != 0 && k.rfind("absorbers.", 0) != 0;
  }
  return s;
}

BuiltModel model_variant(const Case& c, const std::vector<std::string>& skip, bool rigid) {
  BuiltModel m = build_model(c, skip);
  if (!rigid) return m;
  const std::vector<char> structural = structural_nodes(m);
  std::vector<char> slave(structural.size(), 0);
  for (const fem::RigidLink& l : m.model.links) slave[static_cast<std::size_t>(l.slave)] = 1;
  for (std::size_t n = 0; n < structural.size(); ++n) {
    if (!structural[n] || slave[n]) continue;  // a slave follows its (held) master
    for (int comp = 0; comp < fem::kDofsPerNode; ++comp)
      m.model.fixed.push_back({static_cast<Index>(n), comp});
  }
  return m;
}

std::vector<std::string> designed_absorbers(const OptimiseAnalysisDef& d) {
  std::vector<std::string> designed;
  for (const DesignVariableDef& v : d.variables)
    if (std::find(designed.begin(), designed.end(), v.absorber) == designed.end())
      designed.push_back(v.absorber);
  return designed;
}

DesignSetup make_setup(const Case& c, const OptimiseAnalysisDef& d, bool rigid,
                       const BuiltModel* m_given, const System* s_given) {
  DesignSetup out;
  out.rigid = rigid;
  const std::vector<std::string> designed = designed_absorbers(d);
  std::shared_ptr<const BuiltModel> with;
  std::shared_ptr<const System> with_sys;
  if (m_given && !rigid) {
    with = std::shared_ptr<const BuiltModel>(m_given, [](const BuiltModel*) {});
  } else {
    with = std::make_shared<const BuiltModel>(model_variant(c, {}, rigid));
  }
  out.bars = built(*with, designed.front()).def->kind == AbsorberDef::Kind::bar;

  // Baseline: the model without the designed absorbers.
  out.base = std::make_shared<const BuiltModel>(model_variant(c, designed, rigid));
  out.base_sys = std::make_shared<const System>(build_system(c, *out.base));

  if (!out.bars) {
    if (s_given && !rigid) {
      with_sys = std::shared_ptr<const System>(s_given, [](const System*) {});
    } else {
      with_sys = std::make_shared<const System>(build_system(c, *with));
    }
    std::vector<SpringParameter> params;
    for (const DesignVariableDef& v : d.variables) {
      const BuiltAbsorber& b = built(*with, v.absorber);
      const auto& dirs = b.def->directions;
      const std::size_t i =
          static_cast<std::size_t>(std::find(dirs.begin(), dirs.end(), v.direction) - dirs.begin());
      params.push_back({v.absorber + "." + v.parameter, b.springs[i], v.direction, v.stiffness,
                        v.lower, v.upper});
    }
    auto lumped =
        std::make_unique<SpringAbsorberDesign>(*with_sys, with->model, c.rayleigh.beta, params);
    out.start = lumped->initial();
    out.model = std::move(lumped);
    out.T = with_sys->constraints.T();
    for (Index r = 0; r < with_sys->constraints.n_reduced(); ++r)
      out.full_dof.push_back(with_sys->constraints.full_dof(r));
    out.labels = with;
  } else {
    std::vector<absorber::BarDesignBar> list;
    for (const std::string& name : designed) {
      absorber::BarDesignBar bar;
      bar.spec = built(*with, name).spec;
      for (const DesignVariableDef& v : d.variables)
        if (v.absorber == name) bar.parameters.push_back(bar_parameter(v.parameter));
      if (auto it = d.space.find(name); it != d.space.end()) bar.available_length = it->second;
      bar.min_section = d.min_section;
      list.push_back(bar);
    }
    auto design = std::make_unique<absorber::BarAbsorberDesign>(
        out.base->model, list, d.mass_budget.value_or(std::numeric_limits<double>::infinity()));
    for (const DesignVariableDef& v : d.variables) {
      const std::string key =
          v.absorber + "." + absorber::parameter_name(bar_parameter(v.parameter));
      const auto& info = design->parameters();
      for (std::size_t i = 0; i < info.size(); ++i)
        if (info[i].name == key) design->set_bounds(static_cast<Index>(i), v.lower, v.upper);
    }
    out.start = design->initial_parameters();
    out.T = design->constraints().T();
    for (Index r = 0; r < design->constraints().n_reduced(); ++r)
      out.full_dof.push_back(design->constraints().full_dof(r));
    out.bar_design = design.get();
    out.model = std::move(design);
    out.labels = out.base;
  }

  absorber::Objective& objective = out.objective;
  objective.kind = d.objective == OptimiseAnalysisDef::Objective::rms ? absorber::ObjectiveKind::rms
                   : d.objective == OptimiseAnalysisDef::Objective::peak
                       ? absorber::ObjectiveKind::peak
                       : absorber::ObjectiveKind::h2;
  objective.response.points = response_points(c, d, *out.labels, out.T, d.frequencies_hz);
  objective.response.outputs = outputs_for(d, *out.labels, out.T);
  if (objective.kind == absorber::ObjectiveKind::h2) {
    objective.noise = noise_of(objective.response.points);
    objective.h2_outputs = objective.response.outputs;
  }

  if (out.bars && (d.allowable_stress > 0 || d.tip_clearance > 0)) {
    const auto outs = out.model->outputs(out.start);
    absorber::ResponseSet stress{objective.response.points, {}}, tip{objective.response.points, {}};
    for (std::size_t k = 0; k < outs.size(); ++k) {
      const absorber::Output o{outs[k].name, Vector(), static_cast<Index>(k), 1.0};
      (k % 4 < 2 ? stress : tip).outputs.push_back(o);
    }
    if (d.allowable_stress > 0)
      out.constraints.push_back({"root_stress", stress, d.allowable_stress / d.safety_factor});
    if (d.tip_clearance > 0) out.constraints.push_back({"tip_clearance", tip, d.tip_clearance});
  }
  return out;
}

std::vector<absorber::ResponsePoint> setup_points(const Case& c, const OptimiseAnalysisDef& d,
                                                  const DesignSetup& setup,
                                                  const std::vector<double>& frequencies_hz) {
  return response_points(c, d, *setup.labels, setup.T, frequencies_hz);
}

std::vector<absorber::ResponsePoint> baseline_points(const Case& c, const OptimiseAnalysisDef& d,
                                                     const DesignSetup& setup) {
  return response_points(c, d, *setup.base, setup.base_sys->constraints.T(), d.frequencies_hz);
}

Matrix amplitudes(const absorber::DesignModel& model, const Vector& p,
                  const std::vector<absorber::ResponsePoint>& pts,
                  const std::vector<absorber::Output>& outs) {
  return absorber::harmonic_outputs(model, p, pts, outs, false).y.cwiseAbs();
}

double objective_value(OptimiseAnalysisDef::Objective kind, const Matrix& amp,
                       const std::vector<absorber::Output>& outs) {
  double sum = 0, peak = 0;
  for (Index j = 0; j < amp.cols(); ++j)
    for (Index k = 0; k < amp.rows(); ++k) {
      sum += outs[static_cast<std::size_t>(k)].weight * amp(k, j) * amp(k, j) / amp.cols();
      peak = std::max(peak, amp(k, j) * amp(k, j));
    }
  return kind == OptimiseAnalysisDef::Objective::peak ? peak : std::sqrt(sum);
}

Matrix baseline_amplitudes(const Case& c, const OptimiseAnalysisDef& d, const DesignSetup& setup,
                           double* objective) {
  const System& bs = *setup.base_sys;
  const FixedSystem before_model(solver::DynamicSystem{bs.K, bs.M, bs.C, bs.Kh, SparseMatrix()});
  const SparseMatrix& T = bs.constraints.T();
  const auto pts = response_points(c, d, *setup.base, T, d.frequencies_hz);
  const auto outs = outputs_for(d, *setup.base, T);
  const Matrix y = amplitudes(before_model, Vector(), pts, outs);
  if (objective) {
    if (d.objective == OptimiseAnalysisDef::Objective::h2) {
      try {
        *objective = absorber::h2_response(before_model, Vector(), noise_of(pts), outs);
      } catch (const NumericalError&) {
        // an undamped baseline has an infinite mean-square response
        *objective = std::numeric_limits<double>::infinity();
      }
    } else {
      *objective = objective_value(d.objective, y, outs);
    }
  }
  return y;
}

std::vector<OptimiseMethodRun> run_methods(absorber::DesignProblem& problem,
                                           const OptimiseAnalysisDef& d,
                                           const std::string& name, const Log& log,
                                           bool warm_start) {
  std::vector<OptimiseMethodRun> runs;
  using Method = OptimiseAnalysisDef::Method;
  const std::string n = std::to_string(problem.n_parameters());
  if (d.method != Method::nelder_mead) {
    if (log) log(name + ": Ipopt on " + n + " variables");
    absorber::IpoptOptions opt;
    opt.max_iter = d.max_iterations;
    opt.warm_start = warm_start;
    runs.push_back({"ipopt", absorber::optimise_ipopt(problem, opt)});
  }
  if (d.method != Method::ipopt) {
    if (log) log(name + ": Nelder-Mead on " + n + " variables");
    absorber::NelderMeadOptions opt;
    runs.push_back({"nelder_mead", absorber::optimise_nelder_mead(problem, opt)});
  }
  for (const OptimiseMethodRun& r : runs) {
    if (r.result.ok()) continue;
    std::string binding;
    for (const std::string& b : r.result.active_constraints)
      binding += (binding.empty() ? "" : ", ") + b;
    for (const std::string& b : r.result.active_bounds)
      binding += (binding.empty() ? "" : ", ") + b;
    throw NumericalError(name + ": " + r.method + " " + absorber::to_string(r.result.status) +
                         ": " + r.result.message +
                         (binding.empty() || r.result.message.find("binding") != std::string::npos
                              ? ""
                              : "; binding constraints: " + binding));
  }
  return runs;
}

std::vector<OptimiseChannel> channels_of(const OptimiseAnalysisDef& d, const Matrix& before,
                                         const Matrix& start, const Matrix& after) {
  std::vector<OptimiseChannel> out;
  Index k = 0;
  for (const OutputDef& o : d.outputs) {
    for (int dir : o.directions) {
      OptimiseChannel ch;
      ch.point = o.at.name;
      ch.direction = dir;
      for (Index j = 0; j < after.cols(); ++j) {
        ch.before.push_back(before(k, j));
        if (start.size() > 0) ch.start.push_back(start(k, j));
        ch.after.push_back(after(k, j));
      }
      ch.before_rms = std::sqrt(before.row(k).squaredNorm() / before.cols());
      ch.after_rms = std::sqrt(after.row(k).squaredNorm() / after.cols());
      ch.reduction_percent = ch.before_rms > 0 ? 100.0 * (1.0 - ch.after_rms / ch.before_rms) : 0.0;
      out.push_back(ch);
      ++k;
    }
  }
  return out;
}

}  // namespace tmdfe::study::detail
