// waterpaint-cli seed as a user runs it: the real binary, the project's contour assets,
// real picture files, exit codes, messages, and outputs written only on success.
#include "io/painting_file.h"
#include "test_util.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

namespace wp {
namespace {

using namespace test;  // test_util.h: TempDir, runCli, readText, ...

const std::string kAssets = WATERPAINT_ASSETS;

std::string asset(const std::string& name) {
  return "'" + kAssets + "/" + name + "'";
}

TEST(CliSeed, SeedsAnOutlineDrawingIntoAPainting) {
  TempDir dir;
  const test::CommandResult r =
      runCli("seed " + asset("contour-circles.png") + " --spacing 8 -o " + dir.file("s.json"), dir);
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1);
  EXPECT_NE(r.out.find("\"lines\":4,\"rings\":4"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\"canvas\":{\"width\":512,\"height\":384}"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\"written\":true"), std::string::npos) << r.out;
  Document d;
  std::string error;
  ASSERT_TRUE(loadDocument(dir.file("s.json"), d, error)) << error;
  const Painting& p = d.painting;
  // Four rings of radius 40, 80, 120, 160: 2 pi r / 8 particles each.
  EXPECT_NEAR(static_cast<double>(p.water.size()), 2 * 3.14159265 * 400 / 8, 4);
  EXPECT_NE(r.out.find("\"particles\":" + std::to_string(p.water.size())), std::string::npos);
  EXPECT_EQ(countRegions(p.water), p.water.size());  // each particle a region of its own
  EXPECT_EQ(validate(p.params), "");
  EXPECT_EQ(p.step, 0u);
}

TEST(CliSeed, EveryAssetSeeds) {
  TempDir dir;
  for (const char* name : {"contour-flower.png", "contour-fish.png", "contour-house.png",
                           "contour-circles.png", "contour-spiral.png"}) {
    const test::CommandResult r = runCli("seed " + asset(name) + " --spacing 10", dir);
    EXPECT_EQ(r.exitCode, 0) << name << ": " << r.err;
    EXPECT_NE(r.out.find("\"particles\":"), std::string::npos) << r.out;
  }
  // The spiral is light on dark: found without being told, and the same when told.
  const test::CommandResult a =
      runCli("seed " + asset("contour-spiral.png") + " --spacing 10", dir);
  const test::CommandResult b =
      runCli("seed " + asset("contour-spiral.png") + " --spacing 10 --invert", dir);
  EXPECT_NE(a.out.find("\"lines\":1,"), std::string::npos) << a.out;
  EXPECT_NE(a.out.find("\"lines_are\":\"light\""), std::string::npos) << a.out;
  EXPECT_EQ(a.out, b.out);
}

TEST(CliSeed, FitsThePictureIntoTheCanvasAsked) {
  TempDir dir;
  const test::CommandResult r =
      runCli("seed " + asset("contour-house.png") + " --spacing 8 --width 1024 --height 1024 -o " +
                 dir.file("h.json"),
             dir);
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.out.find("\"scale\":2"), std::string::npos) << r.out;
  Document d;
  std::string error;
  ASSERT_TRUE(loadDocument(dir.file("h.json"), d, error)) << error;
  const Painting& p = d.painting;
  EXPECT_EQ(p.canvas.width, 1024);
  // 512x384 at scale 2 is 1024x768, centred: 128 free above and below.
  for (const Vec2& q : p.water.position) {
    EXPECT_GE(q.y(), 128);
    EXPECT_LE(q.y(), 1024 - 128);
  }
}

TEST(CliSeed, WithoutAnOutputItOnlyPrintsTheFigures) {
  TempDir dir;
  const test::CommandResult r =
      runCommand("cd '" + dir.path().string() + "' && " + kCli + " seed " +
                     asset("contour-fish.png") + " --spacing 8",
                 dir);
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.out.find("\"written\":false"), std::string::npos) << r.out;
  std::size_t files = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir.path()))
    files += e.path().filename().string()[0] != '.';
  EXPECT_EQ(files, 0u);
}

