#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "read_case_fixture.h"

namespace tmdfe::study::test {
namespace {

using ::testing::HasSubstr;

const char* const kFullCase = R"(# Pump on a frame
format: 1
title: Pump on a frame
materials:
  steel: {E: 210e9, nu: 0.3, rho: 7850}
  alu: {E: 70e9, nu: 0.33, rho: 2700}
sections:
  rhs60: {shape: rect_hollow, b: 0.06, h: 0.06, t: 0.004}
  bar:   {shape: rectangle, b: 0.006, h: 0.008}
  rod:   {shape: circle, d: 0.02}
  pipe:  {shape: tube, d: 0.05, t: 0.003}
  ipe:   {shape: i_section, b: 0.1, h: 0.2, tw: 0.0056, tf: 0.0085}
  gen:   {shape: general, A: 1e-3, Iy: 1e-6, Iz: 2e-6, J: 5e-7, Asz: 8e-4}
nodes:
  A: [0, 0, 0]
  B: [1.2, 0, 0]
  C: [1.2, 0, 1.0]
members:
  - {from: A, to: B, section: rhs60, material: steel, elements: 12, up: [0, 1, 1], name: deck1}
  - {from: B, to: C, section: ipe, material: alu}
  - {from: C, to: pump.m1, section: rod, material: steel}
node_sets:
  root: [A]
  ends: [B, pump.m1]
supports:
  - {nodes: [A], fix: all}
  - {nodes: [root, C], fix: [ux, uy, rz]}
bodies:
  pump:
    mass: 65
    cg: [1.0, 0, 0.35]
    inertia: [[1.1, 0.1, 0], [0.1, 1.1, 0], [0, 0, 0.6]]
    points: {m1: [0.85, -0.12, 0.05], m2: [0.85, 0.12, 0.05]}
  motor: {mass: 20, cg: [0.5, 0, 0.3], inertia: [0.2, 0.3, 0.4]}
point_masses:
  - {node: B, mass: 2.0, inertia: [0.01, 0.02, 0.03], offset: [0, 0, 0.1]}
  - {node: C, mass: 0.5}
mounts:
  - {between: [pump.m1, B], k: [1.0e5, 2.4e5, 2.4e5], c: [89, 181, 169]}
  - between: [pump.m2, ground]
    k: [1e5, 1e5, 1e5, 10, 20, 30]
    frame: {x: [1, 1, 0], z: [0, 0, 2]}
    location: [0.85, 0.12, 0.0]
  - {between: [ground, motor], k: [5e4, 5e4, 5e4]}
analyses:
  - {type: modal, modes: 12}
  - {type: modal, name: band, band_hz: [10, 100]}
  - {type: modal, modes: 6, allow_rigid_modes: true, shift_hz: 0.5}
)";

TEST_F(ReadCase, FullCaseGivesTheWrittenValues) {
  const std::string path = write(kFullCase);
  const Case c = read_case(path);
  EXPECT_EQ(c.file, path);
  EXPECT_EQ(c.title, "Pump on a frame");

  ASSERT_EQ(c.materials.size(), 2u);
  EXPECT_DOUBLE_EQ(c.materials.at("steel").E, 210e9);
  EXPECT_DOUBLE_EQ(c.materials.at("alu").nu, 0.33);
  EXPECT_DOUBLE_EQ(c.materials.at("alu").rho, 2700);
  EXPECT_EQ(c.materials.at("alu").where.line, 6);
  EXPECT_EQ(c.materials.at("alu").where.column, 3);

  ASSERT_EQ(c.sections.size(), 6u);
  const SectionDef& rhs = c.sections.at("rhs60");
  EXPECT_EQ(rhs.shape, SectionShape::rect_hollow);
  EXPECT_DOUBLE_EQ(rhs.t, 0.004);
  EXPECT_DOUBLE_EQ(c.sections.at("bar").h, 0.008);
  EXPECT_DOUBLE_EQ(c.sections.at("rod").d, 0.02);
  EXPECT_EQ(c.sections.at("pipe").shape, SectionShape::tube);
  EXPECT_DOUBLE_EQ(c.sections.at("ipe").tf, 0.0085);
  const SectionDef& gen = c.sections.at("gen");
  EXPECT_EQ(gen.shape, SectionShape::general);
  EXPECT_DOUBLE_EQ(gen.Iz, 2e-6);
  EXPECT_DOUBLE_EQ(gen.Asy, 0.0);  // not given: no shear deformation
  EXPECT_DOUBLE_EQ(gen.Asz, 8e-4);

  ASSERT_EQ(c.nodes.size(), 3u);
  EXPECT_EQ(c.nodes[1].first, "B");
  EXPECT_DOUBLE_EQ(c.nodes[1].second.x.x(), 1.2);
  EXPECT_EQ(c.nodes[2].second.where.line, 17);

  ASSERT_EQ(c.members.size(), 3u);
  const MemberDef& m0 = c.members[0];
  EXPECT_EQ(m0.name, "deck1");
  EXPECT_EQ(m0.from.name, "A");
  EXPECT_EQ(m0.from.where.line, 19);
  EXPECT_EQ(m0.from.where.column, 12);
  EXPECT_EQ(m0.section, "rhs60");
  EXPECT_EQ(m0.elements, 12);
  EXPECT_TRUE(m0.up_given);
  EXPECT_EQ(m0.up, Vec3(0, 1, 1));  // as given; build_model projects it
  EXPECT_EQ(c.members[1].material, "alu");
  EXPECT_FALSE(c.members[1].up_given);
  EXPECT_EQ(c.members[1].up, Vec3::UnitX());  // vertical member: default up is global X
  EXPECT_EQ(c.members[2].up, Vec3::UnitZ());
  EXPECT_EQ(c.members[2].to.name, "pump.m1");
  EXPECT_EQ(c.members[2].elements, 1);

  ASSERT_EQ(c.node_sets.size(), 2u);
  ASSERT_EQ(c.node_sets.at("ends").size(), 2u);
  EXPECT_EQ(c.node_sets.at("ends")[1].name, "pump.m1");
  EXPECT_EQ(c.node_sets.at("ends")[1].where.line, 24);
  EXPECT_EQ(c.node_sets.at("ends")[1].where.column, 13);

  ASSERT_EQ(c.supports.size(), 2u);
  EXPECT_EQ(c.supports[0].fix, (DofMask{true, true, true, true, true, true}));
  EXPECT_EQ(c.supports[1].fix, (DofMask{true, true, false, false, false, true}));
  ASSERT_EQ(c.supports[1].nodes.size(), 2u);
  EXPECT_EQ(c.supports[1].nodes[0].name, "root");

  ASSERT_EQ(c.bodies.size(), 2u);
  const BodyDef& pump = c.bodies[0].second;
  EXPECT_EQ(c.bodies[0].first, "pump");
  EXPECT_DOUBLE_EQ(pump.mass, 65);
  EXPECT_DOUBLE_EQ(pump.cg.z(), 0.35);
  EXPECT_DOUBLE_EQ(pump.inertia(0, 1), 0.1);
  EXPECT_DOUBLE_EQ(pump.inertia(2, 2), 0.6);
  ASSERT_EQ(pump.points.size(), 2u);
  EXPECT_EQ(pump.points[1].first, "m2");
  EXPECT_DOUBLE_EQ(pump.points[1].second.y(), 0.12);
  const Mat3 motor_inertia = c.bodies[1].second.inertia;  // from 3 principal values
  EXPECT_EQ(motor_inertia, Vec3(0.2, 0.3, 0.4).asDiagonal().toDenseMatrix());

  ASSERT_EQ(c.point_masses.size(), 2u);
  EXPECT_EQ(c.point_masses[0].node.name, "B");
  EXPECT_DOUBLE_EQ(c.point_masses[0].inertia(1, 1), 0.02);
  EXPECT_DOUBLE_EQ(c.point_masses[0].offset.z(), 0.1);
  EXPECT_EQ(c.point_masses[1].inertia, Mat3::Zero());
  EXPECT_EQ(c.point_masses[1].offset, Vec3::Zero());

  ASSERT_EQ(c.mounts.size(), 3u);
  const MountDef& m1 = c.mounts[0];
  EXPECT_EQ(m1.a.name, "pump.m1");
  ASSERT_TRUE(m1.b.has_value());
  EXPECT_EQ(m1.b->name, "B");
  Vec6 k_expected;
  k_expected << 1.0e5, 2.4e5, 2.4e5, 0, 0, 0;  // 3 values: rotational stiffness 0
  EXPECT_EQ(m1.k, k_expected);
  EXPECT_DOUBLE_EQ(m1.c(2), 169);
  EXPECT_DOUBLE_EQ(m1.c(5), 0);
  EXPECT_EQ(m1.frame, Mat3::Identity());
  EXPECT_FALSE(m1.location.has_value());

  const MountDef& m2 = c.mounts[1];
  EXPECT_EQ(m2.a.name, "pump.m2");
  EXPECT_FALSE(m2.b.has_value());
  EXPECT_DOUBLE_EQ(m2.k(5), 30);
  const double s = std::sqrt(0.5);
  Mat3 frame;
  frame << s, s, 0,  // x = (1, 1, 0)/√2
      -s, s, 0,      // y = z × x
      0, 0, 1;       // z = (0, 0, 2)/2
  EXPECT_TRUE(m2.frame.isApprox(frame, 1e-14)) << m2.frame;
  ASSERT_TRUE(m2.location.has_value());
  EXPECT_DOUBLE_EQ(m2.location->x(), 0.85);
  EXPECT_EQ(c.mounts[2].a.name, "motor");  // [ground, motor]: a is the model point
  EXPECT_FALSE(c.mounts[2].b.has_value());

  ASSERT_EQ(c.analyses.size(), 3u);
  EXPECT_EQ(c.analyses[0].name, "modal");
  EXPECT_EQ(c.analyses[0].as<ModalAnalysisDef>().modes, 12);
  EXPECT_FALSE(c.analyses[0].as<ModalAnalysisDef>().band_hz.has_value());
  EXPECT_EQ(c.analyses[1].name, "band");
  ASSERT_TRUE(c.analyses[1].as<ModalAnalysisDef>().band_hz.has_value());
  EXPECT_DOUBLE_EQ((*c.analyses[1].as<ModalAnalysisDef>().band_hz)[1], 100);
  EXPECT_EQ(c.analyses[2].name, "modal_2");
  EXPECT_TRUE(c.analyses[2].as<ModalAnalysisDef>().allow_rigid_modes);
  EXPECT_DOUBLE_EQ(c.analyses[2].as<ModalAnalysisDef>().shift_hz.value_or(-1), 0.5);
  EXPECT_EQ(c.analyses[2].where.line, 48);
}

TEST_F(ReadCase, MinimalCaseUsesDefaults) {
  const Case c = read_case(write("nodes: {A: [0, 0, 0]}\nanalyses: [{type: modal}]\n"));
  EXPECT_EQ(c.title, "");
  ASSERT_EQ(c.analyses.size(), 1u);
  EXPECT_EQ(c.analyses[0].as<ModalAnalysisDef>().modes, 10);
  EXPECT_FALSE(c.analyses[0].as<ModalAnalysisDef>().allow_rigid_modes);
  EXPECT_FALSE(c.analyses[0].as<ModalAnalysisDef>().shift_hz.has_value());
}

TEST_F(ReadCase, EmptyCollectionsAreAllowed) {
  const Case c = read_case(write(kBase + "members:\nmounts: []\nnode_sets: {}\n"));
  EXPECT_TRUE(c.members.empty());
  EXPECT_TRUE(c.mounts.empty());
}

TEST_F(ReadCase, DefaultAnalysisNamesSkipGivenNames) {
  const Case c = read_case(write(kMaterials + kSections + kNodes +
                                 "analyses: [{type: modal}, {type: modal, name: modal_2}, "
                                 "{type: modal}]\n"));
  ASSERT_EQ(c.analyses.size(), 3u);
  EXPECT_EQ(c.analyses[0].name, "modal");
  EXPECT_EQ(c.analyses[1].name, "modal_2");
  EXPECT_EQ(c.analyses[2].name, "modal_3");
}

// ---- file and YAML level --------------------------------------------------------------

TEST_F(ReadCase, MissingFileIsNamed) {
  const std::string path = (dir_ / "nope.yaml").string();
  try {
    read_case(path);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr(path + ": cannot open the case file"));
  }
}

