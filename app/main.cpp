// tmdfe command-line interface: thin layer over study/. Exit codes: 0 ok, 1 bad input,
// 2 numerical failure, 3 internal error.
#include <CLI/CLI.hpp>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <iostream>
#include <memory>
#include <thread>
#include <unistd.h>

#include "common/atomic_output.h"
#include "common/error.h"
#include "common/progress.h"
#include "dry_run.h"
#include "export.h"
#include "fem/model_io.h"
#include "solver/petsc_client.h"
#include "study/analyses/run_case.h"
#include "study/build/build_model.h"
#include "study/build/parameters.h"
#include "study/build/validate.h"
#include "study/case/case.h"
#include "study/results/print_summary.h"
#include "study/results/write_records.h"
#include "study/results/write_results.h"

namespace {

using namespace tmdfe;

void log_line(const std::string& s) { progress::message(s); }

/// -q / -v of every subcommand (the same two flags, excluding each other).
struct Verbosity {
  bool quiet = false, verbose = false;
  void add_to(CLI::App* sub) {
    auto* q = sub->add_flag("-q,--quiet", quiet, "no progress messages");
    auto* v = sub->add_flag("-v,--verbose", verbose,
                            "more detail: per-step timings, solver statistics");
    q->excludes(v);
  }
  /// The progress level on stderr (common/progress.h).
  void apply() const {
    progress::Settings s;
    s.level = quiet ? progress::Level::quiet
                    : verbose ? progress::Level::verbose : progress::Level::normal;
    progress::configure(s);
  }
};

/// A usage error (CLI11's parse errors: unknown option, missing argument, bad value) as one
/// line with the --help hint; exit code 1 like any bad input (CLI11's own codes are 100+).
int usage_error(const CLI::App& app, const CLI::ParseError& e) {
  std::string text = e.what();
  for (char& ch : text) {
    if (ch == '\n' || ch == '\r') ch = ' ';
  }
  while (!text.empty() && text.back() == ' ') text.pop_back();
  const std::vector<std::string> rest = app.remaining();
  if (!rest.empty() && text.find(rest.front()) == std::string::npos) {
    text += " (not understood: " + rest.front() + ")";
  }
  std::string command = "tmdfe";
  for (const CLI::App* sub : app.get_subcommands()) command += " " + sub->get_name();
  std::cerr << "tmdfe: usage error: " << text << "; run '" << command
            << " --help' for usage" << std::endl;
  return 1;
}

/// `body`'s value, timed as a progress task `name` (shown when long; timed with -v).
template <class F>
auto step(const std::string& name, F&& body) {
  progress::Task task(name, 0, progress::Timing::always);
  return body();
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
  } catch (const std::filesystem::filesystem_error& e) {
    // Writing an output file or folder failed (disk full, permission, a file in the way):
    // the user's environment, so exit 1 like bad input, naming the path and the reason.
    std::cerr << "cannot write " << e.path1().string() << ": " << e.code().message()
              << std::endl;
    return 1;
  } catch (const std::bad_alloc&) {
    std::cerr << "out of memory: the run needs more memory than the machine has (tmdfe check "
                 "prints the size estimates)"
              << std::endl;
    return 3;
  } catch (const std::exception& e) {
    std::cerr << "internal error: " << e.what() << std::endl;
    return 3;
  }
}

/// The case read, and its size estimated before anything is built.
study::Case read_sized(const std::string& path, const study::Limits& limits) {
  study::Case c = study::read_case(path);
  study::check_model_size(c, limits);
  return c;
}

/// A case read, validated, built and assembled: the one validation pass that check, run and
/// simulate share (simulate without reading the records it writes), in member order. All of
/// it happens before any analysis runs.
struct Prepared {
  study::Case c;
  study::BuiltModel m;
  study::MeasurementRecords records;
  study::System s;
  std::vector<study::SizeEstimate> estimates;

  Prepared(const std::string& path, const study::Limits& limits, bool load_records,
           study::MechanismCheck mechanisms)
      : c(step("reading the case", [&] { return read_sized(path, limits); })),
        m(step("building the model", [&] { return study::build_model(c); })),
        records(step("reading the measurements",
                     [&] {
                       return load_records ? study::load_measurements(c)
                                           : study::MeasurementRecords{};
                     })),
        s(step("assembling K and M", [&] { return study::build_system(c, m, mechanisms); })),
        estimates(step("validating the model",
                       [&] { return study::validate_model(c, m, s, limits); })) {}
};

