// MITC6 frequency convergence through assembly, constraints and the modal solver: a hard
// simply supported square plate against the exact Reissner–Mindlin frequencies of the same
// model, and NAFEMS FV16 against the converged MITC9 solution, on n × n grids of cells each
// split into two triangles along (i,j)–(i+1,j+1). MITC3 on the same grids for comparison.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <vector>

#include "fem/model.h"
#include "mesh/structured.h"
#include "plate_frequency.h"

namespace tmdfe::fem::plate_frequency {
namespace {

enum class Kind { mitc3, mitc6, mitc9 };

/// a × a plate in the x–y plane on n × n cells: MITC3 (two linear triangles per cell), MITC6
/// (two quadratic triangles on the 9-node cell's nodes) or MITC9.
PlateMesh plate(double a, double t, int n, Kind kind) {
  mesh::PlateOptions o;
  o.quadratic = kind != Kind::mitc3;
  o.triangles = kind == Kind::mitc3;
  PlateMesh p = plate_grid(a, n, o);
  for (const auto& tr : p.grid.triangles) add_shell(p, tr, t);
  if (kind == Kind::mitc9) {
    for (const auto& q : p.grid.quads9) add_shell(p, q, t);
  }
  if (kind != Kind::mitc6) return p;
  for (int cj = 0; cj < n; ++cj) {
    for (int ci = 0; ci < n; ++ci) {
      auto v = [&](int di, int dj) { return p.grid.node(2 * ci + di, 2 * cj + dj); };
      add_shell(p, std::array<Index, 6>{v(0, 0), v(2, 0), v(2, 2), v(1, 0), v(2, 1), v(1, 1)}, t);
      add_shell(p, std::array<Index, 6>{v(0, 0), v(2, 2), v(0, 2), v(1, 1), v(1, 2), v(0, 1)}, t);
    }
  }
  return p;
}

/// Hard simple support on all edges, membrane and drilling fixed everywhere.
std::vector<double> ss_plate_hz(double a, double t, int n, Kind kind) {
  return simply_supported_hz(plate(a, t, n, kind));
}

// Expected order: a second-order element that does not lock has frequency errors O(h^{2p}) =
// O(h⁴) (the square of its O(h²) energy-norm error: Brezzi, Bathe & Fortin 1989 prove the
// latter uniformly in t for MITC7, the shear space and bubble used here); MITC3 is O(h²).
// Measured over 4, 8, 16 (fit): MITC6 3.4–3.8 at t/L = 1e-2, 3.3–3.6 at 1e-3 (8 → 16 alone:
// 3.3–4.1), MITC3 1.9–2.1; at 16×16 MITC6 is within 4.3e-4 of the exact values at both
// thicknesses, MITC3 within 4.1e-2: the asymptotic h⁴ is not yet reached on these meshes.
TEST(Mitc6Convergence, SimplySupportedPlateFrequenciesConvergeAtFourthOrderUnlikeMitc3) {
  const double a = 1.0;
  for (double t : {0.01, 0.001}) {
    const std::vector<double> exact = ss_plate_exact_hz(a, t, kNafems);
    const std::vector<int> meshes = {2, 4, 8, 16};
    std::vector<std::vector<double>> e6(6), e3(6);
    for (int n : meshes) {
      const std::vector<double> f6 = ss_plate_hz(a, t, n, Kind::mitc6);
      const std::vector<double> f3 = ss_plate_hz(a, t, n, Kind::mitc3);
      for (int i = 0; i < 6; ++i) {
        e6[i].push_back(f6[i] / exact[i] - 1);
        e3[i].push_back(f3[i] / exact[i] - 1);
        std::printf("  SS t/L %.0e %2dx%-2d mode %d: MITC6 %+.3e  MITC3 %+.3e\n", t, n, n, i + 1,
                    e6[i].back(), e3[i].back());
      }
    }
    for (int i = 0; i < 6; ++i) {
      const double r6 = rate({4, 8, 16}, {e6[i][1], e6[i][2], e6[i][3]});
      const double r3 = rate({4, 8, 16}, {e3[i][1], e3[i][2], e3[i][3]});
      std::printf("  SS t/L %.0e mode %d: rate MITC6 %.2f, MITC3 %.2f\n", t, i + 1, r6, r3);
      EXPECT_GT(r6, 3.1) << "t " << t << " mode " << i + 1;
      EXPECT_LT(r6, 4.6) << "t " << t << " mode " << i + 1;
      EXPECT_GT(r6, r3 + 1.0) << "t " << t << " mode " << i + 1;
      EXPECT_GT(e6[i][3], 0.0);  // consistent mass, no locking: from above
      EXPECT_LT(e6[i][3], 6e-4);
      EXPECT_LT(e6[i][3], 0.03 * e3[i][3]);
    }
  }
}

/// FV16: 10 m × 10 m, t = 0.05 m, edge x = 0 clamped (all six DOF).
std::vector<double> fv16_hz(int n, Kind kind) {
  return clamped_edge_hz(plate(10.0, 0.05, n, kind));
}

// FV16 against the converged solution (MITC9 16×16, converged to ≲ 0.05 %; the published
// targets sit 0.5–1 % above it, see shell_mitc9_convergence_test.cpp). MITC6 on the node grid
// of MITC9 (two triangles per 9-node cell): 8×8 within 0.24 % (MITC3 5.5 %), 16×16 within
// 0.011 % (MITC3 1.5 %).
TEST(Mitc6Convergence, NafemsFv16FirstSixModesConvergeFasterThanMitc3) {
  const std::vector<double> ref = fv16_hz(16, Kind::mitc9);
  const std::vector<int> meshes = {2, 4, 8};  // 16×16 (measured ≤ 0.011 %) left out: time
  std::vector<std::vector<double>> e6(6), e3(6);
  for (int n : meshes) {
    const std::vector<double> f6 = fv16_hz(n, Kind::mitc6), f3 = fv16_hz(n, Kind::mitc3);
    for (int i = 0; i < 6; ++i) {
      e6[i].push_back(f6[i] / ref[i] - 1);
      e3[i].push_back(f3[i] / ref[i] - 1);
      std::printf("  FV16 %2dx%-2d mode %d: MITC6 %.4f Hz (%+.3f %%)  MITC3 %.4f Hz (%+.3f %%)\n",
                  n, n, i + 1, f6[i], 100 * e6[i].back(), f3[i], 100 * e3[i].back());
    }
  }
  for (int i = 0; i < 6; ++i) {
    const double r6 = rate({4, 8}, {e6[i][1], e6[i][2]}), r3 = rate({4, 8}, {e3[i][1], e3[i][2]});
    std::printf("  FV16 mode %d: rate 4->8 MITC6 %.2f, MITC3 %.2f\n", i + 1, r6, r3);
    EXPECT_LT(std::abs(e6[i][2]), 0.003) << "8x8 mode " << i + 1;  // measured ≤ 0.24 %
    EXPECT_LT(std::abs(e6[i][2]), 0.5 * std::abs(e3[i][2])) << "8x8 mode " << i + 1;
  }
}

}  // namespace
}  // namespace tmdfe::fem::plate_frequency
