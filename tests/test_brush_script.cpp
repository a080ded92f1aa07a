#include "io/brush_script.h"

#include <gtest/gtest.h>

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
      {R"({"samples": [{"step": 0, "x": 1, "y": 2, "radius": 0, "mode": "erase"}]})",
       "radius: must be greater than 0"},
      {R"({"samples": [{"step": 0, "x": 1e300, "y": 2, "radius": 1, "mode": "push"}]})",
       "at most 1e9"},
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