std::unique_ptr<Prepared> prepare(
    const std::string& path, const study::Limits& limits, bool load_records,
    study::MechanismCheck mechanisms = study::MechanismCheck::when_needed) {
  return std::make_unique<Prepared>(path, limits, load_records, mechanisms);
}

/// "--max-memory 8G": bytes with an optional k, M, G or T (powers of 1000) suffix.
std::string parse_memory(const std::string& text, double& bytes) {
  std::size_t used = 0;
  double v = 0;
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) {
    return "'" + text + "': expected a size such as 8G, 500M or 2e9";
  }
  const std::string suffix = text.substr(used);
  const double scale = suffix.empty() || suffix == "B"                    ? 1
                       : suffix == "k" || suffix == "K" || suffix == "kB" ? 1e3
                       : suffix == "M" || suffix == "MB"                  ? 1e6
                       : suffix == "G" || suffix == "GB"                  ? 1e9
                       : suffix == "T" || suffix == "TB"                  ? 1e12
                                                                          : 0;
  if (scale == 0 || !(v > 0) || !std::isfinite(v)) {
    return "'" + text + "': expected a positive size such as 8G, 500M or 2e9 (bytes)";
  }
  bytes = v * scale;
  return "";
}

/// --backend petsc: the driver of the PETSc ranks for the prepared case (whose analyses
/// check_backend_analyses has accepted), after checking that tmdfe-petsc was built.
std::unique_ptr<solver::PetscProcessSolver> petsc_backend(const Prepared& p, int ranks,
                                                          solver::StaticMethod method,
                                                          bool verbose) {
#ifndef TMDFE_HAVE_PETSC
  (void)p, (void)ranks, (void)method, (void)verbose;
  throw InputError(
      "--backend petsc: this tmdfe was built without PETSc; install libpetsc-real3.18-dev, "
      "libslepc-real3.18-dev and openmpi-bin (scripts/install-deps.sh does) and rebuild");
#else
  solver::ProcessLaunch launch;
  launch.ranks = ranks;
  if (const char* l = std::getenv("TMDFE_MPIRUN"); l && *l) launch.launcher = l;
  launch.worker = solver::find_petsc_worker();
  if (launch.worker.empty()) {
    throw InputError("--backend petsc: tmdfe-petsc is not next to this tmdfe (build it: cmake "
                     "finds PETSc, SLEPc and MPI)");
  }
  launch.workdir = std::filesystem::temp_directory_path() /
                   ("tmdfe-petsc-" + std::to_string(::getpid()));
  launch.verbose = verbose;
  return std::make_unique<solver::PetscProcessSolver>(
      fem::serialize_model(p.m.model), p.s.K.rows(), method, std::move(launch));
#endif
}

