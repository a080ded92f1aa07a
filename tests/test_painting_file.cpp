#include "io/painting_file.h"

#include "io/atomic_file.h"
#include "io/brush_script.h"
#include "sim/internal/reference_stepper.h"
#include "sim/stepper.h"
#include "test_util.h"

#include <gtest/gtest.h>

#include <sys/stat.h>
#include <cmath>
#include <limits>
#include <set>
#include <vector>

namespace wp {
namespace {

using test::sameParams;

Document awkwardDocument() {
  Document d;
  Painting& p = d.painting;
  p.canvas = {640, 480};
  p.params.stiffness = 12.345678901234567;
  p.params.particleRadius = 1.0 / 3.0;
  p.params.cohesion = Cohesion::Unbounded;  // not the default
  p.step = 17;
  p.water = test::randomWater(500, 1280, 800, 3, 50);
  // Values whose shortest text is awkward: negative zero, subnormals, long fractions.
  const double awkward[] = {-0.0,
                            5e-324,
                            2.2250738585072014e-308,
                            0.1,
                            1.0 / 3.0,
                            123456789.123456789,
                            -987.65432101234567,
                            1e-300,
                            0.0,
                            3.0};
  for (std::size_t i = 0; i < std::size(awkward); ++i) {
    p.water.position[i] = Vec2(awkward[i], -awkward[std::size(awkward) - 1 - i]);
  }
  canonicalizeRegions(p.water.region);
  d.sheet.color = {0.1f, 0.2f, 0.3f};
  d.sheet.underlay = "contours/fish \"big\".png";
  d.sheet.underlayScale = 0.37;
  d.sheet.underlayY = -12.5;
  d.render.specular = 0.123456789f;
  d.render.lightX = -0.0f;  // a float setting keeps its sign too (found by the fuzzer)
  d.brush.tool = Tool::Erase;
  d.brush.radius = 33.3;
  d.view.zoom = 2.5;
  d.view.showParticles = true;
  return d;
}

TEST(PaintingFile, RoundTripIsBitForBit) {
  const Document doc = awkwardDocument();
  const Painting& p = doc.painting;
  Document backDoc;
  std::string error;
  ASSERT_TRUE(parseDocument(serializeDocument(doc), backDoc, error)) << error;
  const Painting& back = backDoc.painting;
  EXPECT_TRUE(test::sameBits(p.water, back.water));
  EXPECT_TRUE(std::signbit(back.water.position[0].x()));
  EXPECT_EQ(back.water.region, p.water.region);
  EXPECT_EQ(back.canvas.width, 640);
  EXPECT_EQ(back.canvas.height, 480);
  EXPECT_EQ(back.step, 17u);
  EXPECT_TRUE(sameParams(back.params, p.params));
  EXPECT_EQ(backDoc.sheet, doc.sheet);
  EXPECT_EQ(backDoc.render, doc.render);
  EXPECT_EQ(backDoc.brush, doc.brush);
  EXPECT_EQ(backDoc.view, doc.view);
  // Saving what was read gives the same text again.
  EXPECT_EQ(serializeDocument(backDoc), serializeDocument(doc));
}

// Version 6: inks, the stain, bleed and drying, inked brushes and Dry now, bit for bit.
TEST(PaintingFile, InksStainsAndDryingRoundTripBitForBit) {
  Document doc = awkwardDocument();
  Painting& p = doc.painting;
  for (std::size_t i = 0; i < p.water.size(); ++i) p.water.pigment[i] = test::someInk(i);
  p.water.pigment[1] = Pigment(5e-324, 1.0 / 3.0, 0.1);
  p.water.stain.add(Vec2(1.5, -2.25), Pigment(0.2, 0.4, 1.0 / 7.0));
  p.water.stain.add(Vec2(3, 4), Pigment(0, 0, 1.5e6));  // a dot may hold more than water
  p.water.stain.dryingSteps = 41;
  p.params.bleed = 0.7;
  p.params.drying = 1.0 / 3.0;
  doc.history = historyStartingAt(p.water, p.params, p.step);
  appendStep(
      doc.history.events, p.step,
      std::vector<BrushSample>{{Vec2(1, 2), 8, BrushMode::Paint, Vec2::Zero(), test::someInk(0)},
                               {Vec2(3, 2), 8, BrushMode::Paint, Vec2::Zero(), test::someInk(1)},
                               {Vec2(5, 2), 8, BrushMode::Paint}});
  HistoryEvent dry;
  dry.kind = HistoryEventKind::DryAll;
  dry.step = p.step + 1;
  doc.history.events.push_back(dry);
  p.step += 1;
  const std::string text = serializeDocument(doc);
  EXPECT_NE(text.find(R"("version": 6)"), std::string::npos);
  Document back;
  std::string error;
  ASSERT_TRUE(parseDocument(text, back, error)) << error;
  EXPECT_TRUE(test::sameBits(back.painting.water, p.water));
  EXPECT_EQ(back.painting.water.stain.dryingSteps, 41u);
  EXPECT_TRUE(sameParams(back.painting.params, p.params));
  EXPECT_TRUE(test::sameBits(back.history.start.water, doc.history.start.water));
  ASSERT_EQ(back.history.events.size(), 2u);
  ASSERT_EQ(back.history.events[0].brushes.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_TRUE(
        (back.history.events[0].brushes[i].pigment == doc.history.events[0].brushes[i].pigment)
            .all())
        << i;
  }
  EXPECT_EQ(back.history.events[1].kind, HistoryEventKind::DryAll);
  EXPECT_EQ(serializeDocument(back), text);
}

TEST(PaintingFile, ClearPaintingsAreWrittenAsBeforeAndOlderFilesOpenClear) {
  Document doc = awkwardDocument();
  const std::string text = serializeDocument(doc);
  EXPECT_NE(text.find(R"("version": 3)"), std::string::npos) << "no inks: the version of before";
  EXPECT_EQ(text.find("pigment"), std::string::npos);
  EXPECT_EQ(text.find("stain"), std::string::npos);
  EXPECT_EQ(text.find("bleed"), std::string::npos);
  Document back;
  std::string error;
  ASSERT_TRUE(parseDocument(text, back, error)) << error;
  ASSERT_EQ(back.painting.water.pigment.size(), back.painting.water.size());
  EXPECT_FALSE(anyPigment(back.painting.water));
  EXPECT_TRUE(back.painting.water.stain.untouched());
  EXPECT_EQ(back.painting.params.bleed, 0);
  EXPECT_EQ(back.painting.params.drying, 0);
}

TEST(PaintingFile, RegionValuesAreRelabelledButThePartitionKept) {
  Document d;
  std::string error;
  ASSERT_TRUE(parseDocument(R"({"format": "waterpaint", "version": 1,
      "canvas": {"width": 100, "height": 100},
      "params": {"first_action_distance": 12, "second_action_distance": 6,
                 "first_rest_distance": 5, "second_rest_distance": 3,
                 "stiffness": 10, "interval": 0.1, "particle_radius": 2},
      "particles": {"x": [1, 2, 3, 4, 5], "y": [0, 0, 0, 0, 0],
                    "region": [9000000000000, 5, 9000000000000, 0, 4294967301]},
      "something_newer": {"ignored": true}})",
                            d, error))
      << error;
  // 4294967301 is 2^32 + 5: a region of its own, not 5's.
  EXPECT_EQ(d.painting.water.region, (std::vector<RegionId>{0, 1, 0, 2, 3}));
  EXPECT_EQ(d.painting.step, 0u);
  EXPECT_EQ(d.sheet, SheetSettings{});  // absent sections keep their defaults
}

