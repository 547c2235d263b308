// Harmonic benchmark (not a test): a steel grillage floor of about 100 000 DOF with discrete
// dashpots, 1 000-point sweep. The direct method (UMFPACK per frequency) is timed on the 20
// check points; the modal method (Sturm-checked modes + static correction) on all 1 000;
// prints time per point for both and the modal error against direct at the check points.
// Usage: harmonic_bench [nx ny] [points]
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <numbers>
#include <vector>

#include "bench_util.h"
#include "fem/assembly.h"
#include "fem/constraints.h"
#include "fem/section.h"
#include "solver/frequency_grid.h"
#include "solver/harmonic_solver.h"
#include "solver/modal_solver.h"

using namespace tmdfe;

namespace {

using bench::now;
using bench::peak_rss_mib;

/// nx × ny grid of nodes 0.5 m apart in the x-y plane joined by beams; the four edges are
/// pinned (translations fixed); 1 % of the nodes carry a dashpot + spring to ground.
fem::Model grillage(int nx, int ny) {
  fem::Model m;
  const fem::Material steel{210e9, 0.3, 7850};
  const auto s = fem::i_section(0.1, 0.2, 0.0056, 0.0085, steel.nu);
  auto id = [&](int i, int j) { return j * nx + i; };
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) m.mesh.add_node(Vec3(0.5 * i, 0.5 * j, 0));
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      if (i + 1 < nx) m.beams.push_back({id(i, j), id(i + 1, j), Vec3::UnitZ(), s, steel, 0});
      if (j + 1 < ny) m.beams.push_back({id(i, j), id(i, j + 1), Vec3::UnitZ(), s, steel, 0});
      if (i == 0 || j == 0 || i == nx - 1 || j == ny - 1)
        for (int c = 0; c < 3; ++c) m.fixed.push_back({id(i, j), c});
      if ((i * 7 + j * 13) % 100 == 0) {
        fem::Spring d;
        d.n1 = id(i, j);
        d.location = m.mesh.x(d.n1);
        d.k << 0, 0, 1e5, 0, 0, 0;
        d.c << 0, 0, 2e3, 0, 0, 0;
        m.springs.push_back(d);
      }
    }
  }
  return m;
}

/// What the benchmark measured: sizes, times (s) and the modal error against direct.
struct Report {
  int nx = 0, ny = 0, points = 0, checks = 0;
  double f_max = 0;
  std::size_t n_beams = 0, n_dashpots = 0;
  long n_free = 0, nnz_k = 0, n_modes = 0, n_augmentation = 0;
  int sturm_count = 0, sturm_expected = 0;
  double t_model = 0, t_modes = 0, t_modal_setup = 0, t_modal = 0, t_direct_setup = 0,
         t_direct = 0, worst = 0;
};

void print_report(const Report& r) {
  std::printf("harmonic_bench: grillage %d x %d nodes, %zu beams, %zu dashpots\n", r.nx, r.ny,
              r.n_beams, r.n_dashpots);
  std::printf("  DOF (free)                 %ld\n", r.n_free);
  std::printf("  non-zeros of K             %ld\n", r.nnz_k);
  std::printf("  model + reduction          %.2f s\n", r.t_model);
  std::printf("  modes below %.0f Hz         %ld in %.2f s (Sturm %d = %d)\n", 2 * r.f_max,
              r.n_modes, r.t_modes, r.sturm_count, r.sturm_expected);
  std::printf("  modal set-up (projection)  %.3f s, %ld static-residual vectors added\n",
              r.t_modal_setup, r.n_augmentation);
  std::printf("  modal sweep                %d points, %.3f ms/point\n", r.points,
              1e3 * r.t_modal / r.points);
  std::printf("  direct set-up (symbolic)   %.3f s\n", r.t_direct_setup);
  std::printf("  direct                     %.1f ms/point (mean of %d); %d points would take %.0f s\n",
              1e3 * r.t_direct / r.checks, r.checks, r.points, r.t_direct / r.checks * r.points);
  std::printf("  speed-up modal vs direct   %.0f x per point (%.1f x including the mode solve)\n",
              (r.t_direct / r.checks) / (r.t_modal / r.points),
              (r.t_direct / r.checks * r.points) / (r.t_modal + r.t_modes + r.t_modal_setup));
  std::printf("  modal error vs direct      max %.2e relative at %d check points\n", r.worst,
              r.checks);
  std::printf("  peak memory (RSS)          %.1f MiB\n", peak_rss_mib());
}

