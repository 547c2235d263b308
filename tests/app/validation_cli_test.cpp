// The tmdfe executable on careless and hostile inputs (issue 18): every input checked before
// any work, with file:line:col, key and rule; NaN never reported as a result; the output
// folder checked before the analyses run.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "cli_helpers.h"

namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::Not;
using tmdfe::test::CmdResult;
using tmdfe::test::slurp;
using tmdfe::test::tmdfe;

fs::path scratch(const std::string& name) { return tmdfe::test::scratch("tmdfe_valid_", name); }

std::string source(const std::string& rel) { return std::string(TMDFE_SOURCE_DIR) + "/" + rel; }

/// The 1 m cantilever of 4 elements (24 free DOF after the clamp at A).
std::string beam(const std::string& material = "{E: 210e9, nu: 0.3, rho: 7850}",
                 const std::string& section = "bar") {
  return "materials: {steel: " + material +
         "}\n"
         "sections: {bar: {shape: rectangle, b: 0.01, h: 0.02}}\n"
         "nodes: {A: [0, 0, 0], B: [1, 0, 0]}\n"
         "members: [{from: A, to: B, section: " +
         section +
         ", material: steel, elements: 4}]\n"
         "supports: [{nodes: [A], fix: all}]\n";
}

fs::path write(const fs::path& dir, const std::string& text,
               const std::string& name = "case.yaml") {
  const fs::path p = dir / name;
  std::ofstream(p) << text;
  return p;
}

/// check and run give the same exit code and message, and run writes nothing.
CmdResult check_and_run(const fs::path& dir, const fs::path& file) {
  const CmdResult check = tmdfe("check " + file.string(), dir);
  const CmdResult run = tmdfe("run " + file.string() + " -o " + (dir / "out").string(), dir);
  EXPECT_EQ(check.code, run.code);
  EXPECT_EQ(check.err, run.err);
  if (run.code != 0) {
    EXPECT_FALSE(fs::exists(dir / "out"));
  }
  return run;
}

TEST(Validation, ImplausibleYoungsModulusIsAnInputErrorWithTheRange) {
  const auto dir = scratch("e300");
  const CmdResult r = check_and_run(
      dir, write(dir, beam("{E: 1e300, nu: 0.3, rho: 7850}") + "analyses: [{type: modal}]\n"));
  EXPECT_EQ(r.code, 1);
  EXPECT_THAT(r.err, HasSubstr("case.yaml:1:24: materials.steel.E: 1e300; expected 1000 <= E "
                               "<= 1e+13 (Pa): the plausible range of a Young's modulus"));
}

TEST(Validation, ImplausibleDensityAndThicknessNameTheirRange) {
  const auto dir = scratch("rho");
  CmdResult r = check_and_run(
      dir, write(dir, beam("{E: 210e9, nu: 0.3, rho: 7.85e6}") + "analyses: [{type: modal}]\n"));
  EXPECT_EQ(r.code, 1);
  EXPECT_THAT(r.err, HasSubstr("materials.steel.rho: 7.85e6; expected 1 <= rho <= 100000"));
  r = check_and_run(dir,
                    write(dir, beam() + "shell_sections: {p: {thickness: 20, material: steel}}\n"
                                        "analyses: [{type: modal}]\n"));
  EXPECT_EQ(r.code, 1);
  EXPECT_THAT(r.err,
              HasSubstr("shell_sections.p.thickness: 20; expected 1e-06 <= thickness <= 10"));
}

TEST(Validation, ImplausibleFrequencyIsRefusedByItsUnit) {
  const auto dir = scratch("hz");
  const CmdResult r =
      check_and_run(dir, write(dir, beam() + "analyses: [{type: modal, band_hz: [0, 1e300]}]\n"));
  EXPECT_EQ(r.code, 1);
  EXPECT_THAT(r.err, HasSubstr("analyses[0].band_hz[1]: 1e300; expected a magnitude of at most"));
}

TEST(Validation, MoreModesThanFreeDofIsAnInputErrorBeforeAnySolve) {
  const auto dir = scratch("modes");
  const CmdResult r =
      check_and_run(dir, write(dir, beam() + "analyses: [{type: modal, modes: 1000000}]\n"));
  EXPECT_EQ(r.code, 1);
  EXPECT_THAT(r.err,
              HasSubstr("analyses[0].modes: 1000000; expected at most the model's 24 free DOF"));
  // All 24 modes is allowed.
  const CmdResult all =
      tmdfe("run -q " + write(dir, beam() + "analyses: [{type: modal, modes: 24}]\n").string() +
                " -o " + (dir / "all").string(),
            dir);
  EXPECT_EQ(all.code, 0) << all.err;
}

