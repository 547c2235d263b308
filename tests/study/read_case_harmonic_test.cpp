#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "read_case_fixture.h"

namespace tmdfe::study::test {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

const char* const kHarmonicCase = R"(materials:
  steel: {E: 210e9, nu: 0.3, rho: 7850, loss_factor: 0.002}
  alu: {E: 70e9, nu: 0.33, rho: 2700}
sections: {bar: {shape: rectangle, b: 0.01, h: 0.02}}
nodes: {A: [0, 0, 0], B: [1, 0, 0]}
members:
  - {from: A, to: B, section: bar, material: steel, rayleigh: {alpha: 0, beta: 2e-5}}
  - {from: B, to: pump.m1, section: bar, material: alu}
bodies:
  pump:
    mass: 65
    cg: [1, 0, 0.3]
    inertia: [1, 1, 1]
    points: {m1: [0.9, 0, 0]}
    rotor: {polar_inertia: 0.05, axis: [0, 0, 2]}
mounts:
  - {between: [pump.m1, ground], k: [1e5, 1e5, 1e5], loss_factor: 0.1}
  - {between: [pump, B], k: [1e5, 1e5, 1e5]}
damping: {rayleigh: {alpha: 0.5, beta: 1.0e-5}}
loads:
  unbalance:
    - {type: force, at: pump, force: [3.0, 1.8, 2.0], force_phase_deg: [0, 90, 0]}
    - {type: unbalance, at: pump.m1, mass_eccentricity: 2.0e-5, axis: [0, 3, 0], phase_deg: 30}
    - {type: spectrum, at: B, file: forces.csv}
  base:
    - {type: force, at: A, moment: [0, 0, 5], moment_phase_deg: [0, 0, -45]}
    - {type: spectrum, at: A, file: sub/moments.csv}
analyses:
  - {type: modal, modes: 6}
  - type: harmonic
    name: frf
    loads: [unbalance, base]
    frequency_hz: {from: 5, to: 100, points: 400, spacing: log, resonance_points: 5, include: [47]}
    method: modal
    modes: 30
    modal_damping: 0.02
    spin_hz: 47
    outputs:
      - {at: pump, directions: [x, y, z], quantity: velocity}
      - {at: pump.m1, directions: [rz, x]}
      - {at: B, directions: [ry], quantity: acceleration}
    rms_band_hz: [25, 55]
    ods_hz: [47, 100]
  - {type: harmonic, loads: [base], frequency_hz: {from: 0, to: 50}, outputs: [{at: A, directions: [z]}]}
  - {type: harmonic, loads: [base], frequency_hz: {from: 0, to: 50}, outputs: [{at: A, directions: [z]}]}
)";

// f_hz, F re/im: comments, blank lines, spaces and CRLF line ends are allowed.
const char* const kForcesCsv =
    "# identified at the pump feet\r\n"
    "f_hz, Fx_re, Fx_im, Fy_re, Fy_im, Fz_re, Fz_im\r\n"
    "10, 1.5, -0.5, 0, 0, 2, 0\r\n"
    "\r\n"
    "20.5, 1e1, 2, 3, 4, 5, 6\r\n";
const char* const kMomentsCsv =
    "f_hz,Fx_re,Fx_im,Fy_re,Fy_im,Fz_re,Fz_im,Mx_re,Mx_im,My_re,My_im,Mz_re,Mz_im\n"
    "0,0,0,0,0,0,0,1,2,3,4,5,6\n";