/// Times the direct solve at `checks` points spread over the grid (into r.t_direct) and
/// records the largest relative modal error there (r.worst).
void check_against_direct(const solver::DynamicSystem& sys, solver::ModalHarmonicSolver& modal,
                          const std::vector<double>& grid, const solver::ComplexMatrix& F,
                          Report& r) {
  double t = now();
  solver::DirectHarmonicSolver direct(sys);
  r.t_direct_setup = now() - t;
  for (int k = 0; k < r.checks; ++k) {
    const double f = grid[(k * (grid.size() - 1)) / (r.checks - 1)];
    solver::ComplexMatrix qd, qm;
    const double t0 = now();
    direct.solve(2 * std::numbers::pi * f, 0.0, F, qd);
    r.t_direct += now() - t0;
    modal.solve(2 * std::numbers::pi * f, 0.0, F, qm);
    r.worst = std::max(r.worst, (qm - qd).norm() / qd.norm());
  }
}

}  // namespace

int main(int argc, char** argv) {
  Report r;
  r.nx = argc >= 3 ? std::atoi(argv[1]) : 130;
  r.ny = argc >= 3 ? std::atoi(argv[2]) : 130;
  r.points = argc >= 4 ? std::atoi(argv[3]) : 1000;
  r.checks = 20;
  r.f_max = 20.0;  // band of the sweep: 1–20 Hz; modes kept up to 40 Hz
  const int nx = r.nx, ny = r.ny;

  double t = now();
  const fem::Model m = grillage(nx, ny);
  const fem::GlobalMatrices g = fem::assemble(m);
  const fem::Constraints con(m);
  solver::DynamicSystem sys{con.reduce(g.K), con.reduce(g.M), con.reduce(g.C), SparseMatrix(),
                            SparseMatrix()};
  r.t_model = now() - t;
  r.n_beams = m.beams.size();
  r.n_dashpots = m.springs.size();
  r.n_free = static_cast<long>(sys.K.rows());
  r.nnz_k = static_cast<long>(sys.K.nonZeros());

  // unit vertical force near a quarter point
  Vector f_full = Vector::Zero(m.n_dofs());
  f_full(fem::dof_index((ny / 4) * nx + nx / 3, 2)) = 1000.0;
  const solver::ComplexMatrix F = con.reduce_rhs(f_full).cast<Complex>();

  t = now();
  solver::ModalOptions mo;
  mo.band_hz_max = 2.0 * r.f_max;
  const auto modes = solver::solve_modes(sys.K, sys.M, mo);
  r.t_modes = now() - t;
  if (modes.status != solver::ModalStatus::success) {
    std::printf("modal solve failed: %s\n", modes.message.c_str());
    return 1;
  }
  r.n_modes = static_cast<long>(modes.eigenvalues.size());
  r.sturm_count = modes.sturm_count;
  r.sturm_expected = modes.sturm_expected;
  t = now();
  // modal truncation augmentation: static residuals of the load and of every dashpot DOF
  std::vector<Index> dofs = {fem::dof_index((ny / 4) * nx + nx / 3, 2)};
  for (const auto& d : m.springs) dofs.push_back(fem::dof_index(d.n1, 2));
  Matrix unit = Matrix::Zero(m.n_dofs(), static_cast<Index>(dofs.size()));
  for (std::size_t j = 0; j < dofs.size(); ++j) unit(dofs[j], static_cast<Index>(j)) = 1.0;
  solver::ModalHarmonicOptions mopt;
  mopt.load_shapes = con.reduce_rhs(unit);
  solver::ModalHarmonicSolver modal(sys, modes.modes, modes.eigenvalues, mopt);
  r.t_modal_setup = now() - t;
  r.n_augmentation = static_cast<long>(modal.n_augmentation_vectors());

  const auto grid = solver::frequency_grid(1.0, r.f_max, r.points, false);
  t = now();
  solver::ComplexMatrix Q;
  for (double f : grid) modal.solve(2 * std::numbers::pi * f, 0.0, F, Q);
  r.t_modal = now() - t;

  check_against_direct(sys, modal, grid, F, r);
  print_report(r);
  return 0;
}
