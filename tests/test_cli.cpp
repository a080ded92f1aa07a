// waterpaint-cli as a user runs it: the real binary, real files, exit codes and messages.
#include "io/painting_file.h"
#include "test_util.h"

#include <gtest/gtest.h>

#include <cmath>

namespace wp {
namespace {

using namespace test;  // test_util.h: TempDir, runCli, readText, ...

std::string quoted(const std::string& s) {
  return "'" + s + "'";
}

// Writes a painting with `n` random particles and returns its path.
std::string makePainting(const TempDir& dir, const std::string& name, std::size_t n) {
  Document d;
  d.painting.canvas = {200, 150};
  d.painting.water = test::randomWater(n, 200, 150, 5, static_cast<RegionId>(n / 4 + 1));
  std::string error;
  EXPECT_TRUE(saveDocument(dir.file(name), d, error)) << error;
  return dir.file(name);
}

TEST(Cli, NewWritesAnEmptyPaintingWithDefaults) {
  TempDir dir;
  const test::CommandResult r =
      runCli("new --width 300 --height 200 -o " + quoted(dir.file("n.json")), dir);
  ASSERT_EQ(r.exitCode, 0) << r.err;
  Document d;
  std::string error;
  ASSERT_TRUE(loadDocument(dir.file("n.json"), d, error)) << error;
  const Painting& p = d.painting;
  EXPECT_EQ(d.view.centerX, 150.0);
  EXPECT_EQ(p.canvas.width, 300);
  EXPECT_EQ(p.canvas.height, 200);
  EXPECT_EQ(p.water.size(), 0u);
  EXPECT_EQ(validate(p.params), "");
  EXPECT_EQ(p.params.cohesion, Cohesion::SecondActionDistance);
}

TEST(Cli, NewAndInfoTakeAndTellTheCohesion) {
  TempDir dir;
  for (const char* cohesion : {"unbounded", "second_action_distance"}) {
    const std::string file = dir.file(std::string(cohesion) + ".json");
    test::CommandResult r =
        runCli(std::string("new --cohesion ") + cohesion + " -o " + quoted(file), dir);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    r = runCli("info " + quoted(file), dir);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.out.find("\"cohesion\":\"" + std::string(cohesion) + "\""), std::string::npos)
        << r.out;
  }
}

// A version-1 file (no cohesion) is simulated unbounded, as it always was; what simulate
// writes is the current version and says so.
TEST(Cli, AVersion1FileIsSimulatedUnboundedAndWrittenAsTheCurrentVersion) {
  TempDir dir;
  writeText(dir.file("v1.json"),
            R"({"format": "waterpaint", "version": 1, "canvas": {"width": 100, "height": 100},
      "params": {"first_action_distance": 12, "second_action_distance": 6, "first_rest_distance": 5,
                 "second_rest_distance": 3, "stiffness": 10, "interval": 0.1, "particle_radius": 2},
      "particles": {"x": [0, 50], "y": [0, 0], "region": [1, 1]}})");
  const test::CommandResult r =
      runCli("simulate " + dir.file("v1.json") + " --steps 1 -o " + dir.file("out.json"), dir);
  ASSERT_EQ(r.exitCode, 0) << r.err;
  Document d;
  std::string error;
  ASSERT_TRUE(loadDocument(dir.file("out.json"), d, error)) << error;
  EXPECT_EQ(d.painting.params.cohesion, Cohesion::Unbounded);
  EXPECT_NE(readText(dir.file("out.json")).find(R"("version": 3)"), std::string::npos);
  // S8 at D = 50: each end moved α(50 − 3) = 4.7 (within d2 it would not have moved).
  EXPECT_DOUBLE_EQ(d.painting.water.position[0].x(), 4.7);
}

TEST(Cli, InfoPrintsOneJsonLine) {
  TempDir dir;
  const std::string in = makePainting(dir, "in.json", 20);
  const test::CommandResult r = runCli("info " + in, dir);
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1);
  EXPECT_NE(r.out.find("\"particles\":20"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\"regions\":"), std::string::npos);
  EXPECT_NE(r.out.find("\"canvas\":{\"width\":200,\"height\":150}"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\"first_action_distance\":12"), std::string::npos) << r.out;
}