TEST_F(ReadCase, HarmonicCaseGivesTheWrittenValues) {
  write(kForcesCsv, "forces.csv");
  fs::create_directories(dir_ / "sub");
  write(kMomentsCsv, "sub/moments.csv");
  const Case c = read_case(write(kHarmonicCase));

  EXPECT_DOUBLE_EQ(c.materials.at("steel").loss_factor, 0.002);
  EXPECT_DOUBLE_EQ(c.materials.at("alu").loss_factor, 0.0);
  ASSERT_EQ(c.members.size(), 2u);
  ASSERT_TRUE(c.members[0].rayleigh.has_value());
  EXPECT_DOUBLE_EQ(c.members[0].rayleigh->alpha, 0.0);
  EXPECT_DOUBLE_EQ(c.members[0].rayleigh->beta, 2e-5);
  EXPECT_FALSE(c.members[1].rayleigh.has_value());
  EXPECT_DOUBLE_EQ(c.mounts[0].loss_factor, 0.1);
  EXPECT_DOUBLE_EQ(c.mounts[1].loss_factor, 0.0);
  EXPECT_DOUBLE_EQ(c.rayleigh.alpha, 0.5);
  EXPECT_DOUBLE_EQ(c.rayleigh.beta, 1.0e-5);

  const BodyDef& pump = c.bodies[0].second;
  ASSERT_TRUE(pump.rotor.has_value());
  EXPECT_DOUBLE_EQ(pump.rotor->polar_inertia, 0.05);
  EXPECT_EQ(pump.rotor->axis, Vec3::UnitZ());  // [0, 0, 2] normalised

  ASSERT_EQ(c.loads.size(), 2u);
  const std::vector<LoadDef>& unb = c.loads.at("unbalance");
  ASSERT_EQ(unb.size(), 3u);
  EXPECT_EQ(unb[0].kind, LoadDef::Kind::force);
  EXPECT_EQ(unb[0].at.name, "pump");
  EXPECT_EQ(unb[0].at.where.line, 22);
  EXPECT_EQ(unb[0].at.where.column, 25);
  EXPECT_EQ(unb[0].where.line, 22);
  EXPECT_EQ(unb[0].force, Vec3(3.0, 1.8, 2.0));
  EXPECT_EQ(unb[0].force_phase_deg, Vec3(0, 90, 0));
  EXPECT_EQ(unb[0].moment, Vec3::Zero());
  EXPECT_EQ(unb[0].moment_phase_deg, Vec3::Zero());
  EXPECT_EQ(unb[1].kind, LoadDef::Kind::unbalance);
  EXPECT_EQ(unb[1].at.name, "pump.m1");
  EXPECT_DOUBLE_EQ(unb[1].mass_eccentricity, 2.0e-5);
  EXPECT_EQ(unb[1].axis, Vec3::UnitY());
  EXPECT_DOUBLE_EQ(unb[1].phase_deg, 30);
  const LoadDef& spectrum = unb[2];
  EXPECT_EQ(spectrum.kind, LoadDef::Kind::spectrum);
  EXPECT_EQ(spectrum.file, (dir_ / "forces.csv").string());
  EXPECT_EQ(spectrum.table_hz, (std::vector<double>{10, 20.5}));
  ASSERT_EQ(spectrum.table_values.size(), 2u);
  EXPECT_EQ(spectrum.table_values[0][0], Complex(1.5, -0.5));
  EXPECT_EQ(spectrum.table_values[0][2], Complex(2, 0));
  EXPECT_EQ(spectrum.table_values[1][1], Complex(3, 4));
  EXPECT_EQ(spectrum.table_values[1][3], Complex(0, 0));  // no moment columns

  const std::vector<LoadDef>& base = c.loads.at("base");
  ASSERT_EQ(base.size(), 2u);
  EXPECT_EQ(base[0].force, Vec3::Zero());
  EXPECT_EQ(base[0].moment, Vec3(0, 0, 5));
  EXPECT_EQ(base[0].moment_phase_deg, Vec3(0, 0, -45));
  EXPECT_EQ(base[1].file, (dir_ / "sub" / "moments.csv").string());
  ASSERT_EQ(base[1].table_values.size(), 1u);
  EXPECT_EQ(base[1].table_hz[0], 0.0);
  EXPECT_EQ(base[1].table_values[0][3], Complex(1, 2));
  EXPECT_EQ(base[1].table_values[0][5], Complex(5, 6));

  ASSERT_EQ(c.analyses.size(), 4u);
  EXPECT_EQ(c.analyses[0].type(), AnalysisType::modal);
  EXPECT_EQ(c.analyses[0].name, "modal");
  const AnalysisDef& frf = c.analyses[1];
  EXPECT_EQ(frf.type(), AnalysisType::harmonic);
  EXPECT_EQ(frf.name, "frf");
  EXPECT_EQ(frf.where.line, 30);
  const HarmonicAnalysisDef& h = frf.as<HarmonicAnalysisDef>();
  EXPECT_EQ(h.loads, (std::vector<std::string>{"unbalance", "base"}));
  EXPECT_DOUBLE_EQ(h.f_min_hz, 5);
  EXPECT_DOUBLE_EQ(h.f_max_hz, 100);
  EXPECT_EQ(h.points, 400);
  EXPECT_TRUE(h.log_spacing);
  EXPECT_EQ(h.resonance_points, 5);
  EXPECT_EQ(h.extra_hz, (std::vector<double>{47}));
  EXPECT_EQ(h.method, HarmonicAnalysisDef::Method::modal);
  EXPECT_EQ(h.modes, 30);
  EXPECT_DOUBLE_EQ(h.modal_damping, 0.02);
  EXPECT_DOUBLE_EQ(h.spin_hz.value_or(-1), 47);
  ASSERT_EQ(h.outputs.size(), 3u);
  EXPECT_EQ(h.outputs[0].at.name, "pump");
  EXPECT_EQ(h.outputs[0].directions, (std::vector<int>{0, 1, 2}));
  EXPECT_EQ(h.outputs[0].quantity, OutputDef::Quantity::velocity);
  EXPECT_EQ(h.outputs[1].at.name, "pump.m1");
  EXPECT_EQ(h.outputs[1].at.where.line, 40);
  EXPECT_EQ(h.outputs[1].at.where.column, 14);
  EXPECT_EQ(h.outputs[1].directions, (std::vector<int>{5, 0}));  // in the order given
  EXPECT_EQ(h.outputs[1].quantity, OutputDef::Quantity::displacement);
  EXPECT_EQ(h.outputs[2].directions, (std::vector<int>{4}));
  EXPECT_EQ(h.outputs[2].quantity, OutputDef::Quantity::acceleration);
  ASSERT_TRUE(h.rms_band_hz.has_value());
  EXPECT_DOUBLE_EQ((*h.rms_band_hz)[0], 25);
  EXPECT_DOUBLE_EQ((*h.rms_band_hz)[1], 55);
  EXPECT_EQ(h.ods_hz, (std::vector<double>{47, 100}));

  // Unnamed harmonic analyses: defaults, named "harmonic", "harmonic_2".
  EXPECT_EQ(c.analyses[2].name, "harmonic");
  EXPECT_EQ(c.analyses[3].name, "harmonic_2");
  const HarmonicAnalysisDef& d = c.analyses[2].as<HarmonicAnalysisDef>();
  EXPECT_DOUBLE_EQ(d.f_min_hz, 0);
  EXPECT_EQ(d.points, 200);
  EXPECT_FALSE(d.log_spacing);
  EXPECT_EQ(d.resonance_points, 0);
  EXPECT_TRUE(d.extra_hz.empty());
  EXPECT_EQ(d.method, HarmonicAnalysisDef::Method::automatic);
  EXPECT_EQ(d.modes, 0);
  EXPECT_DOUBLE_EQ(d.modal_damping, 0);
  EXPECT_FALSE(d.spin_hz.has_value());
  EXPECT_EQ(d.outputs[0].quantity, OutputDef::Quantity::displacement);
  EXPECT_FALSE(d.rms_band_hz.has_value());
  EXPECT_TRUE(d.ods_hz.empty());
}