TEST_F(ReadCase, YamlSyntaxErrorHasPosition) {
  const std::string msg = error_of("nodes: {A: [0, 0, 0]}\nanalyses: [{type: modal}\n");
  EXPECT_THAT(msg, HasSubstr("case.yaml:3:1: YAML syntax error: "));
}

// yaml-cpp 0.7's LoadAll loops without end on a stray ',' (found by fuzz_case; the reader
// counts the documents itself): a syntax error at the comma, at once.
TEST_F(ReadCase, StrayCommaIsASyntaxErrorNotAHang) {
  EXPECT_THAT(error_of(","), HasSubstr("case.yaml:1:1: YAML syntax error: unexpected ','"));
  EXPECT_THAT(error_of("title: a\n, 2.3\n"), HasSubstr("case.yaml:2:1: YAML syntax error: "));
}

TEST_F(ReadCase, SecondDocumentIsAnError) {
  EXPECT_THAT(error_of("title: a\n---\ntitle: b\n"),
              HasSubstr("case.yaml:3:1: a second YAML document ('---')"));
}

TEST_F(ReadCase, BadIndentationIsASyntaxError) {
  const std::string msg = error_of("nodes:\n  A: [0, 0, 0]\n   B: [1, 0, 0]\n");
  EXPECT_THAT(msg, HasSubstr("case.yaml:3:4: YAML syntax error: "));
}