TEST(Validation, VeryLongUnknownNameIsReportedQuickly) {
  const auto dir = scratch("long");
  const std::string name(20000, 'x');
  const auto t0 = std::chrono::steady_clock::now();
  const CmdResult r = tmdfe("check " + write(dir, beam("{E: 210e9, nu: 0.3, rho: 7850}", name) +
                                                      "analyses: [{type: modal}]\n")
                                           .string(),
                            dir);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_EQ(r.code, 1);
  EXPECT_THAT(r.err, HasSubstr("members[0].section: 'xxxx"));
  EXPECT_THAT(r.err, HasSubstr("is not a known section; known: bar"));
  EXPECT_LT(seconds, 2.0);  // was 19 s and 3.1 GB in the unbounded edit distance
}

TEST(Validation, HugeMemberSubdivisionIsRefusedBeforeBuildingWithTheEstimate) {
  const auto dir = scratch("elements");
  std::string text = beam();
  text.replace(text.find("elements: 4"), 11, "elements: 1000000000");
  const CmdResult r = check_and_run(dir, write(dir, text + "analyses: [{type: modal}]\n"));
  EXPECT_EQ(r.code, 1);
  EXPECT_THAT(r.err, HasSubstr("members[0].elements: about 1e+09 elements and 6e+09 DOF"));
  EXPECT_THAT(r.err, HasSubstr("expected at most the memory limit"));
}

TEST(Validation, HugeHarmonicGridIsRefusedAndMaxMemoryRaisesTheLimit) {
  const auto dir = scratch("grid");
  const fs::path file =
      write(dir, beam() +
                     "loads: {tip: [{type: force, at: B, force: [0, 0, 1]}]}\n"
                     "analyses: [{type: harmonic, loads: [tip], frequency_hz: {from: 1, to: 100, "
                     "points: 1000000000}, outputs: [{at: B, directions: [z]}]}]\n");
  const CmdResult r = check_and_run(dir, file);
  EXPECT_EQ(r.code, 1);
  EXPECT_THAT(r.err, HasSubstr("analyses[0]: 1e+09 frequency points x 24 DOF"));
  // A limit below the model's own estimate refuses even a small grid; a generous one admits it.
  const CmdResult tiny = tmdfe("--max-memory 1k check " + file.string(), dir);
  EXPECT_EQ(tiny.code, 1);
  EXPECT_THAT(tiny.err, HasSubstr("1.0 kB (--max-memory)"));
  const CmdResult big = tmdfe("--max-memory 1000T check " + file.string(), dir);
  EXPECT_EQ(big.code, 0) << big.err;
  EXPECT_THAT(big.out, HasSubstr("memory limit: 1.0 PB (--max-memory)"));
  const CmdResult bad = tmdfe("--max-memory lots check " + file.string(), dir);
  EXPECT_NE(bad.code, 0);
  EXPECT_THAT(bad.err, HasSubstr("--max-memory"));
}

TEST(Validation, ADeviceAsTheCaseOrASpectrumFileIsRefusedNotReadForever) {
  const auto dir = scratch("device");
  CmdResult r = tmdfe("check /dev/zero", dir);
  EXPECT_EQ(r.code, 1);
  EXPECT_THAT(r.err, HasSubstr("/dev/zero: cannot read the case file: it is a device"));
  r = check_and_run(dir, write(dir, beam() +
                                        "loads: {s: [{type: spectrum, at: B, file: /dev/zero}]}\n"
                                        "analyses: [{type: modal}]\n"));
  EXPECT_EQ(r.code, 1);
  EXPECT_THAT(r.err, HasSubstr("/dev/zero is not a regular file"));
}

TEST(Validation, CheckPrintsTheSizeEstimates) {
  const auto dir = scratch("estimate");
  const CmdResult r = tmdfe("check " + source("cases/cantilever_beam.yaml"), dir);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("size estimate, analysis modal: "));
  EXPECT_THAT(r.out, HasSubstr("memory limit: "));
}