TEST(PaintingFile, SaveThenReopenThenStepEqualsStepping) {
  test::TempDir dir;
  Document d = awkwardDocument();
  Painting& p = d.painting;
  p.water = test::randomWater(200, 150, 100, 11, 20);
  d.sheet.underlay.clear();  // tested on its own below
  std::string error;
  ASSERT_TRUE(saveDocument(dir.file("a.json"), d, error)) << error;
  Document reopenedDoc;
  ASSERT_TRUE(loadDocument(dir.file("a.json"), reopenedDoc, error)) << error;
  Painting& reopened = reopenedDoc.painting;
  for (int s = 0; s < 3; ++s) {
    referenceStep(p.water, p.params, {});
    referenceStep(reopened.water, reopened.params, {});
  }
  EXPECT_TRUE(test::sameBits(p.water, reopened.water));
  EXPECT_TRUE(samePartition(p.water.region, reopened.water.region));
}

// tests/data/v1-demo-step10.json and v1-demo-step30.json were written by Waterpaint before
// cohesion existed (format version 1, commit 7ea5286): the demo painting after 10 steps,
// and after 20 more with the brushes of v1-continue-brush.json. Opened now, the first must
// be unbounded and continue to the second bit for bit, with either stepper, and so must
// its copy saved as version 2 and reopened.
TEST(PaintingFile, AVersion1FileContinuesBitForBitAsItWouldHave) {
  const std::string data = std::string(WATERPAINT_TESTS) + "/data/";
  Document start, expected;
  BrushScript brushes;
  std::string error;
  ASSERT_TRUE(loadDocument(data + "v1-demo-step10.json", start, error)) << error;
  ASSERT_TRUE(loadDocument(data + "v1-demo-step30.json", expected, error)) << error;
  ASSERT_TRUE(loadBrushScript(data + "v1-continue-brush.json", brushes, error)) << error;
  EXPECT_EQ(start.painting.params.cohesion, Cohesion::Unbounded);
  test::TempDir dir;
  ASSERT_TRUE(saveDocument(dir.file("v2.json"), start, error)) << error;
  Document resaved;
  ASSERT_TRUE(loadDocument(dir.file("v2.json"), resaved, error)) << error;
  EXPECT_EQ(resaved.painting.params.cohesion, Cohesion::Unbounded);
  for (const Document* from : {&start, &resaved}) {
    for (StepperKind kind : {StepperKind::Reference, StepperKind::Fast}) {
      Particles water = from->painting.water;
      const auto stepper = makeStepper(kind);
      for (std::uint64_t s = 0; s < 20; ++s)
        stepper->step(water, from->painting.params, brushes.at(s));
      EXPECT_TRUE(test::sameBits(water, expected.painting.water)) << stepperName(kind);
      EXPECT_EQ(water.region, expected.painting.water.region) << stepperName(kind);
    }
  }
  // The same water under the new default goes elsewhere: the file's reading matters.
  Particles water = start.painting.water;
  Params within = start.painting.params;
  within.cohesion = Cohesion::SecondActionDistance;
  for (std::uint64_t s = 0; s < 20; ++s) referenceStep(water, within, brushes.at(s));
  EXPECT_FALSE(test::sameBits(water, expected.painting.water));
}

