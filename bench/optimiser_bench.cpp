// The default rig design (cases/pump_rig.yaml, analysis `design`: worst case over 47 Hz ± 4 %
// and mounts ± 15 %, no amplification, on the Craig–Bampton models) solved by multi-start
// Ipopt (the analysis' starts), NLopt's global methods (AUGLAG+MLSL-LDS with L-BFGS, DIRECT-L,
// ISRES) and Nelder–Mead, on the same problem in one run: best objective, evaluations (value
// and gradient), wall time, and the ratios against the best global method.
//
//   build/bench/optimiser_bench [case.yaml] [global evaluation budget, default 3000]
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include "absorber/objective.h"
#include "bench_util.h"
#include "optimise/multistart.h"
#include "optimise/nelder_mead.h"
#include "optimise/nlopt_global.h"
#include "study/analyses/optimise/optimise_placement.h"
#include "study/analyses/optimise/optimise_reduction.h"
#include "study/build/build_model.h"

using namespace tmdfe;

namespace {

struct Row {
  std::string method;
  double objective = 0;
  int values = 0, gradients = 0;
  double seconds = 0;
  std::string status;
};

void print(const Row& r, const Row& ref) {
  std::printf("%-26s %-8s %14.6e %9.4f %8d %8d %9.2f %8.2f\n", r.method.c_str(), r.status.c_str(),
              r.objective, r.objective / ref.objective, r.values, r.gradients, r.seconds,
              double(ref.values + ref.gradients) / std::max(1, r.values + r.gradients));
}

}  // namespace

int main(int argc, char** argv) {
  const std::string file =
      argc > 1 ? argv[1] : std::string(TMDFE_SOURCE_DIR) + "/cases/pump_rig.yaml";
  const int budget = argc > 2 ? std::atoi(argv[2]) : 3000;
  const study::Case c = study::read_case(file);
  const study::AnalysisDef* a = nullptr;
  for (const study::AnalysisDef& x : c.analyses)
    if (x.type() == study::AnalysisType::optimise) a = &x;
  if (!a) {
    std::fprintf(stderr, "no optimise analysis in %s\n", file.c_str());
    return 1;
  }
  const study::OptimiseAnalysisDef& d = a->as<study::OptimiseAnalysisDef>();
  const double t0 = bench::now();
  const study::BuiltModel m = study::build_model(c);
  const study::System s = study::build_system(c, m);
  const study::detail::OptimiseInputs in = study::detail::optimise_inputs(c, d, m, s);
  // the bars at the case's mounting points (the placement step is not benchmarked)
  const std::vector<study::detail::DesignSetup> setups =
      study::detail::make_flexible_setups(in, in.specs);
  std::vector<std::unique_ptr<study::detail::ReducedSetup>> red;
  std::vector<absorber::DesignScenario> sc;
  for (const study::detail::DesignSetup& st : setups) {
    red.push_back(std::make_unique<study::detail::ReducedSetup>(study::detail::reduce_setup(in, st)));
    sc.push_back({st.scenario.empty() ? "nominal" : st.scenario, red.back()->model.get(),
                  red.back()->objective, red.back()->constraints});
  }
  if (setups.size() == 1) sc.front().name.clear();
  const double t_setup = bench::now() - t0;
  absorber::DesignProblem problem(sc, setups.front().start);
  std::printf("optimiser_bench: %s, %lld variables, %lld constraints, %zu scenario(s), "
              "%lld reduced DOF, set-up %.2f s, peak RSS %.0f MiB\n",
              file.c_str(), (long long)problem.n_parameters(), (long long)problem.n_constraints(),
              sc.size(), (long long)red.front()->model->n_dofs(), t_setup, bench::peak_rss_mib());

  std::vector<Row> rows;
  auto run = [&](const std::string& name, auto&& solve) {
    const int v0 = problem.n_value_evaluations(), g0 = problem.n_gradient_evaluations();
    const double t = bench::now();
    const optimise::DesignResult r = solve();
    rows.push_back({name, r.objective, problem.n_value_evaluations() - v0,
                    problem.n_gradient_evaluations() - g0, bench::now() - t,
                    optimise::to_string(r.status)});
    std::fflush(stdout);
  };
  // multi-start Ipopt from the analysis' starts
  std::vector<optimise::StartPoint> starts{{"case", setups.front().start},
                                           {"tuned", study::detail::tuned_start(in, setups.front())}};
  for (optimise::StartPoint& p : optimise::space_filling_starts(problem, d.starts.space_filling,
                                                                d.starts.seed))
    starts.push_back(p);
  optimise::IpoptOptions ipopt;
  ipopt.max_iter = d.max_iterations;
  run("ipopt multi-start (" + std::to_string(starts.size()) + ")",
      [&] { return optimise::solve_multistart(problem, starts, ipopt).best; });
  for (optimise::NloptGlobal g : {optimise::NloptGlobal::mlsl_lds, optimise::NloptGlobal::direct_l,
                                  optimise::NloptGlobal::isres}) {
    run(std::string("nlopt ") + optimise::to_string(g),
        [&] { return optimise::solve_nlopt_global(problem, g, budget, 1); });
  }
  run("nelder-mead (penalty)", [&] { return optimise::solve_nelder_mead(problem, {}); });

  std::size_t best_global = 1;
  for (std::size_t i = 1; i + 1 < rows.size(); ++i)
    if (rows[i].status == "solved" && rows[i].objective < rows[best_global].objective) best_global = i;
  std::printf("%-26s %-8s %14s %9s %8s %8s %9s %8s\n", "method", "status", "objective",
              "/ global", "values", "grads", "wall s", "evals x");
  for (const Row& r : rows) print(r, rows[best_global]);
  const Row& ip = rows.front();
  std::printf("ipopt vs best global (%s): objective %+.3f %% (target within 1 %%), "
              "%.1fx fewer evaluations (target >= 10x)\n",
              rows[best_global].method.c_str(),
              100.0 * (ip.objective / rows[best_global].objective - 1.0),
              double(rows[best_global].values + rows[best_global].gradients) /
                  std::max(1, ip.values + ip.gradients));
  std::printf("peak RSS %.0f MiB\n", bench::peak_rss_mib());
  return 0;
}