/// cases/study_absorbers.yaml with `extra` appended to its load set and, when `harmonic`, its
/// optimise analysis replaced by a harmonic one of a load set at the absorber.
fs::path absorber_case(const fs::path& dir, const std::string& extra, bool harmonic) {
  std::string s = slurp(source("cases/study_absorbers.yaml"));
  const std::string load = "force_phase_deg: [0, 90, 0]}\n";
  s.insert(s.find(load) + load.size(), extra);
  if (harmonic) {
    s = s.substr(0, s.find("  - type: optimise")) +
        "  - {type: harmonic, loads: [at_tmd], frequency_hz: {from: 10, to: 60, points: 20},\n"
        "     outputs: [{at: tmd, directions: [x]}, {at: pump, directions: [x]}]}\n";
  }
  return write(dir, s);
}

TEST(Validation, LoadsAndOutputsAtAnAbsorberNodeWork) {
  const auto dir = scratch("tmd_harmonic");
  const fs::path file =
      absorber_case(dir, "  at_tmd:\n    - {type: force, at: tmd, force: [1, 0, 0]}\n", true);
  const CmdResult r = tmdfe("run -q " + file.string() + " -o " + (dir / "out").string(), dir);
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(slurp(dir / "out" / "results.json"));
  EXPECT_EQ(j["harmonic"]["outputs"][0]["point"], "tmd");
  EXPECT_GT(j["harmonic"]["outputs"][0]["peak"]["magnitude"].get<double>(), 0.0);
}

TEST(Validation, CheckRejectsALoadAtTheAbsorberAnOptimiseDesignsAsRunDoes) {
  const auto dir = scratch("tmd_optimise");
  const CmdResult r = check_and_run(
      dir, absorber_case(dir, "    - {type: force, at: tmd, force: [1, 0, 0]}\n", false));
  EXPECT_EQ(r.code, 1);
  EXPECT_THAT(r.err, HasSubstr("case.yaml:50:25: tmd: a node of absorbers.tmd, which analyses[1] "
                               "(design) designs; expected a point of the structure"));
  EXPECT_THAT(r.err, Not(HasSubstr("tmdfe: modal")));
}

TEST(Validation, ALoadSetNoAnalysisUsesIsCheckedToo) {
  const auto dir = scratch("unused_load");
  const CmdResult r = check_and_run(
      dir, write(dir, beam() + "node_sets: {ends: [A, B]}\n"
                               "loads: {unused: [{type: pressure, on: ends, pressure: 100}]}\n"
                               "analyses: [{type: modal}]\n"));
  EXPECT_EQ(r.code, 1);
  EXPECT_THAT(r.err, HasSubstr("ends: has no shell elements"));
}

// ---- the output folder -----------------------------------------------------------------

TEST(OutputFolder, AFileOrAPathUnderAFileIsAnInputErrorBeforeAnyAnalysis) {
  const auto dir = scratch("ofile");
  const fs::path file = dir / "taken";
  std::ofstream(file) << "x";
  const std::string c = source("cases/cantilever_beam.yaml");
  CmdResult r = tmdfe("run " + c + " -o " + file.string(), dir);
  EXPECT_EQ(r.code, 1);
  EXPECT_THAT(r.err, HasSubstr("output folder " + file.string() + ": is a file, not a folder"));
  EXPECT_THAT(r.err, Not(HasSubstr("tmdfe: modal")));  // refused before the first analysis
  r = tmdfe("run " + c + " -o " + (file / "sub" / "out").string(), dir);
  EXPECT_EQ(r.code, 1);
  EXPECT_THAT(r.err, HasSubstr(file.string() + " is a file, not a folder"));
  EXPECT_THAT(r.err, Not(HasSubstr("tmdfe: modal")));
  EXPECT_EQ(slurp(file), "x");
}

TEST(OutputFolder, AnUnwritablePlaceIsAnInputErrorNamingTheReason) {
  const auto dir = scratch("ounwritable");
  const CmdResult r =
      tmdfe("run " + source("cases/cantilever_beam.yaml") + " -o /proc/tmdfe_results", dir);
  EXPECT_EQ(r.code, 1);
  EXPECT_THAT(r.err,
              HasSubstr("output folder /proc/tmdfe_results: cannot create a folder in /proc ("));
  EXPECT_THAT(r.err, Not(HasSubstr("tmdfe: modal")));
}