std::string paintingWith(const std::string& field, const std::string& value) {
  // A valid painting with one top-level field replaced (or removed when value is empty).
  std::string canvas = R"({"width": 100, "height": 80})";
  std::string params =
      R"({"first_action_distance": 12, "second_action_distance": 6, "first_rest_distance": 5, "second_rest_distance": 3, "stiffness": 10, "interval": 0.1, "particle_radius": 2})";
  std::string particles = R"({"x": [1, 2], "y": [3, 4], "region": [0, 1]})";
  std::string format = "\"waterpaint\"", version = "1";
  for (auto [name, slot] : {std::pair<const char*, std::string*>{"canvas", &canvas},
                            {"params", &params},
                            {"particles", &particles},
                            {"format", &format},
                            {"version", &version}}) {
    if (field == name) *slot = value;
  }
  std::string out = "{";
  bool first = true;
  for (auto [name, text] : {std::pair<const char*, std::string*>{"format", &format},
                            {"version", &version},
                            {"canvas", &canvas},
                            {"params", &params},
                            {"particles", &particles}}) {
    if (text->empty()) continue;
    out += std::string(first ? "" : ", ") + "\"" + name + "\": " + *text;
    first = false;
  }
  return out + "}";
}

// Version 7: the card's tilt, in the parameters and in the history's parameter changes;
// a painting never tilted stays the version it was.
TEST(PaintingFile, TheTiltRoundTripsAndOnlyATiltedPaintingIsVersion7) {
  Document doc = awkwardDocument();
  Painting& p = doc.painting;
  const std::string flat = serializeDocument(doc);
  EXPECT_EQ(flat.find(R"("version": 7)"), std::string::npos);
  EXPECT_EQ(flat.find("tilt"), std::string::npos);
  doc.history = historyStartingAt(p.water, p.params, p.step);
  Params tilted = p.params;
  tilted.tilt = 1.0 / 3.0;
  tilted.tiltDirection = -123.25;
  appendParamsChange(doc.history.events, p.step, tilted);
  p.params = tilted;
  const std::string text = serializeDocument(doc);
  EXPECT_NE(text.find(R"("version": 7)"), std::string::npos);
  Document back;
  std::string error;
  ASSERT_TRUE(parseDocument(text, back, error)) << error;
  EXPECT_EQ(back.painting.params, tilted);
  ASSERT_EQ(back.history.events.size(), 1u);
  EXPECT_EQ(back.history.events[0].params, tilted);
  EXPECT_EQ(back.history.start.params.tilt, 0.0);
}

TEST(PaintingFile, ATiltOutOfRangeIsRefusedNamingIt) {
  const std::string params =
      R"({"first_action_distance": 12, "second_action_distance": 6, "first_rest_distance": 5, "second_rest_distance": 3, "stiffness": 10, "interval": 0.1, "particle_radius": 2, "tilt": )";
  for (const std::string& tilt : {std::string("61"), std::string("-1"), std::string("\"steep\"")}) {
    Document d;
    d.painting.water.add(Vec2(42, 42), 0);
    std::string error;
    EXPECT_FALSE(parseDocument(paintingWith("params", params + tilt + "}"), d, error)) << tilt;
    EXPECT_NE(error.find("tilt"), std::string::npos) << error;
    EXPECT_EQ(d.painting.water.size(), 1u);
  }
}

TEST(PaintingFile, TheValidTemplateParses) {
  Document d;
  std::string error;
  EXPECT_TRUE(parseDocument(paintingWith("", ""), d, error)) << error;
}

// The template as version 2, with params.cohesion written as `cohesion` (JSON text), or
// without it when empty.
std::string version2With(const std::string& cohesion) {
  std::string params =
      R"({"first_action_distance": 12, "second_action_distance": 6, "first_rest_distance": 5, "second_rest_distance": 3, "stiffness": 10, "interval": 0.1, "particle_radius": 2)";
  if (!cohesion.empty()) params += R"(, "cohesion": )" + cohesion;
  std::string text = paintingWith("params", params + "}");
  return text.replace(text.find(R"("version": 1)"), 12, R"("version": 2)");
}

