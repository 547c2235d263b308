// tmdfe command-line interface: thin layer over study/. Exit codes: 0 ok, 1 bad input,
// 2 numerical failure, 3 internal error.
#include <CLI/CLI.hpp>
#include <chrono>
#include <filesystem>
#include <functional>
#include <iostream>

#include "common/error.h"
#include "study/analyses/run_case.h"
#include "study/build/build_model.h"
#include "study/build/parameters.h"
#include "study/case/case.h"
#include "study/results/print_summary.h"
#include "study/results/write_records.h"
#include "study/results/write_results.h"

namespace {

using namespace tmdfe;

void log_line(const std::string& s) { std::cerr << "tmdfe: " << s << std::endl; }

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
      study::print_simulate_summary(c, runs, files);
    });
  }

  if (*check) {
    return run_guarded([&] {
      const study::Case c = study::read_case(check_path);
      const study::BuiltModel m = study::build_model(c);
      study::load_measurements(c);
      const study::System s = study::build_system(c, m);
      study::check_parameters(c, m);
      study::print_check_summary(check_path, c, m, s);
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
    study::print_summary(c, m, s, r);
    study::print_files_written(
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), out_dir,
        files);
  });
}
