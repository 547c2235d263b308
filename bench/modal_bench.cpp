// Modal benchmark (not a test): a generated 3D steel frame of about 100 000 DOF, 20 lowest
// modes. Prints DOF, non-zeros, factor fill, factorisation time, eigen time and peak memory.
// Usage: modal_bench [nx ny nz] [n_modes]
#include <chrono>
#include <cstdio>
#include <cstdlib>

#include "bench_util.h"
#include "fem/assembly.h"
#include "fem/constraints.h"
#include "fem/section.h"
#include "solver/cholmod_solver.h"
#include "solver/modal_solver.h"

using namespace tmdfe;

namespace {

using bench::now;
using bench::peak_rss_mib;

/// nx × ny × nz grid of nodes 1 m apart joined by beams along x, y and z; bottom layer
/// clamped.
fem::Model frame(int nx, int ny, int nz) {
  fem::Model m;
  const fem::Material steel{210e9, 0.3, 7850};
  const auto s = fem::rect_hollow_section(0.1, 0.1, 0.005, steel.nu);
  auto id = [&](int i, int j, int k) { return (k * ny + j) * nx + i; };
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) m.mesh.add_node(Vec3(i, j, k) * 1.0);
  for (int k = 0; k < nz; ++k) {
    for (int j = 0; j < ny; ++j) {
      for (int i = 0; i < nx; ++i) {
        if (i + 1 < nx) m.beams.push_back({id(i, j, k), id(i + 1, j, k), Vec3::UnitZ(), s, steel, 0});
        if (j + 1 < ny) m.beams.push_back({id(i, j, k), id(i, j + 1, k), Vec3::UnitZ(), s, steel, 0});
        if (k + 1 < nz) m.beams.push_back({id(i, j, k), id(i, j, k + 1), Vec3::UnitX(), s, steel, 0});
        if (k == 0)
          for (int c = 0; c < 6; ++c) m.fixed.push_back({id(i, j, k), c});
      }
    }
  }
  return m;
}

}  // namespace

int main(int argc, char** argv) {
  int nx = 24, ny = 24, nz = 30, n_modes = 20;
  if (argc >= 4) {
    nx = std::atoi(argv[1]);
    ny = std::atoi(argv[2]);
    nz = std::atoi(argv[3]);
  }
  if (argc >= 5) n_modes = std::atoi(argv[4]);

  double t = now();
  const fem::Model m = frame(nx, ny, nz);
  const fem::GlobalMatrices g = fem::assemble(m);
  const fem::Constraints con(m);
  const SparseMatrix K = con.reduce(g.K), M = con.reduce(g.M);
  const double t_assembly = now() - t;

  // One stand-alone factorisation of K, timed on its own.
  solver::CholmodSolver chol(solver::FactorKind::supernodal_llt);
  t = now();
  chol.analyze_pattern(K);
  const double t_analyse = now() - t;
  t = now();
  const auto st = chol.factorize(K);
  const double t_factor = now() - t;

  solver::ModalOptions opt;
  opt.n_modes = n_modes;
  t = now();
  const solver::ModalResult r = solver::solve_modes(K, M, opt);
  const double t_eigen = now() - t;

  std::printf("modal_bench: 3D frame %d x %d x %d nodes, %zu beam elements\n", nx, ny, nz,
              m.beams.size());
  std::printf("  DOF (free)            %ld\n", static_cast<long>(K.rows()));
  std::printf("  non-zeros of K        %ld\n", static_cast<long>(K.nonZeros()));
  std::printf("  factor non-zeros      %.0f (fill %.1f x nnz(triu K))\n", chol.factor_nnz(),
              chol.factor_nnz() / ((K.nonZeros() + K.rows()) / 2.0));
  std::printf("  assembly + reduction  %.3f s\n", t_assembly);
  std::printf("  analyse (ordering)    %.3f s\n", t_analyse);
  std::printf("  factorise K           %.3f s (%s)\n", t_factor,
              st == solver::FactorStatus::success ? "ok" : "FAILED");
  std::printf("  eigen (%d modes)      %.3f s, %d factorisations, status %s\n", n_modes, t_eigen,
              r.n_factorizations, r.status == solver::ModalStatus::success ? "ok" : r.message.c_str());
  if (r.eigenvalues.size() > 0) {
    std::printf("  f1 .. f%d             %.4f .. %.4f Hz, max residual %.2e, Sturm %d = %d\n",
                static_cast<int>(r.eigenvalues.size()), r.frequencies_hz(0),
                r.frequencies_hz(r.eigenvalues.size() - 1), r.relative_residuals.maxCoeff(),
                r.sturm_count, r.sturm_expected);
  }
  std::printf("  peak memory (RSS)     %.1f MiB\n", peak_rss_mib());
  return r.status == solver::ModalStatus::success ? 0 : 1;
}
