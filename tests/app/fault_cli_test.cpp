// Fault behaviour of the results folder (issue 18): a run killed with SIGKILL at random
// moments leaves either the previous folder untouched or the complete new one, and a full
// disk (a file size limit in the child) gives exit 1 with a clear message and no partial
// folder. The tmdfe executable runs in a forked child (fork/exec), so it can be killed and
// limited.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "cli_helpers.h"

namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using tmdfe::test::slurp;

fs::path scratch(const std::string& name) { return tmdfe::test::scratch("tmdfe_fault_", name); }

std::string source(const std::string& rel) { return std::string(TMDFE_SOURCE_DIR) + "/" + rel; }

/// Starts `tmdfe args...` in a child with stdout and stderr to files in `dir`; `in_child` runs
/// in the child just before exec.
pid_t spawn(const std::vector<std::string>& args, const fs::path& dir,
            const std::function<void()>& in_child = {}) {
  const std::string out = (dir / "stdout.txt").string(), err = (dir / "stderr.txt").string();
  std::fflush(nullptr);  // or the child writes the parent's buffered output again
  const pid_t pid = ::fork();
  if (pid == 0) {
    if (!std::freopen(out.c_str(), "w", stdout) || !std::freopen(err.c_str(), "w", stderr))
      _exit(127);
    if (in_child) in_child();
    std::vector<char*> argv{const_cast<char*>(TMDFE_EXE)};
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    ::execv(TMDFE_EXE, argv.data());
    _exit(127);
  }
  return pid;
}

/// Exit code, or -signal.
int wait_for(pid_t pid) {
  int status = 0;
  ::waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -WTERMSIG(status);
}

/// The files of a results folder (with those of plots/) and their contents (timings.json only
/// by name: its times differ run to run).
std::map<std::string, std::string> snapshot(const fs::path& dir) {
  std::map<std::string, std::string> out;
  if (!fs::exists(dir)) return out;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {  // plots/ too
    const std::string name = fs::relative(e.path(), dir).string();
    out[name] = name == "timings.json" || e.is_directory() ? "" : slurp(e.path());
  }
  return out;
}

std::vector<std::string> leftovers(const fs::path& dir) {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    if (name.rfind(".tmdfe-", 0) == 0) out.push_back(name);
  }
  return out;
}

TEST(Fault, SigkillAtRandomMomentsLeavesTheOldOrTheCompleteNewFolder) {
  const fs::path dir = scratch("kill");
  const std::string old_case = source("cases/cantilever_beam.yaml");
  const std::string new_case = source("cases/gmsh_platform.yaml");
  const fs::path out = dir / "results" / "out", reference = dir / "reference";
  ASSERT_EQ(wait_for(spawn({"run", "-q", old_case, "-o", out.string()}, dir)), 0);
  const auto old_files = snapshot(out);
  fs::copy(out, dir / "old_copy", fs::copy_options::recursive);
  const auto t0 = std::chrono::steady_clock::now();
  ASSERT_EQ(wait_for(spawn({"run", "-q", new_case, "-o", reference.string()}, dir)), 0);
  const double run_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const auto new_files = snapshot(reference);
  ASSERT_NE(old_files, new_files);

  std::mt19937 rng(18);  // seeded: the same kill moments every time
  // Around the end of the run, where the files are written and renamed.
  std::uniform_real_distribution<double> moment(0.6 * run_seconds, 1.3 * run_seconds);
  int n_old = 0, n_new = 0;
  for (int k = 0; k < 12; ++k) {
    const pid_t pid = spawn({"run", "-q", new_case, "-o", out.string()}, dir);
    std::this_thread::sleep_for(std::chrono::duration<double>(moment(rng)));
    ::kill(pid, SIGKILL);
    wait_for(pid);
    const auto now = snapshot(out);
    const bool is_old = now == old_files, is_new = now == new_files;
    EXPECT_TRUE(is_old || is_new) << "kill " << k << ": a folder of " << now.size() << " files";
    n_old += is_old;
    n_new += is_new;
    fs::remove_all(out);
    fs::copy(dir / "old_copy", out, fs::copy_options::recursive);
  }
  std::printf("run %.2f s; after 12 kills: %d old folders, %d complete new ones\n", run_seconds,
              n_old, n_new);
  // A complete run cleans what the killed ones left beside the folder.
  ASSERT_EQ(wait_for(spawn({"run", "-q", old_case, "-o", out.string()}, dir)), 0);
  EXPECT_TRUE(leftovers(out.parent_path()).empty());
}

/// The child's file size limit: writes beyond it fail with EFBIG (SIGXFSZ ignored).
void limit_file_size() {
  ::signal(SIGXFSZ, SIG_IGN);
  const rlimit limit{4096, 4096};
  ::setrlimit(RLIMIT_FSIZE, &limit);
}

TEST(Fault, FullDiskGivesExitOneAndNoPartialFolder) {
  const fs::path dir = scratch("full");
  const fs::path out = dir / "results" / "out";
  const int code =
      wait_for(spawn({"run", "-q", source("cases/cantilever_beam.yaml"), "-o", out.string()}, dir,
                     limit_file_size));
  const std::string err = slurp(dir / "stderr.txt");
  EXPECT_EQ(code, 1) << err;
  EXPECT_THAT(err, HasSubstr("output folder " + fs::absolute(out).string() +
                             ": cannot write the results: "));
  EXPECT_THAT(err, HasSubstr("(File too large)"));
  EXPECT_FALSE(fs::exists(out));
  EXPECT_TRUE(leftovers(out.parent_path()).empty());
}

TEST(Fault, FullDiskLeavesThePreviousResultsUnchanged) {
  const fs::path dir = scratch("full_previous");
  const fs::path out = dir / "out";
  ASSERT_EQ(
      wait_for(spawn({"run", "-q", source("cases/portal_frame.yaml"), "-o", out.string()}, dir)),
      0);
  const auto before = snapshot(out);
  const int code =
      wait_for(spawn({"run", "-q", source("cases/cantilever_beam.yaml"), "-o", out.string()}, dir,
                     limit_file_size));
  EXPECT_EQ(code, 1) << slurp(dir / "stderr.txt");
  EXPECT_EQ(snapshot(out), before);
  EXPECT_TRUE(leftovers(dir).empty());
}

}  // namespace