TEST_F(ReadCase, CaseWithoutDampingOrLoadsHasNone) {
  const Case c = read_case(write(kBase + kBody + "damping:\nloads: {}\n"));
  EXPECT_EQ(c.rayleigh.alpha, 0.0);
  EXPECT_EQ(c.rayleigh.beta, 0.0);
  EXPECT_TRUE(c.loads.empty());
  EXPECT_FALSE(c.bodies[0].second.rotor.has_value());
}

TEST_F(ReadCase, DefaultNamesAreUniqueAcrossTypes) {
  const Case c =
      read_case(write(kMaterials + kSections + kNodes + kBody +
                      "loads: {unb: [{type: force, at: pump, force: [1, 0, 0]}]}\n"
                      "analyses:\n"
                      "  - {type: modal, name: harmonic}\n"
                      "  - {type: harmonic, loads: [unb], frequency_hz: {from: 1, to: 2}, "
                      "outputs: [{at: A, directions: [x]}]}\n"));
  EXPECT_EQ(c.analyses[1].name, "harmonic_2");
}

// ---- error tests: a valid base whose lines 1-5 define nodes A B C, body pump (points m1
// m2, no rotor) and the load set `unb`; line 6 starts the analyses. --------------------

const std::string kLoads = "loads: {unb: [{type: force, at: pump, force: [1, 0, 0]}]}\n";
const std::string kHead = kMaterials + kSections + kNodes + kBody + kLoads;  // lines 1-5
const std::string kHarmonic = "analyses:\n  - type: harmonic\n";             // lines 6-7
const std::string kHLoads = "    loads: [unb]\n";
const std::string kHFrequency = "    frequency_hz: {from: 5, to: 100}\n";
const std::string kHOutputs = "    outputs: [{at: pump, directions: [x]}]\n";
/// A valid harmonic analysis on lines 6-10; `extra` adds keys from line 11.
std::string harmonic(const std::string& extra = "") {
  return kHead + kHarmonic + kHLoads + kHFrequency + kHOutputs + extra;
}
/// Lines 1-4 and an analysis after one load set line (5).
std::string with_loads(const std::string& loads_line) {
  return kMaterials + kSections + kNodes + kBody + loads_line + kHarmonic + kHLoads + kHFrequency +
         kHOutputs;
}

// ---- damping ----------------------------------------------------------------------------

TEST_F(ReadCase, MaterialLossFactorMustBeNonNegative) {
  const std::string msg =
      error_of("materials: {steel: {E: 210e9, nu: 0.3, rho: 7850, loss_factor: -0.01}}\n" +
               kSections + kNodes + kAnalyses);
  EXPECT_THAT(msg, HasSubstr("case.yaml:1:64: materials.steel.loss_factor: -0.01; expected "
                             "loss_factor >= 0"));
  EXPECT_THAT(msg, Not(HasSubstr("()")));
}