TEST(PaintingFile, CohesionIsReadFromVersion2AndVersion1OpensUnbounded) {
  Document d;
  std::string error;
  ASSERT_TRUE(parseDocument(paintingWith("", ""), d, error)) << error;
  EXPECT_EQ(d.painting.params.cohesion, Cohesion::Unbounded) << "version 1: S8 at any distance";
  ASSERT_TRUE(parseDocument(version2With(R"("second_action_distance")"), d, error)) << error;
  EXPECT_EQ(d.painting.params.cohesion, Cohesion::SecondActionDistance);
  ASSERT_TRUE(parseDocument(version2With(R"("unbounded")"), d, error)) << error;
  EXPECT_EQ(d.painting.params.cohesion, Cohesion::Unbounded);
  // What is written is the current version with the cohesion, whatever was read.
  const std::string text = serializeDocument(d);
  EXPECT_NE(text.find(R"("version": 3)"), std::string::npos);
  EXPECT_NE(text.find(R"("cohesion": "unbounded")"), std::string::npos);
  EXPECT_NE(serializeDocument(Document{}).find(R"("cohesion": "second_action_distance")"),
            std::string::npos);
}

struct BadCase {
  std::string text;
  const char* expected;
};

TEST(PaintingFile, BadFilesAreRefusedWithTheReasonAndChangeNothing) {
  const BadCase cases[] = {
      {"", "not valid JSON"},
      {"{\"format\": \"waterpaint\", \"version\": 1, \"canv", "not valid JSON"},
      {std::string("\x89PNG\r\n\x1a\n\0\0\xff", 11), "not valid JSON"},
      {"[1, 2]", "top level must be an object"},
      {"{\"format\": \"photoshop\"}", "not a Waterpaint painting"},
      {paintingWith("version", "9"), "newer Waterpaint (format version 9)"},
      {version2With(""), "params.cohesion: missing"},
      {version2With("5"), "params.cohesion: must be a string, not a whole number"},
      {version2With("null"), "params.cohesion: must be a string, not null"},
      {version2With(R"("sticky")"), "params.cohesion: unknown cohesion \"sticky\""},
      {version2With(R"("Unbounded")"), "params.cohesion: unknown cohesion"},
      {paintingWith("version", "0"), "version: 0 is out of range"},
      {paintingWith("version", "\"1\""), "version: must be a whole number"},
      {paintingWith("canvas", ""), "canvas: missing"},
      {paintingWith("canvas", R"({"width": 0, "height": 80})"), "canvas.width: 0 is out of range"},
      {paintingWith("canvas", R"({"width": 100000, "height": 80})"),
       "canvas.width: 100000 is out of range"},
      {paintingWith("canvas", R"({"width": 10.5, "height": 80})"),
       "canvas.width: must be a whole number"},
      {paintingWith("params", "[]"), "params: must be an object"},
      {paintingWith("params", R"({"first_action_distance": 12})"),
       "params.second_action_distance: missing"},
      {paintingWith(
           "params",
           R"({"first_action_distance": 4, "second_action_distance": 6, "first_rest_distance": 5, "second_rest_distance": 3, "stiffness": 10, "interval": 0.1, "particle_radius": 2})"),
       "params: the distances must satisfy d1 > d2 > L1 > L2 > 0"},
      {paintingWith(
           "params",
           R"({"first_action_distance": 12, "second_action_distance": 6, "first_rest_distance": 5, "second_rest_distance": 3, "stiffness": 100, "interval": 0.1, "particle_radius": 2})"),
       "k*dt^2 must be at most 0.5"},
      {paintingWith(
           "params",
           R"({"first_action_distance": 12, "second_action_distance": 6, "first_rest_distance": 5, "second_rest_distance": 3, "stiffness": null, "interval": 0.1, "particle_radius": 2})"),
       "params.stiffness: must be a number, not null"},
      {paintingWith("params", R"({"first_action_distance": 1e400, "second_action_distance": 6})"),
       "not valid JSON"},
      {paintingWith("particles", R"({"x": [1], "y": [3, 4], "region": [0, 1]})"),
       "equal lengths, but have 1, 2 and 2"},
      {paintingWith("particles", R"({"x": [1, 2], "y": [3, 4], "region": [0]})"), "equal lengths"},
      {paintingWith("particles", R"({"x": [1, "2"], "y": [3, 4], "region": [0, 1]})"),
       "particles.x[1]: must be a number, not string"},
      {paintingWith("particles", R"({"x": [1, 2], "y": [3, 1e300], "region": [0, 1]})"),
       "particles.y[1]: coordinate out of range"},
      {paintingWith("particles", R"({"x": [1, 2], "y": [3, 4], "region": [0, -1]})"),
       "particles.region[1]: -1 is out of range"},
      {paintingWith("particles", R"({"x": [1, 2], "y": [3, 4], "region": [0, 1.5]})"),
       "particles.region[1]: must be a whole number"},
      {paintingWith("particles",
                    R"({"x": [1, 2], "y": [3, 4], "region": [0, 18446744073709551615]})"),
       "particles.region[1]: 18446744073709551615 is out of range"},
      {paintingWith("particles", R"({"x": [1, 2], "y": [3, 4]})"), "particles.region: missing"},
      {paintingWith("particles", R"({"x": {}, "y": [3, 4], "region": [0, 1]})"),
       "particles.x: must be an array"},
      {paintingWith("particles", "NaN"), "not valid JSON"},
      {paintingWith("particles",
                    R"({"x": [1, 2], "y": [3, 4], "region": [0, 1], "pigment": [1, 2, 3]})"),
       "particles.pigment: must hold 3 numbers for each of the 2 particles, but has 3"},
      {paintingWith(
           "particles",
           R"({"x": [1, 2], "y": [3, 4], "region": [0, 1], "pigment": [1, 2, 3, 0, -0.5, 0]})"),
       "particles.pigment[4]: a pigment must be a finite number from 0"},
      {paintingWith(
           "particles",
           R"({"x": [1, 2], "y": [3, 4], "region": [0, 1], "pigment": [1, 2, 3, 0, 1e300, 0]})"),
       "particles.pigment[4]: a pigment must be a finite number from 0"},
      {paintingWith(
           "particles",
           R"({"x": [1, 2], "y": [3, 4], "region": [0, 1], "pigment": [1, 2, 3, 0, "red", 0]})"),
       "particles.pigment[4]: must be a number, not string"},
      {paintingWith(
           "particles",
           R"({"x": [1, 2], "y": [3, 4], "region": [0, 1], "stain": {"x": [1], "y": [], "pigment": [1, 1, 1]}})"),
       "particles.stain: x and y must have equal lengths"},
      {paintingWith(
           "particles",
           R"({"x": [1, 2], "y": [3, 4], "region": [0, 1], "stain": {"x": [1], "y": [2], "pigment": [1, 1]}})"),
       "particles.stain.pigment: must hold 3 numbers for each of the 1 particles"},
      {paintingWith(
           "particles",
           R"({"x": [1, 2], "y": [3, 4], "region": [0, 1], "stain": {"x": [1], "y": [2], "pigment": [1, 3e6, 1]}})"),
       "particles.stain.pigment[1]: a pigment must be a finite number from 0 to 2e6"},
      {paintingWith(
           "params",
           R"({"first_action_distance": 12, "second_action_distance": 6, "first_rest_distance": 5, "second_rest_distance": 3, "stiffness": 10, "interval": 0.1, "particle_radius": 2, "bleed": -1})"),
       "params.bleed: must be a finite number, 0 or more"},
      {paintingWith(
           "params",
           R"({"first_action_distance": 12, "second_action_distance": 6, "first_rest_distance": 5, "second_rest_distance": 3, "stiffness": 10, "interval": 0.1, "particle_radius": 2, "drying": -0.1})"),
       "params.drying: must be a finite number, 0 or more"},
      {paintingWith(
           "params",
           R"({"first_action_distance": 12, "second_action_distance": 6, "first_rest_distance": 5, "second_rest_distance": 3, "stiffness": 10, "interval": 0.1, "particle_radius": 2, "drying": "fast"})"),
       "params.drying: must be a number, not string"},
      {paintingWith("", "").insert(1, R"("sheet": [], )"), "sheet: must be an object, not array"},
      {paintingWith("", "").insert(1, R"("sheet": {"texture": 2}, )"),
       "sheet.texture: must be from 0"},
      {paintingWith("", "").insert(1, R"("sheet": {"color": [1, 0]}, )"),
       "sheet.color: must be an array of three numbers"},
      {paintingWith("", "").insert(1, R"("sheet": {"color": [1, 0, "red"]}, )"),
       "sheet.color[2]: must be a number"},
      {paintingWith("", "").insert(1, R"("sheet": {"underlay": 5}, )"),
       "sheet.underlay: must be a string"},
      {paintingWith("", "").insert(1, R"("brush": {"tool": "smudge"}, )"),
       "brush.tool: unknown tool \"smudge\""},
      {paintingWith("", "").insert(1, R"("brush": {"radius": "big"}, )"),
       "brush.radius: must be a number, not string"},
      {paintingWith("", "").insert(1, R"("view": {"zoom": "near"}, )"),
       "view.zoom: must be a number, not string"},
      {paintingWith("", "").insert(1, R"("render": {"shadow": 2}, )"),
       "render.shadow: must be from"},
      {paintingWith("", "").insert(1, R"("view": {"show_particles": 1}, )"),
       "view.show_particles: must be true or false"},
  };
  for (const BadCase& c : cases) {
    Document d;
    d.painting.water.add(Vec2(42, 42), 0);
    std::string error;
    EXPECT_FALSE(parseDocument(c.text, d, error)) << c.text;
    EXPECT_NE(error.find(c.expected), std::string::npos) << c.text << "\n gave: " << error;
    EXPECT_EQ(d.painting.water.size(), 1u) << "a failed load must leave the painting untouched";
  }
}

