// waterpaint-cli replay as a user runs it: the real binary on paintings made by
// `simulate` with a brush script, checked, edited by hand, re-flowed and exported as video.
// Here, not in test_cli.cpp, because the export draws through Mesa (see CMakeLists.txt).
#include "io/painting_file.h"
#include "io/picture.h"
#include "test_util.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

namespace wp {
namespace {

using namespace test;  // test_util.h: TempDir, runCli, readText, ...

// 60 steps: a line of paint in the first 20 (three drops a step), a push across it at
// step 40, then the water settles. Returns the painting's path.
std::string makeScriptedPainting(const TempDir& dir) {
  std::string samples;
  for (int s = 0; s < 20; ++s) {
    for (int k = 0; k < 3; ++k) {
      if (!samples.empty()) samples += ",";
      samples += R"({"step": )" + std::to_string(s) + R"(, "x": )" +
                 std::to_string(40 + 4 * (3 * s + k)) +
                 R"(, "y": 75, "radius": 6, "mode": "paint"})";
    }
  }
  samples += R"(, {"step": 40, "x": 120, "y": 60, "radius": 14, "mode": "push"})";
  writeText(dir.file("script.json"), R"({"samples": [)" + samples + "]}");
  test::CommandResult r = runCli("new --width 320 --height 160 -o " + dir.file("empty.json"), dir);
  EXPECT_EQ(r.exitCode, 0) << r.err;
  r = runCli("simulate " + dir.file("empty.json") + " --steps 60 --brush " +
                 dir.file("script.json") + " -o " + dir.file("painted.json"),
             dir);
  EXPECT_EQ(r.exitCode, 0) << r.err;
  return dir.file("painted.json");
}

// `replay PAINTING --params P -o OUT`, P holding `params` (JSON): a re-flow, as a user runs it.
test::CommandResult reflow(const TempDir& dir, const std::string& painting,
                           const std::string& params, const std::string& out) {
  writeText(dir.file("reflow-params.json"), params);
  return runCli("replay " + painting + " --params " + dir.file("reflow-params.json") + " -o " + out,
                dir);
}

// `text` with the first `from` after `after` replaced by `to`.
std::string edited(std::string text, const std::string& after, const std::string& from,
                   const std::string& to) {
  const std::size_t at = text.find(from, text.find(after));
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

TEST(CliReplay, APaintingMadeByScriptReplaysToItsSavedWater) {
  TempDir dir;
  const std::string painted = makeScriptedPainting(dir);
  const test::CommandResult r = runCli("replay " + painted + " --check", dir);
  EXPECT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.out.find(R"("matches_saved":true)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find(R"("steps":60)"), std::string::npos) << r.out;
  Document d;
  std::string error;
  ASSERT_TRUE(loadDocument(painted, d, error)) << error;
  EXPECT_EQ(d.painting.water.size(), 60u);
  EXPECT_EQ(d.history.start.water.size(), 0u) << "the history starts at the empty painting";
}

TEST(CliReplay, AHistoryEditedByHandIsRefusedWithTheEventNamedOrDoesNotMatch) {
  TempDir dir;
  const std::string text = readText(makeScriptedPainting(dir));
  struct Case {
    std::string text, expected;
  };
  const Case cases[] = {
      // A brush moved by a unit: the history replays, to other water.
      {edited(text, R"("events")", R"("xy": [40,)", R"("xy": [41,)"), R"("matches_saved":false)"},
      {edited(text, R"("events")", R"({"step": 1,)", R"({"step": 7,)"),
       "history: events[1]: step 7 is out of order: the painting is at step 1 there"},
      {edited(text, R"("events")", R"("brushes")", R"("smudges")"),
       "history.events[0]: an unknown event"},
      {edited(text, R"("events")", R"("mode": "paint")", R"("mode": "spray")"),
       "history.events[0].brushes[0].mode: unknown mode \"spray\""},
      {edited(text, R"("events")", R"("radius": 12,)", R"("radius": -12,)"),
       "history.events[0].brushes[0].radius: must be greater than 0"},
      {edited(text, R"("events")", R"("steps": 19})", R"("steps": 18})"),
       "history: it ends at step 59 but the painting is at step 60"},
  };
  for (const Case& c : cases) {
    writeText(dir.file("edited.json"), c.text);
    const test::CommandResult r = runCli("replay " + dir.file("edited.json") + " --check", dir);
    EXPECT_EQ(r.exitCode, 1) << c.expected;
    EXPECT_NE((r.out + r.err).find(c.expected), std::string::npos) << r.out << r.err;
  }
}

// Inks and drying replay bit for bit: a blue and a yellow drop run together and bleed, a
// clear one apart, drying on from the start; then a re-flow under other rates.
TEST(CliReplay, APaintingWithInksAndDryingReplaysToItsSavedWaterAndStain) {
  TempDir dir;
  test::CommandResult r = runCli("new --width 320 --height 160 -o " + dir.file("empty.json"), dir);
  ASSERT_EQ(r.exitCode, 0) << r.err;
  writeText(dir.file("inks.json"),
            edited(readText(dir.file("empty.json")), "\"params\"", "\"cohesion\"",
                   "\"bleed\": 2, \"drying\": 0.2, \"cohesion\""));
  writeText(dir.file("script.json"), R"({"samples": [
      {"step": 0, "x": 100, "y": 80, "mode": "drop", "particles": 80, "color": "#2060C0"},
      {"step": 10, "x": 118, "y": 80, "mode": "drop", "particles": 80, "color": "#F0D020"},
      {"step": 20, "x": 240, "y": 80, "mode": "drop", "particles": 40}]})");
  r = runCli("simulate " + dir.file("inks.json") + " --steps 150 --brush " +
                 dir.file("script.json") + " -o " + dir.file("painted.json"),
             dir);
  ASSERT_EQ(r.exitCode, 0) << r.err;
  Document d;
  std::string error;
  ASSERT_TRUE(loadDocument(dir.file("painted.json"), d, error)) << error;
  ASSERT_FALSE(d.painting.water.stain.empty()) << "some ink dried";
  ASSERT_TRUE(anyPigment(d.painting.water)) << "and some is still wet";
  r = runCli("replay " + dir.file("painted.json") + " --check", dir);
  EXPECT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.out.find(R"("matches_saved":true)"), std::string::npos) << r.out;
  // The same gestures drying faster: less water, more stain, and that replays too.
  r = reflow(dir, dir.file("painted.json"), R"({"drying": 0.6})", dir.file("faster.json"));
  ASSERT_EQ(r.exitCode, 0) << r.err;
  Document faster;
  ASSERT_TRUE(loadDocument(dir.file("faster.json"), faster, error)) << error;
  EXPECT_LT(faster.painting.water.size(), d.painting.water.size());
  EXPECT_GT(faster.painting.water.stain.size(), d.painting.water.stain.size());
  r = runCli("replay " + dir.file("faster.json") + " --check", dir);
  EXPECT_NE(r.out.find(R"("matches_saved":true)"), std::string::npos) << r.out << r.err;
}

// A painting made with the card tilted and levelled again (a brush script's "tilt"
// samples) replays to its saved water, and the run is in it: the big drop went downhill,
// the small one stayed. Re-flowed flat, nothing ran.
TEST(CliReplay, APaintingMadeWithTheCardTiltedReplaysToItsSavedWater) {
  TempDir dir;
  test::CommandResult r = runCli("new --width 320 --height 400 -o " + dir.file("empty.json"), dir);
  ASSERT_EQ(r.exitCode, 0) << r.err;
  // And a slow needle (1 unit a step) through a small drop, from step 140.
  std::string slowPull;
  for (int k = 0; k < 12; ++k)
    slowPull += R"(, {"step": )" + std::to_string(140 + k) + R"(, "x": 250, "y": )" +
                std::to_string(300 + k) + R"(, "radius": 8, "mode": "pull", "dx": 0, "dy": 1})";
  writeText(dir.file("script.json"), R"({"samples": [
      {"step": 0, "x": 100, "y": 80, "mode": "drop", "particles": 300},
      {"step": 0, "x": 200, "y": 80, "mode": "drop", "particles": 12},
      {"step": 0, "x": 250, "y": 300, "mode": "drop", "particles": 37},
      {"step": 30, "mode": "tilt", "angle": 30, "direction": 90},
      {"step": 130, "mode": "tilt", "angle": 0, "direction": 90})" +
                                         slowPull + "]}");
  r = runCli("simulate " + dir.file("empty.json") + " --steps 160 --brush " +
                 dir.file("script.json") + " -o " + dir.file("tilted.json"),
             dir);
  ASSERT_EQ(r.exitCode, 0) << r.err;
  r = runCli("replay " + dir.file("tilted.json") + " --check", dir);
  EXPECT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.out.find(R"("matches_saved":true)"), std::string::npos) << r.out;
  Document d;
  std::string error;
  ASSERT_TRUE(loadDocument(dir.file("tilted.json"), d, error)) << error;
  // Version 8: its pulls are by the needle's rule of version 8 (a tilt alone is version 7).
  EXPECT_NE(readText(dir.file("tilted.json")).find(R"("version": 8)"), std::string::npos);
  EXPECT_EQ(d.painting.params.tilt, 0.0) << "levelled at the end";
  double lowest = 0, smallY = 0;
  std::size_t small = 0;
  for (std::size_t i = 0; i < d.painting.water.size(); ++i) {
    const Vec2& p = d.painting.water.position[i];
    if (p.x() < 150) lowest = std::max(lowest, p.y());
    if (p.x() > 180 && p.x() < 220) {
      smallY += p.y();
      ++small;
    }
  }
  EXPECT_GT(lowest, 80 + 40) << "the big drop ran downhill";
  double drawn = 0;  // the slow needle's line, out of the drop at (250, 300)
  for (const Vec2& p : d.painting.water.position)
    if (p.x() > 230) drawn = std::max(drawn, p.y() - 300);
  EXPECT_GT(drawn, 8) << "a slow pull drew water out";
  ASSERT_EQ(small, 12u);
  EXPECT_NEAR(smallY / 12, 80, 0.5) << "the small one stayed";
  r = reflow(dir, dir.file("tilted.json"), R"({"tilt": 0})", dir.file("reflowed.json"));
  ASSERT_EQ(r.exitCode, 0) << r.err;
  Document flat;
  ASSERT_TRUE(loadDocument(dir.file("reflowed.json"), flat, error)) << error;
  for (const Vec2& p : flat.painting.water.position) {
    if (p.x() < 220) {
      EXPECT_LT(p.y(), 100);
    }
  }
}

