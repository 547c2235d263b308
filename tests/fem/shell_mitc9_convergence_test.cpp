// MITC9 frequency convergence through assembly, constraints and the modal solver, on 2×2 …
// 16×16 meshes: a hard simply supported square plate against the exact Reissner–Mindlin
// (Mindlin 1951) frequencies of the same model (shear factor 5/6, rotary inertia ρt³/12), and
// NAFEMS FV16 against its published targets. MITC9 errors fall at O(h⁴); at 8×8 the first
// six FV16 modes are within 0.5 %. MITC4 on the same meshes is printed for comparison.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include "fem/model.h"
#include "mesh/structured.h"
#include "plate_frequency.h"

namespace tmdfe::fem::plate_frequency {
namespace {

/// a × a plate in the x–y plane, n × n cells of MITC9 (quadratic) or MITC4.
PlateMesh plate(double a, double t, int n, bool quadratic) {
  mesh::PlateOptions o;
  o.quadratic = quadratic;
  PlateMesh p = plate_grid(a, n, o);
  for (const auto& q : p.grid.quads9) add_shell(p, q, t);
  for (const auto& q : p.grid.quads) add_shell(p, q, t);
  return p;
}

/// Hard simple support on all edges (plate_frequency.h).
std::vector<double> ss_plate_hz(double a, double t, int n, bool quadratic) {
  return simply_supported_hz(plate(a, t, n, quadratic));
}

TEST(Mitc9Convergence, SimplySupportedPlateFrequenciesConvergeAtFourthOrder) {
  const double a = 1.0, t = 0.01;
  const std::vector<double> exact = ss_plate_exact_hz(a, t, kNafems);
  const std::vector<int> meshes = {2, 4, 8, 16};
  std::vector<std::vector<double>> err(6);
  for (int n : meshes) {
    const std::vector<double> f9 = ss_plate_hz(a, t, n, true), f4 = ss_plate_hz(a, t, n, false);
    for (int i = 0; i < 6; ++i) {
      err[i].push_back(f9[i] / exact[i] - 1);
      std::printf("  SS %2dx%-2d mode %d: MITC9 %+.3e  MITC4 %+.3e\n", n, n, i + 1, err[i].back(),
                  f4[i] / exact[i] - 1);
    }
  }
  for (int i = 0; i < 6; ++i) {
    // Fit over the finer meshes 4, 8, 16 (2×2 has one cell per half-wave for modes ≥ 4).
    const double r = rate({4, 8, 16}, {err[i][1], err[i][2], err[i][3]});
    std::printf("  SS mode %d: MITC9 rate %.2f\n", i + 1, r);
    EXPECT_GT(r, 3.6) << "mode " << i + 1;
    EXPECT_LT(r, 4.6) << "mode " << i + 1;
    EXPECT_GT(err[i][3], 0.0);  // consistent mass, no locking: from above
    EXPECT_LT(err[i][3], 5e-4);
  }
}

/// FV16: 10 m × 10 m, t = 0.05 m, edge x = 0 clamped (all six DOF).
std::vector<double> fv16_hz(int n, bool quadratic, double t = 0.05) {
  return clamped_edge_hz(plate(10.0, t, n, quadratic));
}

const double kFv16[6] = {0.421, 1.029, 2.582, 3.306, 3.753, 6.555};

// The FV16 targets are Barton's (1951) Ritz values λ = 3.492, 8.525, … (Ritz: upper bounds).
// MITC9 and MITC4 both converge to frequencies 0.5–1.0 % below them (mode 4 most), the same
// at t/L = 5e-3 and 5e-4 (next test), so the gap is not a shear or boundary-layer effect.
// The 8×8 MITC9 mesh is therefore checked within 0.5 % of the converged values (the 16×16
// MITC9 solution, itself converged to ≲ 0.05 %) and within 1.2 % of the published targets.
TEST(Mitc9Convergence, NafemsFv16FirstSixModesWithinHalfPercentAt8x8) {
  const std::vector<int> meshes = {2, 4, 8, 16};
  std::vector<std::vector<double>> f(meshes.size());
  for (std::size_t k = 0; k < meshes.size(); ++k) {
    f[k] = fv16_hz(meshes[k], true);
    const std::vector<double> f4 = fv16_hz(meshes[k], false);
    for (int i = 0; i < 6; ++i) {
      std::printf("  FV16 %2dx%-2d mode %d: MITC9 %.4f Hz (%+.3f %%)  MITC4 %.4f Hz (%+.3f %%)\n",
                  meshes[k], meshes[k], i + 1, f[k][i], 100 * (f[k][i] / kFv16[i] - 1), f4[i],
                  100 * (f4[i] / kFv16[i] - 1));
    }
  }
  for (int i = 0; i < 6; ++i) {
    const double converged = f[3][i];
    EXPECT_LT(std::abs(f[2][i] / converged - 1), 0.005) << "8x8 mode " << i + 1;
    EXPECT_LT(std::abs(f[2][i] / kFv16[i] - 1), 0.012) << "8x8 mode " << i + 1;
    EXPECT_LT(std::abs(f[1][i] / converged - 1), 0.012) << "4x4 mode " << i + 1;
    // Successive differences e_n − e_2n: for modes 3–6 they fall at ≈ h³ … h³·⁵ on these
    // meshes; modes 1–2 reach the 1e-4 level at 4×4 already, where the free-edge boundary
    // layer (h ≫ t) sets a slower pre-asymptotic rate.
    const double d1 = f[0][i] - f[1][i], d2 = f[1][i] - f[2][i], d3 = f[2][i] - f[3][i];
    const double r = rate({4, 8}, {d2, d3});
    std::printf("  FV16 mode %d: successive differences %.2e %.2e %.2e, rate %.2f\n", i + 1, d1,
                d2, d3, r);
    if (i >= 2) {
      EXPECT_GT(r, 2.8) << "mode " << i + 1;
    }
  }
}

// The gap to the targets does not depend on the thickness: ten times thinner, the first
// mode's λ = ω a² √(ρt/D) keeps the same deviation from Barton's 3.492 (Leissa 1969: 3.4917).
TEST(Mitc9Convergence, Fv16GapToTheTargetsIsIndependentOfThickness) {
  const double a = 10.0;
  const fem::Material& mat = kNafems;
  auto lambda1 = [&](double t) {
    const double D = mat.E * t * t * t / (12 * (1 - mat.nu * mat.nu));
    return fv16_hz(8, true, t)[0] * 2 * std::numbers::pi * a * a * std::sqrt(mat.rho * t / D);
  };
  const double thick = lambda1(0.05) / 3.4917 - 1, thin = lambda1(0.005) / 3.4917 - 1;
  std::printf("  FV16 8x8 MITC9 mode 1: lambda %+.4f %% (t/L 5e-3), %+.4f %% (5e-4) from 3.4917\n",
              100 * thick, 100 * thin);
  EXPECT_LT(std::abs(thick - thin), 2e-4);
  EXPECT_GT(thick, -0.008);
  EXPECT_LT(thick, -0.004);
}

}  // namespace
}  // namespace tmdfe::fem::plate_frequency
