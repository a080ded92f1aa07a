#include "io/brush_script.h"

#include "model/ink.h"

#include <gtest/gtest.h>

#include <cmath>

namespace wp {
namespace {

TEST(BrushScript, SamplesGroupByStepInListOrder) {
  BrushScript s;
  std::string error;
  ASSERT_TRUE(parseBrushScript(R"({"samples": [
      {"step": 2, "x": 1, "y": 2, "radius": 3, "mode": "push"},
      {"step": 0, "x": 4, "y": 5, "mode": "paint"},
      {"step": 2, "x": 6, "y": 7, "radius": 8, "mode": "erase"}]})",
                               s, error))
      << error;
  EXPECT_EQ(s.size(), 3u);
  EXPECT_EQ(s.at(0).size(), 1u);
  EXPECT_EQ(s.at(1).size(), 0u);
  ASSERT_EQ(s.at(2).size(), 2u);
  EXPECT_EQ(s.at(2)[0].mode, BrushMode::Push);
  EXPECT_EQ(s.at(2)[1].mode, BrushMode::Erase);
  EXPECT_EQ(s.at(2)[1].center, Vec2(6, 7));
}

// A paint sample releases one particle at its centre: its radius, when given, is ignored
// (0 and negative included, as the README says), but it must still be a number.
TEST(BrushScript, PaintSamplesIgnoreTheirRadius) {
  BrushScript s;
  std::string error;
  ASSERT_TRUE(parseBrushScript(R"({"samples": [
      {"step": 0, "x": 4, "y": 5, "radius": 0, "mode": "paint"},
      {"step": 0, "x": 6, "y": 5, "radius": -3, "mode": "paint"},
      {"step": 0, "x": 8, "y": 5, "mode": "paint"}]})",
                               s, error))
      << error;
  ASSERT_EQ(s.at(0).size(), 3u);
  EXPECT_EQ(s.at(0)[0].radius, s.at(0)[2].radius);
  EXPECT_EQ(s.at(0)[1].radius, s.at(0)[2].radius);
  EXPECT_FALSE(parseBrushScript(
      R"({"samples": [{"step": 0, "x": 4, "y": 5, "radius": "big", "mode": "paint"}]})", s, error));
  EXPECT_NE(error.find("samples[0].radius"), std::string::npos) << error;
}

// The needle, the dropper and symmetry in a script: a pull with its motion, a drop of n
// particles as n paint samples on the lattice, every sample at its symmetric positions.
TEST(BrushScript, PullsDropsAndSymmetry) {
  BrushScript s;
  std::string error;
  ASSERT_TRUE(parseBrushScript(R"({"samples": [
      {"step": 0, "x": 10, "y": 20, "radius": 6, "mode": "pull", "dx": 3, "dy": -1},
      {"step": 1, "x": 50, "y": 50, "mode": "drop", "particles": 13, "spacing": 2}]})",
                               s, error))
      << error;
  ASSERT_EQ(s.at(0).size(), 1u);
  EXPECT_EQ(s.at(0)[0].mode, BrushMode::Pull);
  EXPECT_EQ(s.at(0)[0].motion, Vec2(3, -1));
  ASSERT_EQ(s.at(1).size(), 13u);
  const std::vector<Vec2> points = discPoints(Vec2(50, 50), 13, dropRadius(13, 2));
  for (std::size_t i = 0; i < 13; ++i) {
    EXPECT_EQ(s.at(1)[i].mode, BrushMode::Paint);
    EXPECT_EQ(s.at(1)[i].center, points[i]);
  }
  ASSERT_TRUE(parseBrushScript(R"({"symmetry": {"kind": "radial", "folds": 6, "center": [0, 0]},
      "samples": [{"step": 0, "x": 10, "y": 0, "mode": "paint"}]})",
                               s, error))
      << error;
  ASSERT_EQ(s.at(0).size(), 6u);
  EXPECT_NEAR(s.at(0)[1].center.x(), 5, 1e-12);
  EXPECT_NEAR(s.at(0)[1].center.y(), 10 * std::sin(3.14159265358979323846 / 3), 1e-12);
  ASSERT_TRUE(parseBrushScript(R"({"symmetry": {"kind": "mirror", "axes": "both", "center": [0, 0]},
      "samples": [{"step": 0, "x": 10, "y": 5, "radius": 4, "mode": "push"}]})",
                               s, error))
      << error;
  ASSERT_EQ(s.at(0).size(), 4u);
  EXPECT_EQ(s.at(0)[3].center, Vec2(-10, -5));
}