TEST(CliSeed, EdgesModeSeedsAPhoto) {
  TempDir dir;
  cv::Mat photo(200, 300, CV_8UC3, cv::Scalar(180, 200, 210));
  cv::rectangle(photo, {60, 50}, {240, 150}, cv::Scalar(40, 60, 90), cv::FILLED);
  cv::GaussianBlur(photo, photo, cv::Size(0, 0), 1.5);
  ASSERT_TRUE(cv::imwrite(dir.file("photo.jpg"), photo));
  const test::CommandResult r = runCli(
      "seed " + dir.file("photo.jpg") + " --spacing 8 --edges -o " + dir.file("p.json"), dir);
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.out.find("\"mode\":\"edges\""), std::string::npos) << r.out;
  Document d;
  std::string error;
  ASSERT_TRUE(loadDocument(dir.file("p.json"), d, error)) << error;
  const Painting& p = d.painting;
  // The rectangle's outline: 2 * (180 + 100) / 8 = 70 particles.
  EXPECT_NEAR(static_cast<double>(p.water.size()), 70, 6);
}

void expectInputError(const std::string& args, const std::string& words, const TempDir& dir) {
  const std::string out = dir.file("out.json");
  writeText(out, "precious");
  const test::CommandResult r = runCli("seed " + args + " -o " + out, dir);
  EXPECT_EQ(r.exitCode, 1) << args << ": " << r.out;
  EXPECT_EQ(r.err.rfind("error: ", 0), 0u) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_NE(r.err.find(words), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
  EXPECT_EQ(readText(out), "precious");  // nothing written
}

TEST(CliSeed, BadPicturesGiveOneMessageAndWriteNothing) {
  TempDir dir;
  writeText(dir.file("words.png"), "no picture here");
  expectInputError(dir.file("words.png") + " --spacing 8", "not an image", dir);
  expectInputError(dir.file("missing.png") + " --spacing 8", "missing.png", dir);
  cv::Mat m(100, 100, CV_8U, cv::Scalar(255));
  cv::circle(m, {50, 50}, 30, cv::Scalar(0), 3);
  std::vector<uchar> png;
  cv::imencode(".png", m, png);
  writeText(dir.file("cut.png"),
            std::string(png.begin(), png.begin() + static_cast<long>(png.size() / 2)));
  expectInputError(dir.file("cut.png") + " --spacing 8", "truncated", dir);
  ASSERT_TRUE(cv::imwrite(dir.file("blank.png"), cv::Mat(50, 50, CV_8U, cv::Scalar(255))));
  expectInputError(dir.file("blank.png") + " --spacing 8", "no lines", dir);
  ASSERT_TRUE(cv::imwrite(dir.file("ok.png"), m));
  expectInputError(dir.file("ok.png") + " --spacing 0", "spacing", dir);
  expectInputError(dir.file("ok.png") + " --spacing 8 --threshold 300", "--threshold", dir);
  expectInputError(dir.file("ok.png") + " --spacing 8 --width 0", "--width", dir);
  expectInputError(dir.file("ok.png") + " --spacing 8 --fill solid", "--fill", dir);
}

// A decompression bomb (a PNG or JPEG of a few dozen bytes declaring 30000x30000 pixels)
// is refused from its header: the limit named, nothing written, and no large allocation,
// which the address-space limit here (300 MB; decoded, the picture needs 900 MB and more)
// would have turned into another message.
TEST(CliSeed, ADecompressionBombIsRefusedFromItsHeader) {
  TempDir dir;
  writeText(dir.file("bomb.png"), pngDeclaring(30000, 30000));
  writeText(dir.file("bomb.jpg"), jpegDeclaring(30000, 30000));
  // Not under a sanitizer, which reserves terabytes of address space for itself; there the
  // message alone tells the header's refusal from a decode's failure.
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
  const std::string limit;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer)
  const std::string limit;
#else
  const std::string limit = "ulimit -v 300000; ";
#endif
#else
  const std::string limit = "ulimit -v 300000; ";
#endif
  for (const char* bomb : {"bomb.png", "bomb.jpg"}) {
    const test::CommandResult r = runCommand(
        limit + "'" + kCli + "' seed " + dir.file(bomb) + " --spacing 8 -o " + dir.file("out.json"),
        dir);
    EXPECT_EQ(r.exitCode, 1) << bomb;
    EXPECT_NE(r.err.find("30000x30000 pixels, larger than the limit"), std::string::npos)
        << bomb << ": " << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir.file("out.json")));
  }
}