TEST_F(ReadCase, EmptyFileIsAnError) {
  EXPECT_THAT(error_of("# only a comment\n"), HasSubstr("case.yaml:1:1: the case file is empty"));
}

TEST_F(ReadCase, TwoDocumentsAreAnError) {
  const std::string msg = error_of(kBase + "---\n" + kBase);
  EXPECT_THAT(msg, HasSubstr("case.yaml:6:1: a second YAML document ('---')"));
}

TEST_F(ReadCase, TopLevelMustBeAMapping) {
  const std::string msg = error_of("- nodes\n- analyses\n");
  EXPECT_THAT(msg, HasSubstr("case.yaml:1:1: the top level is a list; expected a mapping"));
}

TEST_F(ReadCase, UnknownTopLevelKeySuggestsNearMiss) {
  const std::string msg = error_of(kBase + "member: []\n");
  EXPECT_THAT(msg, HasSubstr("case.yaml:5:1: member: unknown key; allowed keys: format, title,"));
  EXPECT_THAT(msg, HasSubstr("Did you mean 'members'?"));
}

TEST_F(ReadCase, DuplicateKeyIsAnError) {
  const std::string msg = error_of(kBase + "nodes: {D: [0, 0, 1]}\n");
  EXPECT_THAT(msg, HasSubstr("case.yaml:5:1: nodes: duplicate key (first given at line 3)"));
}