void print_estimates(const Prepared& p, const study::Limits& limits) {
  for (const study::SizeEstimate& e : p.estimates) {
    std::printf("  size estimate, %s: %s (%s)\n", e.what.c_str(),
                study::format_bytes(e.bytes).c_str(), e.basis.c_str());
  }
  std::printf("  memory limit: %s\n", limits.describe().c_str());
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"tmdfe: finite-element structural dynamics and vibration-absorber design"};
  app.set_version_flag("--version", std::string("tmdfe ") + TMDFE_VERSION);
  app.require_subcommand(1);
  study::Limits limits;
  app.add_option_function<std::string>(
         "--max-memory",
         [&](const std::string& s) {
           const std::string error = parse_memory(s, limits.max_memory_bytes);
           if (!error.empty()) throw CLI::ValidationError("--max-memory", error);
         },
         "memory limit for the size estimates (default: the machine's memory), e.g. 8G")
      ->type_name("SIZE");
  Verbosity verbosity;

  std::string case_path, out_dir;
  bool dry_run = false;
  auto* run = app.add_subcommand("run", "Run every analysis of a case file and write results");
  run->add_option("CASE", case_path, "case file (YAML, format v1: docs/case-format.md)")
      ->required();
  run->add_option("-o,--output", out_dir, "output folder (default: results/<case name>)");
  run->add_flag("-n,--dry-run", dry_run,
                "validate, print the model size and the analyses that would run with their "
                "size estimates; solve and write nothing");
  study::ResultOptions result_options;
  run->add_option_function<std::string>(
         "--vtu",
         [&](const std::string& v) {
           if (!mesh::parse_vtu_format(v, result_options.vtu.format)) {
             throw CLI::ValidationError("--vtu", "'" + v + "': expected ascii, binary or zlib");
           }
         },
         "format of the ParaView .vtu files: binary (default; appended raw), zlib (binary, "
         "compressed) or ascii (text, for debugging)")
      ->type_name("FORMAT");
  std::string backend = "serial";
  int ranks = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  std::string static_solver = "direct";
  run->add_option("--backend", backend,
                  "where the modal and static analyses are solved: serial (default; CHOLMOD, "
                  "Spectra, MUMPS) or petsc (PETSc/SLEPc over MPI: docs/petsc-backend.md)")
      ->check(CLI::IsMember({"serial", "petsc"}));
  auto* ranks_opt =
      run->add_option("--ranks", ranks, "MPI ranks of --backend petsc (default: the cores)")
          ->check(CLI::Range(1, 1 << 20));
  auto* static_opt = run->add_option("--static-solver", static_solver,
                  "linear solver of --backend petsc's static analyses: direct (MUMPS) or "
                  "cg-gamg (CG with algebraic multigrid, for large shells)")
      ->check(CLI::IsMember({"direct", "cg-gamg"}));
  verbosity.add_to(run);
  // --ranks and --static-solver mean something only to the PETSc backend: an error, not a
  // silently serial run.
  run->callback([&] {
    for (const CLI::Option* o : {ranks_opt, static_opt}) {
      if (o->count() > 0 && backend != "petsc") {
        throw CLI::ValidationError(o->get_name(), "needs --backend petsc");
      }
    }
  });

  std::string check_path;
  auto* check = app.add_subcommand("check", "Validate a case file and its model, solve nothing");
  check->add_option("CASE", check_path, "case file")->required();
  verbosity.add_to(check);

  std::string sim_path, sim_dir;
  auto* simulate = app.add_subcommand(
      "simulate", "Run the simulate analyses of a case and write their records (CSV)");
  simulate->add_option("CASE", sim_path, "case file")->required();
  simulate->add_option("-o,--output", sim_dir,
                       "folder for the records (default: each measurement's file, relative to "
                       "the case file)");
  verbosity.add_to(simulate);

  cli::ExportOptions export_options;
  verbosity.add_to(cli::add_export_command(app, export_options));

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help, --version
    return usage_error(app, e);
  }
  verbosity.apply();

  if (*simulate) {
    return run_guarded([&] {
      if (!sim_dir.empty()) cli::check_record_folder(sim_dir);
      const auto p = prepare(sim_path, limits, false);
      study::Log log;
      if (!verbosity.quiet) log = log_line;
      const auto runs = study::run_simulations(p->c, p->m, p->s, log);
      if (runs.empty()) {
        throw InputError(sim_path +
                         ": no analysis of type simulate; expected at least one "
                         "for tmdfe simulate");
      }
      const auto files = step("writing the records", [&] { return study::write_records(runs, sim_dir); });
      study::print_simulate_summary(p->c, runs, files);
    });
  }

  if (app.got_subcommand("export")) {
    return run_guarded([&] { cli::run_export(export_options, limits, verbosity.quiet); });
  }

  if (*check) {
    return run_guarded([&] {
      // check solves nothing: the LLᵀ of K stands in for the modal solve's own mechanism test
      const auto p = prepare(check_path, limits, true, study::MechanismCheck::always);
      study::print_check_summary(check_path, p->c, p->m, p->s);
      print_estimates(*p, limits);
    });
  }
  return run_guarded([&] {
    const auto t0 = std::chrono::steady_clock::now();
    if (out_dir.empty()) out_dir = "results/" + std::filesystem::path(case_path).stem().string();
    check_output_folder(out_dir);  // before any work: a bad -o is an input error
    const auto p = prepare(case_path, limits, true);
    if (backend == "petsc") study::check_backend_analyses(p->c, "petsc");
    if (dry_run) {
      cli::print_dry_run(p->c, p->m, p->s, p->estimates, limits, out_dir);
      return;
    }
    study::Log log;
    if (!verbosity.quiet) log = log_line;
    std::unique_ptr<solver::PetscProcessSolver> distributed;
    if (backend == "petsc") {
      distributed = petsc_backend(*p, ranks,
                                  static_solver == "cg-gamg" ? solver::StaticMethod::cg_gamg
                                                             : solver::StaticMethod::direct,
                                  verbosity.verbose);
    }
    study::RunResults r =
        study::run_analyses(p->c, p->records, p->m, p->s, log, distributed.get());
    if (distributed) r.backend_solves = distributed->history();
    const auto files = step("writing the results", [&] {
      return study::write_results(p->c, p->m, p->s, r, out_dir, result_options);
    });
    study::print_summary(p->c, p->m, p->s, r);
    study::print_files_written(
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), out_dir,
        files);
  });
}