TEST(CliReplay, AReflowUnderAnotherD2IsANewDifferentPaintingAndTheOldStays) {
  TempDir dir;
  const std::string painted = makeScriptedPainting(dir);
  const std::string before = readText(painted);
  writeText(dir.file("d2.json"), R"({"second_action_distance": 9, "first_action_distance": 15})");
  test::CommandResult r = runCli(
      "replay " + painted + " --params " + dir.file("d2.json") + " -o " + dir.file("new.json"),
      dir);
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(readText(painted), before) << "the old painting is left untouched";
  Document old, reflowed;
  std::string error;
  ASSERT_TRUE(loadDocument(painted, old, error)) << error;
  ASSERT_TRUE(loadDocument(dir.file("new.json"), reflowed, error)) << error;
  EXPECT_EQ(reflowed.painting.params.secondActionDistance, 9);
  EXPECT_EQ(reflowed.history.start.params.secondActionDistance, 9);
  EXPECT_EQ(reflowed.painting.water.size(), old.painting.water.size()) << "the same drops";
  EXPECT_FALSE(test::sameBits(reflowed.painting.water, old.painting.water)) << "flowed otherwise";
  r = runCli("replay " + dir.file("new.json") + " --check", dir);
  EXPECT_NE(r.out.find(R"("matches_saved":true)"), std::string::npos) << r.out << r.err;

  // Parameters that break d1 > d2 are refused, and so is writing over the old painting.
  writeText(dir.file("bad.json"), R"({"second_action_distance": 20})");
  r = runCli(
      "replay " + painted + " --params " + dir.file("bad.json") + " -o " + dir.file("bad-out.json"),
      dir);
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.err.find("d1 > d2"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir.file("bad-out.json")));
  r = runCli("replay " + painted + " --params " + dir.file("d2.json") + " -o " + painted, dir);
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_EQ(readText(painted), before);
}

