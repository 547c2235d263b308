// A cantilever beam built in code with an installed tmdfe (fem/ and solver/ only): its lowest
// bending frequencies in the weak plane against the Euler–Bernoulli closed form
//   f_i = β_i² / (2π L²) · √(E I / (ρ A)),  β_i L = 1.8751, 4.6941, 7.8548, ...
// Prints the table and exits 1 if a frequency is off by more than 0.1 % (20 Timoshenko
// elements on a slender beam, L/h = 100: 0.03 % at the third mode).
#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include "fem/assembly.h"
#include "fem/constraints.h"
#include "fem/model.h"
#include "fem/section.h"
#include "solver/modal_solver.h"

using namespace tmdfe;

int main() {
  const double L = 1.0, b = 0.005, h = 0.010;  // m: bends first about z (deflection along y)
  const fem::Material steel{210e9, 0.3, 7850};
  const fem::SectionProperties s = fem::rectangle_section(b, h, steel.nu);
  const int n = 20;

  fem::Model model;
  for (int i = 0; i <= n; ++i) model.mesh.add_node(Vec3(L * i / n, 0, 0), "n" + std::to_string(i));
  for (int i = 0; i < n; ++i) model.beams.push_back({i, i + 1, Vec3::UnitZ(), s, steel, 0});
  for (int c = 0; c < fem::kDofsPerNode; ++c) model.fixed.push_back({0, c});  // clamped at x = 0

  const fem::GlobalMatrices full = fem::assemble(model);
  const fem::Constraints con(model);
  solver::ModalOptions opts;
  opts.n_modes = 8;
  opts.dense_limit = 0;  // the sparse path: CHOLMOD, Spectra Lanczos, MUMPS Sturm check
  const solver::ModalResult res = solver::solve_modes(con.reduce(full.K), con.reduce(full.M), opts);
  if (res.status != solver::ModalStatus::success) {
    std::fprintf(stderr, "modal solve failed: %s\n", res.message.c_str());
    return 2;
  }

  // Weak-plane modes: the shapes that move mostly along y.
  const Matrix phi = con.expand(res.modes);
  std::vector<double> weak;
  for (Index m = 0; m < res.frequencies_hz.size(); ++m) {
    double uy = 0, uz = 0;
    for (Index node = 0; node <= n; ++node) {
      uy += std::abs(phi(fem::dof_index(node, 1), m));
      uz += std::abs(phi(fem::dof_index(node, 2), m));
    }
    if (uy > 10 * uz) weak.push_back(res.frequencies_hz(m));
  }
  const double beta[] = {1.8751040687, 4.6940911330, 7.8547574382};
  const double scale =
      std::sqrt(steel.E * s.Iz / (steel.rho * s.A)) / (2 * std::numbers::pi * L * L);
  if (weak.size() < 3) {
    std::fprintf(stderr, "found %zu weak-plane bending modes, expected 3\n", weak.size());
    return 1;
  }
  bool ok = true;
  std::printf("mode  tmdfe (Hz)  Euler-Bernoulli (Hz)  ratio\n");
  for (int i = 0; i < 3; ++i) {
    const double f_eb = beta[i] * beta[i] * scale;
    const double ratio = weak[i] / f_eb;
    std::printf("%4d  %10.4f  %20.4f  %.5f\n", i + 1, weak[i], f_eb, ratio);
    ok = ok && std::abs(ratio - 1) < 1e-3;
  }
  std::printf("%s\n", ok ? "ok: within 0.1 % of the closed form" : "FAILED: off the closed form");
  return ok ? 0 : 1;
}
