// The command-line conventions of issue 15: usage errors exit 1 with one line and the --help
// hint; -o problems are input errors naming the path and the reason; -q and -v on every
// subcommand; `run --dry-run` reports the model and the analyses and writes nothing.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>

#include "cli_helpers.h"

namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::Not;
using tmdfe::test::CmdResult;
using tmdfe::test::tmdfe;

fs::path scratch(const std::string& name) { return tmdfe::test::scratch("tmdfe_conv_", name); }

std::string shipped(const std::string& name) {
  return std::string(TMDFE_SOURCE_DIR) + "/cases/" + name;
}

std::size_t lines(const std::string& s) { return std::count(s.begin(), s.end(), '\n'); }

/// Exit 1, nothing on stdout, exactly one line on stderr with the hint to `hint --help`.
void expect_usage_error(const CmdResult& r, const std::string& hint, const std::string& what) {
  EXPECT_EQ(r.code, 1) << r.err;
  EXPECT_EQ(lines(r.err), 1u) << r.err;
  EXPECT_THAT(r.err, HasSubstr("usage error: "));
  EXPECT_THAT(r.err, HasSubstr(what));
  EXPECT_THAT(r.err, HasSubstr("run '" + hint + " --help' for usage"));
  EXPECT_TRUE(r.out.empty()) << r.out;
}

TEST(CliConventions, UsageErrorsExitOneWithOneLineAndTheHelpHint) {
  const auto dir = scratch("usage");
  const std::string c = shipped("cantilever_beam.yaml");
  expect_usage_error(tmdfe("run " + c + " --bogus", dir), "tmdfe run", "--bogus");
  expect_usage_error(tmdfe("run", dir), "tmdfe run", "CASE");
  expect_usage_error(tmdfe("run " + c + " -o", dir), "tmdfe run", "-o");
  expect_usage_error(tmdfe("run " + c + " --vtu xml", dir), "tmdfe run",
                     "expected ascii, binary or zlib");
  expect_usage_error(tmdfe("--max-memory 8X check " + c, dir), "tmdfe check", "8X");
  expect_usage_error(tmdfe("", dir), "tmdfe", "subcommand");
  expect_usage_error(tmdfe("frobnicate " + c, dir), "tmdfe", "frobnicate");
  expect_usage_error(tmdfe("check " + c + " -q -v", dir), "tmdfe check", "excludes");
}

TEST(CliConventions, HelpAndVersionExitZero) {
  const auto dir = scratch("help");
  CmdResult r = tmdfe("--help", dir);
  EXPECT_EQ(r.code, 0);
  EXPECT_THAT(r.out, HasSubstr("run"));
  r = tmdfe("run --help", dir);
  EXPECT_EQ(r.code, 0);
  EXPECT_THAT(r.out, HasSubstr("--dry-run"));
  EXPECT_THAT(r.out, HasSubstr("--verbose"));
  r = tmdfe("--version", dir);
  EXPECT_EQ(r.code, 0);
  EXPECT_THAT(r.out, HasSubstr("tmdfe "));
}

TEST(CliConventions, QuietAndVerboseOnEverySubcommand) {
  const auto dir = scratch("verbosity");
  const std::string c = shipped("cantilever_beam.yaml");
  for (const std::string sub : {"check", "run"}) {
    const std::string out = sub == "run" ? " -o " + (dir / "out").string() : "";
    CmdResult q = tmdfe(sub + " -q " + c + out, dir);
    EXPECT_EQ(q.code, 0) << q.err;
    EXPECT_TRUE(q.err.empty()) << sub << ": " << q.err;
    CmdResult v = tmdfe(sub + " --verbose " + c + out, dir);
    EXPECT_EQ(v.code, 0) << v.err;
    // the per-step timings of -v (every step at least verbose_min_seconds is timed; the
    // case reading, building and validation always print their time with -v)
    EXPECT_THAT(v.err, HasSubstr("tmdfe: validating the model: done in ")) << sub;
    // -q and -v change only stderr (up to the wall time on the last line)
    EXPECT_EQ(q.out.substr(0, q.out.find("results (")), v.out.substr(0, v.out.find("results (")))
        << sub;
  }
  CmdResult s = tmdfe("simulate -q " + c, dir);
  EXPECT_EQ(s.code, 1);  // the case has no simulate analysis: an input error, not a usage error
  EXPECT_THAT(s.err, HasSubstr("no analysis of type simulate"));
  s = tmdfe("simulate -v " + c, dir);
  EXPECT_EQ(s.code, 1);
  EXPECT_THAT(s.err, HasSubstr("tmdfe: reading the case: done in "));
}