std::string probe(const std::string& file) {
  return runCommand(
             "ffprobe -v error -select_streams v:0 -count_frames -show_entries "
             "stream=codec_name,width,height,nb_read_frames -of default=nw=1 " +
                 file,
             TempDir())
      .out;
}

TEST(CliReplay, TheTimeLapseIsAnH264VideoWithEveryFrame) {
  TempDir dir;
  const std::string painted = makeScriptedPainting(dir);
  // 60 ticks at 20 a second times 5, 10 frames a second: one frame every 10 ticks, the
  // start and 6 more, then a second (10 frames) of the finished painting.
  const test::CommandResult r =
      runCli("replay " + painted + " -o " + dir.file("t.mp4") + " --fps 10 --speed 5", dir);
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.out.find(R"("frames":17)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find(R"("steps":60)"), std::string::npos) << r.out;
  const std::string info = probe(dir.file("t.mp4"));
  EXPECT_NE(info.find("codec_name=h264"), std::string::npos) << info;
  EXPECT_NE(info.find("width=320"), std::string::npos) << info;
  EXPECT_NE(info.find("height=160"), std::string::npos) << info;
  EXPECT_NE(info.find("nb_read_frames=17"), std::string::npos) << info;

  const test::CommandResult sized =
      runCli("replay " + painted + " -o " + dir.file("s.mp4") + " --width 160 --speed 50", dir);
  ASSERT_EQ(sized.exitCode, 0) << sized.err;
  EXPECT_NE(probe(dir.file("s.mp4")).find("height=80"), std::string::npos) << "the canvas's aspect";
  const test::CommandResult webp =
      runCli("replay " + painted + " -o " + dir.file("t.webp") + " --speed 50", dir);
  ASSERT_EQ(webp.exitCode, 0) << webp.err;
  EXPECT_EQ(readText(dir.file("t.webp")).substr(0, 4), "RIFF");
}

TEST(CliReplay, AFailedExportLeavesNothingBehindAndTheOldFileAsItWas) {
  TempDir dir;
  const std::string painted = makeScriptedPainting(dir);
  test::CommandResult r = runCli("replay " + painted + " -o " + dir.file("gone/t.mp4"), dir);
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.err.find("does not exist"), std::string::npos) << r.err;
  writeText(dir.file("old.mp4"), "an old video");
  r = runCli("replay " + painted + " -o " + dir.file("old.mp4") + " --width 161", dir);
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.err.find("even width and height"), std::string::npos) << r.err;
  EXPECT_EQ(readText(dir.file("old.mp4")), "an old video");
  // A disk that fills up during the export (a file size limit): no partial file.
  r = runCommand("trap '' XFSZ; ulimit -f 8; " + kCli + " replay " + painted + " -o " +
                     dir.file("old.mp4") + " --speed 0.5",
                 dir);
  EXPECT_NE(r.exitCode, 0);
  EXPECT_EQ(readText(dir.file("old.mp4")), "an old video");
  std::size_t files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir.path())) {
    files += entry.path().filename().string().find("partial") != std::string::npos;
  }
  EXPECT_EQ(files, 0u) << "no temporary file is left";
}