TEST(BrushScript, PaintAndDropsTakeAColour) {
  BrushScript s;
  std::string error;
  ASSERT_TRUE(parseBrushScript(R"({"samples": [
      {"step": 0, "x": 10, "y": 20, "mode": "paint", "color": "#2060c0"},
      {"step": 1, "x": 50, "y": 50, "mode": "drop", "particles": 5, "color": "#F0D020"},
      {"step": 2, "x": 10, "y": 20, "mode": "paint"}]})",
                               s, error))
      << error;
  const Pigment blue = inkOfColour(*parseHexColour("#2060C0"));
  ASSERT_EQ(s.at(0).size(), 1u);
  EXPECT_TRUE((s.at(0)[0].pigment == blue).all());
  ASSERT_EQ(s.at(1).size(), 5u);
  for (const BrushSample& b : s.at(1))
    EXPECT_TRUE((b.pigment == inkOfColour(*parseHexColour("#f0d020"))).all());
  EXPECT_TRUE(isClear(s.at(2)[0].pigment));
}

// The card's tilt from a step on; the last one given for a step is the one that holds.
TEST(BrushScript, TiltSamplesSetTheTiltFromTheirStep) {
  BrushScript s;
  std::string error;
  ASSERT_TRUE(parseBrushScript(R"({"samples": [
      {"step": 40, "mode": "tilt", "angle": 10, "direction": 0},
      {"step": 5, "mode": "tilt", "angle": 30, "direction": 90},
      {"step": 5, "x": 1, "y": 2, "mode": "paint"},
      {"step": 40, "mode": "tilt", "angle": 0, "direction": 45}]})",
                               s, error))
      << error;
  EXPECT_EQ(s.tiltAt(0), nullptr);
  ASSERT_NE(s.tiltAt(5), nullptr);
  EXPECT_EQ(s.tiltAt(5)->angle, 30);
  EXPECT_EQ(s.tiltAt(5)->direction, 90);
  EXPECT_EQ(s.at(5).size(), 1u) << "a tilt is no brush";
  ASSERT_NE(s.tiltAt(40), nullptr);
  EXPECT_EQ(s.tiltAt(40)->angle, 0);
  EXPECT_EQ(s.tiltAt(40)->direction, 45);
}

