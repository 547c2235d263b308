// tmdfe command-line interface: thin layer over study/. Exit codes: 0 ok, 1 bad input,
// 2 numerical failure, 3 internal error.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <numbers>

#include "common/error.h"
#include "study/build/build_model.h"
#include "study/case/case.h"
#include "study/build/parameters.h"
#include "study/analyses/run_case.h"
#include "study/results/write_results.h"
#include "print_optimise_variants.h"

namespace {

using namespace tmdfe;

void print_harmonic(const study::HarmonicRun& h);
void print_static(const study::StaticRun& st);
void print_measure(const study::RunResults& r);
void print_optimise(const study::OptimiseRun& o);
void print_sensitivity(const study::SensitivityRun& r);
void print_bars(const std::vector<study::BarReport>& bars);
void print_update(const study::UpdateRun& u);

void log_line(const std::string& s) { std::cerr << "tmdfe: " << s << std::endl; }

void print_summary(const study::Case& c, const study::BuiltModel& m, const study::System& s,
                   const study::RunResults& r) {
  std::printf("%s\n", c.title.empty() ? c.file.c_str() : c.title.c_str());
  std::printf(
      "  model: %d nodes, %zu beam elements, %zu shell elements, %zu springs, %zu masses, "
      "%zu rigid links\n",
      m.model.mesh.n_nodes(), m.model.beams.size(), m.model.shells.size(),
      m.model.springs.size(), m.model.masses.size(), m.model.links.size());
  std::printf("  %d free DOF of %d; total mass %.6g kg at (%.4g, %.4g, %.4g) m\n",
              s.constraints.n_reduced(), s.constraints.n_full(), s.mass.mass,
              s.mass.centre.x(), s.mass.centre.y(), s.mass.centre.z());
  for (const auto& run : r.modal) {
    std::printf("  %s: %d modes (Sturm check %d = %d)\n", run.name.c_str(),
                static_cast<int>(run.result.eigenvalues.size()), run.result.sturm_count,
                run.result.sturm_expected);
    std::printf("    mode  frequency_hz   eff.mass x/y/z fraction      residual\n");
    for (Index i = 0; i < run.result.eigenvalues.size(); ++i) {
      auto frac = [&](int d) {
        return s.mass.free_mass(d) > 0 ? run.effective_mass(i, d) / s.mass.free_mass(d) : 0.0;
      };
      std::printf("    %4d  %12.5f   %5.3f %5.3f %5.3f   %9.2e\n", static_cast<int>(i + 1),
                  run.result.frequencies_hz(i), frac(0), frac(1), frac(2),
                  run.result.relative_residuals(i));
    }
  }
  for (const auto& h : r.harmonic) print_harmonic(h);
  for (const auto& st : r.statics) print_static(st);
  print_measure(r);
}

void print_measure(const study::RunResults& r) {
  for (const auto& sim : r.simulations) {
    std::printf("  %s: simulated %d samples × %d channels at %.6g Hz (%.6g s)\n", sim.name.c_str(),
                static_cast<int>(sim.record.n_samples()), static_cast<int>(sim.record.n_channels()),
                sim.record.sample_rate, sim.record.duration());
  }
  for (const auto& id : r.identifications) {
    int exact = 0, ls = 0, reg = 0;
    double cmax = 0;
    for (const auto& l : id.spectrum.lines) {
      exact += l.solve == inverse::LineSolve::exact;
      ls += l.solve == inverse::LineSolve::least_squares;
      reg += l.solve == inverse::LineSolve::regularised;
      cmax = std::max(cmax, l.condition);
    }
    std::printf("  %s: %d lines from %d channels, method %s (%d exact, %d least squares, %d "
                "regularised; max condition %.3g)\n",
                id.name.c_str(), static_cast<int>(id.spectrum.n_lines()),
                static_cast<int>(id.n_channels), id.method.c_str(), exact, ls, reg, cmax);
    std::printf("    component   frequency_hz    amplitude   phase_deg\n");
    for (const auto& t : id.tones) {
      std::printf("    %-10s %13.4f %12.5g %11.2f\n",
                  study::direction_name(id.directions[static_cast<std::size_t>(t.input)]),
                  t.frequency_hz, t.amplitude, t.phase * 180.0 / std::numbers::pi);
    }
  }
  for (const auto& ev : r.evaluations) {
    std::printf("  %s: %s → %s, band %.4g–%.4g Hz (Butterworth order %d, %s), running %.4g Hz\n",
                ev.name.c_str(), ev.before.c_str(), ev.after.c_str(), ev.f_low_hz, ev.f_high_hz,
                ev.order, ev.zero_phase ? "zero phase" : "forward", ev.running_hz);
    std::printf("    channel                          band RMS before      after  reduction"
                "   at running before      after  reduction\n");
    for (std::size_t i = 0; i < ev.labels.size(); ++i) {
      const Index c = static_cast<Index>(i);
      std::printf("    %-30s %12.4e %10.4e %8.1f %%  %15.4e %10.4e %8.1f %%\n",
                  ev.labels[i].c_str(), ev.rms_before(c), ev.rms_after(c),
                  ev.rms_reduction_percent(c), ev.tone_before(c), ev.tone_after(c),
                  ev.tone_reduction_percent(c));
    }
  }
  print_bars(r.bars);
  for (const auto& o : r.optimise) print_optimise(o);
  for (const auto& u : r.updates) print_update(u);
  for (const auto& sr : r.sensitivity) print_sensitivity(sr);
}

/// Normalised sensitivities (p/f)(∂f/∂p) per mode (rows) and parameter (columns P1, P2, ...).
void print_sensitivity(const study::SensitivityRun& r) {
  static const char* dirs[6] = {"x", "y", "z", "rx", "ry", "rz"};
  std::printf("  %s: normalised sensitivities (p/f)(df/dp) of %d modes\n", r.name.c_str(),
              static_cast<int>(r.frequencies_hz.size()));
  for (std::size_t j = 0; j < r.parameters.size(); ++j) {
    std::printf("    P%-3zu %-36s = %.6g %s\n", j + 1, r.parameters[j].c_str(),
                r.values(static_cast<Index>(j)), r.units[j].c_str());
  }
  std::printf("    mode  frequency_hz  dir  eff.mass ");
  for (std::size_t j = 0; j < r.parameters.size(); ++j) std::printf("  %8s", ("P" + std::to_string(j + 1)).c_str());
  std::printf("\n");
  for (Index i = 0; i < r.frequencies_hz.size(); ++i) {
    bool repeated = false;
    for (const auto& cl : r.clusters) {
      for (int k : cl) repeated |= k == i;
    }
    const int d = r.dominant[static_cast<std::size_t>(i)];
    const double frac = r.free_mass(d) > 0 ? r.effective_mass(i, d) / r.free_mass(d) : 0.0;
    std::printf("    %4d  %12.5f  %-3s  %5.3f%s   ", static_cast<int>(i + 1), r.frequencies_hz(i),
                dirs[d], frac, repeated ? "*" : " ");
    for (Index j = 0; j < r.normalised.cols(); ++j) std::printf("  %8.4f", r.normalised(i, j));
    std::printf("\n");
  }
  std::printf("    (dir: direction of the largest effective mass, eff.mass: its fraction of the "
              "free mass; *: repeated eigenvalue)\n");
  for (const auto& w : r.warnings) std::printf("    %s\n", w.c_str());
}

void print_bars(const std::vector<study::BarReport>& bars) {
  if (bars.empty()) return;
  std::printf("  bar absorbers (clamped on a rigid base): formula 3EI/l^3, Rayleigh, FE\n");
  std::printf("    bar            length mm  tip kg  formula Hz  Rayleigh Hz   FE Hz y / z"
              "       root stress MPa\n");
  for (const auto& b : bars) {
    std::printf("    %-14s %9.2f  %6.3f  %10.3f  %11.3f  %7.3f / %-7.3f", b.name.c_str(),
                1e3 * b.spec.length, b.estimates.tip_mass, b.estimates.formula_hz_y,
                b.estimates.rayleigh_hz_y, b.fe.bending_y, b.fe.bending_z);
    if (b.operating_amplitude > 0) {
      std::printf("  %.2f at %.3g mm", 1e-6 * std::max(b.root_stress_y, b.root_stress_z),
                  1e3 * b.operating_amplitude);
    }
    std::printf("\n");
    if (b.tuning) {
      std::printf("      tuned to %.3f Hz: l by formula %.2f mm, by FE %.2f mm; the formula's bar "
                  "is off by %+.2f %%\n",
                  b.tuning->target_hz, 1e3 * b.tuning->length_formula,
                  1e3 * b.tuning->length_fe, b.tuning->tuning_error_percent);
    }
  }
}

void print_optimise(const study::OptimiseRun& o) {
  std::printf("  %s: optimise (%s objective) over %zu frequencies\n", o.name.c_str(),
              o.objective.c_str(), o.frequencies_hz.size());
  for (const auto& r : o.runs) {
    std::printf("    %-12s %s, %d iterations, %d evaluations, objective %.6e (%.2f s)\n",
                r.method.c_str(), tmdfe::optimise::to_string(r.result.status), r.result.iterations,
                r.result.n_objective_evaluations + r.result.n_gradient_evaluations,
                r.result.objective, r.result.wall_seconds);
    std::string binding;
    for (const auto& n : r.result.active_constraints) binding += (binding.empty() ? "" : ", ") + n;
    for (const auto& n : r.result.active_bounds) binding += (binding.empty() ? "" : ", ") + n;
    std::printf("      binding: %s\n", binding.empty() ? "none" : binding.c_str());
    for (std::size_t i = 0; i < o.variables.size(); ++i) {
      std::printf("      %-28s %14.6g %s\n", o.variables[i].c_str(),
                  r.result.design(static_cast<Index>(i)), o.units[i].c_str());
    }
  }
  std::printf("    objective: no absorber %.4e, start %.4e, design %.4e\n", o.objective_before,
              o.objective_start, o.objective_after);
  std::printf("    design: absorber  dir   mass kg      k N/m    c N s/m     f_a Hz    zeta_a"
              "  b x d mm     l formula / FE mm  tuning err %%  stroke mm  root MPa\n");
  for (const auto& t : o.table) {
    std::printf("      %-10s %-4s %8.4f %11.5g %10.4g %10.4f %9.2e", t.absorber.c_str(),
                t.direction.c_str(), t.mass, t.k, t.c, t.f_hz, t.zeta);
    if (t.length_fe > 0) {
      std::printf("  %4.1f x %-4.1f %9.2f / %-8.2f %11.2f", 1e3 * t.b, 1e3 * t.d,
                  1e3 * t.length_formula, 1e3 * t.length_fe, t.tuning_error_percent);
    } else {
      std::printf("  %-41s", "");
    }
    std::printf("  %9.4f  %8.2f\n", 1e3 * t.relative_amplitude, 1e-6 * t.root_stress);
  }
  std::printf("    Table 4 form: response at the outputs (RMS over the frequencies)\n");
  std::printf("      output          before m      after m   reduction %%\n");
  for (const auto& ch : o.channels) {
    const std::string label = ch.point + " " + study::direction_name(ch.direction);
    std::printf("      %-14s %11.4e  %11.4e  %8.1f\n", label.c_str(), ch.before_rms,
                ch.after_rms, ch.reduction_percent);
  }
  std::printf("    added mass %.4g kg\n", o.added_mass);
  print_optimise_variants(o);
}

void print_update(const study::UpdateRun& u) {
  const inverse::UpdatingResult& r = u.result;
  std::printf("  %s: model updating, %s, %d iterations, %d model evaluations (%.2f s)\n",
              u.name.c_str(), r.status.c_str(), r.iterations, r.n_evaluations, u.seconds);
  std::printf("    parameter                        start       updated   change %%  unit\n");
  for (std::size_t k = 0; k < u.parameters.size(); ++k) {
    const Index i = static_cast<Index>(k);
    std::printf("    %-28s %11.5g  %12.6g  %8.2f  %s%s\n", u.parameters[k].c_str(), r.start[i],
                r.solution[i], 100.0 * (r.solution[i] - r.start[i]) / r.start[i],
                u.units[k].c_str(),
                std::find_if(r.at_bounds.begin(), r.at_bounds.end(), [&](const std::string& b) {
                  return b.rfind(u.parameters[k] + "=", 0) == 0;
                }) != r.at_bounds.end() ? "  (at a bound)" : "");
  }
  std::printf("    target               measured Hz   mode  before Hz  error %%   mode   after Hz"
              "  error %%   MAC\n");
  for (std::size_t j = 0; j < u.targets.size(); ++j) {
    const Index i = static_cast<Index>(j);
    std::printf("    %-20s %11.4f  %5d %10.4f %8.3f  %5d %10.4f %8.3f", u.targets[j].c_str(),
                u.measured_hz[i], static_cast<int>(r.mode_start[j] + 1), r.frequency_start_hz[i],
                r.error_start_percent[i], static_cast<int>(r.mode[j] + 1), r.frequency_hz[i],
                r.error_percent[i]);
    if (std::isfinite(r.shape_mac[i])) std::printf("  %5.3f", r.shape_mac[i]);
    std::printf("\n");
  }
  if (u.matched) {
    std::printf("    matched: every |error| < %g %%\n", u.tolerance_percent);
  } else {
    std::string which;
    for (Index j : u.unmatched) which += (which.empty() ? "" : ", ") + u.targets[j];
    std::printf("    NOT matched within %g %%: %s\n", u.tolerance_percent, which.c_str());
  }
}

void print_static(const study::StaticRun& st) {
  std::printf("  %s: static, max |u| = %.4e m at %s, equilibrium error %.1e\n", st.name.c_str(),
              st.max_displacement, st.max_displacement_node.c_str(), st.equilibrium_error);
  for (const auto& o : st.outputs) {
    std::printf("    %-28s %12.4e %s\n",
                (o.point + " " + study::direction_name(o.direction)).c_str(), o.value,
                o.direction < 3 ? "m" : "rad");
  }
  std::printf("    reaction resultant F = (%.4g, %.4g, %.4g) N\n", st.reaction_total(0),
              st.reaction_total(1), st.reaction_total(2));
}

void print_harmonic(const study::HarmonicRun& h) {
  std::printf("  %s: %zu frequencies, %s method (%s)\n", h.name.c_str(), h.frequencies_hz.size(),
              h.method.c_str(), h.method_reason.c_str());
  // |value| at the case's `include` frequencies (e.g. the running speed), up to three
  std::vector<std::size_t> at;
  for (double f : h.include_hz) {
    const auto it = std::find(h.frequencies_hz.begin(), h.frequencies_hz.end(), f);
    if (it != h.frequencies_hz.end() && at.size() < 3) {
      at.push_back(static_cast<std::size_t>(it - h.frequencies_hz.begin()));
    }
  }
  std::printf("    output                          peak        at Hz      band RMS");
  for (std::size_t k : at) std::printf("   at %6.2f Hz", h.frequencies_hz[k]);
  std::printf("\n");
  for (const auto& ch : h.channels) {
    static const char* kQuantity[] = {"disp", "vel", "acc"};
    const std::string label = ch.point + " " + study::direction_name(ch.direction) + " " +
                              kQuantity[static_cast<int>(ch.quantity)];
    std::printf("    %-28s %11.4e  %9.3f  ", label.c_str(), ch.peak, ch.peak_hz);
    if (ch.rms_band >= 0) {
      std::printf("%11.4e", ch.rms_band);
    } else {
      std::printf("%11s", "");
    }
    for (std::size_t k : at) std::printf("   %12.4e", std::abs(ch.values[k]));
    std::printf("\n");
  }
}

int run_guarded(const std::function<void()>& body) {
  try {
    body();
    return 0;
  } catch (const InputError& e) {
    std::cerr << e.what() << std::endl;
    return 1;
  } catch (const NumericalError& e) {
    std::cerr << "numerical failure: " << e.what() << std::endl;
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "internal error: " << e.what() << std::endl;
    return 3;
  }
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"tmdfe: finite-element structural dynamics and vibration-absorber design"};
  app.set_version_flag("--version", std::string("tmdfe ") + TMDFE_VERSION);
  app.require_subcommand(1);

