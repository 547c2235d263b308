// MITC9 flat shell quadrilateral: the conformance suite of shell_conformance.h (symmetry,
// exactly six zero-energy modes spanned by the rigid motions, rotation invariance, mass
// sums, linearity in E and ρ, pressure resultant) on regular, distorted, curved-edge, warped
// and offset elements; patch tests on a distorted 9-node patch; no shear locking at
// t/L = 1e-3 against the Kirchhoff closed form, while the untied element locks.
#include <gtest/gtest.h>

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

using E = Mitc9Element;
using X9 = E::X;

/// 9-node element from its corners: mid-sides at the edge midpoints, centre at the mean.
X9 from_corners(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  return {a, b, c, d, (a + b) / 2, (b + c) / 2, (c + d) / 2, (d + a) / 2, (a + b + c + d) / 4};
}

std::vector<ElementCase<E>> cases() {
  X9 curved = from_corners({0, 0, 0}, {1.2, 0.1, 0}, {1.0, 1.1, 0}, {-0.1, 0.9, 0});
  curved[4] += Vec3(0.05, -0.12, 0);  // a curved (parabolic) edge 1–2, in plane
  curved[8] += Vec3(0.04, 0.03, 0);
  X9 warped = from_corners({0, 0, 0.08}, {1.1, 0, -0.08}, {1, 0.9, 0.08}, {0.1, 1, -0.08});
  warped[8].z() = 0.02;
  return {
      {"Regular", from_corners({0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0})},
      {"Distorted", from_corners({0.1, -0.2, 0.3}, {1.3, 0.1, 0.2}, {0.9, 1.2, 0.5},
                                 {-0.2, 0.8, 0.4})},
      {"CurvedEdge", curved},
      {"Warped", warped},
      {"Offset", from_corners({0, 0, 0}, {1, 0.1, 0}, {0.9, 1, 0}, {0, 0.8, 0}), 0.03},
  };
}

class Mitc9Conformance : public ::testing::TestWithParam<ElementCase<E>> {};

TEST_P(Mitc9Conformance, StiffnessAndMassAreSymmetric) { expect_symmetric(GetParam()); }

TEST_P(Mitc9Conformance, ExactlySixZeroEnergyModesSpannedByRigidMotions) {
  expect_six_rigid_zero_modes(GetParam());
}

TEST_P(Mitc9Conformance, PositiveSemiDefiniteStiffnessPositiveDefiniteMass) {
  expect_semi_definite_stiffness_definite_mass(GetParam());
}

TEST_P(Mitc9Conformance, RotatedElementGivesRotatedMatrices) {
  expect_rotation_invariant(GetParam());
}

TEST_P(Mitc9Conformance, MassSumsToRhoTAAndMatricesAreLinearInRhoAndE) {
  expect_mass_sums_and_linearity_in_rho_and_e(GetParam());
}

INSTANTIATE_TEST_SUITE_P(Mitc9, Mitc9Conformance, ::testing::ValuesIn(cases()),
                         [](const auto& test_info) { return test_info.param.name; });

// On a straight-sided element the area is the bilinear one: pressure resultant p·A·n.
TEST(Mitc9, PressureResultantOnStraightSidedElementIsPressureTimesArea) {
  const X9 x = from_corners({0.1, -0.2, 0.3}, {1.3, 0.1, 0.2}, {0.9, 1.2, 0.5}, {-0.2, 0.8, 0.4});
  EXPECT_NEAR(area<E>(x), shell_area(x.data(), 4), 1e-13);
}

// The rigid-link offset equals the plain element on the shifted plane (two routes).
TEST(Mitc9, OffsetEqualsPlainElementOnShiftedPlaneWithRigidLinks) {
  expect_offset_is_rigid_link<E>(from_corners({0, 0, 0}, {1, 0.1, 0}, {0.9, 1, 0}, {0, 0.8, 0}),
                                 0.03);
}

// ----------------------------------------------------------------- patch tests
/// The MacNeal–Harder patch as five 9-node quads: trapezoidal elements.
Patch make_patch9(bool rotated) {
  return make_patch<4>(macneal_harder_corners(), 4,
                       {{0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}, {4, 5, 6, 7}},
                       rotated);
}

