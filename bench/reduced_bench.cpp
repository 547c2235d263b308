// Reduced design loop benchmark: the coarse test rig (tests/cases/rig_small.yaml: pump on a
// beam-and-shell platform, three bars) regenerated at a finer deck mesh, its bar design on
// the full model and on a Craig–Bampton reduction: DOF counts, reduction time, time per
// objective evaluation (responses and adjoint gradients at the design frequencies) of each,
// the ratio, and the reduced-vs-full FRF error over the check band.
// Usage: reduced_bench [element_size_m = 0.1] [cutoff_hz = 150]
#include <cstdio>
#include <cstdlib>
#include <string>

#include "bench_util.h"
#include "study/analyses/optimise/optimise_reduction.h"

using namespace tmdfe;

namespace {

double time_eval(const absorber::DesignModel& model, const Vector& p,
                 const std::vector<absorber::ResponsePoint>& pts,
                 const std::vector<absorber::Output>& outs, int reps) {
  const double t0 = bench::now();
  for (int r = 0; r < reps; ++r) {
    absorber::harmonic_outputs(model, p * (1.0 + 1e-9 * r), pts, outs, true);
  }
  return (bench::now() - t0) / reps;
}

}  // namespace

int main(int argc, char** argv) {
  const double h = argc > 1 ? std::atof(argv[1]) : 0.1;
  const double cutoff = argc > 2 ? std::atof(argv[2]) : 150.0;
  study::Case c =
      study::read_case(std::string(TMDFE_SOURCE_DIR) + "/tests/cases/rig_small.yaml");
  study::PlatformDef& pd = c.platforms.front().second;
  pd.params.element_size = h;
  study::OptimiseAnalysisDef d = c.analyses.front().as<study::OptimiseAnalysisDef>();
  d.reduction->cutoff_hz = cutoff;
  d.reduction->band_hz = std::array<double, 2>{30.0, 65.0};
  d.compare_rigid = false;  // the flexible frame's design loop only

  const double t_setup = bench::now();
  const study::BuiltModel m = study::build_model(c);
  const study::System s = study::build_system(c, m);
  const study::detail::OptimiseInputs in = study::detail::optimise_inputs(c, d, m, s);
  const study::detail::DesignSetup full = study::detail::make_setup(in, in.flexible, in.specs);
  const double setup_s = bench::now() - t_setup;
  const study::detail::ReducedSetup red = study::detail::reduce_setup(in, full);
  absorber::DesignProblem full_problem(*full.model, full.objective, full.constraints, full.start);
  absorber::DesignProblem red_problem(*red.model, red.objective, red.constraints, full.start);
  const study::ReductionReport rep =
      study::detail::check_reduction(in, full, red, full.start, full_problem, red_problem);

  const int reps_full = 3, reps_red = 50;
  const double tf = time_eval(*full.model, full.start, full.objective.response.points,
                              full.objective.response.outputs, reps_full);
  const double tr = time_eval(*red.model, full.start, red.objective.response.points,
                              red.objective.response.outputs, reps_red);
  std::printf("reduced design loop benchmark: deck element size %.3f m, cut-off %.0f Hz\n", h,
              cutoff);
  std::printf("  full model:     %d DOF (model build + bar design setup %.2f s)\n",
              full.model->n_dofs(), setup_s);
  std::printf("  reduced model:  %d DOF = %d boundary + %d modes (up to %.1f Hz), reduction %.3f s\n",
              red.model->n_dofs(), red.model->n_boundary(), red.model->n_modes(),
              rep.highest_interface_mode_hz, red.model->seconds());
  std::printf("  time per objective evaluation (%zu frequencies, adjoint gradient): full %.4e s, "
              "reduced %.4e s, ratio %.1f\n",
              full.objective.response.points.size(), tf, tr, tf / tr);
  std::printf("  FRF error reduced vs full, %.0f-%.0f Hz: %.3g %% (at %.2f Hz, %s)\n",
              rep.check_band_hz[0], rep.check_band_hz[1], rep.frf_error_percent,
              rep.frf_error_frequency_hz, rep.frf_error_output.c_str());
  std::printf("  objective at the start: full %.6e, reduced %.6e\n", rep.objective_full,
              rep.objective_reduced);
  std::printf("  peak memory %.0f MiB\n", bench::peak_rss_mib());
  return 0;
}