TEST_F(ReadCase, RayleighAlphaMustBeNonNegative) {
  const std::string msg = error_of(kBase + "damping: {rayleigh: {alpha: -0.5, beta: 1e-5}}\n");
  EXPECT_THAT(msg, HasSubstr("case.yaml:5:29: damping.rayleigh.alpha: -0.5; expected alpha >= 0 "
                             "(1/s)"));
}

TEST_F(ReadCase, UnknownDampingKeySuggests) {
  const std::string msg = error_of(kBase + "damping: {raleigh: {alpha: 0.5}}\n");
  EXPECT_THAT(msg, HasSubstr("case.yaml:5:11: damping.raleigh: unknown key; allowed keys: "
                             "rayleigh. Did you mean 'rayleigh'?"));
}

TEST_F(ReadCase, MemberRayleighBetaMustBeNonNegative) {
  const std::string msg = error_of(
      kBase +
      "members:\n  - {from: A, to: B, section: bar, material: steel, rayleigh: {beta: -1}}\n");
  EXPECT_THAT(msg, HasSubstr("case.yaml:6:70: members[0].rayleigh.beta: -1; expected beta >= 0 "
                             "(s)"));
}

TEST_F(ReadCase, MountLossFactorMustBeNonNegative) {
  const std::string msg = error_of(
      kBase + kBody + "mounts: [{between: [pump.m1, A], k: [1, 1, 1], loss_factor: -0.1}]\n");
  EXPECT_THAT(msg, HasSubstr("case.yaml:6:61: mounts[0].loss_factor: -0.1; expected loss_factor "
                             ">= 0"));
}

// ---- rotors -----------------------------------------------------------------------------

TEST_F(ReadCase, RotorPolarInertiaMustBePositive) {
  const std::string msg =
      error_of(kBase +
               "bodies:\n  pump:\n    mass: 65\n    cg: [1, 0, 0.3]\n    inertia: [1, 1, 1]\n"
               "    rotor: {polar_inertia: 0, axis: [0, 0, 1]}\n");
  EXPECT_THAT(msg, HasSubstr("case.yaml:10:28: bodies.pump.rotor.polar_inertia: 0; expected "
                             "polar_inertia > 0 (kg*m^2)"));
}

TEST_F(ReadCase, RotorAxisMustNotBeZero) {
  const std::string msg =
      error_of(kBase +
               "bodies:\n  pump:\n    mass: 65\n    cg: [1, 0, 0.3]\n    inertia: [1, 1, 1]\n"
               "    rotor: {polar_inertia: 0.05, axis: [0, 0, 0]}\n");
  EXPECT_THAT(msg, HasSubstr("case.yaml:10:40: bodies.pump.rotor.axis: [0, 0, 0]; expected a "
                             "non-zero direction"));
}

TEST_F(ReadCase, RotorNeedsAnAxis) {
  const std::string msg =
      error_of(kBase +
               "bodies:\n  pump:\n    mass: 65\n    cg: [1, 0, 0.3]\n    inertia: [1, 1, 1]\n"
               "    rotor: {polar_inertia: 0.05}\n");
  EXPECT_THAT(msg, HasSubstr("case.yaml:10:12: bodies.pump.rotor.axis: required key is missing"));
}

// ---- loads ------------------------------------------------------------------------------

TEST_F(ReadCase, UnknownLoadTypeSuggests) {
  const std::string msg = error_of(with_loads("loads: {unb: [{type: forse, at: pump}]}\n"));
  EXPECT_THAT(msg, HasSubstr("case.yaml:5:22: loads.unb[0].type: 'forse'; expected one of: force, "
                             "unbalance, spectrum, pressure, base_motion. Did you mean 'force'?"));
}

TEST_F(ReadCase, LoadAtUnknownPoint) {
  const std::string msg =
      error_of(with_loads("loads: {unb: [{type: force, at: pmup, force: [1, 0, 0]}]}\n"));
  EXPECT_THAT(msg, HasSubstr("case.yaml:5:33: loads.unb[0].at: 'pmup' is not a known node, body or "
                             "body point; known: pump"));
  EXPECT_THAT(msg, HasSubstr("Did you mean 'pump'?"));
}

TEST_F(ReadCase, LoadAtANodeSet) {
  const std::string msg = error_of(
      with_loads("node_sets: {feet: [A, B]}\nloads: {unb: [{type: force, at: feet, force: [1, "
                 "0, 0]}]}\n"));
  EXPECT_THAT(msg, HasSubstr("case.yaml:6:33: loads.unb[0].at: 'feet' is a node set; expected a "
                             "single node, body or body point"));
}