// --shading (render, and replay's video) picks the renderer's backend, and the JSON line
// says which one drew. On llvmpipe the GPU backend runs too, only slower.
TEST(CliRender, TheShadingAskedForIsTheOneNamedInTheJsonLine) {
  TempDir dir;
  const std::string painted = makeScriptedPainting(dir);
  for (const std::string shading : {"cpu", "gpu"}) {
    const std::string png = dir.file(shading + ".png");
    const test::CommandResult r =
        runCli("render " + painted + " -o " + png + " --frames 1 --shading " + shading, dir);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.out.find(R"("shading":")" + shading + R"(")"), std::string::npos) << r.out;
    EXPECT_EQ(readText(png).substr(1, 3), "PNG");
  }
  // Auto (the default, and said outright) chooses one of the two and names it.
  for (const std::string flag : {"", " --shading auto"}) {
    const test::CommandResult r =
        runCli("render " + painted + " -o " + dir.file("auto.png") + " --frames 1" + flag, dir);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_TRUE(r.out.find(R"("shading":"cpu")") != std::string::npos ||
                r.out.find(R"("shading":"gpu")") != std::string::npos)
        << r.out;
  }
}

// A painting sent without its underlay picture: every command that reads it carries on,
// with one warning on stderr naming the picture, and renders the water on the bare sheet
// (the same picture as the painting without an underlay at all); --strict refuses it
// instead, exit 1, writing nothing.
TEST(CliRender, APaintingWhosePictureIsMissingRendersWithAWarningUnlessStrict) {
  TempDir dir;
  const std::string painted = makeScriptedPainting(dir);
  Document d;
  std::string error;
  ASSERT_TRUE(loadDocument(painted, d, error)) << error;
  ASSERT_TRUE(saveDocument(dir.file("bare.json"), d, error)) << error;
  d.sheet.underlay = "gone.png";
  ASSERT_TRUE(saveDocument(dir.file("sent.json"), d, error)) << error;
  const std::string sent = dir.file("sent.json");
  const std::string fact = sent + ": sheet.underlay: the image \"gone.png\" is not there " +
                           "(looked for " + dir.file("gone.png") + ")";
  const std::string warning = "warning: " + fact + "; the water is drawn on the bare sheet\n";
  const std::string commands[] = {
      "info " + sent,
      "simulate " + sent + " --steps 2 -o " + dir.file("on.json"),
      "render " + sent + " -o " + dir.file("sent.png") + " --frames 1",
      "replay " + sent + " --check",
  };
  for (const std::string& command : commands) {
    const test::CommandResult r = runCli(command, dir);
    EXPECT_EQ(r.exitCode, 0) << command << "\n" << r.err;
    EXPECT_EQ(r.err, warning) << command;
  }
  ASSERT_TRUE(
      runCli("render " + dir.file("bare.json") + " -o " + dir.file("bare.png") + " --frames 1", dir)
          .exitCode == 0);
  EXPECT_EQ(readText(dir.file("sent.png")), readText(dir.file("bare.png")));
  Document simulated;
  ASSERT_TRUE(loadDocument(dir.file("on.json"), simulated, error)) << error;
  EXPECT_EQ(simulated.sheet.underlay, "gone.png") << "still named, to be put back";
  for (const std::string& command : commands) {
    std::filesystem::remove(dir.file("on.json"));
    std::filesystem::remove(dir.file("sent.png"));
    const test::CommandResult r = runCli(command + " --strict", dir);
    EXPECT_EQ(r.exitCode, 1) << command;
    EXPECT_EQ(r.err,
              "error: " + fact + "; put it back, or leave out --strict to go on without it\n")
        << command;
    EXPECT_FALSE(std::filesystem::exists(dir.file("on.json")));
    EXPECT_FALSE(std::filesystem::exists(dir.file("sent.png")));
  }
}

