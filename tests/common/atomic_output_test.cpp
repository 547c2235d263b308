#include "common/atomic_output.h"

#include <gtest/gtest.h>

#include <unistd.h>

#include <fstream>
#include <sstream>

#include "common/error.h"

namespace tmdfe {
namespace {

namespace fs = std::filesystem;

TEST(AtomicOutput, NothingAppearsUntilCommit) {
  const fs::path dir = fs::path(::testing::TempDir()) / "tmdfe_atomic" / "out";
  fs::remove_all(dir.parent_path());
  {
    AtomicOutput out(dir);
    std::ofstream(out.path("a.txt")) << "x";
    EXPECT_FALSE(fs::exists(dir));
    out.commit();
  }
  EXPECT_TRUE(fs::exists(dir / "a.txt"));
}

TEST(AtomicOutput, AbandonedOutputLeavesNoFiles) {
  const fs::path root = fs::path(::testing::TempDir()) / "tmdfe_atomic2";
  fs::remove_all(root);
  {
    AtomicOutput out(root / "out");
    std::ofstream(out.path("a.txt")) << "x";
  }
  EXPECT_FALSE(fs::exists(root / "out"));
  EXPECT_TRUE(fs::is_empty(root));
}

fs::path fresh(const std::string& name) {
  const fs::path root = fs::path(::testing::TempDir()) / name;
  fs::remove_all(root);
  fs::create_directories(root);
  return root;
}

std::string read(const fs::path& p) {
  std::ifstream f(p);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

TEST(AtomicOutput, CommitReplacesAResultsFolderAsAWhole) {
  const fs::path root = fresh("tmdfe_atomic_replace");
  fs::create_directories(root / "out");
  std::ofstream(root / "out" / "results.json") << "old";
  std::ofstream(root / "out" / "stale.csv") << "old";
  {
    AtomicOutput out(root / "out");
    std::ofstream(out.path("results.json")) << "new";
    EXPECT_EQ(read(root / "out" / "results.json"), "old");  // untouched until commit
    out.commit();
  }
  EXPECT_EQ(read(root / "out" / "results.json"), "new");
  EXPECT_FALSE(fs::exists(root / "out" / "stale.csv"));
  std::size_t entries = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(root)) ++entries;
  EXPECT_EQ(entries, 1u);  // no staging or old folder left beside it
}

TEST(AtomicOutput, RefusesAFolderThatIsNotAResultsFolder) {
  const fs::path root = fresh("tmdfe_atomic_other");
  fs::create_directories(root / "docs");
  std::ofstream(root / "docs" / "notes.txt") << "mine";
  EXPECT_THROW(AtomicOutput(root / "docs"), InputError);
  EXPECT_EQ(read(root / "docs" / "notes.txt"), "mine");
  fs::create_directories(root / "empty");
  EXPECT_NO_THROW(check_output_folder(root / "empty"));
}

TEST(AtomicOutput, CheckNamesAFileInThePath) {
  const fs::path root = fresh("tmdfe_atomic_file");
  std::ofstream(root / "f") << "x";
  try {
    check_output_folder(root / "f" / "sub");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find((root / "f").string() + " is a file, not a folder"),
              std::string::npos)
        << e.what();
  }
  EXPECT_THROW(check_output_folder(root / "f"), InputError);
  EXPECT_THROW(check_output_folder("/"), InputError);
}

TEST(AtomicOutput, StaleStagingOfADeadRunIsRemovedAndAMovedAsideFolderRestored) {
  const fs::path root = fresh("tmdfe_atomic_stale");
  // pid 0x7ffffffe: above every pid_max, so certainly not running.
  fs::create_directories(root / ".tmdfe-staging-2147483646-out-abcdef");
  fs::create_directories(root / ".tmdfe-old-2147483646-kept-abcdef");
  std::ofstream(root / ".tmdfe-old-2147483646-kept-abcdef" / "results.json") << "previous";
  const std::string live = ".tmdfe-staging-" + std::to_string(::getpid()) + "-out-abcdef";
  fs::create_directories(root / live);
  clean_stale_staging(root);
  EXPECT_FALSE(fs::exists(root / ".tmdfe-staging-2147483646-out-abcdef"));
  EXPECT_EQ(read(root / "kept" / "results.json"), "previous");
  EXPECT_FALSE(fs::exists(root / ".tmdfe-old-2147483646-kept-abcdef"));
  EXPECT_TRUE(fs::exists(root / live));  // a running process's folder stays
}

TEST(InputError, MessageHasOneBasedPositionKeyAndText) {
  InputError e(SourceLocation{"case.yaml", 3, 7}, "members[0].section", "'x' is unknown");
  EXPECT_STREQ(e.what(), "case.yaml:3:7: members[0].section: 'x' is unknown");
}

TEST(Assert, FailureThrowsInternalErrorNamingTheExpression) {
  try {
    TMDFE_ASSERT(1 + 1 == 3);
    FAIL();
  } catch (const InternalError& e) {
    EXPECT_NE(std::string(e.what()).find("1 + 1 == 3"), std::string::npos);
  }
}

}  // namespace
}  // namespace tmdfe
