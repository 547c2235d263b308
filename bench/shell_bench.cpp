// Modal benchmark (not a test): a generated stiffened shell platform (mesh::make_platform:
// 12 m x 6 m steel deck, 10 mm MITC4 shells, eccentric edge beams, three stiffeners, cross
// beams every 2 m, root clamped), 20 lowest modes. Prints DOF, non-zeros, factor fill
// (CHOLMOD factor nnz), assembly / factorise / eigen wall and CPU times, the Sturm check and
// peak memory. Usage: shell_bench [nx ny] [n_modes]; the defaults (182 x 91) give about
// 100 000 DOF, 577 x 289 about 1 000 000.
#include <sys/resource.h>

#include <cstdio>
#include <cstdlib>

#include "bench_util.h"
#include "fem/assembly.h"
#include "fem/constraints.h"
#include "fem/section.h"
#include "mesh/platform.h"
#include "solver/cholmod_solver.h"
#include "solver/modal_solver.h"

using namespace tmdfe;

namespace {

using bench::now;
using bench::peak_rss_mib;

/// User + system CPU time of this process (s): with 2 shared cores, wall time alone is noisy.
double cpu_seconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_utime.tv_sec + u.ru_stime.tv_sec + 1e-6 * (u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

/// Wall and CPU time from construction to stop().
struct Clock {
  double wall = now(), cpu = cpu_seconds();
  void stop() { wall = now() - wall, cpu = cpu_seconds() - cpu; }
  void print(const char* what) const {
    std::printf("  %-22s %8.3f s wall, %8.3f s CPU\n", what, wall, cpu);
  }
};

fem::Model platform_model(int nx, int ny) {
  const double length = 12.0, width = 6.0, t = 0.010;
  const fem::Material steel{210e9, 0.3, 7850};
  mesh::PlatformParams p;
  p.length = length, p.width = width, p.thickness = t, p.nx = nx, p.ny = ny;
  p.node_plane = mesh::DeckNodePlane::underside;
  p.edge_beam_depth = 0.3;
  for (int k = -1; k <= 1; ++k) {
    p.stiffeners.push_back({"stiffener_" + std::to_string(k + 1), k * width / 3, 0.2, 0.0});
  }
  for (int k = 1; k <= 6; ++k)
    p.cross_beams.push_back({"cross_" + std::to_string(k), 2.0 * k, 0.25, 0.0});
  const mesh::Platform plat = mesh::make_platform(p);

  fem::Model m;
  m.mesh = plat.mesh;
  for (const auto& q : plat.deck) {
    fem::Shell s;
    s.nodes = q;
    s.thickness = t;
    s.material = steel;
    s.offset = plat.shell_offset;
    m.shells.push_back(s);
  }
  for (const auto& b : plat.beams) {
    const double depth = b.name.rfind("edge", 0) == 0    ? 0.3
                         : b.name.rfind("cross", 0) == 0 ? 0.25
                                                         : 0.2;
    const auto sec = fem::i_section(0.15, depth, 0.008, 0.012, steel.nu);
    for (const auto& e : b.elements) {
      fem::Beam fb;
      fb.n1 = e[0], fb.n2 = e[1], fb.up = b.up, fb.section = sec, fb.material = steel;
      fb.offset1 = fb.offset2 = b.offset;
      m.beams.push_back(fb);
    }
  }
  for (Index n : *plat.mesh.find_set("root")) {
    for (int c = 0; c < fem::kDofsPerNode; ++c) m.fixed.push_back({n, c});
  }
  return m;
}

}  // namespace

int main(int argc, char** argv) {
  std::setvbuf(stdout, nullptr, _IOLBF, 0);  // progress visible while a long run goes on
  int nx = 182, ny = 91, n_modes = 20;
  if (argc >= 3) nx = std::atoi(argv[1]), ny = std::atoi(argv[2]);
  if (argc >= 4) n_modes = std::atoi(argv[3]);

  Clock c_build;
  const fem::Model m = platform_model(nx, ny);
  c_build.stop();
  Clock c_asm;
  const fem::GlobalMatrices g = fem::assemble(m);
  const fem::Constraints con(m);
  const SparseMatrix K = con.reduce(g.K), M = con.reduce(g.M);
  c_asm.stop();
  std::printf("shell_bench: stiffened platform, %d nodes, %zu shells, %zu beams\n",
              static_cast<int>(m.mesh.n_nodes()), m.shells.size(), m.beams.size());
  c_build.print("mesh generation");
  c_asm.print("assembly + reduction");
  std::printf("  DOF (free)             %ld\n", static_cast<long>(K.rows()));
  std::printf("  non-zeros of K         %ld\n", static_cast<long>(K.nonZeros()));

  // One stand-alone factorisation of K, timed on its own.
  solver::CholmodSolver chol(solver::FactorKind::supernodal_llt);
  Clock c_an;
  chol.analyze_pattern(K);
  c_an.stop();
  c_an.print("analyse (ordering)");
  Clock c_fac;
  const auto st = chol.factorize(K);
  c_fac.stop();
  c_fac.print(st == solver::FactorStatus::success ? "factorise K (ok)" : "factorise K (FAILED)");
  std::printf("  factor non-zeros       %.0f (fill %.1f x nnz(triu K))\n", chol.factor_nnz(),
              chol.factor_nnz() / ((K.nonZeros() + K.rows()) / 2.0));

  solver::ModalOptions opt;
  opt.n_modes = n_modes;
  Clock c_eig;
  const solver::ModalResult r = solver::solve_modes(K, M, opt);
  c_eig.stop();
  c_eig.print("eigen (incl. Sturm)");
  std::printf("  eigen: %d modes, %d factorisations, status %s\n", n_modes, r.n_factorizations,
              r.status == solver::ModalStatus::success ? "ok" : r.message.c_str());
  if (r.eigenvalues.size() > 0) {
    std::printf("  f1 .. f%d  %.4f .. %.4f Hz, max residual %.2e, Sturm %d = %d (%s)\n",
                static_cast<int>(r.eigenvalues.size()), r.frequencies_hz(0),
                r.frequencies_hz(r.eigenvalues.size() - 1), r.relative_residuals.maxCoeff(),
                r.sturm_count, r.sturm_expected,
                r.sturm_count == r.sturm_expected ? "passed" : "FAILED");
  }
  std::printf("  peak memory (RSS)      %.1f MiB\n", peak_rss_mib());
  return r.status == solver::ModalStatus::success ? 0 : 1;
}