TEST(CliConventions, OutputFolderProblemsAreInputErrorsNamingPathAndReason) {
  const auto dir = scratch("output");
  const std::string c = shipped("cantilever_beam.yaml");
  const fs::path file = dir / "a_file";
  std::ofstream(file) << "x";
  // -o is a file; -o under a file; both for run and simulate
  for (const std::string sub : {"run", "simulate"}) {
    for (const fs::path& o : {file, file / "sub"}) {
      const CmdResult r = tmdfe(sub + " -q " + c + " -o " + o.string(), dir);
      EXPECT_EQ(r.code, 1) << sub << " " << o << ": " << r.err;
      EXPECT_THAT(r.err, HasSubstr(o.string())) << sub;
      EXPECT_THAT(r.err, Not(HasSubstr("internal error"))) << sub;
      EXPECT_EQ(lines(r.err), 1u) << r.err;
    }
  }
  // a folder without write permission (skipped as root, who may write anywhere)
  const fs::path locked = dir / "locked";
  fs::create_directories(locked);
  fs::permissions(locked, fs::perms::owner_read | fs::perms::owner_exec);
  if (::access(locked.c_str(), W_OK) != 0) {
    for (const std::string sub : {"run", "simulate"}) {
      const CmdResult r = tmdfe(sub + " -q " + c + " -o " + (locked / "out").string(), dir);
      EXPECT_EQ(r.code, 1) << r.err;
      EXPECT_THAT(r.err, HasSubstr((locked / "out").string()));
      EXPECT_THAT(r.err, HasSubstr("ermission denied")) << r.err;
    }
  }
  fs::permissions(locked, fs::perms::owner_all);
}

TEST(CliConventions, DryRunPrintsTheModelAndTheAnalysesAndWritesNothing) {
  const auto dir = scratch("dry");
  const std::string c = shipped("cantilever_beam.yaml");
  const fs::path out = dir / "out";
  const CmdResult r = tmdfe("run --dry-run " + c + " -o " + out.string(), dir);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_FALSE(fs::exists(out));
  // 21 nodes, 20 beams, 126 DOF of which 120 free (the root clamped)
  EXPECT_THAT(r.out, HasSubstr("model: 21 nodes, 20 elements (20 beams"));
  EXPECT_THAT(r.out, HasSubstr("126 DOF, 120 free DOF"));
  EXPECT_THAT(r.out, HasSubstr("analyses that would run: 2"));
  EXPECT_THAT(r.out, HasSubstr("1. modal (modal): 8 modes x 120 DOF, estimated "));
  EXPECT_THAT(r.out, HasSubstr("2. band (modal)"));
  EXPECT_THAT(r.out, HasSubstr("dry run: nothing solved, nothing written"));
  // the same validation as check and run: a bad case fails the dry run the same way
  const fs::path bad = dir / "bad.yaml";
  std::ofstream(bad) << "materials: {steel: {E: -1, nu: 0.3, rho: 7850}}\n";
  const CmdResult b = tmdfe("run --dry-run " + bad.string() + " -o " + out.string(), dir);
  const CmdResult k = tmdfe("check " + bad.string(), dir);
  EXPECT_EQ(b.code, 1);
  EXPECT_EQ(b.err, k.err);
  EXPECT_FALSE(fs::exists(out));
}

}  // namespace
