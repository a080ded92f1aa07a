#include "io/recovery.h"

#include "io/painting_file.h"
#include "test_util.h"

#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>
#include <filesystem>

namespace wp {
namespace {

TEST(Recovery, WriteThenFindAfterTheProcessIsGone) {
  test::TempDir dir;
  // A child process writes its recovery file and dies without cleaning up, as in a crash.
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    Document d;
    d.painting.water.add(Vec2(1.25, 2.5), 0);
    d.painting.water.add(Vec2(3, 4), 1);
    std::string error;
    const bool ok =
        RecoveryFile(dir.path().string()).write(d, "/somewhere/flower.json", true, error);
    ::_exit(ok ? 0 : 1);
  }
  int status = 0;
  ::waitpid(child, &status, 0);
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);

  // Our own file (this process is alive) is never offered.
  Document mine;
  std::string error;
  const RecoveryFile own(dir.path().string());
  ASSERT_TRUE(own.write(mine, "", false, error)) << error;

  const auto found = findOrphanedRecoveries(dir.path().string());
  ASSERT_EQ(found.size(), 1u);
  Document back;
  RecoveryInfo info;
  ASSERT_TRUE(loadRecovery(found[0].path, back, info, error)) << error;
  EXPECT_EQ(info.originalPath, "/somewhere/flower.json");
  EXPECT_TRUE(info.unsavedChanges);
  ASSERT_EQ(back.painting.water.size(), 2u);
  EXPECT_EQ(back.painting.water.position[0], Vec2(1.25, 2.5));

  // A recovery file is an ordinary painting file too.
  Document plain;
  EXPECT_TRUE(loadDocument(found[0].path, plain, error)) << error;

  own.remove();
  EXPECT_FALSE(std::filesystem::exists(own.path()));
}

TEST(Recovery, FolderComesFromTheEnvironment) {
  ::setenv("WATERPAINT_RECOVERY_DIR", "/tmp/wp-recovery-test", 1);
  EXPECT_EQ(recoveryFolder(), "/tmp/wp-recovery-test");
  ::unsetenv("WATERPAINT_RECOVERY_DIR");
  ::setenv("XDG_STATE_HOME", "/tmp/state", 1);
  EXPECT_EQ(recoveryFolder(), "/tmp/state/waterpaint");
  ::unsetenv("XDG_STATE_HOME");
}

TEST(Recovery, UnwritableFolderIsReported) {
  test::TempDir dir;
  test::writeText(dir.file("file"), "x");
  Document d;
  std::string error;
  EXPECT_FALSE(RecoveryFile(dir.file("file/sub")).write(d, "", true, error));
  EXPECT_NE(error.find("cannot create the recovery folder"), std::string::npos) << error;
}

}  // namespace
}  // namespace wp
