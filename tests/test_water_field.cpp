// The renderer's CPU half (src/render/water_field.h): the surface it hands to the GL, on
// small fields whose answers can be worked out by hand.
#include "render/water_field.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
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

// Shading (WaterField::shade): the field 64x48 texels, the light above and towards +y
// (down the canvas) unless a test says otherwise.
struct Shaded {
  int red, r, g, b;  // shaded(): the signed height, the sheet's gain (85 is 1)
};

Shaded shadedAt(const WaterField& field, int x, int y) {
  const std::size_t t = (static_cast<std::size_t>(kH - 1 - y) * kW + x) * 4;
  const std::vector<std::uint8_t>& s = field.shaded();
  return {s[t], s[t + 1], s[t + 2], s[t + 3]};
}

void shade(WaterField& field, const SurfaceLook& look, BlockShade everywhere) {
  field.shade(look,
              std::vector<BlockShade>(static_cast<std::size_t>(kW / 4) * (kH / 4), everywhere));
}

SurfaceLook overhead() {
  SurfaceLook look;
  look.specular = 0;  // no highlight, so that the sheet seen is what is measured
  return look;
}

constexpr int kFullGain = 85;  // 1 over kSheetGainRange, as a byte

TEST(WaterField, BlocksNotShadedAreBareSheetInFullLight) {
  WaterField field;
  build(field, {{20.5f, 20.5f, 12, 1, 6}});
  shade(field, overhead(), BlockShade::None);
  for (int x : {0, 20, 63}) {
    const Shaded s = shadedAt(field, x, 20);
    EXPECT_EQ(s.red, 0) << x;
    EXPECT_EQ(s.r, kFullGain) << x;
    EXPECT_EQ(s.g, kFullGain) << x;
    EXPECT_EQ(s.b, kFullGain) << x;
  }
}

// Level clear water shows the sheet through it, less the share the surface mirrors, plus
// what it mirrors: the sky, added in linear light (water_shading.cpp, shadeBand). With no sky
// that is the sheet as it is but for the 2 % mirrored; under a sky it is brighter, the more
// so the darker the sheet, and never coloured. Towards the rim away from the light the
// surface darkens, and the rim facing the light mirrors the bright window.
TEST(WaterField, ClearWaterShowsTheSheetThroughItAndAddsNoColour) {
  WaterField field;
  build(field, {{24.5f, 24.5f, 16, 1, 6}});
  SurfaceLook look = overhead();
  look.sheet[0] = look.sheet[1] = look.sheet[2] = 0.5f;  // a mid-grey sheet
  shade(field, look, BlockShade::Water);
  const Shaded dark = shadedAt(field, 24, 24);
  EXPECT_NEAR(dark.g, (1 - kMirrorDown) * kFullGain, 1) << "no sky: the sheet, less its mirror";
  look.sky = 5;
  shade(field, look, BlockShade::Water);
  const Shaded top = shadedAt(field, 24, 24);
  EXPECT_EQ(top.red, at(field, 24, 24).height) << "the signed height as the field's";
  EXPECT_GT(top.red, 128);
  const float seen = 0.5f * (1 - kMirrorDown);
  const float veiled = std::sqrt(seen * seen + kMirrorDown * look.sky) / 0.5f;
  EXPECT_NEAR(top.g, veiled * kFullGain, 1.5) << "the sky mirrored over the level top";
  EXPECT_GT(top.g, 1.15 * kFullGain);
  EXPECT_EQ(top.r, top.g);
  EXPECT_EQ(top.b, top.g);
  // The same sky over a white sheet: a faint sheen.
  SurfaceLook white = look;
  white.sheet[0] = white.sheet[1] = white.sheet[2] = 0.95f;
  shade(field, white, BlockShade::Water);
  EXPECT_GT(shadedAt(field, 24, 24).g, kFullGain);
  EXPECT_LT(shadedAt(field, 24, 24).g, 1.08 * kFullGain);
  shade(field, look, BlockShade::Water);
  // Along y: towards the light (+y) and away from it (−y).
  int darkestAway = 255, darkestLit = 255, brightestAway = 0, brightestLit = 0;
  for (int y = 24; y < kH && shadedAt(field, 24, y).red > 128; ++y) {
    darkestLit = std::min(darkestLit, shadedAt(field, 24, y).g);
    brightestLit = std::max(brightestLit, shadedAt(field, 24, y).g);
  }
  for (int y = 24; y >= 0 && shadedAt(field, 24, y).red > 128; --y) {
    darkestAway = std::min(darkestAway, shadedAt(field, 24, y).g);
    brightestAway = std::max(brightestAway, shadedAt(field, 24, y).g);
  }
  EXPECT_LT(darkestAway, 0.6 * kFullGain) << "the dark band away from the light";
  EXPECT_LT(darkestAway, darkestLit);
  EXPECT_GT(brightestLit, 1.15 * kFullGain) << "the sky mirrored on the rim facing the light";
  EXPECT_GT(brightestLit, brightestAway);
  // Tinted water takes the tint's colour, the deeper the more (under no sky, which would
  // add its own light over the tint).
  SurfaceLook ink = look;
  ink.sky = 0;
  ink.tint[1] = ink.tint[2] = 0.3f;
  ink.tintStrength = 1;
  shade(field, ink, BlockShade::Water);
  const Shaded inked = shadedAt(field, 24, 24);
  EXPECT_EQ(inked.r, dark.r) << "a tint of full red keeps red";
  EXPECT_LT(inked.g, 0.45 * dark.g);
  EXPECT_EQ(inked.g, inked.b);
}