TEST_F(ReadCase, WrongFormatVersion) {
  EXPECT_THAT(
      error_of("format: 2\n" + kBase),
      HasSubstr("case.yaml:1:9: format: 2; expected 1 (this program reads case format v1)"));
}

TEST_F(ReadCase, MissingAnalysesIsNamed) {
  const std::string msg = error_of(kMaterials + kSections + kNodes);
  EXPECT_THAT(msg, HasSubstr("case.yaml:1:1: analyses: required key is missing"));
}

TEST_F(ReadCase, EmptyAnalysesList) {
  EXPECT_THAT(error_of(kNodes + "analyses: []\n"),
              HasSubstr("case.yaml:2:11: analyses: an empty list; expected at least one analysis"));
}

TEST_F(ReadCase, NoNodesAndNoBodies) {
  EXPECT_THAT(error_of(kMaterials + "nodes: {}\n" + kAnalyses),
              HasSubstr("case.yaml:2:8: nodes: the case defines no nodes and no bodies"));
}

// ---- types ----------------------------------------------------------------------------

TEST_F(ReadCase, TextWhereANumberIsExpected) {
  const std::string msg = error_of("materials: {steel: {E: 210 GPa, nu: 0.3, rho: 7850}}\n" +
                                   kSections + kNodes + kAnalyses);
  EXPECT_THAT(msg,
              HasSubstr("case.yaml:1:24: materials.steel.E: '210 GPa'; expected a number (Pa)"));
}

