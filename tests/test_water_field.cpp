// The renderer's CPU half (src/render/water_field.h): the surface it hands to the GL, on
// small fields whose answers can be worked out by hand.
#include "render/water_field.h"

#include <gtest/gtest.h>

#include <vector>

namespace wp {
namespace {

constexpr int kW = 64, kH = 48;
constexpr float kCap = 6.0f;

struct Texel {
  int height, slopeX;  // the encoded bytes (water_field.h)
};

// The texel under canvas point (x, y) with the identity mapping (one texel per unit).
Texel at(const WaterField& field, int x, int y) {
  const std::size_t t = (static_cast<std::size_t>(kH - 1 - y) * kW + x) * 4;
  return {field.surface()[t], field.surface()[t + 2]};
}

void build(WaterField& field, const std::vector<FieldSplat>& splats) {
  field.resize(kW, kH);
  field.build(splats, FieldMapping{}, kCap);
}

TEST(WaterField, ALoneDropIsWaterAtItsCentreAndSheetFarFromIt) {
  WaterField field;
  build(field, {{20.5f, 20.5f, 8, 1, 3}});
  EXPECT_GT(at(field, 20, 20).height, 128) << "above the sheet";
  EXPECT_EQ(at(field, 50, 40).height, 0) << "no water at all: minus the cap";
  EXPECT_EQ(at(field, 20, 20).slopeX, 128) << "flat at its top";
  // Its 4x4 block holds water; one far away does not.
  const int bw = kW / 4;
  EXPECT_EQ(field.wetBlocks()[static_cast<std::size_t>((kH - 1 - 20) / 4) * bw + 20 / 4], 1);
  EXPECT_EQ(field.wetBlocks()[static_cast<std::size_t>((kH - 1 - 40) / 4) * bw + 50 / 4], 0);
}

// Two drops that overlap are one surface: the height between them never dips to the
// sheet, and rises smoothly from the left drop's top to the neck and on to the right's
// (no line is drawn where they meet); two far apart have dry sheet between them.
TEST(WaterField, TwoDropsThatOverlapAreOneSurface) {
  WaterField field;
  build(field, {{24.5f, 24.5f, 10, 1, 3}, {36.5f, 24.5f, 10, 1, 3}});
  for (int x = 24; x <= 36; ++x) EXPECT_GT(at(field, x, 24).height, 128) << x;
  EXPECT_EQ(at(field, 30, 24).slopeX, 128) << "the neck is level midway";
  build(field, {{14.5f, 24.5f, 6, 1, 3}, {44.5f, 24.5f, 6, 1, 3}});
  EXPECT_LT(at(field, 29, 24).height, 128) << "dry sheet between drops that do not meet";
}

// The field keeps what it wrote last time to clear only that: whatever came before, a
// frame gives the same surface as in a new field. Rows of both bands (one per thread).
TEST(WaterField, AFrameDoesNotDependOnTheFramesBefore) {
  const std::vector<FieldSplat> first = {
      {10.5f, 5.5f, 6, 1, 3}, {30.5f, 40.5f, 9, 1, 4}, {33.5f, 42.5f, 9, 0.5f, 6}};
  const std::vector<FieldSplat> other = {{50.5f, 20.5f, 20, 1, 5}, {12.5f, 30.5f, 4, 1, 2}};
  WaterField fresh;
  build(fresh, first);
  WaterField reused;
  build(reused, other);
  build(reused, first);
  EXPECT_EQ(reused.surface(), fresh.surface());
  EXPECT_EQ(reused.wetBlocks(), fresh.wetBlocks());
}

TEST(WaterField, MoreWaterSpreadsFurther) {
  WaterField small, large;
  build(small, {{32.5f, 24.5f, 5, 1, 2}});
  build(large, {{32.5f, 24.5f, 12, 1, 4}});
  int wetSmall = 0, wetLarge = 0;
  for (int x = 0; x < kW; ++x) {
    wetSmall += at(small, x, 24).height > 128;
    wetLarge += at(large, x, 24).height > 128;
  }
  EXPECT_GT(wetSmall, 2);
  EXPECT_GT(wetLarge, 2 * wetSmall);
}

}  // namespace
}  // namespace wp