TEST(OutputFolder, AFolderOfOtherFilesIsNeverReplaced) {
  const auto dir = scratch("oother");
  fs::create_directories(dir / "mine");
  std::ofstream(dir / "mine" / "thesis.tex") << "precious";
  const CmdResult r = tmdfe(
      "run -q " + source("cases/cantilever_beam.yaml") + " -o " + (dir / "mine").string(), dir);
  EXPECT_EQ(r.code, 1);
  EXPECT_THAT(r.err, HasSubstr("holds files but no results.json"));
  EXPECT_EQ(slurp(dir / "mine" / "thesis.tex"), "precious");
}

// ---- files named by the case -----------------------------------------------------------

/// cases/gmsh_platform.yaml copied into `dir`, with `msh` as its mesh file's contents (or a
/// folder in its place when `folder`).
fs::path gmsh_case(const fs::path& dir, const std::string& msh, bool folder = false) {
  fs::copy_file(source("cases/gmsh_platform.yaml"), dir / "gmsh_platform.yaml");
  fs::create_directories(dir / "meshes");
  if (folder) {
    fs::create_directories(dir / "meshes" / "platform.msh");
  } else {
    std::ofstream(dir / "meshes" / "platform.msh") << msh;
  }
  return dir / "gmsh_platform.yaml";
}

TEST(CaseFiles, EmptyGmshFileNamesItsLineAndTheCaseEntry) {
  const auto dir = scratch("msh_empty");
  const CmdResult r = check_and_run(dir, gmsh_case(dir, ""));
  EXPECT_EQ(r.code, 1);
  EXPECT_THAT(r.err, HasSubstr("meshes/platform.msh:1:1: the file is empty"));
  EXPECT_THAT(r.err, HasSubstr("; file of meshes.deck.file at " +
                               (dir / "gmsh_platform.yaml").string() + ":16:11"));
}

TEST(CaseFiles, GmshFileWithoutElementsNamesWhereItEnds) {
  const auto dir = scratch("msh_noelements");
  std::string msh = slurp(source("cases/meshes/platform.msh"));
  msh = msh.substr(0, msh.find("$Elements"));
  const int lines = static_cast<int>(std::count(msh.begin(), msh.end(), '\n'));
  const CmdResult r = check_and_run(dir, gmsh_case(dir, msh));
  EXPECT_EQ(r.code, 1);
  EXPECT_THAT(r.err, HasSubstr("platform.msh:" + std::to_string(lines + 1) +
                               ":1: $Elements: missing section"));
  EXPECT_THAT(r.err, HasSubstr("; file of meshes.deck.file at "));
}

TEST(CaseFiles, GmshFileThatIsAFolderSaysSo) {
  const auto dir = scratch("msh_folder");
  const CmdResult r = check_and_run(dir, gmsh_case(dir, "", true));
  EXPECT_EQ(r.code, 1);
  EXPECT_THAT(r.err,
              HasSubstr("gmsh_platform.yaml:16:11: meshes.deck.file: 'meshes/platform.msh': "));
  EXPECT_THAT(r.err, HasSubstr("is a directory"));
}

TEST(CaseFiles, MissingMeasurementFileNamesTheFileKey) {
  const auto dir = scratch("csv_missing");
  fs::copy_file(source("cases/study_rig/evaluate.yaml"), dir / "evaluate.yaml");
  fs::copy_file(source("cases/study_rig/before.csv"), dir / "before.csv");
  const CmdResult r = check_and_run(dir, dir / "evaluate.yaml");
  EXPECT_EQ(r.code, 1);
  EXPECT_THAT(r.err,
              HasSubstr("evaluate.yaml:44:11: measurements.after.file: 'after.csv': no such file"));
  fs::create_directories(dir / "after.csv");
  const CmdResult d = check_and_run(dir, dir / "evaluate.yaml");
  EXPECT_THAT(d.err, HasSubstr("measurements.after.file: 'after.csv': "));
  EXPECT_THAT(d.err, HasSubstr("is a directory; expected a CSV file"));
}

// ---- results ---------------------------------------------------------------------------

