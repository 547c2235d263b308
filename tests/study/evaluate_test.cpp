// Evaluation of the shipped before/after records (cases/study_rig) against the reductions
// the two models predict, and the shipped records against a fresh simulation.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "measure_fixture.h"
#include "signal/butterworth.h"

namespace tmdfe::study::test {
namespace {

std::string rig(const std::string& name) {
  return std::string(TMDFE_SOURCE_DIR) + "/cases/study_rig/" + name;
}

RunResults run_file(const std::string& path) {
  const Case c = read_case(path);
  const MeasurementRecords records = load_measurements(c);
  const BuiltModel m = build_model(c);
  const System s = build_system(c, m);
  return run_analyses(c, records, m, s, {});
}

std::string slurp(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

TEST(StudyRig, RunningSpeedReductionsMatchTheHarmonicResponsesOfBothModels) {
  // Independent route: harmonic responses at 47 Hz of the untreated and treated models under
  // the unbalance tones (the `running` analyses, frequencies 46, 47, 48 Hz).
  const RunResults before = run_file(rig("rig_before.yaml"));
  const RunResults after = run_file(rig("rig_after.yaml"));
  const RunResults ev = run_file(rig("evaluate.yaml"));
  ASSERT_EQ(ev.evaluations.size(), 1u);
  const EvaluateRun& e = ev.evaluations[0];
  const auto& hb = before.harmonic.at(0);
  const auto& ha = after.harmonic.at(0);
  ASSERT_DOUBLE_EQ(hb.frequencies_hz[1], 47.0);
  ASSERT_EQ(e.labels.size(), hb.channels.size());
  // The records carry white sensor noise of 0.002 m/s² RMS (rig_*.yaml): on a flat-top line
  // of N = 20 000 samples its complex amplitude has σ = 2·0.002·√(3.7702/N) = 5.5e-5 m/s².
  // Tolerances are 4σ (amplitudes) and the 4σ spread of the ratio (reductions).
  const double sigma = 2 * 0.002 * std::sqrt(3.7702 / 20000.0);
  for (std::size_t i = 0; i < hb.channels.size(); ++i) {
    const Index c = static_cast<Index>(i);
    const double b = std::abs(hb.channels[i].values[1]), a = std::abs(ha.channels[i].values[1]);
    const double predicted = 100.0 * (1.0 - a / b);
    const double tol = 4 * 100.0 * (a / b) * std::hypot(sigma / a, sigma / b);
    std::printf("    %-30s reduction %.2f %% (model %.2f %%, tolerance %.2f)\n",
                e.labels[i].c_str(), e.tone_reduction_percent(c), predicted, tol);
    EXPECT_NEAR(e.tone_reduction_percent(c), predicted, tol) << e.labels[i];
    // the amplitudes themselves, not only their ratio
    EXPECT_NEAR(e.tone_before(c), b, 4 * sigma) << e.labels[i];
    EXPECT_NEAR(e.tone_after(c), a, 4 * sigma) << e.labels[i];
    EXPECT_NEAR(e.tone_hz_before(c), 47.0, 0.05);
  }
  // The forward band-pass passes the tone with its gain |H(47 Hz)|: band RMS ≥ that part, and
  // the flow noise below 25 Hz adds only a little (under 10 %) before the absorbers.
  const auto bp = signal::butterworth_band_pass(3, 25, 55, 1000);
  const double g = std::abs(signal::frequency_response(bp, 47));
  for (std::size_t i = 0; i < hb.channels.size(); ++i) {
    const double tone_rms = g * std::abs(hb.channels[i].values[1]) / std::sqrt(2.0);
    EXPECT_GT(e.rms_before(static_cast<Index>(i)), 0.99 * tone_rms);
    EXPECT_LT(e.rms_before(static_cast<Index>(i)), 1.10 * tone_rms);
  }
}

TEST(StudyRig, ZeroPhaseOptionChangesTheFilterButNotTheRunningSpeedReduction) {
  const RunResults fwd = run_file(rig("evaluate.yaml"));
  std::string text = slurp(rig("evaluate.yaml"));
  text.replace(text.find("zero_phase: false"), 17, "zero_phase: true");
  const fs::path dir = fs::path(::testing::TempDir()) / "tmdfe_zero_phase";
  fs::create_directories(dir);
  for (const char* f : {"before.csv", "after.csv"}) {
    fs::copy_file(rig(f), dir / f, fs::copy_options::overwrite_existing);
  }
  std::ofstream(dir / "evaluate.yaml") << text;
  const RunResults zp = run_file((dir / "evaluate.yaml").string());
  const EvaluateRun &a = fwd.evaluations[0], &b = zp.evaluations[0];
  EXPECT_TRUE(b.zero_phase);
  const auto bp = signal::butterworth_band_pass(3, 25, 55, 1000);
  const double g = std::abs(signal::frequency_response(bp, 47));
  for (Index c = 0; c < a.rms_before.size(); ++c) {
    EXPECT_DOUBLE_EQ(a.tone_reduction_percent(c), b.tone_reduction_percent(c));
    // zero phase applies |H|² instead of |H|: the tone-dominated band RMS scales by ~|H(47)|
    EXPECT_NEAR(b.rms_before(c) / a.rms_before(c), g, 0.05);
  }
  fs::remove_all(dir);
}

TEST_F(MeasureCase, ShippedRecordsAreWhatTheirCaseFilesSimulate) {
  for (const char* name : {"rig_before.yaml", "rig_after.yaml"}) {
    const Case c = read_case(rig(name));
    const BuiltModel m = build_model(c);
    const System s = build_system(c, m);
    const auto files = write_records(run_simulations(c, m, s, {}), dir_);
    ASSERT_EQ(files.size(), 1u);
    EXPECT_EQ(slurp(files[0]), slurp(rig(files[0].filename().string())))
        << name << ": regenerate with tmdfe simulate (cases/study_rig/README.md)";
  }
}

TEST(StudyRig, ShippedBeforeRecordIdentifiesTheStudyTones) {
  const RunResults r = run_file(rig("identify.yaml"));
  ASSERT_EQ(r.identifications.size(), 1u);
  const double expected[3] = {3.0, 1.8, 2.0};
  int found = 0;
  for (const auto& t : r.identifications[0].tones) {
    if (std::abs(t.frequency_hz - 47.0) > 0.05) continue;
    EXPECT_NEAR(t.amplitude, expected[t.input], 0.02 * expected[t.input]);
    ++found;
  }
  EXPECT_EQ(found, 3);
}

}  // namespace
}  // namespace tmdfe::study::test