TEST_F(ReadCase, LoadAtGround) {
  const std::string msg =
      error_of(with_loads("loads: {unb: [{type: force, at: ground, force: [1, 0, 0]}]}\n"));
  EXPECT_THAT(msg, HasSubstr("case.yaml:5:33: loads.unb[0].at: 'ground' is only allowed in "
                             "mounts.between"));
}

TEST_F(ReadCase, ForceLoadMustNotBeZero) {
  const std::string msg = error_of(
      with_loads("loads: {unb: [{type: force, at: pump, force: [0, 0, 0], moment: [0, 0, 0]}]}\n"));
  EXPECT_THAT(msg, HasSubstr("case.yaml:5:46: loads.unb[0].force: all zero; expected at least one "
                             "non-zero force or moment component"));
}

TEST_F(ReadCase, ForceLoadNeedsForceOrMoment) {
  const std::string msg = error_of(with_loads("loads: {unb: [{type: force, at: pump}]}\n"));
  EXPECT_THAT(msg, HasSubstr("case.yaml:5:15: loads.unb[0]: a force load without force or moment; "
                             "expected force: [Fx, Fy, Fz] (N), moment: [Mx, My, Mz] (N*m), or "
                             "both"));
}

TEST_F(ReadCase, PhaseWithoutAmplitude) {
  const std::string msg = error_of(with_loads(
      "loads: {unb: [{type: force, at: pump, force: [1, 0, 0], moment_phase_deg: [0, 0, 90]}]}\n"));
  EXPECT_THAT(msg, HasSubstr("case.yaml:5:75: loads.unb[0].moment_phase_deg: given without "
                             "moment; expected moment_phase_deg only with moment amplitudes"));
}

TEST_F(ReadCase, UnbalanceMustBePositive) {
  const std::string msg = error_of(with_loads(
      "loads: {unb: [{type: unbalance, at: pump, mass_eccentricity: 0, axis: [0, 0, 1]}]}\n"));
  EXPECT_THAT(msg, HasSubstr("case.yaml:5:62: loads.unb[0].mass_eccentricity: 0; expected m*e > "
                             "0 (kg*m)"));
}

TEST_F(ReadCase, KeyOfAnotherLoadType) {
  const std::string msg = error_of(
      with_loads("loads: {unb: [{type: force, at: pump, force: [1, 0, 0], phase_deg: 90}]}\n"));
  EXPECT_THAT(msg, HasSubstr("case.yaml:5:57: loads.unb[0].phase_deg: unknown key for type force "
                             "(a key of type unbalance); allowed keys: type, at, force, "
                             "force_phase_deg, moment, moment_phase_deg."));
}

TEST_F(ReadCase, EmptyLoadSet) {
  const std::string msg = error_of(with_loads("loads: {unb: []}\n"));
  EXPECT_THAT(msg, HasSubstr("case.yaml:5:14: loads.unb: an empty list; expected at least one "
                             "load"));
}

// ---- spectrum files ---------------------------------------------------------------------

const std::string kSpectrumLoads = "loads: {unb: [{type: spectrum, at: pump, file: f.csv}]}\n";
const std::string kHeader = "f_hz,Fx_re,Fx_im,Fy_re,Fy_im,Fz_re,Fz_im\n";

TEST_F(ReadCase, SpectrumFileMissing) {
  const std::string msg = error_of(with_loads(kSpectrumLoads));
  EXPECT_THAT(msg, HasSubstr("case.yaml:5:48: loads.unb[0].file: 'f.csv': cannot open " +
                             (dir_ / "f.csv").string() + " (No such file or directory)"));
}

TEST_F(ReadCase, SpectrumBadNumberNamesLineAndColumn) {
  write(kHeader + "10,1,0,0,0,0,0\n20, 1, 2 N, 0, 0, 0, 0\n", "f.csv");
  const std::string msg = error_of(with_loads(kSpectrumLoads));
  const std::string csv = (dir_ / "f.csv").string();
  EXPECT_THAT(msg, HasSubstr(csv +
                             ":3:8: Fx_im (column 3): '2 N'; expected a number (N); file of "
                             "loads.unb[0].file at " +
                             (dir_ / "case.yaml").string() + ":5:48"));
}

TEST_F(ReadCase, SpectrumEmptyValue) {
  write(kHeader + "10,1,0,0,,0,0\n", "f.csv");
  const std::string msg = error_of(with_loads(kSpectrumLoads));
  EXPECT_THAT(msg, HasSubstr("f.csv:2:10: Fy_im (column 5): no value; expected a number (N)"));
}

TEST_F(ReadCase, SpectrumWrongColumnCount) {
  write(kHeader + "10,1,0,0,0,0,0\n20,1,0,0,0,0\n", "f.csv");
  const std::string msg = error_of(with_loads(kSpectrumLoads));
  EXPECT_THAT(msg, HasSubstr("f.csv:3:13: 6 values; expected 7, one per column of the header "
                             "(line 1)"));
}