// Refraction, highlight and zoom have the panels' ranges (model/document.h, one table);
// a file beyond them (older versions read refraction and highlight up to 10, zoom 1/64 to
// 64) opens with the value clamped into them.
TEST(PaintingFile, RenderAndViewSettingsBeyondThePanelsRangesOpenClamped) {
  const std::string text = paintingWith("", "").insert(
      1, R"("render": {"refraction": 8, "specular": -1}, "view": {"zoom": 0}, )");
  Document d;
  std::string error;
  ASSERT_TRUE(parseDocument(text, d, error)) << error;
  EXPECT_EQ(d.render.refraction, static_cast<float>(kRefractionRange.hi));
  EXPECT_EQ(d.render.specular, static_cast<float>(kHighlightRange.lo));
  EXPECT_EQ(d.view.zoom, kZoomRange.lo);
  const RenderSettings defaults;
  EXPECT_GE(defaults.refraction, kRefractionRange.lo);
  EXPECT_LE(defaults.refraction, kRefractionRange.hi);
  EXPECT_LE(defaults.specular, kHighlightRange.hi);
}

// The brush's radius and flow have one range each, the app's (model/document.h). A file
// with a value outside it (older versions wrote and read radius 0.5 to 1000, flow 0.01 to
// 100) opens with the value clamped into the range, and saves it so.
TEST(PaintingFile, BrushOutsideTheAppsRangeOpensClamped) {
  struct Case {
    const char* brush;
    double radius, flow;
  };
  const Case cases[] = {
      {R"({"radius": 0.5, "flow": 0.01})", kMinBrushRadius, kMinBrushFlow},
      {R"({"radius": 1000, "flow": 100})", kMaxBrushRadius, kMaxBrushFlow},
      {R"({"radius": -3, "flow": 1e300})", kMinBrushRadius, kMaxBrushFlow},
      {R"({"radius": 33.3, "flow": 2.5})", 33.3, 2.5},  // within: as it is
      {R"({"radius": 1, "flow": 4})", 1.0, 4.0},        // the ends are in the range
  };
  for (const Case& c : cases) {
    const std::string text =
        paintingWith("", "").insert(1, std::string(R"("brush": )") + c.brush + ", ");
    Document d;
    std::string error;
    ASSERT_TRUE(parseDocument(text, d, error)) << c.brush << ": " << error;
    EXPECT_EQ(d.brush.radius, c.radius) << c.brush;
    EXPECT_EQ(d.brush.flow, c.flow) << c.brush;
    Document again;
    ASSERT_TRUE(parseDocument(serializeDocument(d), again, error)) << error;
    EXPECT_EQ(again.brush, d.brush) << "what was clamped saves and reads back as clamped";
  }
  EXPECT_EQ(clampBrushRadius(1e9), kMaxBrushRadius);
  EXPECT_EQ(clampBrushFlow(0.0), kMinBrushFlow);
  const BrushSettings defaults;
  EXPECT_EQ(clampBrushRadius(defaults.radius), defaults.radius) << "the default is in range";
  EXPECT_EQ(clampBrushFlow(defaults.flow), defaults.flow);
}