// A filled bar 200 x 60 seeds its outline by default and its centre line with --fill
// skeleton; the choice is printed.
TEST(CliSeed, FillChoosesOutlinesOrCentreLines) {
  TempDir dir;
  cv::Mat m(300, 300, CV_8U, cv::Scalar(255));
  cv::rectangle(m, cv::Point(50, 120), cv::Point(249, 179), cv::Scalar(0), cv::FILLED);
  ASSERT_TRUE(cv::imwrite(dir.file("bar.png"), m));
  std::size_t particles[2] = {};
  int k = 0;
  for (const char* fill : {"auto", "skeleton"}) {
    const test::CommandResult r =
        runCli("seed " + dir.file("bar.png") + " --spacing 5 --fill " + fill, dir);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const auto line = nlohmann::json::parse(r.out);
    EXPECT_EQ(line["fill"], fill);
    particles[k++] = line["particles"].get<std::size_t>();
  }
  EXPECT_NEAR(static_cast<double>(particles[0]), 2 * (200 + 60) / 5.0, 8) << "the outline";
  EXPECT_LT(particles[1], 200 / 5u) << "one centre line, shorter than the bar";
}

TEST(CliSeed, ScaleAndCornerPlaceThePicture) {
  TempDir dir;
  cv::Mat m(100, 100, CV_8U, cv::Scalar(255));
  cv::circle(m, {50, 50}, 30, cv::Scalar(0), 3);
  ASSERT_TRUE(cv::imwrite(dir.file("ring.png"), m));
  const test::CommandResult r =
      runCli("seed " + dir.file("ring.png") +
                 " --spacing 8 --width 400 --height 400 --scale 2 --left 10 --top 20 -o " +
                 dir.file("s.json"),
             dir);
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.out.find("\"scale\":2"), std::string::npos) << r.out;
  Document d;
  std::string error;
  ASSERT_TRUE(loadDocument(dir.file("s.json"), d, error)) << error;
  // The ring's centre, picture pixel (50, 50), lands at 10 + 2 · 50, 20 + 2 · 50; its
  // radius of 30 pixels is 60 units.
  const Particles& w = d.painting.water;
  ASSERT_GT(w.size(), 20u);
  Vec2 sum(0, 0);
  for (const Vec2& p : w.position) sum += p;
  const Vec2 centre = sum / static_cast<double>(w.size());
  EXPECT_NEAR(centre.x(), 111, 2);
  EXPECT_NEAR(centre.y(), 121, 2);
  for (const Vec2& p : w.position) EXPECT_NEAR((p - centre).norm(), 60, 4);
  expectInputError(dir.file("ring.png") + " --spacing 8 --scale 0", "--scale", dir);
  expectInputError(dir.file("ring.png") + " --spacing 8 --scale 2 --left 1e9", "--left", dir);
  const test::CommandResult lone =
      runCli("seed " + dir.file("ring.png") + " --spacing 8 --left 5", dir);
  EXPECT_EQ(lone.exitCode, 2) << "--left without --scale";
}

TEST(CliSeed, WrongUsageShowsTheUsage) {
  TempDir dir;
  for (const char* args : {"", " --spacing 8", " a.png", " a.png b.png --spacing 8",
                           " a.png --spacing 8 --edges --threshold 100",
                           " a.png --spacing 8 --edges --fill outline", " a.png --spacing"}) {
    const test::CommandResult r = runCli(std::string("seed") + args, dir);
    EXPECT_EQ(r.exitCode, 2) << args;
    EXPECT_NE(r.err.find("usage:"), std::string::npos) << r.err;
  }
}

}  // namespace
}  // namespace wp