TEST_F(ReadCase, SpectrumFrequenciesMustIncrease) {
  write(kHeader + "10,1,0,0,0,0,0\n20,1,0,0,0,0,0\n20,1,0,0,0,0,0\n", "f.csv");
  const std::string msg = error_of(with_loads(kSpectrumLoads));
  EXPECT_THAT(msg, HasSubstr("f.csv:4:1: f_hz (column 1): 20; expected f_hz > 20 (Hz), the "
                             "frequency on line 3 (rows in increasing frequency)"));
}

TEST_F(ReadCase, SpectrumFrequencyMustBeNonNegative) {
  write(kHeader + "  -5,1,0,0,0,0,0\n", "f.csv");
  const std::string msg = error_of(with_loads(kSpectrumLoads));
  EXPECT_THAT(msg, HasSubstr("f.csv:2:3: f_hz (column 1): -5; expected f_hz >= 0 (Hz)"));
}

TEST_F(ReadCase, SpectrumHeaderNamesTheColumns) {
  write("f_hz,Fx_re,Fx_im,Fy_re,Fy_im,Fz_re,Fz-im\n10,1,0,0,0,0,0\n", "f.csv");
  const std::string msg = error_of(with_loads(kSpectrumLoads));
  EXPECT_THAT(msg, HasSubstr("f.csv:1:36: Fz_im (column 7): 'Fz-im'; expected the column name "
                             "'Fz_im'"));
}

TEST_F(ReadCase, SpectrumHeaderColumnCount) {
  write("f_hz,Fx_re,Fx_im,Fy_re,Fy_im\n10,1,0,0,0\n", "f.csv");
  const std::string msg = error_of(with_loads(kSpectrumLoads));
  EXPECT_THAT(msg, HasSubstr("f.csv:1:1: header: 5 columns; expected 7 (f_hz, Fx_re, Fx_im, Fy_re, "
                             "Fy_im, Fz_re, Fz_im) or 13"));
}

TEST_F(ReadCase, SpectrumColumnsAreSeparatedByCommas) {
  write("f_hz;Fx_re;Fx_im;Fy_re;Fy_im;Fz_re;Fz_im\n10;1;0;0;0;0;0\n", "f.csv");
  const std::string msg = error_of(with_loads(kSpectrumLoads));
  EXPECT_THAT(msg, HasSubstr("f.csv:1:1: header: 'f_hz;Fx_re;Fx_im;Fy_re;Fy_im;Fz_re;Fz_im'; "
                             "expected columns separated by commas"));
}

TEST_F(ReadCase, SpectrumNeedsRows) {
  write("# no data yet\n" + kHeader, "f.csv");
  const std::string msg = error_of(with_loads(kSpectrumLoads));
  EXPECT_THAT(msg, HasSubstr("f.csv:2:1: a header but no rows; expected at least one row"));
}

// ---- harmonic analyses ------------------------------------------------------------------

TEST_F(ReadCase, HarmonicNeedsKnownLoadSets) {
  const std::string msg =
      error_of(kHead + kHarmonic + "    loads: [unbb]\n" + kHFrequency + kHOutputs);
  EXPECT_THAT(msg, HasSubstr("case.yaml:8:13: analyses[0].loads[0]: 'unbb' is not a known load "
                             "set; known: unb. Did you mean 'unb'?"));
}

TEST_F(ReadCase, HarmonicLoadSetListedTwice) {
  const std::string msg =
      error_of(kHead + kHarmonic + "    loads: [unb, unb]\n" + kHFrequency + kHOutputs);
  EXPECT_THAT(msg, HasSubstr("case.yaml:8:18: analyses[0].loads[1]: 'unb' is listed twice"));
}

TEST_F(ReadCase, HarmonicNeedsLoads) {
  const std::string msg = error_of(kHead + kHarmonic + kHFrequency + kHOutputs);
  EXPECT_THAT(msg, HasSubstr("case.yaml:7:5: analyses[0].loads: required key is missing"));
}

TEST_F(ReadCase, FrequencyRangeUpperAboveLower) {
  const std::string msg =
      error_of(kHead + kHarmonic + kHLoads + "    frequency_hz: {from: 50, to: 50}\n" + kHOutputs);
  EXPECT_THAT(msg, HasSubstr("case.yaml:9:34: analyses[0].frequency_hz.to: 50; expected to > "
                             "from = 50 (Hz)"));
}

TEST_F(ReadCase, FrequencyPointsAtLeastTwo) {
  const std::string msg = error_of(kHead + kHarmonic + kHLoads +
                                   "    frequency_hz: {from: 5, to: 50, points: 1}\n" + kHOutputs);
  EXPECT_THAT(msg, HasSubstr("case.yaml:9:45: analyses[0].frequency_hz.points: 1; expected an "
                             "integer >= 2"));
}