// The highlight, on: a level surface shows none of it (the sheet as it is), a dome shows it
// on the side towards the light, as one bright spot.
TEST(WaterField, LevelWaterShowsNoHighlightADomeOneTowardsTheLight) {
  WaterField field;
  build(field, {{24.5f, 24.5f, 16, 1, 6}});
  SurfaceLook look;  // the highlight on; the light up the canvas (−y) and above
  const float lx = 0, ly = -0.6f, lz = 0.8f, hn = std::hypot(lx, ly, lz + 1);
  look.lightFlatX = 0;
  look.lightFlatY = -1;
  look.halfway[0] = lx / hn;
  look.halfway[1] = ly / hn;
  look.halfway[2] = (lz + 1) / hn;
  shade(field, look, BlockShade::Water);
  EXPECT_LE(shadedAt(field, 24, 24).g, 1.02 * kFullGain) << "level top";
  int brightest = 0, at = 0;
  for (int y = 0; y < kH; ++y)
    if (shadedAt(field, 24, y).red > 128 && shadedAt(field, 24, y).g > brightest) {
      brightest = shadedAt(field, 24, y).g;
      at = y;
    }
  EXPECT_GT(brightest, 1.5 * kFullGain);
  EXPECT_LT(at, 24) << "towards the light, up the canvas";
}

// The shadow falls away from the light: the light towards +x (the water shading a point
// lies `shift` texels towards it), so the sheet left of the drop is darker, right of it lit.
TEST(WaterField, TheShadowFallsAwayFromTheLight) {
  WaterField field;
  build(field, {{32.5f, 24.5f, 8, 1, 6}});
  SurfaceLook look = overhead();
  look.shiftX = 5;
  shade(field, look, BlockShade::Water);
  int left = 0, right = 0;  // the first dry texel either side of the drop
  for (int x = 32; x > 0 && !left; --x)
    if (shadedAt(field, x, 24).red <= 128) left = x;
  for (int x = 32; x < kW && !right; ++x)
    if (shadedAt(field, x, 24).red <= 128) right = x;
  EXPECT_LT(shadedAt(field, left - 1, 24).g, kFullGain - 10) << "in the shadow";
  EXPECT_EQ(shadedAt(field, right + 1, 24).g, kFullGain) << "in full light";
  EXPECT_EQ(shadedAt(field, 2, 24).g, kFullGain) << "far from the water";
  // Where only a shadow can fall, the shadow alone, with no height.
  shade(field, look, BlockShade::ShadowOnly);
  EXPECT_EQ(shadedAt(field, left - 1, 24).red, 0);
  EXPECT_LT(shadedAt(field, left - 1, 24).g, kFullGain - 10);
}

}  // namespace
}  // namespace wp
