#pragma once
/// \file Fixture for the measurement analyses: the study's pump-on-mounts rig as case text,
/// sensor declarations, and helpers that simulate a record into a per-test folder and run
/// identify/evaluate cases on it.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "study/build/build_model.h"
#include "study/case/case.h"
#include "study/analyses/run_case.h"
#include "study/results/write_records.h"
#include "study/results/write_results.h"

namespace tmdfe::study::test {

namespace fs = std::filesystem;

/// One sensor: CSV column, point, direction.
struct Sensor {
  std::string column, at, direction;
};

/// The rig of cases/pump_on_mounts.yaml with sensor points on its casing, the unbalance
/// tones 3.0 N (x), 1.8 N (y, +90°), 2.0 N (z) as load set `tones`.
inline std::string rig_model() {
  return R"(bodies:
  pump:
    mass: 65
    cg: [0, 0, 0]
    inertia: [2.32, 2.32, 0.73]
    points:
      m1: [-0.15, -0.15, 0]
      m2: [ 0.15, -0.15, 0]
      m3: [-0.15,  0.15, 0]
      m4: [ 0.15,  0.15, 0]
      top: [0, 0, 0.25]
      drive_end: [0.3, 0, 0.1]
      pump_end: [-0.3, 0, 0.1]
mounts:
  - {between: [pump.m1, ground], k: [1.0e5, 2.375e5, 2.375e5], c: [89, 181.25, 169.25]}
  - {between: [pump.m2, ground], k: [1.0e5, 2.375e5, 2.375e5], c: [89, 181.25, 169.25]}
  - {between: [pump.m3, ground], k: [1.0e5, 2.375e5, 2.375e5], c: [89, 181.25, 169.25]}
  - {between: [pump.m4, ground], k: [1.0e5, 2.375e5, 2.375e5], c: [89, 181.25, 169.25]}
loads:
  tones:
    - {type: force, at: pump, force: [3.0, 1.8, 2.0], force_phase_deg: [0, 90, 0]}
)";
}

/// `measurements: {rec: {...}}` with acceleration channels (in g) and the given timing line
/// ("sample_rate: 1000" or "time_column: time_s").
inline std::string measurement_yaml(const std::vector<Sensor>& sensors, const std::string& timing,
                                    const std::string& file = "rec.csv") {
  std::string s =
      "measurements:\n  rec:\n    file: " + file + "\n    " + timing + "\n    channels:\n";
  for (const Sensor& x : sensors) {
    s += "      - {column: " + x.column + ", at: " + x.at + ", direction: " + x.direction +
         ", quantity: acceleration, scale: 9.80665}\n";
  }
  return s;
}

inline std::vector<Sensor> triaxial(const std::string& point, const std::string& prefix) {
  return {{prefix + "_x", point, "x"}, {prefix + "_y", point, "y"}, {prefix + "_z", point, "z"}};
}

class MeasureCase : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::path(::testing::TempDir()) /
           ("tmdfe_measure_" + std::string(info->test_suite_name()) + "_" + info->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string write(const std::string& text, const std::string& name) const {
    const fs::path p = dir_ / name;
    std::ofstream(p, std::ios::binary) << text;
    return p.string();
  }

  /// Simulates `rec.csv` into the test folder: tones at tone_hz, flow forces 10–20 Hz,
  /// white sensor noise of `noise` m/s² RMS, 20 s at 1 kHz.
  void simulate(const std::vector<Sensor>& sensors, double tone_hz, double noise,
                int seed = 7) const {
    const std::string text = rig_model() + measurement_yaml(sensors, "sample_rate: 1000") +
                             "analyses:\n  - type: simulate\n    measurement: rec\n"
                             "    duration: 20\n    tones: [{loads: [tones], frequency_hz: " +
                             std::to_string(tone_hz) +
                             "}]\n    random: [{at: pump, band_hz: [10, 20], psd: [0.01, 0.006, "
                             "0.008]}]\n    noise: " +
                             std::to_string(noise) + "\n    seed: " + std::to_string(seed) + "\n";
    const Case c = read_case(write(text, "simulate.yaml"));
    const BuiltModel m = build_model(c);
    const System s = build_system(c, m);
    write_records(run_simulations(c, m, s, {}), {});
  }

  /// Runs every analysis of the case text (the model of rig_model() prepended).
  RunResults run(const std::string& body, const std::string& name = "case.yaml") const {
    const Case c = read_case(write(rig_model() + body, name));
    const MeasurementRecords records = load_measurements(c);
    const BuiltModel m = build_model(c);
    const System s = build_system(c, m);
    return run_analyses(c, records, m, s, {});
  }

  /// The InputError message of read_case, mesh_case and load_measurements for the case text
  /// (model prepended); "" if accepted.
  std::string error_of(const std::string& body) const {
    try {
      const Case c = read_case(write(rig_model() + body, "case.yaml"));
      mesh_case(c);
      load_measurements(c);
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  }

  fs::path dir_;
};

}  // namespace tmdfe::study::test
