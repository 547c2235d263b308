#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "read_case_fixture.h"

namespace tmdfe::study::test {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

// ---- materials and sections -----------------------------------------------------------

TEST_F(ReadCase, YoungsModulusMustBePositive) {
  const std::string msg = error_of("materials: {steel: {E: -210e9, nu: 0.3, rho: 7850}}\n" +
                                   kSections + kNodes + kAnalyses);
  EXPECT_THAT(msg, HasSubstr("case.yaml:1:24: materials.steel.E: -210e9; expected E > 0 (Pa)"));
}

TEST_F(ReadCase, DensityMustBePositive) {
  const std::string msg = error_of("materials: {steel: {E: 210e9, nu: 0.3, rho: 0}}\n" + kSections +
                                   kNodes + kAnalyses);
  EXPECT_THAT(msg, HasSubstr("case.yaml:1:45: materials.steel.rho: 0; expected rho > 0 (kg/m^3)"));
}

TEST_F(ReadCase, PoissonRatioRange) {
  const std::string msg = error_of("materials: {steel: {E: 210e9, nu: 0.5, rho: 7850}}\n" +
                                   kSections + kNodes + kAnalyses);
  EXPECT_THAT(msg, HasSubstr("case.yaml:1:35: materials.steel.nu: 0.5; expected -1 < nu < 0.5"));
}

TEST_F(ReadCase, MissingMaterialKey) {
  const std::string msg =
      error_of("materials: {steel: {E: 210e9, rho: 7850}}\n" + kSections + kNodes + kAnalyses);
  EXPECT_THAT(msg, HasSubstr("case.yaml:1:20: materials.steel.nu: required key is missing"));
}

TEST_F(ReadCase, UnknownMaterialKeySuggests) {
  const std::string msg = error_of("materials: {steel: {E: 210e9, nu: 0.3, rh0: 7850}}\n" +
                                   kSections + kNodes + kAnalyses);
  EXPECT_THAT(msg, HasSubstr("case.yaml:1:40: materials.steel.rh0: unknown key; allowed keys: "
                             "E, nu, rho, loss_factor. Did you mean 'rho'?"));
}

TEST_F(ReadCase, SectionSizeMustBePositive) {
  const std::string msg = error_of(
      kMaterials + "sections: {bar: {shape: rectangle, b: 0, h: 0.02}}\n" + kNodes + kAnalyses);
  EXPECT_THAT(msg, HasSubstr("case.yaml:2:39: sections.bar.b: 0; expected b > 0 (m)"));
}

TEST_F(ReadCase, UnknownShapeSuggests) {
  const std::string msg = error_of(
      kMaterials + "sections: {bar: {shape: rectangel, b: 1, h: 1}}\n" + kNodes + kAnalyses);
  EXPECT_THAT(msg, HasSubstr("case.yaml:2:25: sections.bar.shape: 'rectangel'; expected one of: "
                             "rectangle, circle, tube, rect_hollow, i_section, general. "
                             "Did you mean 'rectangle'?"));
}

TEST_F(ReadCase, KeyOfAnotherShapeIsUnknown) {
  const std::string msg = error_of(
      kMaterials + "sections: {rod: {shape: circle, d: 0.02, t: 0.001}}\n" + kNodes + kAnalyses);
  EXPECT_THAT(msg,
              HasSubstr("case.yaml:2:42: sections.rod.t: unknown key; allowed keys: shape, d."));
  EXPECT_THAT(msg, Not(HasSubstr("Did you mean")));
}

TEST_F(ReadCase, TubeWallThickerThanRadius) {
  const std::string msg = error_of(
      kMaterials + "sections: {pipe: {shape: tube, d: 0.05, t: 0.03}}\n" + kNodes + kAnalyses);
  EXPECT_THAT(msg, HasSubstr("case.yaml:2:44: sections.pipe.t: 0.03; expected t < d/2 = 0.025 m"));
}

TEST_F(ReadCase, HollowRectangleWallTooThick) {
  const std::string msg =
      error_of(kMaterials + "sections: {rhs: {shape: rect_hollow, b: 0.06, h: 0.04, t: 0.02}}\n" +
               kNodes + kAnalyses);
  EXPECT_THAT(msg,
              HasSubstr("case.yaml:2:59: sections.rhs.t: 0.02; expected t < min(b, h)/2 = 0.02 m"));
}

TEST_F(ReadCase, ISectionFlangesTooThick) {
  const std::string msg = error_of(
      kMaterials + "sections: {ipe: {shape: i_section, b: 0.1, h: 0.2, tw: 0.005, tf: 0.1}}\n" +
      kNodes + kAnalyses);
  EXPECT_THAT(msg, HasSubstr("case.yaml:2:67: sections.ipe.tf: 0.1; expected tf < h/2 = 0.1 m"));
}

TEST_F(ReadCase, ISectionWebWiderThanFlange) {
  const std::string msg = error_of(
      kMaterials + "sections: {ipe: {shape: i_section, b: 0.1, h: 0.2, tw: 0.2, tf: 0.01}}\n" +
      kNodes + kAnalyses);
  EXPECT_THAT(msg, HasSubstr("case.yaml:2:56: sections.ipe.tw: 0.2; expected tw <= b = 0.1 m"));
}

TEST_F(ReadCase, GeneralSectionNeedsItsConstants) {
  const std::string msg =
      error_of(kMaterials + "sections: {gen: {shape: general, A: 1e-3, Iy: 1e-6, Iz: 2e-6}}\n" +
               kNodes + kAnalyses);
  EXPECT_THAT(msg, HasSubstr("case.yaml:2:17: sections.gen.J: required key is missing"));
}

// ---- members --------------------------------------------------------------------------

TEST_F(ReadCase, UnknownSectionListsKnownOnes) {
  const std::string msg = error_of(
      kMaterials +
      "sections: {rhs60: {shape: rect_hollow, b: 0.06, h: 0.06, t: 0.004}, "
      "bar: {shape: rectangle, b: 0.01, h: 0.01}}\n" +
      kNodes + kAnalyses + "members: [{from: A, to: B, section: rhs80, material: steel}]\n");
  EXPECT_THAT(msg, HasSubstr("case.yaml:5:37: members[0].section: 'rhs80' is not a known "
                             "section; known: rhs60, bar. Did you mean 'rhs60'?"));
}

TEST_F(ReadCase, UnknownMaterial) {
  const std::string msg =
      error_of(kBase + "members:\n  - {from: A, to: B, section: bar, material: stel}\n");
  EXPECT_THAT(msg, HasSubstr("case.yaml:6:46: members[0].material: 'stel' is not a known material; "
                             "known: steel. Did you mean 'steel'?"));
}

TEST_F(ReadCase, UnknownKeyInMember) {
  const std::string msg =
      error_of(kBase + "members:\n  - {from: A, to: B, secton: bar, material: steel}\n");
  EXPECT_THAT(msg, HasSubstr("case.yaml:6:22: members[0].secton: unknown key; allowed keys: from, "
                             "to, section, material, elements, up, name, rayleigh. Did you mean "
                             "'section'?"));
}

TEST_F(ReadCase, MissingMemberKey) {
  const std::string msg = error_of(kBase + "members:\n  - {from: A, to: B, section: bar}\n");
  EXPECT_THAT(msg, HasSubstr("case.yaml:6:5: members[0].material: required key is missing"));
}

TEST_F(ReadCase, UnknownNodeInMemberListsNearNames) {
  const std::string msg =
      error_of(kBase + kBody + "members: [{from: A, to: D, section: bar, material: steel}]\n");
  EXPECT_THAT(msg, HasSubstr("case.yaml:6:25: members[0].to: 'D' is not a known node, body or "
                             "body point; known: A, B, C, pump, pump.m1, pump.m2"));
}

TEST_F(ReadCase, UnknownBodyPoint) {
  const std::string msg = error_of(
      kBase + kBody + "members: [{from: A, to: pump.m3, section: bar, material: steel}]\n");
  EXPECT_THAT(msg, HasSubstr("case.yaml:6:25: members[0].to: 'pump.m3': body 'pump' has no "
                             "point 'm3'; its points: m1, m2"));
}

TEST_F(ReadCase, UnknownBodyInPointReference) {
  const std::string msg =
      error_of(kBase + kBody + "members: [{from: pmp.m1, to: A, section: bar, material: steel}]\n");
  EXPECT_THAT(msg, HasSubstr("case.yaml:6:18: members[0].from: 'pmp.m1': 'pmp' is not a known "
                             "body; known bodies: pump. Did you mean 'pump'?"));
}

TEST_F(ReadCase, NodeSetIsNotAMemberEnd) {
  const std::string msg =
      error_of(kBase + "node_sets: {tips: [B, C]}\n" +
               "members: [{from: A, to: tips, section: bar, material: steel}]\n");
  EXPECT_THAT(msg, HasSubstr("case.yaml:6:25: members[0].to: 'tips' is a node set; expected a "
                             "single node, body or body point"));
}

TEST_F(ReadCase, MemberWithTheSameEnds) {
  const std::string msg =
      error_of(kBase + "members: [{from: A, to: A, section: bar, material: steel}]\n");
  EXPECT_THAT(msg, HasSubstr("case.yaml:5:25: members[0].to: 'A' is also the member's 'from'"));
}

TEST_F(ReadCase, MemberOfZeroLength) {
  const std::string msg =
      error_of(kMaterials + kSections + "nodes: {A: [0, 0, 0], B: [0, 0, 0]}\n" + kAnalyses +
               "members: [{from: A, to: B, section: bar, material: steel}]\n");
  EXPECT_THAT(msg, HasSubstr("case.yaml:5:25: members[0].to: 'B' is at [0, 0, 0], the position of "
                             "'from' 'A'; expected a member of length > 0"));
}

TEST_F(ReadCase, ElementsMustBeAPositiveInteger) {
  const std::string msg =
      error_of(kBase + "members: [{from: A, to: B, section: bar, material: steel, elements: 0}]\n");
  EXPECT_THAT(msg, HasSubstr("case.yaml:5:69: members[0].elements: 0; expected an integer >= 1"));
}

TEST_F(ReadCase, ElementsMustBeAnInteger) {
  const std::string msg = error_of(
      kBase + "members: [{from: A, to: B, section: bar, material: steel, elements: 2.5}]\n");
  EXPECT_THAT(msg, HasSubstr("case.yaml:5:69: members[0].elements: 2.5; expected an integer"));
}

TEST_F(ReadCase, UpParallelToTheMember) {
  const std::string msg = error_of(
      kBase + "members: [{from: A, to: B, section: bar, material: steel, up: [-2, 0, 0]}]\n");
  EXPECT_THAT(msg, HasSubstr("case.yaml:5:63: members[0].up: [-2, 0, 0] is parallel to the "
                             "member ('A' -> 'B', direction [1, 0, 0])"));
}

TEST_F(ReadCase, UpMustNotBeZero) {
  const std::string msg = error_of(
      kBase + "members: [{from: A, to: B, section: bar, material: steel, up: [0, 0, 0]}]\n");
  EXPECT_THAT(msg, HasSubstr("case.yaml:5:63: members[0].up: [0, 0, 0]; expected a non-zero "
                             "direction"));
}

TEST_F(ReadCase, DuplicateMemberName) {
  const std::string msg =
      error_of(kBase +
               "members:\n"
               "  - {from: A, to: B, section: bar, material: steel, name: m}\n"
               "  - {from: B, to: C, section: bar, material: steel, name: m}\n");
  EXPECT_THAT(msg, HasSubstr("case.yaml:7:59: members[1].name: 'm' is already the name of the "
                             "member at line 6"));
}

// ---- names, sets, supports ------------------------------------------------------------

TEST_F(ReadCase, BodyNamedLikeANode) {
  const std::string msg = error_of(kMaterials + kSections +
                                   "nodes: {A: [0, 0, 0], pump: [1, 0, 0]}\n" + kAnalyses + kBody);
  EXPECT_THAT(msg, HasSubstr("case.yaml:5:10: bodies.pump: 'pump' is already the name of a node "
                             "(nodes.pump at line 3)"));
}

TEST_F(ReadCase, NodeDefinedAfterABodyOfTheSameName) {
  const std::string msg = error_of(kMaterials + kSections + kAnalyses + kBody +
                                   "nodes: {A: [0, 0, 0], pump: [1, 0, 0]}\n");
  EXPECT_THAT(msg, HasSubstr("case.yaml:5:23: nodes.pump: 'pump' is already the name of a body "
                             "(bodies.pump at line 4)"));
}

TEST_F(ReadCase, SetNamedLikeANode) {
  const std::string msg = error_of(kBase + "node_sets: {B: [A, C]}\n");
  EXPECT_THAT(msg, HasSubstr("case.yaml:5:13: node_sets.B: 'B' is already the name of a node "
                             "(nodes.B at line 3)"));
}

TEST_F(ReadCase, SetEntryMustBeANode) {
  const std::string msg = error_of(kBase + "node_sets: {left: [A], all: [left, B]}\n");
  EXPECT_THAT(msg, HasSubstr("case.yaml:5:30: node_sets.all[0]: 'left' is a node set"));
}

TEST_F(ReadCase, UnknownNameInSupport) {
  const std::string msg =
      error_of(kBase + "node_sets: {root: [A]}\nsupports: [{nodes: [rot], fix: all}]\n");
  EXPECT_THAT(msg, HasSubstr("case.yaml:6:21: supports[0].nodes[0]: 'rot' is not a known node, "
                             "body, body point or node set; known: root"));
  EXPECT_THAT(msg, HasSubstr("Did you mean 'root'?"));
}

TEST_F(ReadCase, SupportFixUnknownDof) {
  const std::string msg = error_of(kBase + "supports: [{nodes: [A], fix: [ux, uy, uzz]}]\n");
  EXPECT_THAT(msg, HasSubstr("case.yaml:5:39: supports[0].fix[2]: 'uzz'; expected one of ux, uy, "
                             "uz, rx, ry, rz. Did you mean 'uz'?"));
}

TEST_F(ReadCase, SupportFixDuplicateDof) {
  const std::string msg = error_of(kBase + "supports: [{nodes: [A], fix: [ux, rz, ux]}]\n");
  EXPECT_THAT(msg, HasSubstr("case.yaml:5:39: supports[0].fix[2]: 'ux' is listed twice"));
}

TEST_F(ReadCase, SupportFixWord) {
  const std::string msg = error_of(kBase + "supports: [{nodes: [A], fix: fixed}]\n");
  EXPECT_THAT(msg, HasSubstr("case.yaml:5:30: supports[0].fix: 'fixed'; expected all, or a list "
                             "of ux, uy, uz, rx, ry, rz"));
}

// ---- bodies and point masses ----------------------------------------------------------

TEST_F(ReadCase, BodyMassMustBePositive) {
  const std::string msg =
      error_of(kBase + "bodies: {pump: {mass: -65, cg: [1, 0, 0.3], inertia: [1, 1, 1]}}\n");
  EXPECT_THAT(msg, HasSubstr("case.yaml:5:23: bodies.pump.mass: -65; expected mass > 0 (kg)"));
}

TEST_F(ReadCase, InertiaMustBeSymmetric) {
  const std::string msg = error_of(kBase +
                                   "bodies:\n  pump:\n    mass: 65\n    cg: [1, 0, 0.3]\n"
                                   "    inertia: [[1, 0.2, 0], [0.1, 1, 0], [0, 0, 1]]\n");
  EXPECT_THAT(msg, HasSubstr("case.yaml:9:14: bodies.pump.inertia: not symmetric: row 1 column 2 "
                             "is 0.2 but row 2 column 1 is 0.1"));
}

TEST_F(ReadCase, InertiaMustBePositiveSemiDefinite) {
  const std::string msg = error_of(kBase +
                                   "bodies:\n  pump:\n    mass: 65\n    cg: [1, 0, 0.3]\n"
                                   "    inertia: [[1, 2, 0], [2, 1, 0], [0, 0, 1]]\n");
  EXPECT_THAT(msg, HasSubstr("case.yaml:9:14: bodies.pump.inertia: principal moments -1, 1, 3 "
                             "kg*m^2; expected a positive semi-definite inertia"));
}

TEST_F(ReadCase, InertiaMustSatisfyTheTriangleInequality) {
  const std::string msg =
      error_of(kBase + "bodies: {pump: {mass: 65, cg: [1, 0, 0.3], inertia: [0.1, 0.2, 0.5]}}\n");
  EXPECT_THAT(msg, HasSubstr("case.yaml:5:53: bodies.pump.inertia: principal moments 0.1, 0.2, "
                             "0.5 kg*m^2; expected each to be at most the sum of the other two"));
}

TEST_F(ReadCase, NegativePrincipalMoment) {
  const std::string msg =
      error_of(kBase + "point_masses: [{node: B, mass: 2, inertia: [0.1, -0.1, 0.1]}]\n");
  EXPECT_THAT(msg, HasSubstr("case.yaml:5:50: point_masses[0].inertia[1]: -0.1; expected a "
                             "principal moment >= 0 (kg*m^2)"));
}

TEST_F(ReadCase, InertiaOfWrongShape) {
  const std::string msg =
      error_of(kBase + "point_masses: [{node: B, mass: 2, inertia: [0.1, 0.1]}]\n");
  EXPECT_THAT(msg, HasSubstr("case.yaml:5:44: point_masses[0].inertia: a list of 2; expected "
                             "[Ixx, Iyy, Izz] or a 3x3 tensor"));
}

TEST_F(ReadCase, MissingBodyInertia) {
  const std::string msg = error_of(kBase + "bodies: {pump: {mass: 65, cg: [1, 0, 0.3]}}\n");
  EXPECT_THAT(msg, HasSubstr("case.yaml:5:16: bodies.pump.inertia: required key is missing"));
}

TEST_F(ReadCase, PointMassOnUnknownNode) {
  const std::string msg = error_of(kBase + "point_masses: [{node: BB, mass: 2}]\n");
  EXPECT_THAT(msg, HasSubstr("case.yaml:5:23: point_masses[0].node: 'BB' is not a known node, "
                             "body or body point; known: B, A, C"));
}

// ---- mounts ---------------------------------------------------------------------------

TEST_F(ReadCase, MountNeedsTwoEnds) {
  const std::string msg =
      error_of(kBase + kBody + "mounts: [{between: [pump.m2], k: [1, 1, 1]}]\n");
  EXPECT_THAT(msg, HasSubstr("case.yaml:6:20: mounts[0].between: a list of 1; expected two point "
                             "names [a, b], or [a, ground] for a mount to ground"));
}

TEST_F(ReadCase, MountStiffnessMustBeNonNegative) {
  const std::string msg =
      error_of(kBase + kBody + "mounts: [{between: [pump.m1, A], k: [1e5, -1, 1e5]}]\n");
  EXPECT_THAT(msg, HasSubstr("case.yaml:6:43: mounts[0].k[1]: -1; expected >= 0 (N/m, N*m/rad)"));
}

TEST_F(ReadCase, MountNeedsSomeStiffness) {
  const std::string msg =
      error_of(kBase + kBody + "mounts: [{between: [pump.m1, A], k: [0, 0, 0, 0, 0, 0]}]\n");
  EXPECT_THAT(msg, HasSubstr("case.yaml:6:37: mounts[0].k: all zero; expected at least one "
                             "stiffness > 0"));
}

TEST_F(ReadCase, MountStiffnessOfWrongLength) {
  const std::string msg =
      error_of(kBase + kBody + "mounts: [{between: [pump.m1, A], k: [1, 2, 3, 4]}]\n");
  EXPECT_THAT(msg, HasSubstr("case.yaml:6:37: mounts[0].k: a list of 4; expected [kx, ky, kz] or "
                             "[kx, ky, kz, krx, kry, krz] (3 or 6 numbers, N/m, N*m/rad)"));
}

TEST_F(ReadCase, MountDampingMustBeNonNegative) {
  const std::string msg =
      error_of(kBase + kBody + "mounts: [{between: [pump.m1, A], k: [1, 1, 1], c: [-5, 0, 0]}]\n");
  EXPECT_THAT(msg,
              HasSubstr("case.yaml:6:52: mounts[0].c[0]: -5; expected >= 0 (N*s/m, N*m*s/rad)"));
}

TEST_F(ReadCase, MountBetweenPointsOfOneBody) {
  const std::string msg =
      error_of(kBase + kBody + "mounts: [{between: [pump.m1, pump], k: [1, 1, 1]}]\n");
  EXPECT_THAT(msg, HasSubstr("case.yaml:6:30: mounts[0].between[1]: 'pump' and 'pump.m1' are both "
                             "on body 'pump', which is rigid"));
}

TEST_F(ReadCase, MountFrameAxesMustBeOrthogonal) {
  const std::string msg = error_of(kBase + kBody +
                                   "mounts:\n  - between: [pump.m1, ground]\n    k: [1, 1, 1]\n"
                                   "    frame: {x: [1, 0, 0], z: [1, 0, 1]}\n");
  EXPECT_THAT(msg, HasSubstr("case.yaml:9:30: mounts[0].frame.z: [1, 0, 1] is at 45 degrees to "
                             "frame.x [1, 0, 0]; expected a local z axis orthogonal to x"));
}

TEST_F(ReadCase, MountFrameNeedsBothAxes) {
  const std::string msg =
      error_of(kBase + kBody +
               "mounts: [{between: [pump.m1, ground], k: [1, 1, 1], frame: {x: [1, 0, 0]}}]\n");
  EXPECT_THAT(msg, HasSubstr("case.yaml:6:60: mounts[0].frame.z: required key is missing"));
}

TEST_F(ReadCase, MountFromGroundToGround) {
  const std::string msg = error_of(kBase + "mounts: [{between: [ground, ground], k: [1, 1, 1]}]\n");
  EXPECT_THAT(msg, HasSubstr("case.yaml:5:29: mounts[0].between[1]: 'ground' twice"));
}

TEST_F(ReadCase, GroundOnlyInMounts) {
  const std::string msg = error_of(kBase + "point_masses: [{node: ground, mass: 1}]\n");
  EXPECT_THAT(msg, HasSubstr("case.yaml:5:23: point_masses[0].node: 'ground' is only allowed in "
                             "mounts.between"));
}

// ---- analyses -------------------------------------------------------------------------

TEST_F(ReadCase, UnknownAnalysisType) {
  const std::string msg = error_of(kMaterials + kSections + kNodes + "analyses: [{type: modl}]\n");
  EXPECT_THAT(msg, HasSubstr("case.yaml:4:19: analyses[0].type: 'modl'; expected one of: modal, "
                             "harmonic, static, identify, evaluate, simulate, optimise, "
                             "sensitivity, update, campbell. Did you mean 'modal'?"));
}

TEST_F(ReadCase, UnknownAnalysisKeySuggestsTheLongerKey) {
  const std::string msg =
      error_of(kMaterials + kSections + kNodes + "analyses: [{type: modal, band: [10, 100]}]\n");
  EXPECT_THAT(msg, HasSubstr("case.yaml:4:26: analyses[0].band: unknown key; allowed keys: type, "
                             "name, modes, band_hz, shift_hz, allow_rigid_modes. Did you mean "
                             "'band_hz'?"));
}

TEST_F(ReadCase, ModesMustBePositive) {
  const std::string msg =
      error_of(kMaterials + kSections + kNodes + "analyses: [{type: modal, modes: 0}]\n");
  EXPECT_THAT(msg, HasSubstr("case.yaml:4:33: analyses[0].modes: 0; expected an integer >= 1"));
}

TEST_F(ReadCase, BandUpperBelowLower) {
  const std::string msg =
      error_of(kMaterials + kSections + kNodes + "analyses: [{type: modal, band_hz: [100, 10]}]\n");
  EXPECT_THAT(msg,
              HasSubstr("case.yaml:4:41: analyses[0].band_hz[1]: 10; expected f2 > f1 = 100 (Hz)"));
}

TEST_F(ReadCase, BandLowerNegative) {
  const std::string msg =
      error_of(kMaterials + kSections + kNodes + "analyses: [{type: modal, band_hz: [-1, 10]}]\n");
  EXPECT_THAT(msg, HasSubstr("case.yaml:4:36: analyses[0].band_hz[0]: -1; expected f1 >= 0 (Hz)"));
}

TEST_F(ReadCase, ModesAndBandTogether) {
  const std::string msg = error_of(kMaterials + kSections + kNodes +
                                   "analyses: [{type: modal, modes: 5, band_hz: [0, 10]}]\n");
  EXPECT_THAT(msg, HasSubstr("case.yaml:4:45: analyses[0].band_hz: given together with modes"));
}

TEST_F(ReadCase, DuplicateAnalysisName) {
  const std::string msg =
      error_of(kMaterials + kSections + kNodes +
               "analyses:\n  - {type: modal, name: low}\n  - {type: modal, name: low, modes: 3}\n");
  EXPECT_THAT(msg, HasSubstr("case.yaml:6:25: analyses[1].name: 'low' is already the name of an "
                             "earlier analysis"));
}

}  // namespace
}  // namespace tmdfe::study::test