// A stranger's painting naming a picture outside its folder: render and the time-lapse
// draw the water on the bare sheet with a warning, and never open the picture (inotify
// sees every open); --allow-outside-pictures reads and draws it.
TEST(CliRender, APictureOutsideThePaintingsFolderIsNotOpenedWithoutConsent) {
  TempDir dir;
  const std::string painted = makeScriptedPainting(dir);
  std::filesystem::create_directory(dir.file("art"));
  std::filesystem::copy_file(std::string(WATERPAINT_ASSETS) + "/contour-fish.png",
                             dir.file("photo.png"));
  Document d;
  std::string error;
  ASSERT_TRUE(loadDocument(painted, d, error)) << error;
  ASSERT_TRUE(saveDocument(dir.file("art/bare.json"), d, error)) << error;
  d.sheet.underlay = "../photo.png";
  d.sheet.underlayOpacity = 1;
  const std::string sent = dir.file("art/sent.json");
  ASSERT_TRUE(saveDocument(sent, d, error)) << error;
  test::OpenWatch watch(dir.file("photo.png"));
  ASSERT_TRUE(watch.watching());
  const std::string warning = "warning: " + sent +
                              ": sheet.underlay: \"../photo.png\" lies outside the painting's "
                              "folder, so it is not read (--allow-outside-pictures reads it); "
                              "the water is drawn on the bare sheet\n";
  for (const std::string& command :
       {"render " + sent + " -o " + dir.file("sent.png") + " --frames 1",
        "replay " + sent + " -o " + dir.file("sent.gif") + " --speed 50"}) {
    const test::CommandResult r = runCli(command, dir);
    EXPECT_EQ(r.exitCode, 0) << command << "\n" << r.err;
    EXPECT_EQ(r.err, warning) << command;
  }
  EXPECT_EQ(watch.opens(), 0);
  ASSERT_EQ(
      runCli("render " + dir.file("art/bare.json") + " -o " + dir.file("bare.png") + " --frames 1",
             dir)
          .exitCode,
      0);
  EXPECT_EQ(readText(dir.file("sent.png")), readText(dir.file("bare.png")));
  // With consent: read, and drawn under the water.
  const test::CommandResult r = runCli(
      "render " + sent + " -o " + dir.file("allowed.png") + " --frames 1 --allow-outside-pictures",
      dir);
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(r.err, "");
  EXPECT_GT(watch.opens(), 0);
  EXPECT_NE(readText(dir.file("allowed.png")), readText(dir.file("bare.png")));
}