TEST_F(ReadCase, QuotedNumberIsText) {
  const std::string msg = error_of("materials: {steel: {E: \"210e9\", nu: 0.3, rho: 7850}}\n" +
                                   kSections + kNodes + kAnalyses);
  EXPECT_THAT(msg, HasSubstr("case.yaml:1:24: materials.steel.E: '210e9' is quoted text"));
}

TEST_F(ReadCase, EmptyValueWhereANumberIsExpected) {
  const std::string msg = error_of("materials:\n  steel:\n    E:\n    nu: 0.3\n    rho: 7850\n" +
                                   kSections + kNodes + kAnalyses);
  EXPECT_THAT(msg, HasSubstr("case.yaml:3:5: materials.steel.E: no value; expected a number (Pa)"));
}

TEST_F(ReadCase, VectorOfWrongLength) {
  const std::string msg = error_of(kMaterials + kSections + "nodes: {A: [0, 0]}\n" + kAnalyses);
  EXPECT_THAT(msg, HasSubstr("case.yaml:3:12: nodes.A: a list of 2; expected node coordinates "
                             "[x, y, z] (3 numbers, m)"));
}

TEST_F(ReadCase, NumberInsideVectorIsChecked) {
  const std::string msg = error_of(kMaterials + kSections + "nodes: {A: [0, x, 0]}\n" + kAnalyses);
  EXPECT_THAT(msg, HasSubstr("case.yaml:3:16: nodes.A[1]: 'x'; expected a number (m)"));
}

TEST_F(ReadCase, MappingWhereAListIsExpected) {
  const std::string msg = error_of(kBase + "members: {from: A, to: B}\n");
  EXPECT_THAT(msg, HasSubstr("case.yaml:5:10: members: a mapping; expected a list of members"));
}

TEST_F(ReadCase, BooleanMustBeTrueOrFalse) {
  const std::string msg = error_of(kMaterials + kSections + kNodes +
                                   "analyses: [{type: modal, modes: 6, allow_rigid_modes: yes}]\n");
  EXPECT_THAT(msg, HasSubstr("case.yaml:4:55: analyses[0].allow_rigid_modes: 'yes'; expected "
                             "true or false"));
}

TEST_F(ReadCase, InvalidNodeName) {
  const std::string msg =
      error_of(kMaterials + kSections + "nodes: {my node: [0, 0, 0]}\n" + kAnalyses);
  EXPECT_THAT(msg, HasSubstr("case.yaml:3:9: nodes.my node: 'my node' is not a valid node name"));
}

TEST_F(ReadCase, GroundIsAReservedName) {
  const std::string msg =
      error_of(kMaterials + kSections + "nodes: {A: [0, 0, 0], ground: [0, 0, -1]}\n" + kAnalyses);
  EXPECT_THAT(msg, HasSubstr("case.yaml:3:23: nodes.ground: 'ground' is reserved"));
}

}  // namespace
}  // namespace tmdfe::study::test