TEST_F(ReadCase, LogSpacingNeedsPositiveStart) {
  const std::string msg =
      error_of(kHead + kHarmonic + kHLoads + "    frequency_hz: {from: 0, to: 50, spacing: log}\n" +
               kHOutputs);
  EXPECT_THAT(msg, HasSubstr("case.yaml:9:26: analyses[0].frequency_hz.from: 0; expected from > 0 "
                             "(Hz) for spacing: log"));
}

TEST_F(ReadCase, UnknownSpacingSuggests) {
  const std::string msg =
      error_of(kHead + kHarmonic + kHLoads + "    frequency_hz: {from: 1, to: 50, spacing: lin}\n" +
               kHOutputs);
  EXPECT_THAT(msg, HasSubstr("case.yaml:9:46: analyses[0].frequency_hz.spacing: 'lin'; expected "
                             "one of: linear, log. Did you mean 'linear'?"));
}

TEST_F(ReadCase, IncludedFrequencyOutsideTheRange) {
  const std::string msg =
      error_of(kHead + kHarmonic + kHLoads +
               "    frequency_hz: {from: 5, to: 100, include: [47, 120]}\n" + kHOutputs);
  EXPECT_THAT(msg, HasSubstr("case.yaml:9:52: analyses[0].frequency_hz.include[1]: 120; expected "
                             "a frequency within frequency_hz [from, to] = [5, 100] (Hz)"));
}

TEST_F(ReadCase, UnknownMethodSuggests) {
  const std::string msg = error_of(harmonic("    method: moda\n"));
  EXPECT_THAT(msg, HasSubstr("case.yaml:11:13: analyses[0].method: 'moda'; expected one of: auto, "
                             "direct, modal. Did you mean 'modal'?"));
}

TEST_F(ReadCase, ModesNeedTheModalMethodOrResonancePoints) {
  const std::string msg = error_of(harmonic("    method: direct\n    modes: 20\n"));
  EXPECT_THAT(msg,
              HasSubstr("case.yaml:12:12: analyses[0].modes: given with method: direct and "
                        "no frequency_hz.resonance_points; modes applies to the modal method"));
  const Case c = read_case(write(kHead + kHarmonic + kHLoads +
                                 "    frequency_hz: {from: 5, to: 100, resonance_points: 3}\n" +
                                 kHOutputs + "    method: direct\n    modes: 20\n"));
  EXPECT_EQ(c.analyses[0].as<HarmonicAnalysisDef>().modes, 20);
}

TEST_F(ReadCase, ModalDampingNeedsTheModalMethod) {
  const std::string msg = error_of(harmonic("    method: direct\n    modal_damping: 0.02\n"));
  EXPECT_THAT(msg, HasSubstr("case.yaml:12:20: analyses[0].modal_damping: given with method: "
                             "direct; modal_damping applies to the modal method"));
}

TEST_F(ReadCase, HarmonicModesMustBePositive) {
  const std::string msg = error_of(harmonic("    modes: 0\n"));
  EXPECT_THAT(msg, HasSubstr("case.yaml:11:12: analyses[0].modes: 0; expected an integer >= 1"));
}

TEST_F(ReadCase, ModalDampingBelowOne) {
  const std::string msg = error_of(harmonic("    modal_damping: 1.0\n"));
  EXPECT_THAT(msg, HasSubstr("case.yaml:11:20: analyses[0].modal_damping: 1.0; expected 0 <= "
                             "modal_damping < 1 (a damping ratio)"));
}

TEST_F(ReadCase, SpinNeedsARotor) {
  const std::string msg = error_of(harmonic("    spin_hz: 47\n"));
  EXPECT_THAT(msg, HasSubstr("case.yaml:11:14: analyses[0].spin_hz: 47, but no body has a rotor; "
                             "expected spin_hz only with a spinning rotor"));
}

TEST_F(ReadCase, SpinMustBeNonNegative) {
  const std::string msg = error_of(harmonic("    spin_hz: -1\n"));
  EXPECT_THAT(msg, HasSubstr("case.yaml:11:14: analyses[0].spin_hz: -1; expected spin_hz >= 0 "
                             "(Hz)"));
}

TEST_F(ReadCase, HarmonicNeedsOutputs) {
  const std::string msg = error_of(kHead + kHarmonic + kHLoads + kHFrequency + "    outputs: []\n");
  EXPECT_THAT(msg, HasSubstr("case.yaml:10:14: analyses[0].outputs: an empty list; expected at "
                             "least one output"));
}

