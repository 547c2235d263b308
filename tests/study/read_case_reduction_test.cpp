// Case-file keys of the optimise analysis' reduced design loop (issue 7): reduction,
// placement, placement_rule, compare_rigid, read and rejected with file:line:col.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "read_case_fixture.h"

namespace tmdfe::study::test {
namespace {

using ::testing::HasSubstr;

// A case with a body carrying a bar and a lumped absorber and an optimise analysis whose
// last fixed key is on line 18; `extra` starts on line 19.
std::string rig(const std::string& extra, const std::string& variable = "bar1") {
  const std::string var =
      variable == "bar1" ? "{absorber: bar1, parameter: length, lower: 0.07, upper: 0.09}"
                         : "{absorber: tmd, parameter: k_x, lower: 1e4, upper: 1e5}";
  return kMaterials + kSections + kNodes +                                        // 1-3
         "bodies: {pump: {mass: 65, cg: [1, 0, 0.3], inertia: [1, 1, 1], "
         "points: {m1: [0.9, 0, 0], m2: [1.1, 0, 0], a2: [1, 0, 0.5]}},\n"        // 4
         "  motor: {mass: 5, cg: [0, 1, 0], inertia: [1, 1, 1], points: {p: [0, 1, 0.1]}}}\n"  // 5
         "mounts: [{between: [pump.m1, A], k: [1e5, 1e5, 1e5]}]\n"                // 6
         "absorbers:\n"                                                           // 7
         "  bar1: {type: bar, at: pump.m1, axis: [0, 0, 1], y_reference: [1, 0, 0],\n"  // 8
         "         section: {b: 0.006, d: 0.006}, length: 0.08, material: steel,\n"     // 9
         "         tip: {mass: 0.65, inertia: [1e-4, 1e-4, 1e-4]}}\n"                    // 10
         "  tmd: {type: lumped, at: pump, mass: 0.5, directions: [x], k: [5e4], c: [1]}\n"  // 11
         "loads: {f: [{type: force, at: pump, force: [1, 0, 0]}]}\n"              // 12
         "analyses:\n"                                                            // 13
         "  - type: optimise\n"                                                   // 14
         "    loads: [f]\n"                                                       // 15
         "    frequency_hz: {tones: [47]}\n"                                      // 16
         "    outputs: [{at: pump, directions: [x]}]\n"                           // 17
         "    variables: [" + var + "]\n"                                         // 18
         + extra;                                                                 // 19-
}

TEST_F(ReadCase, ReductionPlacementAndCompareRigidAreRead) {
  const Case c = read_case(write(rig("    reduction: {method: craig_bampton, cutoff_hz: 120, "
                                     "band_hz: [30, 60]}\n"
                                     "    placement: {bar1: [pump.m2, pump.a2]}\n"
                                     "    placement_rule: enumerate\n"
                                     "    compare_rigid: true\n")));
  const OptimiseAnalysisDef& d = c.analyses[0].as<OptimiseAnalysisDef>();
  ASSERT_TRUE(d.reduction.has_value());
  EXPECT_EQ(d.reduction->cutoff_hz, 120.0);
  EXPECT_EQ(d.reduction->modes, 0);
  ASSERT_TRUE(d.reduction->band_hz.has_value());
  EXPECT_EQ((*d.reduction->band_hz)[1], 60.0);
  ASSERT_EQ(d.placement.size(), 1u);
  EXPECT_EQ(d.placement[0].absorber, "bar1");
  ASSERT_EQ(d.placement[0].candidates.size(), 2u);
  EXPECT_EQ(d.placement[0].candidates[1].name, "pump.a2");
  EXPECT_EQ(d.placement_rule, OptimiseAnalysisDef::PlacementRule::enumerate);
  EXPECT_TRUE(d.compare_rigid);
  const Case m = read_case(write(rig("    reduction: {method: craig_bampton, modes: 12}\n")));
  EXPECT_EQ(m.analyses[0].as<OptimiseAnalysisDef>().reduction->modes, 12);
  EXPECT_FALSE(m.analyses[0].as<OptimiseAnalysisDef>().compare_rigid);
}

TEST_F(ReadCase, ReductionErrorsNameTheKey) {
  EXPECT_THAT(error_of(rig("    reduction: {method: guyan, modes: 5}\n")),
              HasSubstr("case.yaml:19:25: analyses[0].reduction.method: 'guyan'; expected one "
                        "of: craig_bampton"));
  EXPECT_THAT(error_of(rig("    reduction: {method: craig_bampton, cutoff_hz: 100, modes: 5}\n")),
              HasSubstr(":19:63: analyses[0].reduction.modes: given together with cutoff_hz"));
  EXPECT_THAT(error_of(rig("    reduction: {method: craig_bampton}\n")),
              HasSubstr(":19:16: analyses[0].reduction: no cutoff_hz or modes"));
  EXPECT_THAT(error_of(rig("    reduction: {method: craig_bampton, cutoff_hz: -5}\n")),
              HasSubstr("analyses[0].reduction.cutoff_hz: -5"));
  EXPECT_THAT(error_of(rig("    reduction: {method: craig_bampton, modes: 0}\n")),
              HasSubstr("analyses[0].reduction.modes: 0; expected an integer >= 1"));
  EXPECT_THAT(error_of(rig("    reduction: {method: craig_bampton, modes: 4, band_hz: [60, 30]}\n")),
              HasSubstr(":19:59: analyses[0].reduction.band_hz: a list of 2; expected [f1, f2] with 0 < f1 < f2"));
  EXPECT_THAT(error_of(rig("    reduction: {method: craig_bampton, modes: 4, cut: 3}\n")),
              HasSubstr("analyses[0].reduction.cut"));
}

TEST_F(ReadCase, PlacementErrorsNameTheKey) {
  EXPECT_THAT(error_of(rig("    placement: {tmd: [pump.m2]}\n")),
              HasSubstr(":19:17: analyses[0].placement.tmd: 'tmd' is not a bar absorber"));
  EXPECT_THAT(error_of(rig("    placement: {bar1: [motor.p]}\n")),
              HasSubstr(":19:24: analyses[0].placement.bar1[0]: 'motor.p' is not a point of body "
                        "'pump'"));
  EXPECT_THAT(error_of(rig("    placement: {bar1: [pump.m2, pump.m2]}\n")),
              HasSubstr("analyses[0].placement.bar1[1]: 'pump.m2' is listed twice"));
  EXPECT_THAT(error_of(rig("    placement: {bar1: [pump.zz]}\n")),
              HasSubstr("analyses[0].placement.bar1[0]"));
  EXPECT_THAT(error_of(rig("    placement: {bar1: []}\n")),
              HasSubstr("analyses[0].placement.bar1: an empty list"));
  EXPECT_THAT(error_of(rig("    placement: {tmd: [pump.m2]}\n", "tmd")),
              HasSubstr("analyses[0].placement: given with lumped-absorber variables"));
  EXPECT_THAT(error_of(rig("    placement_rule: rank\n")),
              HasSubstr(":19:21: analyses[0].placement_rule: given without placement"));
  EXPECT_THAT(error_of(rig("    placement: {bar1: [pump.m2]}\n    placement_rule: best\n")),
              HasSubstr(":20:21: analyses[0].placement_rule: 'best'; expected one of: rank, "
                        "enumerate"));
  EXPECT_THAT(error_of(rig("    compare_rigid: maybe\n")),
              HasSubstr(":19:20: analyses[0].compare_rigid: 'maybe'"));
}

}  // namespace
}  // namespace tmdfe::study::test