// A painting that carries its picture exports the PNG that the painting linking to the
// file exports, byte for byte, and goes on doing so once the file has gone.
TEST(CliRender, APaintingCarryingItsPictureExportsWhatTheLinkedOneDoes) {
  TempDir dir;
  const std::string painted = makeScriptedPainting(dir);
  std::filesystem::copy_file(std::string(WATERPAINT_ASSETS) + "/contour-fish.png",
                             dir.file("fish.png"));
  Document d;
  std::string error;
  ASSERT_TRUE(loadDocument(painted, d, error)) << error;
  d.sheet.underlay = "fish.png";
  d.sheet.underlayOpacity = 1;
  ASSERT_TRUE(saveDocument(dir.file("linked.json"), d, error)) << error;
  ASSERT_TRUE(readEmbeddablePicture(dir.file("fish.png"), d.sheet.picture, error)) << error;
  ASSERT_TRUE(saveDocument(dir.file("carried.json"), d, error)) << error;
  for (const char* name : {"linked", "carried"}) {
    const test::CommandResult r = runCli(
        std::string("render ") + dir.file(name) + ".json -o " + dir.file(name) + ".png --frames 1",
        dir);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(r.err, "") << name;
  }
  EXPECT_EQ(readText(dir.file("carried.png")), readText(dir.file("linked.png")));
  std::filesystem::remove(dir.file("fish.png"));
  const test::CommandResult r = runCli(
      "render " + dir.file("carried.json") + " -o " + dir.file("alone.png") + " --frames 1", dir);
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(r.err, "") << "nothing is missing";
  EXPECT_EQ(readText(dir.file("alone.png")), readText(dir.file("linked.png")));
}

TEST(CliReplay, TheTimeLapseIsDrawnByTheShadingAskedFor) {
  TempDir dir;
  const std::string painted = makeScriptedPainting(dir);
  for (const std::string shading : {"cpu", "gpu"}) {
    const std::string gif = dir.file(shading + ".gif");
    const test::CommandResult r =
        runCli("replay " + painted + " -o " + gif + " --speed 50 --shading " + shading, dir);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.out.find(R"("shading":")" + shading + R"(")"), std::string::npos) << r.out;
    EXPECT_EQ(readText(gif).substr(0, 3), "GIF");
  }
}

// A --shading that is none of the three is wrong input: exit 1, one line naming the flag
// and its values, and no file written.
TEST(CliRender, AnUnknownShadingIsRefusedWithItsValuesAndWritesNothing) {
  TempDir dir;
  const std::string painted = makeScriptedPainting(dir);
  for (const std::string& command :
       {"render " + painted + " -o " + dir.file("out.png"),
        "replay " + painted + " -o " + dir.file("out.gif") + " --speed 50"}) {
    const test::CommandResult r = runCli(command + " --shading bogus", dir);
    EXPECT_EQ(r.exitCode, 1) << command;
    EXPECT_EQ(r.err, "error: --shading must be one of auto, cpu, gpu, not 'bogus'\n") << command;
    EXPECT_TRUE(r.out.empty()) << r.out;
  }
  EXPECT_FALSE(std::filesystem::exists(dir.file("out.png")));
  EXPECT_FALSE(std::filesystem::exists(dir.file("out.gif")));
  // Both commands' usage names the flag.
  const test::CommandResult help = runCli("--help", dir);
  EXPECT_EQ(help.exitCode, 0);
  EXPECT_NE(help.out.find("--preset P] [--shading auto|cpu|gpu]"), std::string::npos) << help.out;
  EXPECT_NE(help.out.find("--height H] [--shading auto|cpu|gpu]"), std::string::npos) << help.out;
}

}  // namespace
}  // namespace wp
