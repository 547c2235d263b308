// Case-file keys of issue 6: `absorbers:` (lumped, bar) and `type: optimise`, read and rejected.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "read_case_fixture.h"

namespace tmdfe::study::test {
namespace {

using ::testing::HasSubstr;

// kBase (lines 1-4) + kBody (line 5) + one absorber block from line 6.
std::string with_absorber(const std::string& block, const std::string& extra = "") {
  return kBase + kBody + "absorbers:\n" + block + extra;
}

const std::string kLumped =
    "  tmd:\n"                  // 7
    "    type: lumped\n"        // 8
    "    at: pump\n"            // 9
    "    mass: 0.65\n"          // 10
    "    directions: [x, z]\n"  // 11
    "    k: [5.0e4, 6.0e4]\n"   // 12
    "    c: [1, 2]\n";          // 13

const std::string kBar =
    "  bar1:\n"                                                            // 7
    "    type: bar\n"                                                      // 8
    "    at: pump.m1\n"                                                    // 9
    "    axis: [0, 0, 1]\n"                                                // 10
    "    y_reference: [1, 0, 0]\n"                                         // 11
    "    section: {b: 0.006, d: 0.006}\n"                                  // 12
    "    length: 0.08\n"                                                   // 13
    "    material: steel\n"                                                // 14
    "    tip: {mass: 0.65, inertia: [1e-4, 1e-4, 1e-4], offset: 0.01}\n";  // 15

TEST_F(ReadCase, LumpedAbsorberIsRead) {
  const Case c = read_case(write(with_absorber(kLumped)));
  ASSERT_EQ(c.absorbers.size(), 1u);
  const AbsorberDef& a = c.absorbers[0];
  EXPECT_EQ(a.name, "tmd");
  EXPECT_EQ(a.kind, AbsorberDef::Kind::lumped);
  EXPECT_EQ(a.at.name, "pump");
  EXPECT_DOUBLE_EQ(a.mass, 0.65);
  EXPECT_EQ(a.directions, (std::vector<int>{0, 2}));
  EXPECT_EQ(a.k, (std::vector<double>{5.0e4, 6.0e4}));
  EXPECT_EQ(a.c, (std::vector<double>{1, 2}));
  EXPECT_EQ(a.form, AbsorberDef::Form::shared);
}

TEST_F(ReadCase, BarAbsorberIsRead) {
  const Case c = read_case(write(with_absorber(kBar)));
  ASSERT_EQ(c.absorbers.size(), 1u);
  const AbsorberDef& a = c.absorbers[0];
  EXPECT_EQ(a.kind, AbsorberDef::Kind::bar);
  EXPECT_FALSE(a.round);
  EXPECT_DOUBLE_EQ(a.b, 0.006);
  EXPECT_DOUBLE_EQ(a.length, 0.08);
  EXPECT_EQ(a.material, "steel");
  EXPECT_FALSE(a.tip_cylinder);
  EXPECT_DOUBLE_EQ(a.tip_mass, 0.65);
  EXPECT_DOUBLE_EQ(a.tip_offset, 0.01);
  EXPECT_DOUBLE_EQ(a.tip_inertia(1, 1), 1e-4);
  EXPECT_EQ(a.axis, Vec3(0, 0, 1));
}

TEST_F(ReadCase, ShippedAbsorberCasesAreRead) {
  const Case s = read_case(std::string(TMDFE_SOURCE_DIR) + "/cases/study_absorbers.yaml");
  ASSERT_EQ(s.analyses.size(), 2u);
  const OptimiseAnalysisDef& o = s.analyses[1].as<OptimiseAnalysisDef>();
  EXPECT_EQ(s.analyses[1].type(), AnalysisType::optimise);
  EXPECT_EQ(o.variables.size(), 6u);
  EXPECT_EQ(o.method, OptimiseAnalysisDef::Method::both);
  EXPECT_EQ(o.frequencies_hz, std::vector<double>{47});
  ASSERT_TRUE(o.size_bars);
  EXPECT_DOUBLE_EQ(o.size_bars->tip_mass, 0.65);
  const Case b = read_case(std::string(TMDFE_SOURCE_DIR) + "/cases/study_bars_ipopt.yaml");
  ASSERT_EQ(b.absorbers.size(), 3u);
  EXPECT_TRUE(b.absorbers[1].tune_hz.has_value());
  EXPECT_TRUE(b.absorbers[1].tip_cylinder);
  EXPECT_DOUBLE_EQ(b.analyses[1].as<OptimiseAnalysisDef>().allowable_stress, 250e6);
  EXPECT_DOUBLE_EQ(b.analyses[1].as<OptimiseAnalysisDef>().space.at("bar_z"), 0.10);
}

TEST_F(ReadCase, AbsorberTypeMustBeKnown) {
  std::string block = kLumped;
  block.replace(block.find("lumped"), 6, "spring");
  EXPECT_THAT(
      error_of(with_absorber(block)),
      HasSubstr("case.yaml:8:11: absorbers.tmd.type: 'spring'; expected one of: lumped, bar"));
}

TEST_F(ReadCase, AbsorberNeedsOneStiffnessPerDirection) {
  std::string block = kLumped;
  block.replace(block.find("[5.0e4, 6.0e4]"), 14, "[5.0e4]");
  EXPECT_THAT(error_of(with_absorber(block)),
              HasSubstr("case.yaml:12:8: absorbers.tmd.k: a list of 1 values; expected 2 (one per "
                        "listed direction)"));
}

TEST_F(ReadCase, AbsorberDirectionListedTwice) {
  std::string block = kLumped;
  block.replace(block.find("[x, z]"), 6, "[x, x]");
  EXPECT_THAT(
      error_of(with_absorber(block)),
      HasSubstr("case.yaml:11:21: absorbers.tmd.directions[1]: 'x' is listed twice; expected each "
                "direction once"));
}

TEST_F(ReadCase, AbsorberUnknownKeyForLumped) {
  EXPECT_THAT(error_of(with_absorber(kLumped + "    length: 0.1\n")),
              HasSubstr("case.yaml:14:5: absorbers.tmd.length: unknown key"));
}

TEST_F(ReadCase, AbsorberAttachmentMustExist) {
  std::string block = kLumped;
  block.replace(block.find("at: pump"), 8, "at: pmup");
  EXPECT_THAT(error_of(with_absorber(block)), HasSubstr("case.yaml:9:9: absorbers.tmd.at: "));
}

TEST_F(ReadCase, BarLengthAndTuneAreExclusive) {
  EXPECT_THAT(error_of(with_absorber(kBar + "    tune: {frequency_hz: 47}\n")),
              HasSubstr("case.yaml:16:11: absorbers.bar1.tune: given together with length"));
}

TEST_F(ReadCase, BarYReferenceMustNotBeParallelToAxis) {
  std::string block = kBar;
  block.replace(block.find("y_reference: [1, 0, 0]"), 22, "y_reference: [0, 0, 2]");
  EXPECT_THAT(error_of(with_absorber(block)),
              HasSubstr("case.yaml:11:18: absorbers.bar1.y_reference: a list of 3; expected a "
                        "direction not parallel to the bar axis [0, 0, 1]"));
}

TEST_F(ReadCase, BarSectionIsRectangleOrRound) {
  std::string block = kBar;
  block.replace(block.find("{b: 0.006, d: 0.006}"), 20, "{b: 0.006, diameter: 0.006}");
  EXPECT_THAT(
      error_of(with_absorber(block)),
      HasSubstr("case.yaml:12:35: absorbers.bar1.section.diameter: given together with b or d"));
}

TEST_F(ReadCase, BarMaterialMustExist) {
  std::string block = kBar;
  block.replace(block.find("material: steel"), 15, "material: stell");
  EXPECT_THAT(error_of(with_absorber(block)),
              HasSubstr("case.yaml:14:15: absorbers.bar1.material: "));
}

// ---- optimise -------------------------------------------------------------------------

std::string optimise_case(const std::string& absorber, const std::string& analysis) {
  return kMaterials + kSections + kNodes + kBody + "absorbers:\n" + absorber +
         "loads: {tone: [{type: force, at: pump, force: [1, 0, 0]}]}\n" + "analyses:\n" + analysis;
}

// Lines: 1-3 defs, 4 body, 5 absorbers, 6-12 lumped, 13 loads, 14 analyses, 15- the analysis.
const std::string kOptimise =
    "  - type: optimise\n"                                                   // 15
    "    loads: [tone]\n"                                                    // 16
    "    frequency_hz: {tones: [47]}\n"                                      // 17
    "    outputs: [{at: pump, directions: [x], weight: 2}]\n"                // 18
    "    variables:\n"                                                       // 19
    "      - {absorber: tmd, parameter: k_x, lower: 1.0e4, upper: 1.0e5}\n"  // 20
    "      - {absorber: tmd, parameter: c_x, lower: 0.01, upper: 10}\n";     // 21

TEST_F(ReadCase, OptimiseAnalysisIsRead) {
  const Case c = read_case(write(optimise_case(kLumped, kOptimise + "    method: nelder_mead\n")));
  ASSERT_EQ(c.analyses.size(), 1u);
  EXPECT_EQ(c.analyses[0].name, "optimise");
  const OptimiseAnalysisDef& o = c.analyses[0].as<OptimiseAnalysisDef>();
  EXPECT_EQ(o.method, OptimiseAnalysisDef::Method::nelder_mead);
  ASSERT_EQ(o.variables.size(), 2u);
  EXPECT_EQ(o.variables[0].parameter, "k_x");
  EXPECT_TRUE(o.variables[0].stiffness);
  EXPECT_EQ(o.variables[1].direction, 0);
  EXPECT_FALSE(o.variables[1].stiffness);
  EXPECT_DOUBLE_EQ(o.variables[1].upper, 10);
  EXPECT_EQ(o.output_weights, std::vector<double>{2});
}

TEST_F(ReadCase, OptimiseVariableMustNameAnAbsorber) {
  std::string a = kOptimise;
  a.replace(a.find("absorber: tmd, parameter: c_x"), 13, "absorber: tnd");
  EXPECT_THAT(error_of(optimise_case(kLumped, a)),
              HasSubstr("case.yaml:21:20: analyses[0].variables[1].absorber: "));
}

TEST_F(ReadCase, OptimiseParameterMustExistOnTheAbsorber) {
  std::string a = kOptimise;
  a.replace(a.find("c_x"), 3, "k_y");  // tmd moves along x and z only
  EXPECT_THAT(error_of(optimise_case(kLumped, a)),
              HasSubstr("case.yaml:21:36: analyses[0].variables[1].parameter: 'k_y'; expected "
                        "one of: k_x, c_x, k_z, c_z"));
}

TEST_F(ReadCase, OptimiseBoundsMustBeOrdered) {
  std::string a = kOptimise;
  a.replace(a.find("upper: 10"), 9, "upper: 0.001");
  EXPECT_THAT(error_of(optimise_case(kLumped, a)),
              HasSubstr("case.yaml:21:61: analyses[0].variables[1].upper: 0.001; expected upper "
                        "> lower = 0.01"));
}

TEST_F(ReadCase, OptimiseVariableListedTwice) {
  std::string a = kOptimise;
  a.replace(a.find("c_x"), 3, "k_x");
  EXPECT_THAT(error_of(optimise_case(kLumped, a)),
              HasSubstr("case.yaml:21:9: analyses[0].variables[1]: tmd.k_x is listed twice"));
}

TEST_F(ReadCase, OptimiseBarConstraintsNeedBarVariables) {
  EXPECT_THAT(
      error_of(optimise_case(kLumped, kOptimise + "    constraints: {min_section: 0.004}\n")),
      HasSubstr("case.yaml:22:18: analyses[0].constraints: bar constraints"));
}

TEST_F(ReadCase, OptimiseSpaceMustNameABar) {
  EXPECT_THAT(
      error_of(optimise_case(kLumped, kOptimise + "    constraints: {space: {tmd: 0.1}}\n")),
      HasSubstr("case.yaml:22:27: analyses[0].constraints.space.tmd: 'tmd' is not a bar absorber"));
}

TEST_F(ReadCase, OptimiseMethodMustBeKnown) {
  EXPECT_THAT(error_of(optimise_case(kLumped, kOptimise + "    method: fminsearch\n")),
              HasSubstr("case.yaml:22:13: analyses[0].method: 'fminsearch'; expected one of: "
                        "ipopt, nelder_mead, both"));
}

TEST_F(ReadCase, OptimiseBarParameterMustFitTheBar) {
  std::string bar = kBar;
  const std::string a =
      "  - type: optimise\n"
      "    loads: [tone]\n"
      "    frequency_hz: {tones: [47]}\n"
      "    outputs: [{at: pump, directions: [x]}]\n"
      "    variables:\n"
      "      - {absorber: bar1, parameter: diameter, lower: 0.004, upper: 0.01}\n";  // line 22
  EXPECT_THAT(error_of(optimise_case(bar, a)),
              HasSubstr("case.yaml:22:37: analyses[0].variables[0].parameter: 'diameter' does "
                        "not apply to absorber 'bar1' (rectangular section"));
}

TEST_F(ReadCase, OptimiseOutputErrorsKeepTheirPosition) {
  std::string a = kOptimise;
  a.replace(a.find("directions: [x]"), 15, "directions: [q]");
  EXPECT_THAT(error_of(optimise_case(kLumped, a)),
              HasSubstr("case.yaml:18:39: analyses[0].outputs[0].directions[0]: 'q'; expected "
                        "one of x, y, z"));
  a = kOptimise;
  a.replace(a.find("weight: 2"), 9, "weight: -2");
  EXPECT_THAT(error_of(optimise_case(kLumped, a)),
              HasSubstr("case.yaml:18:51: analyses[0].outputs[0].weight: -2; expected weight > 0"));
}

TEST_F(ReadCase, HarmonicOutputsHaveNoWeight) {
  const std::string msg = error_of(
      kBase.substr(0, kBase.find("analyses:")) + kBody +
      "loads: {tone: [{type: force, at: pump, force: [1, 0, 0]}]}\n"
      "analyses: [{type: harmonic, loads: [tone], frequency_hz: {from: 1, to: 2},\n"
      "            outputs: [{at: pump, directions: [x], weight: 2}]}]\n");
  EXPECT_THAT(msg, HasSubstr("case.yaml:7:51: analyses[0].outputs[0].weight: unknown key"));
}

TEST_F(ReadCase, OptimiseNeedsVariables) {
  std::string a = kOptimise.substr(0, kOptimise.find("    variables:"));
  a += "    variables: []\n";
  EXPECT_THAT(error_of(optimise_case(kLumped, a)),
              HasSubstr("case.yaml:19:16: analyses[0].variables: an empty list; expected at "
                        "least one design variable"));
}

}  // namespace
}  // namespace tmdfe::study::test