// Inks through the command line: a script's coloured drops, bleed and drying in the
// params, info's counts of inked particles and the stain.
TEST(Cli, ColouredDropsBleedAndDryThroughTheCommandLine) {
  TempDir dir;
  ASSERT_EQ(runCli("new --width 200 --height 150 -o " + dir.file("new.json"), dir).exitCode, 0);
  std::string text = readText(dir.file("new.json"));
  const std::string key = "\"cohesion\": \"second_action_distance\"";
  ASSERT_NE(text.find(key), std::string::npos);
  text.replace(text.find(key), key.size(), key + ", \"bleed\": 2, \"drying\": 0.4");
  writeText(dir.file("in.json"), text);
  writeText(dir.file("brush.json"), R"({"samples": [
      {"step": 0, "x": 60, "y": 75, "mode": "drop", "particles": 40, "color": "#2060C0"},
      {"step": 0, "x": 140, "y": 75, "mode": "drop", "particles": 40}]})");
  test::CommandResult r = runCli("simulate " + dir.file("in.json") + " --steps 100 --brush " +
                                     dir.file("brush.json") + " -o " + dir.file("out.json"),
                                 dir);
  ASSERT_EQ(r.exitCode, 0) << r.err;
  r = runCli("info " + dir.file("out.json"), dir);
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.out.find("\"bleed\":2.0"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\"drying\":0.4"), std::string::npos) << r.out;
  Document d;
  std::string error;
  ASSERT_TRUE(loadDocument(dir.file("out.json"), d, error)) << error;
  const auto inked = std::count_if(d.painting.water.pigment.begin(), d.painting.water.pigment.end(),
                                   [](const Pigment& p) { return !isClear(p); });
  EXPECT_GT(inked, 0);
  EXPECT_LT(d.painting.water.size(), 80u) << "some water dried";
  EXPECT_FALSE(d.painting.water.stain.empty());
  EXPECT_NE(r.out.find("\"inked_particles\":" + std::to_string(inked)), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\"stain_dots\":" + std::to_string(d.painting.water.stain.size())),
            std::string::npos)
      << r.out;
  // A negative rate is refused, naming the field, and nothing is written.
  text.replace(text.find("\"drying\": 0.4"), 13, "\"drying\": -1");
  writeText(dir.file("bad.json"), text);
  r = runCli("simulate " + dir.file("bad.json") + " --steps 1 -o " + dir.file("never.json"), dir);
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.err.find("params.drying: must be a finite number, 0 or more"), std::string::npos)
      << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir.file("never.json")));
}

TEST(Cli, SimulateWithBrushesIsDeterministic) {
  TempDir dir;
  const std::string in = makePainting(dir, "in.json", 150);
  writeText(dir.file("brush.json"), R"({"samples": [
      {"step": 0, "x": 100, "y": 75, "radius": 12, "mode": "push"},
      {"step": 1, "x": 20, "y": 20, "mode": "paint"},
      {"step": 2, "x": 150, "y": 100, "radius": 10, "mode": "erase"}]})");
  for (const char* stepper : {"reference", "fast"}) {
    for (const char* out : {"a.json", "b.json"}) {
      const test::CommandResult r =
          runCli("simulate " + in + " --steps 5 --stepper " + stepper + " --brush " +
                     dir.file("brush.json") + " -o " + dir.file(out),
                 dir);
      ASSERT_EQ(r.exitCode, 0) << r.err;
      EXPECT_NE(r.out.find("\"ms_per_step\":"), std::string::npos) << r.out;
      EXPECT_NE(r.out.find("\"regions\":"), std::string::npos) << r.out;
    }
    EXPECT_EQ(readText(dir.file("a.json")), readText(dir.file("b.json")));
  }
  Document d;
  std::string error;
  ASSERT_TRUE(loadDocument(dir.file("a.json"), d, error)) << error;
  EXPECT_EQ(d.painting.step, 5u);
}

