#include "study/run_optimise.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <sstream>

#include "absorber/bar_absorber_design.h"
#include "absorber/ipopt_problem.h"
#include "absorber/nelder_mead.h"
#include "absorber/objective.h"
#include "study/absorber_design.h"
#include "study/run_harmonic.h"

namespace tmdfe::study {

namespace {

constexpr double kTwoPi = 2.0 * M_PI;

/// Row `full_dof` of T as a dense vector (ℓ of that DOF in reduced coordinates).
Vector t_row(const SparseMatrix& T, Index full_dof) { return Matrix(T.row(full_dof)).transpose(); }

const BuiltAbsorber& built(const BuiltModel& m, const std::string& name) {
  for (const BuiltAbsorber& b : m.absorbers)
    if (b.name == name) return b;
  throw std::logic_error("absorber '" + name + "' was not built");
}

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
/// `n_model` ≤ T.rows(): the loads live on the first n_model full DOFs (bars come after).
std::vector<absorber::ResponsePoint> response_points(const Case& c, const OptimiseAnalysisDef& d,
                                                     const BuiltModel& loads_model,
                                                     const SparseMatrix& T) {
  std::vector<absorber::ResponsePoint> pts;
  const SparseMatrix Tt = T.transpose();
  for (double f : d.frequencies_hz) {
    const double omega = kTwoPi * f;
    Eigen::VectorXcd F = Eigen::VectorXcd::Zero(T.rows());
    F.head(loads_model.model.n_dofs()) = load_vector(c, d.loads, loads_model, omega);
    pts.push_back({omega, 0.0, Tt * F, 1.0 / static_cast<double>(d.frequencies_hz.size())});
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

/// Objective value from output amplitudes (n_outputs × n_points), as DesignProblem poses it.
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

Matrix amplitudes(const absorber::DesignModel& model, const Vector& p,
                  const std::vector<absorber::ResponsePoint>& pts,
                  const std::vector<absorber::Output>& outs) {
  return absorber::harmonic_outputs(model, p, pts, outs, false).y.cwiseAbs();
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

/// A bar of b × d with a steel-cylinder tip of the given mass (diameter = length), clamped
/// on the ground: the study's sizing bar.
absorber::BarAbsorberSpec sizing_bar(const Case& c, const OptimiseAnalysisDef::BarSizing& z) {
  absorber::BarAbsorberSpec s;
  s.name = "sizing";
  s.b = z.b;
  s.d = z.d;
  const MaterialDef& mat = c.materials.at(z.material);
  s.material = fem::Material{mat.E, mat.nu, mat.rho};
  s.tip.shape = absorber::TipShape::cylinder;
  s.tip.density = 7850;
  s.tip.diameter = std::cbrt(4.0 * z.tip_mass / (M_PI * s.tip.density));
  s.tip.length = s.tip.diameter;
  return s;
}

}  // namespace

std::vector<BarReport> bar_reports(const BuiltModel& m) {
  std::vector<BarReport> out;
  for (const BuiltAbsorber& b : m.absorbers) {
    if (b.def->kind != AbsorberDef::Kind::bar) continue;
    BarReport r;
    r.name = b.name;
    r.spec = b.spec;
    r.estimates = absorber::bar_estimates(b.spec);
    r.fe = absorber::clamped_bar_frequencies(b.spec);
    r.tuning = b.tuning;
    r.operating_amplitude = b.def->operating_amplitude;
    if (r.operating_amplitude > 0) {
      r.root_stress_y = absorber::static_root_stress(b.spec, 1, r.operating_amplitude);
      r.root_stress_z = absorber::static_root_stress(b.spec, 2, r.operating_amplitude);
    }
    out.push_back(r);
  }
  return out;
}

OptimiseRun run_optimise(const Case& c, const AnalysisDef& a, const BuiltModel& m, const System& s,
                         const Log& log) {
  const auto t0 = std::chrono::steady_clock::now();
  const OptimiseAnalysisDef& d = a.optimise;
  OptimiseRun run;
  run.name = a.name;
  run.objective = d.objective == OptimiseAnalysisDef::Objective::rms    ? "rms"
                  : d.objective == OptimiseAnalysisDef::Objective::peak ? "peak"
                                                                        : "h2";
  run.frequencies_hz = d.frequencies_hz;

  std::vector<std::string> designed;
  for (const DesignVariableDef& v : d.variables)
    if (std::find(designed.begin(), designed.end(), v.absorber) == designed.end())
      designed.push_back(v.absorber);
  const bool bars = built(m, designed.front()).def->kind == AbsorberDef::Kind::bar;

  // Baseline: the model without the designed absorbers.
  const BuiltModel base = build_model(c, designed);
  const System base_sys = build_system(c, base);

  std::unique_ptr<absorber::DesignModel> model;
  const absorber::BarAbsorberDesign* bar_design = nullptr;
  Vector start;
  SparseMatrix T;
  if (!bars) {
    std::vector<SpringParameter> params;
    for (const DesignVariableDef& v : d.variables) {
      const BuiltAbsorber& b = built(m, v.absorber);
      const auto& dirs = b.def->directions;
      const std::size_t i =
          static_cast<std::size_t>(std::find(dirs.begin(), dirs.end(), v.direction) - dirs.begin());
      params.push_back({v.absorber + "." + v.parameter, b.springs[i], v.direction, v.stiffness,
                        v.lower, v.upper});
    }
    auto lumped = std::make_unique<SpringAbsorberDesign>(s, m.model, c.rayleigh.beta, params);
    start = lumped->initial();
    model = std::move(lumped);
    T = s.constraints.T();
  } else {
    std::vector<absorber::BarDesignBar> list;
    for (const std::string& name : designed) {
      absorber::BarDesignBar bar;
      bar.spec = built(m, name).spec;
      for (const DesignVariableDef& v : d.variables)
        if (v.absorber == name) bar.parameters.push_back(bar_parameter(v.parameter));
      if (auto it = d.space.find(name); it != d.space.end()) bar.available_length = it->second;
      bar.min_section = d.min_section;
      list.push_back(bar);
    }
    auto design = std::make_unique<absorber::BarAbsorberDesign>(
        base.model, list, d.mass_budget.value_or(std::numeric_limits<double>::infinity()));
    for (const DesignVariableDef& v : d.variables) {
      const std::string key =
          v.absorber + "." + absorber::parameter_name(bar_parameter(v.parameter));
      const auto& info = design->parameters();
      for (std::size_t i = 0; i < info.size(); ++i)
        if (info[i].name == key) design->set_bounds(static_cast<Index>(i), v.lower, v.upper);
    }
    start = design->initial_parameters();
    T = design->constraints().T();
    bar_design = design.get();
    model = std::move(design);
  }
  for (const auto& p : model->parameters()) {
    run.variables.push_back(p.name);
    run.units.push_back(p.unit);
  }
  run.start = start;

  const BuiltModel& labels = bars ? base : m;
  absorber::Objective objective;
  objective.kind = d.objective == OptimiseAnalysisDef::Objective::rms ? absorber::ObjectiveKind::rms
                   : d.objective == OptimiseAnalysisDef::Objective::peak
                       ? absorber::ObjectiveKind::peak
                       : absorber::ObjectiveKind::h2;
  objective.response.points = response_points(c, d, labels, T);
  objective.response.outputs = outputs_for(d, labels, T);
  if (objective.kind == absorber::ObjectiveKind::h2) {
    objective.noise = noise_of(objective.response.points);
    objective.h2_outputs = objective.response.outputs;
  }

  std::vector<absorber::AmplitudeConstraint> constraints;
  if (bars && (d.allowable_stress > 0 || d.tip_clearance > 0)) {
    const auto outs = model->outputs(start);
    absorber::ResponseSet stress{objective.response.points, {}}, tip{objective.response.points, {}};
    for (std::size_t k = 0; k < outs.size(); ++k) {
      const absorber::Output o{outs[k].name, Vector(), static_cast<Index>(k), 1.0};
      (k % 4 < 2 ? stress : tip).outputs.push_back(o);
    }
    if (d.allowable_stress > 0)
      constraints.push_back({"root_stress", stress, d.allowable_stress / d.safety_factor});
    if (d.tip_clearance > 0) constraints.push_back({"tip_clearance", tip, d.tip_clearance});
  }

  absorber::DesignProblem problem(*model, objective, constraints, start);
  run.constraint_names = problem.constraint_names();
  using Method = OptimiseAnalysisDef::Method;
  if (d.method != Method::nelder_mead) {
    if (log) log(a.name + ": Ipopt on " + std::to_string(model->n_parameters()) + " variables");
    absorber::IpoptOptions opt;
    opt.max_iter = d.max_iterations;
    run.runs.push_back({"ipopt", absorber::optimise_ipopt(problem, opt)});
  }
  if (d.method != Method::ipopt) {
    if (log)
      log(a.name + ": Nelder-Mead on " + std::to_string(model->n_parameters()) + " variables");
    absorber::NelderMeadOptions opt;
    run.runs.push_back({"nelder_mead", absorber::optimise_nelder_mead(problem, opt)});
  }
  for (const OptimiseMethodRun& r : run.runs) {
    if (r.result.ok()) continue;
    std::string binding;
    for (const std::string& n : r.result.active_constraints)
      binding += (binding.empty() ? "" : ", ") + n;
    for (const std::string& n : r.result.active_bounds)
      binding += (binding.empty() ? "" : ", ") + n;
    throw NumericalError(a.name + ": " + r.method + " " + absorber::to_string(r.result.status) +
                         ": " + r.result.message +
                         (binding.empty() || r.result.message.find("binding") != std::string::npos
                              ? ""
                              : "; binding constraints: " + binding));
  }
  const Vector& p = run.runs.front().result.design;
  if (!bars && d.mass_budget) {
    // lumped masses are not design variables: the budget is a check of the given masses
    double mass = 0;
    for (const std::string& name : designed) {
      const BuiltAbsorber& b = built(m, name);
      const bool shared = b.def->form == AbsorberDef::Form::shared;
      mass += b.def->mass * (shared ? 1.0 : static_cast<double>(b.def->directions.size()));
    }
    if (mass > *d.mass_budget) {
      throw NumericalError(a.name + ": infeasible: added_mass <= budget (" + std::to_string(mass) +
                           " kg of absorbers > budget " + std::to_string(*d.mass_budget) +
                           " kg); the lumped masses are given, not designed");
    }
  }

  // Responses before (baseline system), at the start and at the design.
  const FixedSystem before_model(
      solver::DynamicSystem{base_sys.K, base_sys.M, base_sys.C, base_sys.Kh, SparseMatrix()});
  const auto before_pts = response_points(c, d, base, base_sys.constraints.T());
  const auto before_outs = outputs_for(d, base, base_sys.constraints.T());
  const Matrix y_before = amplitudes(before_model, Vector(), before_pts, before_outs);
  const Matrix y_start =
      amplitudes(*model, start, objective.response.points, objective.response.outputs);
  const Matrix y_after =
      amplitudes(*model, p, objective.response.points, objective.response.outputs);
  if (objective.kind == absorber::ObjectiveKind::h2) {
    try {
      run.objective_before =
          absorber::h2_response(before_model, Vector(), noise_of(before_pts), before_outs);
    } catch (const NumericalError&) {
      // an undamped baseline has an infinite mean-square response
      run.objective_before = std::numeric_limits<double>::infinity();
    }
  } else {
    run.objective_before = objective_value(d.objective, y_before, before_outs);
  }
  run.objective_start = problem.objective_at(start);
  run.objective_after = problem.objective_at(p);
  std::size_t k = 0;
  for (const OutputDef& o : d.outputs) {
    for (int dir : o.directions) {
      OptimiseChannel ch;
      ch.point = o.at.name;
      ch.direction = dir;
      const Index kk = static_cast<Index>(k++);
      for (Index j = 0; j < y_after.cols(); ++j) {
        ch.before.push_back(y_before(kk, j));
        ch.start.push_back(y_start(kk, j));
        ch.after.push_back(y_after(kk, j));
      }
      ch.before_rms = std::sqrt(y_before.row(kk).squaredNorm() / y_before.cols());
      ch.after_rms = std::sqrt(y_after.row(kk).squaredNorm() / y_after.cols());
      ch.reduction_percent = ch.before_rms > 0 ? 100.0 * (1.0 - ch.after_rms / ch.before_rms) : 0.0;
      run.channels.push_back(ch);
    }
  }

  // Design table.
  if (!bars) {
    for (const std::string& name : designed) {
      const BuiltAbsorber& b = built(m, name);
      const AbsorberDef& def = *b.def;
      for (std::size_t i = 0; i < def.directions.size(); ++i) {
        const int dir = def.directions[i];
        DesignTableRow row;
        row.absorber = name;
        row.direction = direction_name(dir);
        row.mass = def.mass;
        row.k = def.k[i];
        row.c = def.c[i];
        for (std::size_t v = 0; v < d.variables.size(); ++v) {
          const DesignVariableDef& var = d.variables[v];
          if (var.absorber != name || var.direction != dir) continue;
          (var.stiffness ? row.k : row.c) = p(static_cast<Index>(v));
        }
        row.f_hz = std::sqrt(row.k / row.mass) / kTwoPi;
        row.zeta = row.c / (2.0 * std::sqrt(row.k * row.mass));
        // stroke: absorber DOF minus the attachment point, largest over the frequencies
        const Vector ell =
            t_row(T, fem::dof_index(b.nodes[i], dir)) - t_row(T, fem::dof_index(b.attachment, dir));
        const absorber::Output stroke{"stroke", ell, -1, 1.0};
        row.relative_amplitude =
            amplitudes(*model, p, objective.response.points, {stroke}).maxCoeff();
        if (d.size_bars) {
          absorber::BarAbsorberSpec bar = sizing_bar(c, *d.size_bars);
          const absorber::BarTuningReport t = absorber::tune_bar_length(bar, row.f_hz, 2);
          row.b = bar.b;
          row.d = bar.d;
          row.length_formula = t.length_formula;
          row.length_fe = t.length_fe;
          row.tuning_error_percent = t.tuning_error_percent;
          bar.length = t.length_fe;
          row.root_stress = absorber::static_root_stress(bar, 2, row.relative_amplitude);
        }
        run.added_mass += def.form == AbsorberDef::Form::per_direction || i == 0 ? def.mass : 0.0;
        run.table.push_back(row);
      }
    }
  } else {
    const auto outs = model->outputs(p);
    std::vector<absorber::Output> fo;
    for (std::size_t j = 0; j < outs.size(); ++j)
      fo.push_back({outs[j].name, Vector(), static_cast<Index>(j), 1.0});
    const Matrix y = amplitudes(*model, p, objective.response.points, fo);
    for (Index j = 0; j < bar_design->n_bars(); ++j) {
      const absorber::BarAbsorberSpec spec = bar_design->spec_at(p, j);
      const absorber::BarFrequencies fe = absorber::clamped_bar_frequencies(spec);
      const absorber::BarEstimates est = absorber::bar_estimates(spec);
      DesignTableRow row;
      row.absorber = spec.name;
      row.direction = "bar";
      row.mass = est.tip_mass;
      row.k = est.k_y;
      row.f_hz = fe.bending_y;
      row.zeta = spec.loss_factor / 2.0;
      row.b = spec.section == absorber::BarSectionShape::round ? spec.diameter : spec.b;
      row.d = spec.section == absorber::BarSectionShape::round ? spec.diameter : spec.d;
      row.length_fe = spec.length;
      row.length_formula = std::cbrt(3.0 * spec.material.E * bar_section(spec).Iz /
                                     (est.tip_mass * std::pow(kTwoPi * fe.bending_y, 2)));
      absorber::BarAbsorberSpec by_formula = spec;
      by_formula.length = row.length_formula;
      const double f_formula = absorber::clamped_bar_frequencies(by_formula).bending_y;
      row.tuning_error_percent = (f_formula - fe.bending_y) / fe.bending_y * 100.0;
      row.root_stress = std::max(y.row(4 * j).maxCoeff(), y.row(4 * j + 1).maxCoeff());
      row.relative_amplitude = std::max(y.row(4 * j + 2).maxCoeff(), y.row(4 * j + 3).maxCoeff());
      run.table.push_back(row);
    }
    run.added_mass = bar_design->added_mass(p);
  }
  run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (log) {
    std::ostringstream msg;
    msg << a.name << ": objective " << run.objective_before << " (no absorber) → "
        << run.objective_after << " in " << run.seconds << " s";
    log(msg.str());
  }
  return run;
}

}  // namespace tmdfe::study
