// Bad measurement files and bad sensor or analysis declarations are rejected by read_case
// with file:line:col (of the CSV for file errors, of the case file for declarations).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <sstream>

#include "measure_fixture.h"

namespace tmdfe::study::test {
namespace {

using ::testing::HasSubstr;

/// Lines of rig_model(): the body of a case starts on the line after.
int model_lines() {
  const std::string m = rig_model();
  return static_cast<int>(std::count(m.begin(), m.end(), '\n'));
}

std::string at_line(int body_line, int column) {
  return "case.yaml:" + std::to_string(model_lines() + body_line) + ":" + std::to_string(column) +
         ":";
}

const std::string kIdentify =
    "analyses:\n  - {type: identify, measurement: rec, at: pump, band_hz: [5, 60]}\n";

std::string good_csv() {
  std::ostringstream s;
  s << "time_s,a_x,a_y,a_z\n";
  for (int i = 0; i < 100; ++i) s << i * 0.001 << ",0.1,0.2,0.3\n";
  return s.str();
}

TEST_F(MeasureCase, AGoodRecordIsReadInSIWithItsScale) {
  write(good_csv(), "rec.csv");
  const Case c = read_case(write(
      rig_model() + measurement_yaml(triaxial("pump", "a"), "time_column: time_s") + kIdentify,
      "case.yaml"));
  const MeasurementRecords records = load_measurements(c);
  const auto rec = records.find("rec");
  ASSERT_TRUE(rec != records.end());
  EXPECT_NEAR(rec->second.sample_rate, 1000.0, 1e-9);
  EXPECT_EQ(rec->second.samples.rows(), 100);
  EXPECT_DOUBLE_EQ(rec->second.samples(5, 1), 0.2 * 9.80665);
}

TEST_F(MeasureCase, NonNumericCsvValueNamesTheCsvLineAndColumn) {
  std::string csv = good_csv();
  csv.replace(csv.find("0.005,0.1,0.2"), 13, "0.005,0.1,abc");  // data row 6 = file line 7
  write(csv, "rec.csv");
  const std::string e =
      error_of(measurement_yaml(triaxial("pump", "a"), "time_column: time_s") + kIdentify);
  EXPECT_THAT(e, HasSubstr("rec.csv:7:11:")) << e;
  EXPECT_THAT(e, HasSubstr("a_y")) << e;
  EXPECT_THAT(e, HasSubstr("; file of measurements.rec.file at ")) << e;
  EXPECT_THAT(e, ::testing::EndsWith("case.yaml:" + std::to_string(model_lines() + 3) + ":11")) << e;
}

TEST_F(MeasureCase, MissingCsvColumnIsAnError) {
  write(good_csv(), "rec.csv");
  std::vector<Sensor> s = triaxial("pump", "a");
  s[2].column = "a_w";
  const std::string e = error_of(measurement_yaml(s, "time_column: time_s") + kIdentify);
  EXPECT_THAT(e, HasSubstr("rec.csv:1:")) << e;
  EXPECT_THAT(e, HasSubstr("a_w")) << e;
}

TEST_F(MeasureCase, RaggedCsvRowIsAnError) {
  std::string csv = good_csv();
  csv.replace(csv.find("0.003,0.1,0.2,0.3"), 17, "0.003,0.1,0.2");  // file line 5
  write(csv, "rec.csv");
  const std::string e =
      error_of(measurement_yaml(triaxial("pump", "a"), "time_column: time_s") + kIdentify);
  EXPECT_THAT(e, HasSubstr("rec.csv:5:")) << e;
}

TEST_F(MeasureCase, MissingFileIsAnError) {
  const std::string e =
      error_of(measurement_yaml(triaxial("pump", "a"), "time_column: time_s") + kIdentify);
  EXPECT_THAT(e, HasSubstr("rec.csv")) << e;
  EXPECT_THAT(e, HasSubstr("measurements.rec")) << e;
}

TEST_F(MeasureCase, UnknownDirectionIsRejectedAtItsPosition) {
  std::vector<Sensor> s = triaxial("pump", "a");
  s[1].direction = "w";
  const std::string e = error_of(measurement_yaml(s, "sample_rate: 1000") + kIdentify);
  // body line 7 is the second channel; its direction value starts at column 44
  EXPECT_THAT(e, HasSubstr(at_line(7, 44) + " measurements.rec.channels[1].direction: 'w'")) << e;
}

TEST_F(MeasureCase, UnknownSensorPointIsRejected) {
  std::vector<Sensor> s = triaxial("pump", "a");
  s[0].at = "pump.tpo";
  const std::string e = error_of(measurement_yaml(s, "sample_rate: 1000") + kIdentify);
  EXPECT_THAT(e, HasSubstr(at_line(6, 27) + " measurements.rec.channels[0].at")) << e;
  EXPECT_THAT(e, HasSubstr("Did you mean 'top'?")) << e;  // the near match is offered
}

TEST_F(MeasureCase, DuplicateColumnIsRejected) {
  std::vector<Sensor> s = triaxial("pump", "a");
  s[2].column = "a_x";
  const std::string e = error_of(measurement_yaml(s, "sample_rate: 1000") + kIdentify);
  EXPECT_THAT(e, HasSubstr(at_line(8, 18) + " measurements.rec.channels[2].column: 'a_x' is "
                                            "listed twice"))
      << e;
}

TEST_F(MeasureCase, TimeColumnAndSampleRateTogetherAreRejected) {
  const std::string e = error_of(
      measurement_yaml(triaxial("pump", "a"), "time_column: time_s\n    sample_rate: 1000") +
      kIdentify);
  EXPECT_THAT(e, HasSubstr("measurements.rec.sample_rate: given together with time_column")) << e;
}

TEST_F(MeasureCase, MissingQuantityIsRejected) {
  const std::string e = error_of(
      "measurements:\n  rec:\n    file: rec.csv\n    sample_rate: 1000\n    channels:\n"
      "      - {column: a, at: pump, direction: x}\n" +
      kIdentify);
  EXPECT_THAT(e, HasSubstr(at_line(6, 9) + " measurements.rec.channels[0]")) << e;
  EXPECT_THAT(e, HasSubstr("quantity")) << e;
}

TEST_F(MeasureCase, IdentifyBandAboveNyquistIsRejected) {
  write(good_csv(), "rec.csv");
  std::string body = measurement_yaml(triaxial("pump", "a"), "time_column: time_s") + kIdentify;
  body.replace(body.find("[5, 60]"), 7, "[5, 600]");
  const std::string e = error_of(body);
  EXPECT_THAT(e, HasSubstr(at_line(10, 59) + " analyses[0].band_hz: top 600 Hz; expected below "
                                             "half the sample rate of 'rec', 500 Hz"))
      << e;
}

TEST_F(MeasureCase, FewerChannelsThanUnknownsIsRejected) {
  write(good_csv(), "rec.csv");
  std::string body = measurement_yaml(triaxial("pump", "a"), "time_column: time_s") + kIdentify;
  body.replace(body.find("band_hz"), 0, "directions: [x, y, z, rx], ");
  const std::string e = error_of(body);
  EXPECT_THAT(e, HasSubstr("3 channels for 4 unknown load components")) << e;
}

TEST_F(MeasureCase, SimulateNeedsASampleRate) {
  const std::string e = error_of(measurement_yaml(triaxial("pump", "a"), "time_column: time_s") +
                                 "analyses:\n  - {type: simulate, measurement: rec, duration: 1, "
                                 "tones: [{loads: [tones], frequency_hz: 47}]}\n");
  EXPECT_THAT(e, HasSubstr("expected a measurement with sample_rate")) << e;
}

TEST_F(MeasureCase, EvaluateNeedsMatchingSensors) {
  std::string body = measurement_yaml(triaxial("pump", "a"), "sample_rate: 1000");
  std::vector<Sensor> other = triaxial("pump", "a");
  std::swap(other[0].direction, other[1].direction);
  std::string second = measurement_yaml(other, "sample_rate: 1000", "after.csv");
  second.replace(second.find("  rec:"), 6, "  aft:");
  body += second.substr(second.find("  aft:"));
  const std::string e =
      error_of(body + "analyses:\n  - {type: evaluate, before: rec, after: aft}\n");
  EXPECT_THAT(e, HasSubstr("is not the same sensor")) << e;
}

}  // namespace
}  // namespace tmdfe::study::test