TEST_F(ReadCase, OutputAtUnknownBodyPoint) {
  const std::string msg = error_of(kHead + kHarmonic + kHLoads + kHFrequency +
                                   "    outputs: [{at: pump.m3, directions: [x]}]\n");
  EXPECT_THAT(msg, HasSubstr("case.yaml:10:20: analyses[0].outputs[0].at: 'pump.m3': body 'pump' "
                             "has no point 'm3'; its points: m1, m2"));
}

TEST_F(ReadCase, OutputDirectionIsAGlobalAxis) {
  const std::string msg = error_of(kHead + kHarmonic + kHLoads + kHFrequency +
                                   "    outputs: [{at: pump, directions: [x, uy]}]\n");
  EXPECT_THAT(msg, HasSubstr("case.yaml:10:42: analyses[0].outputs[0].directions[1]: 'uy'; "
                             "expected one of x, y, z, rx, ry, rz (global directions). Did you "
                             "mean 'y'?"));
}

TEST_F(ReadCase, OutputDirectionListedTwice) {
  const std::string msg = error_of(kHead + kHarmonic + kHLoads + kHFrequency +
                                   "    outputs: [{at: pump, directions: [rz, x, rz]}]\n");
  EXPECT_THAT(msg, HasSubstr("case.yaml:10:46: analyses[0].outputs[0].directions[2]: 'rz' is "
                             "listed twice; expected each direction once"));
}

TEST_F(ReadCase, UnknownOutputQuantity) {
  const std::string msg = error_of(kHead + kHarmonic + kHLoads + kHFrequency +
                                   "    outputs: [{at: pump, directions: [x], quantity: accel}]\n");
  EXPECT_THAT(msg, HasSubstr("case.yaml:10:53: analyses[0].outputs[0].quantity: 'accel'; expected "
                             "one of: displacement, velocity, acceleration. Did you mean "
                             "'acceleration'?"));
}

TEST_F(ReadCase, RmsBandUpperAboveLower) {
  const std::string msg = error_of(harmonic("    rms_band_hz: [55, 25]\n"));
  EXPECT_THAT(msg, HasSubstr("case.yaml:11:23: analyses[0].rms_band_hz[1]: 25; expected f2 > f1 = "
                             "55 (Hz)"));
}

TEST_F(ReadCase, RmsBandWithinTheRange) {
  const std::string msg = error_of(harmonic("    rms_band_hz: [1, 25]\n"));
  EXPECT_THAT(msg, HasSubstr("case.yaml:11:19: analyses[0].rms_band_hz[0]: 1; expected f1 within "
                             "frequency_hz [from, to] = [5, 100] (Hz)"));
}

TEST_F(ReadCase, OdsFrequencyWithinTheRange) {
  const std::string msg = error_of(harmonic("    ods_hz: [47, 100.5]\n"));
  EXPECT_THAT(msg, HasSubstr("case.yaml:11:18: analyses[0].ods_hz[1]: 100.5; expected a frequency "
                             "within frequency_hz [from, to] = [5, 100] (Hz)"));
}

TEST_F(ReadCase, ModalKeyOnAHarmonicAnalysis) {
  const std::string msg = error_of(harmonic("    band_hz: [10, 20]\n"));
  EXPECT_THAT(msg, HasSubstr("case.yaml:11:5: analyses[0].band_hz: unknown key for type harmonic "
                             "(a key of type modal); allowed keys: type, name, loads, "
                             "frequency_hz, method, modes, modal_damping, spin_hz, outputs, "
                             "rms_band_hz, ods_hz."));
}

TEST_F(ReadCase, HarmonicKeyOnAModalAnalysis) {
  const std::string msg =
      error_of(kMaterials + kSections + kNodes + "analyses: [{type: modal, spin_hz: 10}]\n");
  EXPECT_THAT(msg, HasSubstr("case.yaml:4:26: analyses[0].spin_hz: unknown key for type modal (a "
                             "key of type harmonic); allowed keys: type, name, modes, band_hz, "
                             "shift_hz, allow_rigid_modes."));
}

TEST_F(ReadCase, AnalysisNameMustNotBeAResultKey) {
  const std::string msg =
      error_of(kMaterials + kSections + kNodes + "analyses: [{type: modal, name: model}]\n");
  EXPECT_THAT(msg, HasSubstr("case.yaml:4:32: analyses[0].name: 'model' is reserved (a top-level "
                             "key of results.json); choose another analysis name"));
}

TEST_F(ReadCase, AnalysisNamesUniqueAcrossTypes) {
  const std::string msg = error_of(harmonic("    name: frf\n  - {type: modal, name: frf}\n"));
  EXPECT_THAT(msg, HasSubstr("case.yaml:12:25: analyses[1].name: 'frf' is already the name of an "
                             "earlier analysis"));
}

}  // namespace
}  // namespace tmdfe::study::test