TEST(Results, RigidBodyModesAreReportedAsZeroAndMarked) {
  const auto dir = scratch("rigid");
  const fs::path file =
      write(dir,
            "materials: {steel: {E: 210e9, nu: 0.3, rho: 7850}}\n"
            "sections: {bar: {shape: rectangle, b: 0.01, h: 0.02}}\n"
            "nodes: {A: [0, 0, 0], B: [1, 0, 0]}\n"
            "members: [{from: A, to: B, section: bar, material: steel, elements: 4}]\n"
            "analyses: [{type: modal, modes: 8, allow_rigid_modes: true}]\n");
  const CmdResult r = tmdfe("run " + file.string() + " -o " + (dir / "out").string(), dir);
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(slurp(dir / "out" / "results.json"));
  for (int i = 0; i < 6; ++i) {
    EXPECT_EQ(j["modal"]["modes"][i]["frequency_hz"].get<double>(), 0.0) << i;
    EXPECT_TRUE(j["modal"]["modes"][i]["rigid_body"].get<bool>()) << i;
  }
  EXPECT_FALSE(j["modal"]["modes"][6]["rigid_body"].get<bool>());
  EXPECT_GT(j["modal"]["modes"][6]["frequency_hz"].get<double>(), 10.0);
  EXPECT_THAT(r.out, HasSubstr("       0.00000"));
  EXPECT_THAT(r.out, HasSubstr("rigid-body mode"));
  EXPECT_THAT(r.out, Not(HasSubstr("-0.0")));
  const std::string csv = slurp(dir / "out" / "modes.csv");
  EXPECT_THAT(csv, HasSubstr(",rigid_body\n1,0,"));
}

TEST(Results, TwoRunsGiveByteIdenticalResultsJsonAndTimingsApart) {
  const auto dir = scratch("repro");
  for (const char* c : {"cases/cantilever_beam.yaml", "cases/pump_on_mounts.yaml"}) {
    const std::string cmd = "run -q " + source(c) + " -o ";
    ASSERT_EQ(tmdfe(cmd + (dir / "a").string(), dir).code, 0) << c;
    ASSERT_EQ(tmdfe(cmd + (dir / "b").string(), dir).code, 0) << c;
    const std::string a = slurp(dir / "a" / "results.json"), b = slurp(dir / "b" / "results.json");
    EXPECT_FALSE(a.empty());
    EXPECT_EQ(a, b) << c;
    EXPECT_THAT(a, Not(HasSubstr("seconds")));
    const auto t = nlohmann::json::parse(slurp(dir / "a" / "timings.json"));
    EXPECT_TRUE(t["model"]["assembly_seconds"].is_number()) << c;
  }
}

TEST(Results, SelfChecksAreReportedForModesAndHarmonicSolves) {
  const auto dir = scratch("checks");
  const CmdResult r =
      tmdfe("run " + source("cases/pump_on_mounts.yaml") + " -o " + (dir / "out").string(), dir);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_THAT(r.out, Not(HasSubstr("warning:")));
  const auto j = nlohmann::json::parse(slurp(dir / "out" / "results.json"));
  const auto& modal = j["modal"]["self_checks"];
  EXPECT_LT(modal["max_relative_residual"].get<double>(), modal["residual_tolerance"].get<double>());
  EXPECT_LT(modal["max_mass_orthogonality_error"].get<double>(), 1e-12);
  EXPECT_TRUE(modal["warnings"].empty());
  const auto& frf = j["unbalance"]["self_checks"];
  ASSERT_EQ(frf["backward_errors"].size(), 3u);
  for (const auto& e : frf["backward_errors"]) EXPECT_LT(e["value"].get<double>(), 1e-14);
  EXPECT_EQ(frf["backward_error_tolerance"].get<double>(), 1e-10);
  EXPECT_TRUE(j["modal"]["sturm_check"]["passed"].get<bool>());
}

TEST(Results, ARerunWithFewerAnalysesLeavesNoStaleFile) {
  const auto dir = scratch("stale");
  const std::string out = (dir / "out").string();
  ASSERT_EQ(tmdfe("run -q " + source("cases/cantilever_beam.yaml") + " -o " + out, dir).code, 0);
  ASSERT_TRUE(fs::exists(dir / "out" / "band_modes.csv"));
  const fs::path one = write(dir, beam() + "analyses: [{type: modal, modes: 3}]\n");
  ASSERT_EQ(tmdfe("run -q " + one.string() + " -o " + out, dir).code, 0);
  EXPECT_FALSE(fs::exists(dir / "out" / "band_modes.csv"));
  EXPECT_FALSE(fs::exists(dir / "out" / "band.vtu"));
  EXPECT_TRUE(fs::exists(dir / "out" / "modes.csv"));
  for (const auto& e : fs::directory_iterator(dir)) {
    EXPECT_THAT(e.path().filename().string(), Not(HasSubstr(".tmdfe-"))) << e.path();
  }
}

}  // namespace