// Threads change how fast, never what: `simulate` on 1 and 2 threads writes the same file
// (a painting of 12,000 particles, which 2 threads divide, with paint, push and pull
// strokes), and `replay --check` on 1 and 2 threads finds the saved water again, for that
// long painting and for the demo.
TEST(Cli, SimulateAndReplayGiveTheSameBitsOnAnyThreads) {
  TempDir dir;
  Document d;
  d.painting.canvas = {1400, 900};
  d.painting.water = test::randomWater(12000, 1400, 900, 9);
  std::string error;
  ASSERT_TRUE(saveDocument(dir.file("in.json"), d, error)) << error;
  std::string samples;
  for (int step = 0; step < 80; ++step) {
    const double x = 100 + 15 * step, y = 450 + 200 * std::sin(step / 9.0);
    samples += std::string(samples.empty() ? "" : ",") + "{\"step\": " + std::to_string(step) +
               ", \"x\": " + std::to_string(x) + ", \"y\": " + std::to_string(y) +
               ", \"mode\": \"" +
               (step % 10 == 3   ? "push"
                : step % 10 == 7 ? "pull"
                                 : "paint") +
               "\", \"radius\": 9, \"dx\": 4, \"dy\": 1}";
  }
  writeText(dir.file("brush.json"), "{\"samples\": [" + samples + "]}");
  for (const char* threads : {"1", "2", "auto"}) {
    const test::CommandResult r = runCli(
        "simulate " + dir.file("in.json") + " --steps 80 --threads " + threads + " --brush " +
            dir.file("brush.json") + " -o " + dir.file(std::string("t") + threads + ".json"),
        dir);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    if (std::string(threads) != "auto") {
      EXPECT_NE(r.out.find(std::string("\"threads\":") + threads), std::string::npos) << r.out;
    }
  }
  EXPECT_EQ(readText(dir.file("t1.json")), readText(dir.file("t2.json")));
  EXPECT_EQ(readText(dir.file("t1.json")), readText(dir.file("tauto.json")));
  for (const std::string& painting :
       {dir.file("t2.json"), std::string(WATERPAINT_ASSETS) + "/demo.json"}) {
    for (const char* threads : {"1", "2"}) {
      const test::CommandResult r =
          runCli("replay " + painting + " --check --threads " + threads, dir);
      EXPECT_EQ(r.exitCode, 0) << painting << ": " << r.err;
      EXPECT_NE(r.out.find(R"("matches_saved":true)"), std::string::npos) << painting << r.out;
      EXPECT_NE(r.out.find(std::string("\"threads\":") + threads), std::string::npos) << r.out;
    }
  }
}

struct Bad {
  std::string args;
  int exitCode;
  const char* expected;
};