  std::string case_path, out_dir;
  bool quiet = false;
  auto* run = app.add_subcommand("run", "Run every analysis of a case file and write results");
  run->add_option("CASE", case_path, "case file (YAML, format v1: docs/case-format.md)")
      ->required();
  run->add_option("-o,--output", out_dir, "output folder (default: results/<case name>)");
  run->add_flag("-q,--quiet", quiet, "no progress messages");

  std::string check_path;
  auto* check = app.add_subcommand("check", "Validate a case file and its model, solve nothing");
  check->add_option("CASE", check_path, "case file")->required();

  std::string sim_path, sim_dir;
  bool sim_quiet = false;
  auto* simulate = app.add_subcommand(
      "simulate", "Run the simulate analyses of a case and write their records (CSV)");
  simulate->add_option("CASE", sim_path, "case file")->required();
  simulate->add_option("-o,--output", sim_dir,
                       "folder for the records (default: each measurement's file, relative to "
                       "the case file)");
  simulate->add_flag("-q,--quiet", sim_quiet, "no progress messages");

  CLI11_PARSE(app, argc, argv);

  if (*simulate) {
    return run_guarded([&] {
      const study::Case c = study::read_case(sim_path);
      study::Log log;
      if (!sim_quiet) log = log_line;
      const study::BuiltModel m = study::build_model(c);
      const study::System s = study::build_system(c, m);
      const auto runs = study::run_simulations(c, m, s, log);
      if (runs.empty()) {
        throw InputError(sim_path + ": no analysis of type simulate; expected at least one "
                         "for tmdfe simulate");
      }
      const auto files = study::write_records(runs, sim_dir);
      study::RunResults r;
      r.simulations = runs;
      std::printf("%s\n", c.title.empty() ? c.file.c_str() : c.title.c_str());
      print_measure(r);
      for (const auto& f : files) std::printf("  record: %s\n", f.c_str());
    });
  }

