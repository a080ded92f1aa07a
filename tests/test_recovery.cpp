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

// A painting saved in `paintings` as p.json, with its recovery file in `recoveries`.
Document recoverable(const test::TempDir& recoveries, const test::TempDir& paintings,
                     const std::string& underlay, std::string& recoveryPath) {
  Document d;
  d.painting.water = test::randomWater(300, 1280, 800, 5, 40);
  canonicalizeRegions(d.painting.water.region);  // as a file reads back
  d.sheet.underlay = underlay;
  std::string error;
  const RecoveryFile file(recoveries.path().string());
  EXPECT_TRUE(file.write(d, paintings.file("p.json"), true, error)) << error;
  recoveryPath = file.path();
  return d;
}

// A painting that carries its picture is restored with it, and nothing is missing even
// with no file beside the painting.
TEST(Recovery, ACarriedPictureComesBackWithThePainting) {
  test::TempDir recoveries, paintings;
  const PictureRef picture =
      carryPicture("png", test::readText(std::string(WATERPAINT_ASSETS) + "/contour-flower.png"));
  Document d;
  d.painting.water = test::randomWater(50, 400, 300, 2);
  d.sheet.underlay = "flower.png";
  d.sheet.picture = picture;
  std::string error;
  const RecoveryFile file(recoveries.path().string());
  ASSERT_TRUE(file.write(d, paintings.file("p.json"), true, error)) << error;
  Document back;
  RecoveryInfo info;
  ASSERT_TRUE(loadRecovery(file.path(), back, info, error)) << error;
  EXPECT_EQ(back.sheet, d.sheet);
  EXPECT_EQ(info.warning, "");
}

TEST(Recovery, AMissingUnderlayStillRestoresThePaintingWithAWarning) {
  test::TempDir recoveries, paintings;
  std::string path, error;
  // Relative: to the painting's own folder, where the picture is not (any more).
  const Document d = recoverable(recoveries, paintings, "outline.png", path);
  Document back;
  RecoveryInfo info;
  ASSERT_TRUE(loadRecovery(path, back, info, error)) << error;
  EXPECT_TRUE(test::sameBits(back.painting.water, d.painting.water));
  EXPECT_EQ(back.painting.water.region, d.painting.water.region);
  EXPECT_EQ(back.sheet.underlay, "outline.png");  // kept: the picture shows once it is back
  EXPECT_EQ(info.originalPath, paintings.file("p.json"));
  EXPECT_NE(info.warning.find("\"outline.png\" is not there (looked for " +
                              paintings.file("outline.png") + ")"),
            std::string::npos)
      << info.warning;
  // Opened as a plain painting, it opens too, with the same picture named (loadDocument).
  Document plain;
  std::string warning;
  EXPECT_TRUE(loadDocument(path, plain, error, &warning)) << error;
  EXPECT_NE(warning.find("\"outline.png\" is not there"), std::string::npos) << warning;

  // Put back beside the painting (not in the recovery folder), it is found: no warning.
  test::writeText(paintings.file("outline.png"), "an image");
  ASSERT_TRUE(loadRecovery(path, back, info, error)) << error;
  EXPECT_EQ(info.warning, "");

  // An absolute path that has gone.
  recoverable(recoveries, paintings, paintings.file("gone/outline.png"), path);
  ASSERT_TRUE(loadRecovery(path, back, info, error)) << error;
  EXPECT_NE(info.warning.find(paintings.file("gone/outline.png")), std::string::npos)
      << info.warning;
}

TEST(Recovery, ADamagedOriginLosesOnlyTheOrigin) {
  test::TempDir dir;
  Document d;
  d.painting.water.add(Vec2(1, 2), 0);
  const std::string path = dir.file("recovery-1.json");
  test::writeText(path, serializeDocument(d, R"("recovery": {"original_path": 5})"));
  Document back;
  RecoveryInfo info;
  std::string error;
  ASSERT_TRUE(loadRecovery(path, back, info, error)) << error;
  EXPECT_EQ(info.path, path);
  EXPECT_EQ(info.originalPath, "");
  EXPECT_TRUE(info.unsavedChanges);
  EXPECT_EQ(back.painting.water.size(), 1u);
}

TEST(Recovery, ABrokenPaintingIsRefusedAndNothingChanges) {
  test::TempDir dir;
  const std::string path = dir.file("recovery-1.json");
  test::writeText(path, R"({"format": "waterpaint", "version": 1, "recovery": {}})");
  Document back;
  back.painting.water.add(Vec2(1, 2), 0);
  RecoveryInfo info;
  info.originalPath = "/kept.json";
  std::string error;
  EXPECT_FALSE(loadRecovery(path, back, info, error));
  EXPECT_EQ(error.rfind(path + ": canvas: missing", 0), 0u) << error;
  EXPECT_EQ(back.painting.water.size(), 1u);
  EXPECT_EQ(info.originalPath, "/kept.json");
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