TEST(PaintingFile, MissingAndOversizedFiles) {
  test::TempDir dir;
  Document d;
  std::string error;
  EXPECT_FALSE(loadDocument(dir.file("nothing.json"), d, error));
  EXPECT_NE(error.find("cannot open"), std::string::npos) << error;
  EXPECT_FALSE(loadDocument(dir.path().string(), d, error));
  EXPECT_NE(error.find("not a regular file"), std::string::npos) << error;
  std::string contents;
  test::writeText(dir.file("big"), std::string(100, ' '));
  EXPECT_FALSE(readFile(dir.file("big"), 99, contents, error));
  EXPECT_NE(error.find("more than the limit of 99"), std::string::npos) << error;
}

// A painting whose underlay picture is missing opens, water and all, still naming the
// picture, with a warning that says which and where it was looked for.
TEST(PaintingFile, AMissingUnderlayIsNamedAndThePaintingOpens) {
  test::TempDir dir;
  Document d;
  d.painting.water.add(Vec2(1, 1), 0);
  d.painting.water.add(Vec2(7, 3), 1);
  d.sheet.underlay = "outline.png";
  std::string error, warning;
  ASSERT_TRUE(saveDocument(dir.file("p.json"), d, error)) << error;
  Document opened;
  ASSERT_TRUE(loadDocument(dir.file("p.json"), opened, error, &warning)) << error;
  EXPECT_EQ(warning, dir.file("p.json") + ": sheet.underlay: the image \"outline.png\" is not " +
                         "there (looked for " + dir.file("outline.png") + ")");
  EXPECT_EQ(opened.painting.water.size(), 2u);
  EXPECT_EQ(opened.sheet.underlay, "outline.png");
  // Next to the painting, it is found: no warning.
  test::writeText(dir.file("outline.png"), "an image");
  EXPECT_TRUE(loadDocument(dir.file("p.json"), opened, error, &warning)) << error;
  EXPECT_EQ(warning, "");
  EXPECT_EQ(resolveUnderlay(dir.file("p.json"), "outline.png"), dir.file("outline.png"));
  EXPECT_EQ(resolveUnderlay(dir.file("p.json"), "/abs/x.png"), "/abs/x.png");
  EXPECT_EQ(missingUnderlay(dir.file("p.json"), opened.sheet), "");
  opened.sheet.underlay = "gone.png";
  EXPECT_EQ(missingUnderlay(dir.file("p.json"), opened.sheet),
            "the image \"gone.png\" is not there (looked for " + dir.file("gone.png") + ")");
  opened.sheet.underlay.clear();
  EXPECT_EQ(missingUnderlay(dir.file("p.json"), opened.sheet), "");
}

