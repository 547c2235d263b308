// Harmonic benchmark (not a test): a steel grillage floor of about 100 000 DOF with discrete
// dashpots, 1 000-point sweep. The direct method (UMFPACK per frequency) is timed on the 20
// check points; the modal method (Sturm-checked modes + static correction) on all 1 000;
// prints time per point for both and the modal error against direct at the check points.
// Usage: harmonic_bench [nx ny] [points]
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <numbers>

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

}  // namespace

int main(int argc, char** argv) {
  int nx = 130, ny = 130, points = 1000;
  if (argc >= 3) {
    nx = std::atoi(argv[1]);
    ny = std::atoi(argv[2]);
  }
  if (argc >= 4) points = std::atoi(argv[3]);
  const double f_max = 20.0;  // band of the sweep: 1–20 Hz; modes kept up to 40 Hz

  double t = now();
  const fem::Model m = grillage(nx, ny);
  const fem::GlobalMatrices g = fem::assemble(m);
  const fem::Constraints con(m);
  solver::DynamicSystem sys{con.reduce(g.K), con.reduce(g.M), con.reduce(g.C), SparseMatrix(),
                            SparseMatrix()};
  const double t_model = now() - t;
  const Index n = sys.K.rows();

  // unit vertical force near a quarter point
  Vector f_full = Vector::Zero(m.n_dofs());
  f_full(fem::dof_index((ny / 4) * nx + nx / 3, 2)) = 1000.0;
  const solver::ComplexMatrix F = con.reduce_rhs(f_full).cast<Complex>();

  t = now();
  solver::ModalOptions mo;
  mo.band_hz_max = 2.0 * f_max;
  const auto modes = solver::solve_modes(sys.K, sys.M, mo);
  const double t_modes = now() - t;
  if (modes.status != solver::ModalStatus::success) {
    std::printf("modal solve failed: %s\n", modes.message.c_str());
    return 1;
  }
  t = now();
  // modal truncation augmentation: static residuals of the load and of every dashpot DOF
  std::vector<Index> dofs = {fem::dof_index((ny / 4) * nx + nx / 3, 2)};
  for (const auto& d : m.springs) dofs.push_back(fem::dof_index(d.n1, 2));
  Matrix unit = Matrix::Zero(m.n_dofs(), static_cast<Index>(dofs.size()));
  for (std::size_t j = 0; j < dofs.size(); ++j) unit(dofs[j], static_cast<Index>(j)) = 1.0;
  solver::ModalHarmonicOptions mopt;
  mopt.load_shapes = con.reduce_rhs(unit);
  solver::ModalHarmonicSolver modal(sys, modes.modes, modes.eigenvalues, mopt);
  const double t_modal_setup = now() - t;

  const auto grid = solver::frequency_grid(1.0, f_max, points, false);
  t = now();
  solver::ComplexMatrix Q;
  for (double f : grid) modal.solve(2 * std::numbers::pi * f, 0.0, F, Q);
  const double t_modal = now() - t;

  t = now();
  solver::DirectHarmonicSolver direct(sys);
  const double t_direct_setup = now() - t;
  double worst = 0, t_direct = 0;
  const int checks = 20;
  for (int k = 0; k < checks; ++k) {
    const double f = grid[(k * (grid.size() - 1)) / (checks - 1)];
    solver::ComplexMatrix qd, qm;
    const double t0 = now();
    direct.solve(2 * std::numbers::pi * f, 0.0, F, qd);
    t_direct += now() - t0;
    modal.solve(2 * std::numbers::pi * f, 0.0, F, qm);
    worst = std::max(worst, (qm - qd).norm() / qd.norm());
  }

  std::printf("harmonic_bench: grillage %d x %d nodes, %zu beams, %zu dashpots\n", nx, ny,
              m.beams.size(), m.springs.size());
  std::printf("  DOF (free)                 %ld\n", static_cast<long>(n));
  std::printf("  non-zeros of K             %ld\n", static_cast<long>(sys.K.nonZeros()));
  std::printf("  model + reduction          %.2f s\n", t_model);
  std::printf("  modes below %.0f Hz         %ld in %.2f s (Sturm %d = %d)\n", 2 * f_max,
              static_cast<long>(modes.eigenvalues.size()), t_modes, modes.sturm_count,
              modes.sturm_expected);
  std::printf("  modal set-up (projection)  %.3f s, %ld static-residual vectors added\n",
              t_modal_setup, static_cast<long>(modal.n_augmentation_vectors()));
  std::printf("  modal sweep                %d points, %.3f ms/point\n", points,
              1e3 * t_modal / points);
  std::printf("  direct set-up (symbolic)   %.3f s\n", t_direct_setup);
  std::printf("  direct                     %.1f ms/point (mean of %d); %d points would take %.0f s\n",
              1e3 * t_direct / checks, checks, points, t_direct / checks * points);
  std::printf("  speed-up modal vs direct   %.0f x per point (%.1f x including the mode solve)\n",
              (t_direct / checks) / (t_modal / points),
              (t_direct / checks * points) / (t_modal + t_modes + t_modal_setup));
  std::printf("  modal error vs direct      max %.2e relative at %d check points\n", worst,
              checks);
  std::printf("  peak memory (RSS)          %.1f MiB\n", peak_rss_mib());
  return 0;
}
