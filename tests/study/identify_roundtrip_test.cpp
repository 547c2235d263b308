// Round trip: simulate the study's rig (tones 3.0/1.8/2.0 N at 47 Hz, flow forces 10–20 Hz,
// sensor noise), identify the forces at the pump from the record, recover the tones.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <numbers>

#include "measure_fixture.h"

namespace tmdfe::study::test {
namespace {

using ::testing::HasSubstr;

constexpr double kBin = 1000.0 / 20000.0;      // Hz, fs/N of the 20 s records
const double kAmplitude[3] = {3.0, 1.8, 2.0};  // N, x y z
const double kPhaseDeg[3] = {0.0, 90.0, 0.0};

std::string identify_yaml(const std::string& method, const std::string& extra = "") {
  return "analyses:\n  - type: identify\n    measurement: rec\n    at: pump\n"
         "    band_hz: [5, 60]\n    method: " +
         method + "\n    tone_relative_threshold: 0.5\n" + extra;
}

/// The largest tone of each component (x, y, z) near the expected frequency: amplitude within
/// rel_tol, frequency within one bin, phase within phase_tol_deg (negative: not checked).
void expect_tones(const IdentifyRun& id, double tone_hz, double rel_tol, double phase_tol_deg) {
  for (int k = 0; k < 3; ++k) {
    const inverse::Tone* best = nullptr;
    for (const auto& t : id.tones) {
      if (t.input == k && (!best || t.amplitude > best->amplitude)) best = &t;
    }
    ASSERT_NE(best, nullptr) << "no tone for component " << k;
    std::printf("    component %d: %.5f N (error %+.3f %%), %.4f Hz (error %+.4f bin), %.2f deg\n",
                k, best->amplitude, 100 * (best->amplitude / kAmplitude[k] - 1), best->frequency_hz,
                (best->frequency_hz - tone_hz) / kBin, best->phase * 180.0 / std::numbers::pi);
    EXPECT_NEAR(best->frequency_hz, tone_hz, kBin) << "component " << k;
    EXPECT_NEAR(best->amplitude, kAmplitude[k], rel_tol * kAmplitude[k]) << "component " << k;
    // phase at the record's first sample (the simulated tones start at t = 0)
    if (phase_tol_deg >= 0) {
      EXPECT_NEAR(best->phase * 180.0 / std::numbers::pi, kPhaseDeg[k], phase_tol_deg) << "component " << k;
    }
  }
}

int count(const IdentifyRun& id, inverse::LineSolve s) {
  int n = 0;
  for (const auto& l : id.spectrum.lines) n += l.solve == s;
  return n;
}

/// RMS of |f| over the lines in [f1, f2] (all components): where the true force is zero.
double quiet_rms(const IdentifyRun& id, double f1, double f2) {
  double sum = 0;
  int n = 0;
  for (Index j = 0; j < id.spectrum.n_lines(); ++j) {
    const double f = id.spectrum.frequency_hz[static_cast<std::size_t>(j)];
    if (f < f1 || f > f2) continue;
    sum += id.spectrum.inputs.col(j).squaredNorm();
    ++n;
  }
  return std::sqrt(sum / n);
}

TEST_F(MeasureCase, SquareSensorSetRecoversTheStudyTonesWithin2Percent) {
  simulate(triaxial("pump.top", "top"), 47.0, 0.002);
  const RunResults r = run(measurement_yaml(triaxial("pump.top", "top"), "time_column: time_s") +
                           identify_yaml("gcv"));
  ASSERT_EQ(r.identifications.size(), 1u);
  const IdentifyRun& id = r.identifications[0];
  EXPECT_EQ(id.spectrum.n_lines(), 1101);  // 5–60 Hz at 0.05 Hz
  // 3 channels, 3 unknowns, well conditioned: every line solved exactly
  EXPECT_EQ(count(id, inverse::LineSolve::exact), id.spectrum.n_lines());
  expect_tones(id, 47.0, 0.02, 0.5);
}

TEST_F(MeasureCase, OffLineToneIsRefinedToWithinOneBin) {
  // 47.023 Hz lies between lines 940 and 941; the flat-top peak line alone is 0.023 Hz off.
  simulate(triaxial("pump.top", "top"), 47.023, 0.002);
  const RunResults r = run(measurement_yaml(triaxial("pump.top", "top"), "time_column: time_s") +
                           identify_yaml("gcv"));
  // The phase rests on the refined offset δ (180° per bin), which the flat-top's flat main
  // lobe determines only to ~0.01 bin under this noise: a few degrees.
  expect_tones(r.identifications[0], 47.023, 0.02, 3.0);
  for (const auto& t : r.identifications[0].tones) {
    if (t.amplitude > 1) {
      EXPECT_NEAR(t.frequency_hz, 47.023, 0.1 * kBin);
    }
  }
}

TEST_F(MeasureCase, RedundantSensorIsUsedByLeastSquares) {
  std::vector<Sensor> sensors = triaxial("pump.top", "top");
  sensors.push_back({"de_x", "pump.drive_end", "x"});
  simulate(sensors, 47.0, 0.002);
  const RunResults r =
      run(measurement_yaml(sensors, "time_column: time_s") + identify_yaml("none"));
  const IdentifyRun& id = r.identifications[0];
  EXPECT_EQ(id.n_channels, 4);
  EXPECT_EQ(count(id, inverse::LineSolve::least_squares), id.spectrum.n_lines());
  for (const auto& l : id.spectrum.lines) EXPECT_EQ(l.rank, 3);
  expect_tones(id, 47.0, 0.02, 0.5);
}

TEST_F(MeasureCase, LargeNoiseIsRegularisedAndTheTonesStayWithin2Percent) {
  // 0.05 m/s² RMS white noise on each of 9 channels: as large as the 47 Hz tone's amplitude.
  std::vector<Sensor> sensors = triaxial("pump.top", "top");
  for (const Sensor& s : triaxial("pump.drive_end", "de")) sensors.push_back(s);
  for (const Sensor& s : triaxial("pump.pump_end", "pe")) sensors.push_back(s);
  simulate(sensors, 47.0, 0.05);
  const std::string meas = measurement_yaml(sensors, "time_column: time_s");
  const RunResults gcv = run(meas + identify_yaml("gcv", "    noise: 0.05\n"), "gcv.yaml");
  const RunResults none = run(meas + identify_yaml("none"), "none.yaml");
  const IdentifyRun& g = gcv.identifications[0];
  const IdentifyRun& n = none.identifications[0];
  // GCV regularises most lines, and on the lines where no force acts (25–45 Hz, 49–60 Hz)
  // the identified force noise is clearly smaller than the plain least-squares one.
  EXPECT_GT(count(g, inverse::LineSolve::regularised), g.spectrum.n_lines() / 2);
  EXPECT_EQ(count(n, inverse::LineSolve::regularised), 0);
  const double q_gcv = quiet_rms(g, 25, 45) + quiet_rms(g, 49, 60);
  const double q_none = quiet_rms(n, 25, 45) + quiet_rms(n, 49, 60);
  std::printf("    quiet-line force RMS: gcv %.4g N, none %.4g N\n", q_gcv, q_none);
  EXPECT_LT(q_gcv, 0.8 * q_none) << "gcv " << q_gcv << " none " << q_none;
  expect_tones(g, 47.0, 0.02, -1);
}

TEST_F(MeasureCase, IdentifiedLoadSpectrumReplaysAsASpectrumLoad) {
  // Two routes to the 47 Hz response: the model under the known tones, and the model under
  // the identified load table written in the `type: spectrum` format.
  simulate(triaxial("pump.top", "top"), 47.0, 0.002);
  const std::string body =
      measurement_yaml(triaxial("pump.top", "top"), "time_column: time_s") + identify_yaml("gcv");
  const Case c = read_case(write(rig_model() + body, "identify.yaml"));
  const BuiltModel m = build_model(c);
  const System s = build_system(c, m);
  const RunResults r = run_analyses(c, load_measurements(c), m, s, {});
  write_results(c, m, s, r, dir_ / "out");
  ASSERT_TRUE(fs::exists(dir_ / "out" / "identify_loads.csv"));
  const std::string harmonic =
      "  - type: harmonic\n    loads: [LOADS]\n    frequency_hz: {from: 46, to: 48, points: 3}\n"
      "    method: direct\n    outputs: [{at: pump.top, directions: [x, y, z], quantity: "
      "acceleration}]\n";
  std::string replay = rig_model();
  replay.replace(
      replay.find("loads:\n"), 7,
      "loads:\n  identified:\n    - {type: spectrum, at: pump, file: out/identify_loads.csv}\n");
  auto h = harmonic;
  h.replace(h.find("LOADS"), 5, "identified");
  auto t = harmonic;
  t.replace(t.find("LOADS"), 5, "tones");
  const Case c2 = read_case(write(replay + "analyses:\n" + h + t, "replay.yaml"));
  const BuiltModel m2 = build_model(c2);
  const System s2 = build_system(c2, m2);
  const RunResults r2 = run_analyses(c2, {}, m2, s2, {});
  ASSERT_EQ(r2.harmonic.size(), 2u);
  for (int k = 0; k < 3; ++k) {
    const Complex replayed = r2.harmonic[0].channels[k].values[1];  // 47 Hz
    const Complex known = r2.harmonic[1].channels[k].values[1];
    EXPECT_NEAR(std::abs(replayed), std::abs(known), 0.02 * std::abs(known)) << k;
    EXPECT_LT(std::abs(replayed - known), 0.03 * std::abs(known)) << k;
  }
}

}  // namespace
}  // namespace tmdfe::study::test
