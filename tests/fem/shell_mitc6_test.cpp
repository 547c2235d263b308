// MITC6 flat shell triangle: the conformance suite of shell_conformance.h (symmetry, exactly six
// zero-energy modes spanned by the rigid motions, rotation invariance, mass sums, linearity in
// E and ρ, pressure resultant, offset as rigid links) on regular, distorted, curved-edge and
// offset elements; patch tests on distorted 6-node patches; no shear locking at t/L = 1e-3
// and 1e-4 against the Kirchhoff closed form, while the untied element locks.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "fem/shell_element.h"
#include "mesh/structured.h"
#include "shell_conformance.h"
#include "shell_patch_tools.h"

namespace tmdfe::fem::shell_test {
namespace {

using E = Mitc6Element;
using X6 = E::X;

/// 6-node element from its corners: mid-sides at the edge midpoints.
X6 from_corners(const Vec3& a, const Vec3& b, const Vec3& c) {
  return {a, b, c, (a + b) / 2, (b + c) / 2, (c + a) / 2};
}

std::vector<ElementCase<E>> cases() {
  X6 curved = from_corners({0, 0, 0}, {1.2, 0.1, 0}, {0.3, 1.1, 0});
  curved[3] += Vec3(0.05, -0.12, 0);  // a curved (parabolic) edge 1–2, in plane
  return {
      {"Regular", from_corners({0, 0, 0}, {1, 0, 0}, {0, 1, 0})},
      {"Equilateral", from_corners({0, 0, 0}, {1, 0, 0}, {0.5, std::sqrt(0.75), 0})},
      {"Distorted", from_corners({0.1, -0.2, 0.3}, {1.3, 0.1, 0.2}, {0.9, 1.2, 0.5})},
      {"Slender", from_corners({0, 0, 0}, {2.0, 0.1, 0}, {0.3, 0.4, 0})},
      {"CurvedEdge", curved},
      {"Offset", from_corners({0, 0, 0}, {1, 0.1, 0}, {0.2, 0.8, 0}), 0.03},
  };
}

class Mitc6Conformance : public ::testing::TestWithParam<ElementCase<E>> {};

TEST_P(Mitc6Conformance, StiffnessAndMassAreSymmetric) { expect_symmetric(GetParam()); }

TEST_P(Mitc6Conformance, ExactlySixZeroEnergyModesSpannedByRigidMotions) {
  expect_six_rigid_zero_modes(GetParam());
}

TEST_P(Mitc6Conformance, PositiveSemiDefiniteStiffnessPositiveDefiniteMass) {
  expect_semi_definite_stiffness_definite_mass(GetParam());
}

TEST_P(Mitc6Conformance, RotatedElementGivesRotatedMatrices) {
  expect_rotation_invariant(GetParam());
}

// Isotropy (Lee & Bathe 2004): renumbering the corners cyclically (1 2 3 → 2 3 1) gives the
// same element, its matrices permuted.
TEST_P(Mitc6Conformance, CyclicRenumberingGivesPermutedMatrices) {
  const auto& c = GetParam();
  const int perm[6] = {1, 2, 0, 4, 5, 3};  // new node k is old node perm[k]
  X6 y;
  for (int k = 0; k < 6; ++k) y[k] = c.x[perm[k]];
  Matrix P = Matrix::Zero(36, 36);
  for (int k = 0; k < 6; ++k) P.block<6, 6>(6 * k, 6 * perm[k]).setIdentity();
  const Matrix K = stiffness<E>(c.x, c.offset), M = mass<E>(c.x, c.offset);
  EXPECT_LT((stiffness<E>(y, c.offset) - P * K * P.transpose()).norm(), 1e-11 * K.norm());
  EXPECT_LT((mass<E>(y, c.offset) - P * M * P.transpose()).norm(), 1e-12 * M.norm());
}

TEST_P(Mitc6Conformance, MassSumsToRhoTAAndMatricesAreLinearInRhoAndE) {
  expect_mass_sums_and_linearity_in_rho_and_e(GetParam());
}

INSTANTIATE_TEST_SUITE_P(Mitc6, Mitc6Conformance, ::testing::ValuesIn(cases()),
                         [](const auto& test_info) { return test_info.param.name; });

TEST(Mitc6, PressureResultantOnStraightSidedElementIsPressureTimesArea) {
  const X6 x = from_corners({0.1, -0.2, 0.3}, {1.3, 0.1, 0.2}, {0.9, 1.2, 0.5});
  EXPECT_NEAR(area<E>(x), shell_area(x.data(), 3), 1e-13);
  // The quadratic triangle's consistent load puts nothing on the corners: p·A/3 per mid-side.
  Vec36 f;
  shell_tri6_pressure(x, 1.0, 0.0, f);
  EXPECT_LT(f.segment<3>(0).norm(), 1e-14);
  EXPECT_NEAR(f.segment<3>(18).norm(), shell_area(x.data(), 3) / 3, 1e-13);
}

TEST(Mitc6, OffsetEqualsPlainElementOnShiftedPlaneWithRigidLinks) {
  expect_offset_is_rigid_link<E>(from_corners({0, 0, 0}, {1, 0.1, 0}, {0.2, 0.8, 0}), 0.03);
}

// ----------------------------------------------------------------- patch tests
/// The MacNeal–Harder patch, each of its five quads split into two triangles.
Patch macneal_harder6(bool rotated) {
  return make_patch<3>(macneal_harder_corners(), 4,
                       {{0, 1, 5}, {0, 5, 4}, {1, 2, 6}, {1, 6, 5}, {2, 3, 7}, {2, 7, 6},
                        {3, 0, 4}, {3, 4, 7}, {4, 5, 6}, {4, 6, 7}},
                       rotated);
}

// Straight-sided triangles have a constant Jacobian: constant membrane strain and constant
// curvature (with zero shear, which the tying reproduces) are exact on any such patch.
TEST(Mitc6Patch, ConstantMembraneStrainAndCurvatureReproducedOnDistortedPatch) {
  for (bool rotated : {false, true}) {
    EXPECT_LT(patch_error(macneal_harder6(rotated), membrane_field), 1e-9) << rotated;
    EXPECT_LT(patch_error(macneal_harder6(rotated), bending_field), 1e-9) << rotated;
  }
}

TEST(Mitc6Patch, ResultantsOfConstantStatesAreTheirClosedForms) {
  expect_constant_state_resultants<E>(macneal_harder6(false));
}

// ----------------------------------------------------------------- locking
/// The thin plate of shell_conformance.h, each cell split into two MITC6 triangles along
/// (i,j)–(i+1,j+1).
double ss_plate_deflection_ratio(int n, double ratio, const ShellOptions& o) {
  return ss_plate_deflection_ratio_of<E>(n, ratio, o, [n](const auto& g) {
    std::vector<std::array<Index, 6>> tris;
    for (int cj = 0; cj < n; ++cj) {
      for (int ci = 0; ci < n; ++ci) {
        auto v = [&](int di, int dj) { return g.node(2 * ci + di, 2 * cj + dj); };
        tris.push_back({v(0, 0), v(2, 0), v(2, 2), v(1, 0), v(2, 1), v(1, 1)});
        tris.push_back({v(0, 0), v(2, 2), v(0, 2), v(1, 1), v(1, 2), v(0, 1)});
      }
    }
    return tris;
  });
}

// t/L = 1e-3 and 1e-4: the Reissner–Mindlin correction is ≤ 1e-5, so a locking-free element
// lands on the Kirchhoff value whatever the thickness. Measured: MITC6 −5.6e-3 (4×4),
// −5.4e-4 (8×8) at both thicknesses (rate ≈ 3.4); the untied element −0.84, −0.74 … −0.80
// (it locks, more so when thinner).
TEST(Mitc6Locking, ThinSimplySupportedPlateMatchesKirchhoffWithoutShearLocking) {
  ShellOptions untied;
  untied.mitc_shear = false;
  std::vector<double> at8;
  for (double ratio : {1e-3, 1e-4}) {
    double prev = 0;
    for (int n : {2, 4, 8}) {
      const double r = ss_plate_deflection_ratio(n, ratio, {}) - 1;
      const double u = ss_plate_deflection_ratio(n, ratio, untied) - 1;
      std::printf("  t/L = %.0e, %dx%d: MITC6 error %+.2e, untied %+.2e\n", ratio, n, n, r, u);
      if (n >= 4) {
        EXPECT_LT(std::abs(r), n == 4 ? 8e-3 : 1e-3) << ratio << " " << n;
        EXPECT_GT(std::abs(u), 100.0 * std::abs(r));
      }
      if (n == 8) {
        EXPECT_GT(prev / r, 8.0);  // ≈ 10 = 2^3.4
        at8.push_back(r);
      }
      prev = r;
    }
  }
  EXPECT_LT(std::abs(at8[1] / at8[0] - 1), 0.05);  // the same error ten times thinner
}

}  // namespace
}  // namespace tmdfe::fem::shell_test
