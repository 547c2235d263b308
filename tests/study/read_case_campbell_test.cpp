// Reading `type: campbell` analyses: the defaults, the keys, and each rule's error message
// with its exact file:line:col.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "read_case_fixture.h"

namespace tmdfe::study::test {
namespace {

using ::testing::HasSubstr;

// Lines 1-4: materials, sections, nodes A B C and a modal analysis (kBase); line 5 the body
// `pump` without a rotor (kBody); line 6 a body `fan` with a rotor.
const std::string kFan =
    "bodies: {pump: {mass: 65, cg: [1, 0, 0.3], inertia: [1, 1, 1], points: {m1: [0.9, 0, 0]}}, "
    "fan: {mass: 20, cg: [0, 0, 0], inertia: [1, 1, 1], rotor: {polar_inertia: 0.1, axis: [0, "
    "0, 1]}}}\n";
const std::string kHead = kMaterials + kSections + kNodes;  // lines 1-3

/// Lines 1-3, the bodies on line 4, the analyses from line 5 (`analyses:`) with the
/// campbell analysis on line 6.
std::string campbell(const std::string& bodies, const std::string& analysis) {
  return kHead + bodies + "analyses:\n" + analysis;
}

TEST_F(ReadCase, CampbellDefaultsAndKeys) {
  const Case c = read_case(
      write(campbell(kFan,
                     "  - {type: campbell, name: cd, speed_hz: {from: 0, to: 50, points: 11}, "
                     "band_hz: [0, 200], rotor_body: fan, excitation_orders: [1, 2.5], "
                     "modal_damping: 0.01}\n"
                     "  - {type: campbell, speeds_hz: [10, 20, 45]}\n")));
  ASSERT_EQ(c.analyses.size(), 2u);
  const auto& d = c.analyses[0].as<CampbellAnalysisDef>();
  EXPECT_EQ(c.analyses[0].type(), AnalysisType::campbell);
  ASSERT_EQ(d.speeds_hz.size(), 11u);
  EXPECT_DOUBLE_EQ(d.speeds_hz[1], 5.0);
  EXPECT_DOUBLE_EQ(d.speeds_hz.back(), 50.0);
  ASSERT_TRUE(d.band_hz.has_value());
  EXPECT_DOUBLE_EQ((*d.band_hz)[1], 200.0);
  EXPECT_EQ(d.band_path, "analyses[0].band_hz");
  EXPECT_EQ(d.band_where.line, 6);
  EXPECT_EQ(d.rotor_body, "fan");
  EXPECT_EQ(d.excitation_orders, (std::vector<double>{1, 2.5}));
  EXPECT_DOUBLE_EQ(d.modal_damping, 0.01);
  // the second: defaults, the only rotor body, the 1× line
  const auto& e = c.analyses[1].as<CampbellAnalysisDef>();
  EXPECT_EQ(c.analyses[1].name, "campbell");
  EXPECT_EQ(e.speeds_hz, (std::vector<double>{10, 20, 45}));
  EXPECT_EQ(e.modes, 20);
  EXPECT_FALSE(e.band_hz.has_value());
  EXPECT_EQ(e.rotor_body, "fan");
  EXPECT_EQ(e.excitation_orders, (std::vector<double>{1}));
  EXPECT_DOUBLE_EQ(e.modal_damping, 0.0);
}

TEST_F(ReadCase, CampbellNeedsABodyWithARotor) {
  const std::string msg =
      error_of(campbell(kBody, "  - {type: campbell, speed_hz: {from: 0, to: 50}}\n"));
  EXPECT_THAT(msg,
              HasSubstr("case.yaml:6:12: analyses[0].type: 'campbell', but no body has a rotor; "
                        "expected a campbell analysis only with a spinning rotor "
                        "(bodies.NAME.rotor: {polar_inertia, axis})"));
}

TEST_F(ReadCase, CampbellRotorBodyMustHaveARotor) {
  const std::string msg = error_of(
      campbell(kFan, "  - {type: campbell, speed_hz: {from: 0, to: 50}, rotor_body: pump}\n"));
  EXPECT_THAT(msg, HasSubstr("case.yaml:6:63: analyses[0].rotor_body: 'pump' has no rotor; "
                             "expected a body with bodies.pump.rotor: {polar_inertia, axis}; "
                             "bodies with a rotor: fan"));
}

TEST_F(ReadCase, CampbellRotorBodyMustBeABody) {
  const std::string msg = error_of(
      campbell(kFan, "  - {type: campbell, speed_hz: {from: 0, to: 50}, rotor_body: fna}\n"));
  EXPECT_THAT(msg, HasSubstr("case.yaml:6:63: analyses[0].rotor_body: 'fna' is not a known body; "
                             "known: fan, pump. Did you mean 'fan'?"));
}

TEST_F(ReadCase, CampbellWithTwoRotorsMustNameOne) {
  const std::string two =
      "bodies: {fan: {mass: 20, cg: [0, 0, 0], inertia: [1, 1, 1], rotor: {polar_inertia: 0.1, "
      "axis: [0, 0, 1]}}, motor: {mass: 20, cg: [1, 0, 0], inertia: [1, 1, 1], rotor: "
      "{polar_inertia: 0.1, axis: [1, 0, 0]}}}\n";
  const std::string msg =
      error_of(campbell(two, "  - {type: campbell, speed_hz: {from: 0, to: 50}}\n"));
  EXPECT_THAT(msg, HasSubstr("case.yaml:6:5: analyses[0]: 2 bodies have a rotor (fan, motor); "
                             "expected rotor_body: NAME to choose the one that spins"));
}

TEST_F(ReadCase, CampbellSpeedRangeMustIncrease) {
  const std::string msg =
      error_of(campbell(kFan, "  - {type: campbell, speed_hz: {from: 50, to: 10}}\n"));
  EXPECT_THAT(msg, HasSubstr("case.yaml:6:47: analyses[0].speed_hz.to: 10; expected to > from = "
                             "50 (Hz)"));
}

TEST_F(ReadCase, CampbellSpeedRangeNeedsTwoPoints) {
  const std::string msg =
      error_of(campbell(kFan, "  - {type: campbell, speed_hz: {from: 0, to: 10, points: 1}}\n"));
  EXPECT_THAT(msg, HasSubstr("case.yaml:6:58: analyses[0].speed_hz.points: 1; expected an "
                             "integer in [2, 100000]"));
}

TEST_F(ReadCase, CampbellSpeedListMustIncrease) {
  const std::string msg =
      error_of(campbell(kFan, "  - {type: campbell, speeds_hz: [0, 30, 20]}\n"));
  EXPECT_THAT(msg, HasSubstr("case.yaml:6:41: analyses[0].speeds_hz[2]: 20; expected a speed > "
                             "30 (Hz), the one before it (speeds in increasing order)"));
}

TEST_F(ReadCase, CampbellSpeedsMustNotBeNegative) {
  const std::string msg = error_of(campbell(kFan, "  - {type: campbell, speeds_hz: [-5, 30]}\n"));
  EXPECT_THAT(msg, HasSubstr("case.yaml:6:34: analyses[0].speeds_hz[0]: -5; expected a speed >= 0 "
                             "(Hz)"));
}

TEST_F(ReadCase, CampbellNeedsSpeeds) {
  const std::string msg = error_of(campbell(kFan, "  - {type: campbell, modes: 6}\n"));
  EXPECT_THAT(msg, HasSubstr("case.yaml:6:5: analyses[0]: a campbell analysis without spin "
                             "speeds; expected speed_hz: {from: Hz, to: Hz, points} or "
                             "speeds_hz: [Hz, ...]"));
}

TEST_F(ReadCase, CampbellTakesOneKindOfSpeeds) {
  const std::string msg = error_of(
      campbell(kFan, "  - {type: campbell, speed_hz: {from: 0, to: 50}, speeds_hz: [0, 10]}\n"));
  EXPECT_THAT(msg, HasSubstr("case.yaml:6:62: analyses[0].speeds_hz: given together with "
                             "speed_hz"));
}

TEST_F(ReadCase, CampbellOrdersMustBePositive) {
  const std::string msg = error_of(campbell(
      kFan, "  - {type: campbell, speed_hz: {from: 0, to: 50}, excitation_orders: [1, 0]}\n"));
  EXPECT_THAT(msg, HasSubstr("case.yaml:6:74: analyses[0].excitation_orders[1]: 0; expected "
                             "order > 0"));
}

TEST_F(ReadCase, CampbellModesAndBandExcludeEachOther) {
  const std::string msg = error_of(campbell(
      kFan, "  - {type: campbell, speed_hz: {from: 0, to: 50}, modes: 6, band_hz: [0, 100]}\n"));
  EXPECT_THAT(msg, HasSubstr("case.yaml:6:70: analyses[0].band_hz: given together with modes"));
}

TEST_F(ReadCase, CampbellModalDampingRange) {
  const std::string msg = error_of(
      campbell(kFan, "  - {type: campbell, speed_hz: {from: 0, to: 50}, modal_damping: 1.5}\n"));
  EXPECT_THAT(msg, HasSubstr("case.yaml:6:66: analyses[0].modal_damping: 1.5; expected 0 <= "
                             "modal_damping < 1 (a damping ratio)"));
}

TEST_F(ReadCase, CampbellUnknownKeyNamesItsType) {
  const std::string msg =
      error_of(campbell(kFan, "  - {type: campbell, speed_hz: {from: 0, to: 50}, spin_hz: 10}\n"));
  EXPECT_THAT(msg, HasSubstr("case.yaml:6:51: analyses[0].spin_hz: unknown key for type campbell "
                             "(a key of type harmonic)"));
}

}  // namespace
}  // namespace tmdfe::study::test