// A picture the app names for a painting (Locate): relative to the painting's folder when
// it lies inside it, so that the two move together; absolute otherwise.
TEST(PaintingFile, APictureInThePaintingsFolderIsNamedRelativeToIt) {
  EXPECT_EQ(underlayPathFor("/art/p.json", "/art/outline.png"), "outline.png");
  EXPECT_EQ(underlayPathFor("/art/p.json", "/art/pictures/./fish.png"), "pictures/fish.png");
  EXPECT_EQ(underlayPathFor("/art/p.json", "/photos/fish.png"), "/photos/fish.png");
  EXPECT_EQ(underlayPathFor("/art/p.json", "/art/../photos/fish.png"), "/photos/fish.png");
  EXPECT_EQ(underlayPathFor("/art/p.json", "/artist/fish.png"), "/artist/fish.png");
  EXPECT_EQ(underlayPathFor("", "/art/outline.png"), "/art/outline.png") << "not saved yet";
  // Resolved again, each is the picture it was made from.
  for (const char* picture : {"/art/outline.png", "/art/pictures/fish.png", "/photos/fish.png"})
    EXPECT_EQ(resolveUnderlay("/art/p.json", underlayPathFor("/art/p.json", picture)), picture);
}

// A picture outside the painting's folder, however it is named: an absolute path elsewhere,
// a relative one that climbs out, or a link inside the folder that leads out.
TEST(PaintingFile, APictureOutsideThePaintingsFolderIsToldApartHoweverItIsNamed) {
  test::TempDir dir;
  std::filesystem::create_directories(dir.file("art/pictures"));
  const std::string painting = dir.file("art/p.json");
  test::writeText(dir.file("art/pictures/fish.png"), "a picture");
  test::writeText(dir.file("elsewhere.png"), "a picture");
  std::filesystem::create_symlink(dir.file("elsewhere.png"), dir.file("art/link.png"));
  const std::string inside[] = {"pictures/fish.png", "./pictures/../pictures/fish.png",
                                dir.file("art/pictures/fish.png"), "not-there.png"};
  for (const std::string& name : inside)
    EXPECT_FALSE(underlayOutsideFolder(painting, name)) << name;
  const std::string outside[] = {"../elsewhere.png", dir.file("elsewhere.png"), "link.png",
                                 "/etc/shadow", "pictures/../../elsewhere.png"};
  for (const std::string& name : outside)
    EXPECT_TRUE(underlayOutsideFolder(painting, name)) << name;
  EXPECT_FALSE(underlayOutsideFolder(painting, "")) << "no picture";
}

// A painting that carries its picture: written as version 4 (every other painting stays
// version 3), the picture's bytes exactly as they were, reopened bit for bit, saved again
// byte for byte; the file grows by the bytes and base64's third, with the picture once.
TEST(PaintingFile, APictureCarriedInsideRoundTripsByteForByte) {
  test::TempDir dir;
  Document d = awkwardDocument();
  d.sheet.underlay = "fish.png";
  std::string error;
  ASSERT_TRUE(saveDocument(dir.file("linked.json"), d, error)) << error;
  const PictureRef picture =
      carryPicture("png", test::readText(std::string(WATERPAINT_ASSETS) + "/contour-fish.png"));
  d.sheet.picture = picture;
  ASSERT_TRUE(saveDocument(dir.file("carried.json"), d, error)) << error;
  const std::string text = test::readText(dir.file("carried.json"));
  EXPECT_NE(text.find(R"("version": 4)"), std::string::npos);
  EXPECT_NE(test::readText(dir.file("linked.json")).find(R"("version": 3)"), std::string::npos);
  const double grown = static_cast<double>(text.size()) -
                       static_cast<double>(test::readText(dir.file("linked.json")).size());
  const double base64 = 4.0 * std::ceil(static_cast<double>(picture->bytes.size()) / 3);
  EXPECT_GE(grown, base64);
  EXPECT_LE(grown, base64 + 100) << "the picture once, with its type and hash";
  Document back;
  ASSERT_TRUE(loadDocument(dir.file("carried.json"), back, error)) << error;
  ASSERT_TRUE(back.sheet.picture);
  EXPECT_EQ(back.sheet.picture->bytes, picture->bytes);
  EXPECT_EQ(back.sheet.picture->type, "png");
  EXPECT_EQ(back.sheet, d.sheet);
  ASSERT_TRUE(saveDocument(dir.file("again.json"), back, error)) << error;
  EXPECT_EQ(test::readText(dir.file("again.json")), text);
  // Carried, it is never missing, wherever the painting goes.
  EXPECT_EQ(missingUnderlay(dir.file("carried.json"), back.sheet), "");

  // A damaged picture is refused with the painting, saying where.
  const std::size_t digits = text.find(R"("base64": ")") + 11;
  std::string damaged = text;
  damaged[digits + 40] = damaged[digits + 40] == 'A' ? 'B' : 'A';
  Document untouched;
  EXPECT_FALSE(parseDocument(damaged, untouched, error));
  EXPECT_NE(error.find("picture.fnv1a64: does not match the picture's bytes"), std::string::npos)
      << error;
  damaged = text;
  damaged[digits + 5] = '*';
  EXPECT_FALSE(parseDocument(damaged, untouched, error));
  EXPECT_NE(error.find("picture.base64: not base64"), std::string::npos) << error;
  damaged = text;
  damaged.replace(damaged.find(R"("type": "png")"), 13, R"("type": "jpeg")");
  EXPECT_FALSE(parseDocument(damaged, untouched, error));
  EXPECT_NE(error.find("picture.base64: the bytes are not a jpeg file"), std::string::npos)
      << error;
  damaged = text;
  damaged.replace(damaged.find(R"("type": "png")"), 13, R"("type": "gif")");
  EXPECT_FALSE(parseDocument(damaged, untouched, error));
  EXPECT_NE(error.find("picture.type: \"gif\" is not png or jpeg"), std::string::npos) << error;
  EXPECT_FALSE(untouched.sheet.picture);
}