/// Irregular parallelograms: grid lines x = 0, 0.09, 0.24 and y = 0, 0.05, 0.12 under the
/// affine map (x + 0.4 y, 0.2 x + y); the interior corner is node 8.
Patch make_parallelogram_patch9(bool rotated) {
  const double xs[3] = {0, 0.09, 0.24}, ys[3] = {0, 0.05, 0.12};
  // Outer corners first (counter-clockwise), the interior one last.
  const int order[9][2] = {{0, 0}, {1, 0}, {2, 0}, {2, 1}, {2, 2}, {1, 2}, {0, 2}, {0, 1}, {1, 1}};
  std::vector<Vec3> c;
  for (const auto& ij : order) {
    const double x = xs[ij[0]], y = ys[ij[1]];
    c.push_back(Vec3(x + 0.4 * y, 0.2 * x + y, 0));
  }
  return make_patch<4>(c, 8, {{0, 1, 8, 7}, {1, 2, 3, 8}, {8, 3, 4, 5}, {7, 8, 5, 6}}, rotated);
}

// With a constant Jacobian the tied covariant in-plane strains of a constant strain field
// are exact and so are their virtual-work counterparts: the patch test holds exactly.
TEST(Mitc9Patch, MembraneConstantStrainReproducedOnParallelogramPatch) {
  for (bool rotated : {false, true}) {
    EXPECT_LT(patch_error(make_parallelogram_patch9(rotated), membrane_field), 1e-9)
        << "rotated " << rotated;
  }
}

// On trapezoids the published in-plane tying reproduces a constant strain inside each element
// (element energy exact), but its nodal forces differ from the compatible ones by a
// consistency error that vanishes with refinement: the membrane patch test is not passed
// exactly. This records its size on the MacNeal–Harder patch (interior displacement error
// relative to the field's largest value); a change in it means the tying changed.
TEST(Mitc9Patch, MembraneDistortedPatchErrorIsTheTyingConsistencyError) {
  const double e = patch_error(make_patch9(false), membrane_field);
  std::printf("  MITC9 membrane, MacNeal-Harder patch: interior error %.4f\n", e);
  EXPECT_GT(e, 0.1);
  EXPECT_LT(e, 0.3);
}

TEST(Mitc9Patch, BendingConstantCurvatureReproducedOnDistortedPatches) {
  for (bool rotated : {false, true}) {
    EXPECT_LT(patch_error(make_patch9(rotated), bending_field), 1e-9) << "rotated " << rotated;
    EXPECT_LT(patch_error(make_parallelogram_patch9(rotated), bending_field), 1e-9);
  }
}

TEST(Mitc9Patch, ResultantsOfConstantStatesAreTheirClosedForms) {
  expect_constant_state_resultants<E>(make_patch9(false));
}

// ----------------------------------------------------------------- locking
/// The thin plate of shell_conformance.h on an n × n MITC9 mesh.
double ss_plate_deflection_ratio(int n, double ratio, const ShellOptions& o) {
  return ss_plate_deflection_ratio_of<E>(n, ratio, o, [](const auto& g) { return g.quads9; });
}

TEST(Mitc9Locking, ThinSimplySupportedPlateMatchesKirchhoffWithoutShearLocking) {
  // t/L = 1e-3 and 1e-4: the Reissner–Mindlin correction is ≤ 1e-5, so a locking-free
  // element lands on the Kirchhoff value whatever the thickness, converging at O(h⁴).
  // The untied (fully integrated Lagrange) element keeps only C¹-continuous deflections in
  // the thin limit: it converges, but an order of magnitude worse on the same mesh.
  ShellOptions untied;
  untied.mitc_shear = false;
  for (double ratio : {1e-3, 1e-4}) {
    double prev = 0;
    for (int n : {2, 4, 8}) {
      const double r = ss_plate_deflection_ratio(n, ratio, {}) - 1;
      const double u = ss_plate_deflection_ratio(n, ratio, untied) - 1;
      std::printf("  t/L = %.0e, %dx%d: MITC9 error %+.2e, untied %+.2e\n", ratio, n, n, r, u);
      if (n >= 4) {
        EXPECT_LT(std::abs(r), n == 4 ? 2e-3 : 1.5e-4) << ratio << " " << n;
        EXPECT_GT(std::abs(u), 8.0 * std::abs(r));
        EXPECT_GT(prev / r, 12.0);  // ≈ 16 = 2⁴
      }
      prev = r;
    }
  }
}

}  // namespace
}  // namespace tmdfe::fem::shell_test