  if (*check) {
    return run_guarded([&] {
      const study::Case c = study::read_case(check_path);
      const study::BuiltModel m = study::build_model(c);
      study::load_measurements(c);
      const study::System s = study::build_system(c, m);
      study::check_parameters(c, m);
      std::printf("%s: ok (%d nodes, %d free DOF, %zu analyses)\n", check_path.c_str(),
                  m.model.mesh.n_nodes(), s.constraints.n_reduced(), c.analyses.size());
    });
  }
  return run_guarded([&] {
    const auto t0 = std::chrono::steady_clock::now();
    const study::Case c = study::read_case(case_path);
    if (out_dir.empty()) out_dir = "results/" + std::filesystem::path(case_path).stem().string();
    study::Log log;
    if (!quiet) log = log_line;
    const study::BuiltModel m = study::build_model(c);
    const study::MeasurementRecords records = study::load_measurements(c);
    const study::System s = study::build_system(c, m);
    const study::RunResults r = study::run_analyses(c, records, m, s, log);
    const auto files = study::write_results(c, m, s, r, out_dir);
    print_summary(c, m, s, r);
    const double secs =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::printf("  results (%.2f s) in %s/: ", secs, out_dir.c_str());
    for (std::size_t i = 0; i < files.size(); ++i) {
      std::printf("%s%s", i ? ", " : "", files[i].filename().c_str());
    }
    std::printf("\n");
  });
}
