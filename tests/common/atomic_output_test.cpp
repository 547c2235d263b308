#include "common/atomic_output.h"

#include <gtest/gtest.h>

#include <fstream>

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