TEST(Cli, BadInputFailsCleanlyAndLeavesTheOutputAlone) {
  TempDir dir;
  const std::string in = makePainting(dir, "in.json", 10);
  const std::string out = dir.file("out.json");
  writeText(dir.file("garbage.json"), "\x01\x02 not json at all");
  writeText(dir.file("nan.json"),
            readText(in).replace(readText(in).find("\"x\": [") + 6, 0, "NaN,"));
  writeText(dir.file("mode.json"),
            R"({"samples": [{"step": 0, "x": 1, "y": 1, "radius": 2, "mode": "smudge"}]})");
  writeText(dir.file("nocohesion.json"),
            R"({"format": "waterpaint", "version": 2, "canvas": {"width": 10, "height": 10},
      "params": {"first_action_distance": 12, "second_action_distance": 6, "first_rest_distance": 5,
                 "second_rest_distance": 3, "stiffness": 10, "interval": 0.1, "particle_radius": 2},
      "particles": {"x": [], "y": [], "region": []}})");
  writeText(dir.file("badcohesion.json"),
            readText(dir.file("nocohesion.json"))
                .replace(readText(dir.file("nocohesion.json")).find("\"particle_radius\": 2") + 20,
                         0, R"(, "cohesion": "gluey")"));
  writeText(dir.file("numbercohesion.json"),
            readText(dir.file("nocohesion.json"))
                .replace(readText(dir.file("nocohesion.json")).find("\"particle_radius\": 2") + 20,
                         0, R"(, "cohesion": 6)"));
  writeText(dir.file("params.json"),
            R"({"format": "waterpaint", "version": 1, "canvas": {"width": 10, "height": 10},
      "params": {"first_action_distance": 1, "second_action_distance": 6, "first_rest_distance": 5,
                 "second_rest_distance": 3, "stiffness": 10, "interval": 0.1, "particle_radius": 2},
      "particles": {"x": [], "y": [], "region": []}})");
  const Bad cases[] = {
      {"simulate " + dir.file("missing.json") + " --steps 1 -o " + out, 1, "cannot open"},
      {"simulate " + dir.file("garbage.json") + " --steps 1 -o " + out, 1, "not valid JSON"},
      {"simulate " + dir.file("nan.json") + " --steps 1 -o " + out, 1, "not valid JSON"},
      {"simulate " + dir.file("params.json") + " --steps 1 -o " + out, 1, "d1 > d2 > L1 > L2 > 0"},
      {"simulate " + in + " --steps -3 -o " + out, 1, "--steps must be from 0"},
      {"simulate " + in + " --steps ten -o " + out, 1, "--steps 'ten' is not a whole number"},
      {"simulate " + in + " --steps 1 --stepper quantum -o " + out, 1, "unknown stepper 'quantum'"},
      {"simulate " + in + " --steps 1 --threads 0 -o " + out, 1,
       "--threads must be a count from 1 to 32, or auto, not '0'"},
      {"simulate " + in + " --steps 1 --threads many -o " + out, 1,
       "--threads must be a count from 1 to 32, or auto, not 'many'"},
      {"replay " + in + " --check --threads 33", 1,
       "--threads must be a count from 1 to 32, or auto, not '33'"},
      {"simulate " + in + " --steps 1 --brush " + dir.file("mode.json") + " -o " + out, 1,
       "unknown mode \"smudge\""},
      {"simulate " + in + " --steps 1 -o " + dir.path().string(), 1, "it is a folder"},
      {"info " + dir.file("garbage.json"), 1, "not valid JSON"},
      {"simulate " + dir.file("nocohesion.json") + " --steps 1 -o " + out, 1,
       "params.cohesion: missing"},
      {"simulate " + dir.file("badcohesion.json") + " --steps 1 -o " + out, 1,
       "params.cohesion: unknown cohesion \"gluey\""},
      {"info " + dir.file("numbercohesion.json"), 1, "params.cohesion: must be a string"},
      {"new --cohesion sticky -o " + out, 1, "--cohesion 'sticky' is not"},
      {"new --width 0 -o " + out, 1, "--width must be from 1"},
      {"simulate " + in + " -o " + out, 2, "missing option --steps"},
      {"simulate --steps 1 -o " + out, 2, "missing input painting"},
      {"simulate " + in + " --steps 1", 2, "missing option -o"},
      {"simulate " + in + " --steps 1 --frobnicate -o " + out, 2, "unknown option --frobnicate"},
      {"info", 2, "missing input painting"},
      {"paint " + in, 2, "unknown command 'paint'"},
      {"", 2, "usage:"},
  };
  for (const Bad& c : cases) {
    writeText(out, "precious");
    const test::CommandResult r = runCli("" + c.args, dir);
    EXPECT_EQ(r.exitCode, c.exitCode) << c.args << "\n" << r.err;
    EXPECT_NE(r.err.find(c.expected), std::string::npos) << c.args << "\n gave: " << r.err;
    if (c.exitCode == 1) {
      EXPECT_EQ(r.err.rfind("error: ", 0), 0u) << r.err;
      EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    } else {
      EXPECT_NE(r.err.find("usage:"), std::string::npos) << r.err;
    }
    EXPECT_EQ(readText(out), "precious") << c.args;
    EXPECT_TRUE(r.out.empty()) << c.args;
  }
}

// --version: the project's version (CMakeLists.txt), one line; the usage lists it.
TEST(Cli, VersionPrintsTheProjectsVersion) {
  TempDir dir;
  const test::CommandResult r = runCli("--version", dir);
  EXPECT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(r.out, "waterpaint-cli " WATERPAINT_VERSION "\n");
  EXPECT_NE(runCli("--help", dir).out.find("waterpaint-cli --version"), std::string::npos);
}

TEST(Cli, AFullDiskLeavesTheOldOutputAndNoTemporary) {
  // RLIMIT_FSIZE makes writes past 4 KiB fail as they would on a full disk.
  TempDir dir;
  const std::string in = makePainting(dir, "in.json", 2000);
  const std::string out = dir.file("out.json");
  writeText(out, "precious");
  const test::CommandResult r = runCommand("bash -c \"ulimit -f 4; trap '' XFSZ; exec " + kCli +
                                               " simulate " + in + " --steps 0 -o " + out + "\"",
                                           dir);
  EXPECT_EQ(r.exitCode, 1) << r.err;
  EXPECT_EQ(r.err.rfind("error: cannot write " + out, 0), 0u) << r.err;
  EXPECT_EQ(readText(out), "precious");
  std::size_t files = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir.path())) {
    files += e.path().filename().string().find(".tmp-") != std::string::npos;
  }
  EXPECT_EQ(files, 0u);
}

}  // namespace
}  // namespace wp
