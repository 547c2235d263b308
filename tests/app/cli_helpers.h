#pragma once
/// \file Running the tmdfe executable from a test: its exit code, stdout and stderr, and a
/// scratch folder per test (shared by the CLI test files of tests/app).
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace tmdfe::test {

namespace fs = std::filesystem;

struct CmdResult {
  int code = -1;
  std::string out, err;
};

inline std::string slurp(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

/// An empty folder TempDir()/<prefix><name>; with per_process, the process id is appended
/// (for suites whose tests ctest runs in parallel processes sharing a set-up).
inline fs::path scratch(const std::string& prefix, const std::string& name,
                        bool per_process = false) {
  fs::path d = fs::path(::testing::TempDir()) /
               (prefix + name + (per_process ? "_" + std::to_string(::getpid()) : ""));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

/// Runs `tmdfe ARGS` with stdout and stderr captured in files of `dir`.
inline CmdResult tmdfe(const std::string& args, const fs::path& dir) {
  const fs::path out = dir / "stdout.txt", err = dir / "stderr.txt";
  const std::string cmd = std::string("\"") + TMDFE_EXE + "\" " + args + " >\"" + out.string() +
                          "\" 2>\"" + err.string() + "\"";
  const int status = std::system(cmd.c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(out), slurp(err)};
}

}  // namespace tmdfe::test
