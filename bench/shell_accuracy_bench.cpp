// Accuracy per DOF benchmark (not a test): NAFEMS FV16 (10 m × 10 m cantilevered plate,
// t = 0.05 m, E = 200 GPa, ν = 0.3, ρ = 8000 kg/m³; targets 0.421, 1.029, 2.582, 3.306,
// 3.753, 6.555 Hz) on n × n MITC4 and MITC9 meshes. Both elements converge to values
// 0.5–1.0 % below these (Ritz upper-bound) targets, so accuracy is measured against the
// converged solution (MITC9 on 24 × 24) and the error against the targets printed beside it.
// Per mesh: reduced DOF, the largest error of the first six modes, and the wall time of
// assembly, constraints and the modal solve. Then, per element, the coarsest mesh with all
// six within 0.5 % of the converged values, its DOF and time.
// Usage: shell_accuracy_bench [max_n_mitc4] (default 64).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "bench_util.h"
#include "fem/assembly.h"
#include "fem/constraints.h"
#include "mesh/structured.h"
#include "solver/modal_solver.h"

using namespace tmdfe;

namespace {

const double kFv16[6] = {0.421, 1.029, 2.582, 3.306, 3.753, 6.555};

struct Run {
  int n = 0;
  Index dofs = 0;
  double max_err = 0;         ///< largest |f/f_converged − 1| of the first six modes
  double max_err_target = 0;  ///< largest |f/target − 1|
  double seconds = 0;  ///< assembly + constraints + modal solve (wall)
  double f[6] = {};
};

double g_converged[6] = {};

Run fv16(int n, bool quadratic) {
  const double t0 = bench::now();
  fem::Model m;
  mesh::PlateOptions o;
  o.quadratic = quadratic;
  const auto g = mesh::rectangular_plate(m.mesh, Vec3::Zero(), Vec3(10, 0, 0), Vec3(0, 10, 0), n,
                                         n, o);
  const fem::Material mat{200e9, 0.3, 8000};
  auto add = [&](const fem::ShellNodes& nodes) {
    fem::Shell s;
    s.nodes = nodes;
    s.thickness = 0.05;
    s.material = mat;
    m.shells.push_back(s);
  };
  for (const auto& q : g.quads9) add(q);
  for (const auto& q : g.quads) add(q);
  const int lines = quadratic ? 2 * n : n;
  for (int j = 0; j <= lines; ++j) {
    for (int c = 0; c < 6; ++c) m.fixed.push_back({g.node(0, j), c});
  }
  const fem::GlobalMatrices gm = fem::assemble(m);
  const fem::Constraints con(m);
  solver::ModalOptions mo;
  mo.n_modes = 6;
  const auto r = solver::solve_modes(con.reduce(gm.K), con.reduce(gm.M), mo);
  Run run;
  run.seconds = bench::now() - t0;
  run.n = n;
  run.dofs = con.n_reduced();
  if (r.status != solver::ModalStatus::success) {
    std::fprintf(stderr, "modal solve failed: %s\n", r.message.c_str());
    std::exit(2);
  }
  for (int i = 0; i < 6; ++i) {
    run.f[i] = r.frequencies_hz(i);
    run.max_err_target = std::max(run.max_err_target, std::abs(run.f[i] / kFv16[i] - 1));
    if (g_converged[0] > 0) {
      run.max_err = std::max(run.max_err, std::abs(run.f[i] / g_converged[i] - 1));
    }
  }
  return run;
}

void report(const char* name, const std::vector<int>& meshes, bool quadratic) {
  std::printf("\n%s\n  %-7s %8s %10s %10s %9s   modes 1-6 (Hz)\n", name, "mesh", "DOF",
              "max err", "vs target", "time (s)");
  const Run* first_ok = nullptr;
  std::vector<Run> runs;
  runs.reserve(meshes.size());
  for (int n : meshes) {
    runs.push_back(fv16(n, quadratic));
    const Run& r = runs.back();
    std::printf("  %3dx%-3d %8lld %9.3f%% %9.3f%% %9.3f  ", n, n, static_cast<long long>(r.dofs),
                100 * r.max_err, 100 * r.max_err_target, r.seconds);
    for (double f : r.f) std::printf(" %.4f", f);
    std::printf("\n");
    if (!first_ok && r.max_err <= 0.005) first_ok = &runs.back();
  }
  if (first_ok) {
    std::printf("  0.5 %% of converged on the first six modes: %dx%d, %lld DOF, %.3f s\n",
                first_ok->n,
                first_ok->n, static_cast<long long>(first_ok->dofs), first_ok->seconds);
  } else {
    std::printf("  0.5 %% on the first six modes: not reached up to %dx%d\n", meshes.back(),
                meshes.back());
  }
}

}  // namespace

int main(int argc, char** argv) {
  const int max4 = argc > 1 ? std::atoi(argv[1]) : 64;
  std::printf("NAFEMS FV16, accuracy per DOF: MITC4 vs MITC9 (targets");
  for (double f : kFv16) std::printf(" %.3f", f);
  std::printf(" Hz)\n");
  const Run ref = fv16(24, true);
  std::copy(ref.f, ref.f + 6, g_converged);
  std::printf("converged (MITC9 24x24, %lld DOF):", static_cast<long long>(ref.dofs));
  for (double f : g_converged) std::printf(" %.4f", f);
  std::printf(" Hz\n");
  std::vector<int> m4;
  for (int n : {4, 8, 12, 16, 20, 24, 32, 48, 64, 96, 128}) {
    if (n <= max4) m4.push_back(n);
  }
  report("MITC4", m4, false);
  report("MITC9", {2, 3, 4, 5, 6, 8, 12, 16}, true);
  return 0;
}
