/// \file CSV time histories: every error path with its position and rule; round trips.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <sstream>

#include "common/error.h"
#include "signal/csv_reader.h"

namespace tmdfe::signal {
namespace {

TimeHistory parse(const std::string& text, const CsvReadOptions& o) {
  std::istringstream in(text);
  return parse_time_history_csv(in, "m.csv", o);
}

CsvReadOptions timed(Index min_samples = 3) {
  CsvReadOptions o;
  o.time_column = std::string(1, 't');  // (a one-char literal trips GCC 12 -Wrestrict)
  o.min_samples = min_samples;
  return o;
}

/// Expects an InputError whose message starts with `where` and contains `rule`.
void expect_error(const std::string& text, const CsvReadOptions& o, const std::string& where,
                  const std::string& rule) {
  try {
    parse(text, o);
    ADD_FAILURE() << "no error for: " << text;
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_EQ(m.rfind(where, 0), 0u) << m;
    EXPECT_NE(m.find(rule), std::string::npos) << m;
  }
}

TEST(CsvReader, ReadsSelectedChannelsWithScaleAndTime) {
  CsvReadOptions o = timed();
  o.channels = {{"az", 9.80665}, {"ax", 1.0}};
  const TimeHistory th =
      parse("\xEF\xBB\xBFt, \"ax\" ,az,unused\r\n0.5,1,2,x\r\n0.501,3,4,\r\n\n0.502,5,-6e-1,y\r\n", o);
  ASSERT_EQ(th.n_samples(), 3);
  ASSERT_EQ(th.names, (std::vector<std::string>{"az", "ax"}));
  EXPECT_NEAR(th.sample_rate, 1000.0, 1e-9);
  EXPECT_DOUBLE_EQ(th.start_time, 0.5);
  EXPECT_DOUBLE_EQ(th.samples(2, 0), -0.6 * 9.80665);
  EXPECT_DOUBLE_EQ(th.samples(1, 1), 3.0);
  EXPECT_EQ(th.channel("ax"), 1);
  EXPECT_THROW(th.channel("ay"), InputError);
}

TEST(CsvReader, SampleRateWithoutTimeColumnReadsAllColumns) {
  CsvReadOptions o;
  o.sample_rate = 256.0;
  o.min_samples = 2;
  const TimeHistory th = parse("a;b\n1;2\n+3;4\n", [&] { o.delimiter = ';'; return o; }());
  EXPECT_EQ(th.names, (std::vector<std::string>{"a", "b"}));
  EXPECT_DOUBLE_EQ(th.sample_rate, 256.0);
  EXPECT_DOUBLE_EQ(th.samples(1, 0), 3.0);
  o.sample_rate = 0.0;
  expect_error("a;b\n1;2\n3;4\n", o, "m.csv:1:1: sample_rate: 0 Hz", "expected a positive");
}

TEST(CsvReader, EmptyFile) {
  expect_error("", timed(), "m.csv:1:1: header: empty file", "expected a header row");
  expect_error("\n  \n", timed(), "m.csv:1:1: header: empty file", "expected a header row");
}

TEST(CsvReader, BadHeader) {
  expect_error("t,a,,b\n", timed(), "m.csv:1:5: header: empty column name", "expected a name");
  expect_error("t,a,a\n", timed(), "m.csv:1:5: header: 'a' appears twice", "unique");
}

TEST(CsvReader, UnknownColumn) {
  CsvReadOptions o = timed();
  o.channels = {{"ay", 1.0}};
  expect_error("t,ax\n0,1\n", o, "m.csv:1:1: channels: 'ay' not in the header",
               "expected one of: t, ax");
  CsvReadOptions p;
  p.time_column = "time";
  expect_error("t,ax\n0,1\n", p, "m.csv:1:1: time_column: 'time' not in the header", "t, ax");
}

TEST(CsvReader, MissingAndExtraFields) {
  expect_error("t,a,b\n0,1,2\n0.1,1\n", timed(), "m.csv:3:6: row: missing field: 2 fields",
               "expected 3 (one per header column)");
  expect_error("t,a\n0,1\n0.1,2,3\n", timed(), "m.csv:3:7: row: extra field: 3 fields",
               "expected 2");
}

TEST(CsvReader, GapInsideAColumn) {
  expect_error("t,a,b\n0,1,2\n1,,2\n2,3,4\n3,5,6\n", timed(),
               "m.csv:3:3: a: gap: empty field followed by values at line 4",
               "expected a number in every row");
}

TEST(CsvReader, MismatchedLengths) {
  expect_error("t,a,b\n0,1,2\n1,3,4\n2,5,\n3,7,\n", timed(),
               "m.csv:4:5: b: mismatched lengths: 2 samples while 't' has 4",
               "same length");
}

TEST(CsvReader, NonNumericAndNonFinite) {
  expect_error("t,a\n0,1\n1,1.2.3\n", timed(), "m.csv:3:3: a: '1.2.3'", "expected a number");
  expect_error("t,a\n0,1\n1,abc\n", timed(), "m.csv:3:3: a: 'abc'", "expected a number");
  expect_error("t,a\n0,nan\n1,2\n", timed(), "m.csv:2:3: a: 'nan'", "expected a finite number");
  expect_error("t,a\n0,1\n1,-inf\n", timed(), "m.csv:3:3: a: '-inf'", "expected a finite number");
  expect_error("t,a\n0,1\n1,1e999\n", timed(), "m.csv:3:3: a: '1e999'", "finite number");
  expect_error("t,a\nx,1\n1,2\n", timed(), "m.csv:2:1: t: 'x'", "expected a number");
}

TEST(CsvReader, NonIncreasingTime) {
  expect_error("t,a\n0,1\n0.001,1\n0.001,1\n", timed(), "m.csv:4:1: t: 0.001 s after 0.001 s",
               "expected strictly increasing time");
  expect_error("t,a\n0,1\n0.001,1\n0.0005,1\n", timed(), "m.csv:4:1: t: 0.0005 s after 0.001 s",
               "strictly increasing");
}

TEST(CsvReader, NonUniformTime) {
  // One skipped sample: the step at line 5 is twice the others.
  expect_error("t,a\n0,1\n0.001,1\n0.002,1\n0.004,1\n0.005,1\n", timed(),
               "m.csv:5:1: t: time step 0.002 s against the median step 0.001 s",
               "expected uniform sampling within a relative 0.001 (time_step_tolerance)");
  // Rounded time stamps (±0.05 % of the step) pass with the default tolerance.
  const TimeHistory th = parse("t,a\n0,1\n0.0010005,1\n0.002,1\n0.0029995,1\n0.004,1\n", timed());
  EXPECT_NEAR(th.sample_rate, 1000.0, 1e-9);
}

TEST(CsvReader, TooShortRecord) {
  expect_error("t,a\n0,1\n1,2\n", timed(16), "m.csv:3:1: record: 2 samples",
               "expected at least 16 (min_samples)");
  expect_error("t,a\n", timed(16), "m.csv:1:1: record: 0 samples", "at least 16");
}

TEST(CsvReader, BadScale) {
  CsvReadOptions o = timed();
  o.channels = {{"a", 0.0}};
  expect_error("t,a\n0,1\n", o, "m.csv:1:1: channels.a.scale: 0", "finite non-zero");
}

TEST(CsvReader, WriterRoundTripsExactly) {
  TimeHistory th;
  th.sample_rate = 1024.0;
  th.start_time = 0.25;
  th.names = {"ax", "ay"};
  th.samples.resize(40, 2);
  for (Index i = 0; i < 40; ++i) {
    th.samples(i, 0) = std::sin(0.37 * i) * 1e-3 / 3.0;
    th.samples(i, 1) = -std::exp(-0.1 * i) * 7.0;
  }
  const auto file = std::filesystem::path(TMDFE_BINARY_DIR) / "signal_roundtrip.csv";
  write_time_history_csv(file, th);
  CsvReadOptions o;
  o.time_column = "time_s";
  const TimeHistory back = read_time_history_csv(file, o);
  std::filesystem::remove(file);
  EXPECT_EQ(back.names, th.names);
  EXPECT_TRUE((back.samples.array() == th.samples.array()).all());
  EXPECT_NEAR(back.sample_rate, 1024.0, 1e-9);
  EXPECT_DOUBLE_EQ(back.start_time, 0.25);
  EXPECT_THROW(read_time_history_csv(file, o), InputError);  // gone now
}

TEST(CsvReader, SpectrumWritersHaveOneColumnGroupPerChannel) {
  Spectrum s;
  s.frequency = Eigen::Vector2d(0.0, 0.5);
  s.names = {"x"};
  s.values = Eigen::Vector2cd(Complex(1.0, 0.0), Complex(0.0, 2.0));
  std::ostringstream out;
  write_spectrum_csv(out, s);
  EXPECT_EQ(out.str(), "frequency_hz,x_abs,x_phase_rad,x_re,x_im\n0,1,0,1,0\n"
                       "0.5,2,1.5707963267948966,0,2\n");
  PowerSpectrum p;
  p.frequency = Eigen::Vector2d(0.0, 0.5);
  p.names = {"x"};
  p.values = Eigen::Vector2d(3.0, 4.0);
  std::ostringstream out2;
  write_power_spectrum_csv(out2, p, "_psd");
  EXPECT_EQ(out2.str(), "frequency_hz,x_psd\n0,3\n0.5,4\n");
}

}  // namespace
}  // namespace tmdfe::signal