TEST(AtomicWrite, FailureLeavesTheOldFileAndNoTemporary) {
  test::TempDir dir;
  const std::string target = dir.file("painting.json");
  test::writeText(target, "old");
  std::string error;
  // A folder in the way.
  EXPECT_FALSE(writeFileAtomically(dir.path().string(), "new", error));
  EXPECT_NE(error.find("it is a folder"), std::string::npos) << error;
  // A folder that does not exist.
  EXPECT_FALSE(writeFileAtomically(dir.file("gone/painting.json"), "new", error));
  EXPECT_NE(error.find("cannot write"), std::string::npos) << error;
  // A read-only folder (root ignores permissions, so only check when they bite).
  ::chmod(dir.path().c_str(), 0555);
  const bool refused = !writeFileAtomically(target, "new", error);
  ::chmod(dir.path().c_str(), 0755);
  if (refused) {
    EXPECT_EQ(test::readText(target), "old");
  }
  // Nothing but the target is left.
  std::size_t files = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir.path())) {
    (void)e;
    ++files;
  }
  EXPECT_EQ(files, 1u);
  EXPECT_TRUE(writeFileAtomically(target, "new", error)) << error;
  EXPECT_EQ(test::readText(target), "new");
}

// A process killed while it wrote leaves its temporary file (".NAME.tmp-PID-XXXXXX"); the
// next write into that folder, or an open of a painting there, clears it away, but not a
// temporary of a process that still runs (another app saving), nor anything else.
TEST(AtomicWrite, TemporariesOfKilledProcessesAreClearedAway) {
  test::TempDir dir;
  const pid_t gone = ::fork();
  if (gone == 0) ::_exit(0);
  ::waitpid(gone, nullptr, 0);
  const std::string dead = "." + std::string("p.wpaint.tmp-") + std::to_string(gone) + "-a1B2c3";
  const std::string alive = ".p.wpaint.tmp-" + std::to_string(::getppid()) + "-a1B2c3";
  const std::string deadVideo = ".film.mp4.tmp-" + std::to_string(gone) + "-XyZ123";
  const std::vector<std::string> kept = {alive, "p.wpaint", "notes.tmp-" + std::to_string(gone),
                                         ".hidden.tmp-" + std::to_string(gone) + "-short"};
  for (const std::string& name : kept) test::writeText(dir.file(name), "x");
  test::writeText(dir.file(dead), "half a painting");
  test::writeText(dir.file(deadVideo), "half a video");
  std::string error;
  ASSERT_TRUE(writeFileAtomically(dir.file("other.json"), "{}", error)) << error;
  std::set<std::string> names;
  for (const auto& e : std::filesystem::directory_iterator(dir.path()))
    names.insert(e.path().filename().string());
  std::set<std::string> expected(kept.begin(), kept.end());
  expected.insert("other.json");
  EXPECT_EQ(names, expected);
}

TEST(AtomicWrite, AFullDiskSaysSo) {
  const test::SmallDisk disk(16 * 1024);
  if (!disk.ok()) GTEST_SKIP() << disk.why();
  std::string error;
  EXPECT_FALSE(writeFileAtomically(disk.file("p.wpaint"), std::string(64 * 1024, 'x'), error));
  EXPECT_EQ(error, "cannot write " + disk.file("p.wpaint") +
                       ": the disk is full (no space left for it in " + disk.path().string() + ")");
  EXPECT_TRUE(std::filesystem::is_empty(disk.path()));
}

TEST(PaintingFile, RefusesToSaveNonFiniteWater) {
  test::TempDir dir;
  Document d;
  d.painting.water.add(Vec2(std::numeric_limits<double>::quiet_NaN(), 0), 0);
  std::string error;
  EXPECT_FALSE(saveDocument(dir.file("x.json"), d, error));
  EXPECT_NE(error.find("not finite"), std::string::npos);
  EXPECT_FALSE(std::filesystem::exists(dir.file("x.json")));
}

}  // namespace
}  // namespace wp