TEST(BrushScript, BadScriptsSayWhatAndWhere) {
  const std::pair<const char*, const char*> cases[] = {
      {"[", "not valid JSON"},
      {"{}", "samples: missing"},
      {R"({"samples": 3})", "samples: must be an array"},
      {R"({"samples": [{"x": 1, "y": 2, "radius": 3, "mode": "push"}]})",
       "samples[0].step: missing"},
      {R"({"samples": [{"step": -1, "x": 1, "y": 2, "radius": 3, "mode": "push"}]})",
       "samples[0].step: -1 is out of range"},
      {R"({"samples": [{"step": 0.5, "x": 1, "y": 2, "radius": 3, "mode": "push"}]})",
       "samples[0].step: must be a whole number"},
      {R"({"samples": [{"step": 0, "x": "1", "y": 2, "radius": 3, "mode": "push"}]})",
       "samples[0].x: must be a number, not string"},
      {R"({"samples": [{"step": 0, "x": 1, "y": 2, "radius": 3, "mode": "smudge"}]})",
       "unknown mode \"smudge\""},
      {R"({"samples": [{"step": 0, "x": 1, "y": 2, "mode": "push"}]})",
       "samples[0].radius: missing"},
      {R"({"samples": [{"step": 0, "mode": "tilt", "angle": 61, "direction": 90}]})",
       "samples[0].angle: must be from 0 to 60 degrees"},
      {R"({"samples": [{"step": 0, "mode": "tilt", "angle": -0.5, "direction": 90}]})",
       "samples[0].angle: must be from 0 to 60 degrees"},
      // JSON has no NaN and no infinity: too large a number is refused as it is read.
      {R"({"samples": [{"step": 0, "mode": "tilt", "angle": 1e999, "direction": 90}]})",
       "number overflow"},
      {R"({"samples": [{"step": 0, "mode": "tilt", "direction": 90}]})",
       "samples[0].angle: missing"},
      {R"({"samples": [{"step": 0, "mode": "tilt", "angle": 30}]})",
       "samples[0].direction: missing"},
      {R"({"samples": [{"step": 0, "mode": "tilt", "angle": 30, "direction": "north"}]})",
       "samples[0].direction: must be a number, not string"},
      {R"({"samples": [{"step": 0, "x": 1, "y": 2, "radius": 0, "mode": "erase"}]})",
       "radius: must be greater than 0"},
      {R"({"samples": [{"step": 0, "x": 1e300, "y": 2, "radius": 1, "mode": "push"}]})",
       "at most 1e9"},
      {R"({"samples": [{"step": 0, "x": 1, "y": 2, "mode": "drop", "particles": 0}]})",
       "samples[0].particles: 0 is out of range"},
      {R"({"samples": [{"step": 0, "x": 1, "y": 2, "mode": "drop", "particles": 5001}]})",
       "samples[0].particles: 5001 is out of range"},
      {R"({"samples": [{"step": 0, "x": 1, "y": 2, "mode": "drop"}]})",
       "samples[0].particles: missing"},
      {R"({"samples": [{"step": 0, "x": 1, "y": 2, "radius": 5, "mode": "pull", "dy": 1}]})",
       "samples[0].dx: missing"},
      {R"({"samples": [{"step": 0, "x": 1, "y": 2, "mode": "paint", "color": "blue"}]})",
       "samples[0].color: must be a colour written \"#RRGGBB\""},
      {R"({"samples": [{"step": 0, "x": 1, "y": 2, "mode": "paint", "color": "#12345"}]})",
       "samples[0].color: must be a colour"},
      {R"({"samples": [{"step": 0, "x": 1, "y": 2, "mode": "drop", "particles": 3, "color": 255}]})",
       "samples[0].color: must be a colour"},
      {R"({"samples": [{"step": 0, "x": 1, "y": 2, "radius": 4, "mode": "push", "color": "#FF0000"}]})",
       "samples[0].color: only paint and drop samples lay water of a colour"},
      {R"({"samples": [], "symmetry": {"kind": "spiral", "center": [0, 0]}})",
       "symmetry.kind: unknown symmetry \"spiral\""},
      {R"({"samples": [], "symmetry": {"kind": "radial", "folds": 1, "center": [0, 0]}})",
       "symmetry.folds: 1 is out of range"},
      {R"({"samples": [], "symmetry": {"kind": "radial", "folds": 13, "center": [0, 0]}})",
       "symmetry.folds: 13 is out of range"},
      {R"({"samples": [], "symmetry": {"kind": "mirror", "axes": "diagonal", "center": [0, 0]}})",
       "symmetry.axes: unknown axes"},
      {R"({"samples": [], "symmetry": {"kind": "mirror", "axes": "both"}})",
       "symmetry.center: missing"},
  };
  for (const auto& [text, expected] : cases) {
    BrushScript s;
    s.add(9, BrushSample{});
    std::string error;
    EXPECT_FALSE(parseBrushScript(text, s, error)) << text;
    EXPECT_NE(error.find(expected), std::string::npos) << text << " gave: " << error;
    EXPECT_EQ(s.size(), 1u) << "a failed parse must leave the script untouched";
  }
}

}  // namespace
}  // namespace wp
