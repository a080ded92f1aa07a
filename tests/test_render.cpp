// The droplet renderer through a real offscreen GL context (Mesa llvmpipe via SDL's
// offscreen driver): pixels of small known paintings, the shader fallback, determinism,
// and `waterpaint-cli render` as a user runs it.
#include "io/painting_file.h"
#include "io/picture.h"
#include "model/ink.h"
#include "render/looks.h"
#include "render/offscreen_gl.h"
#include "render/render_image.h"
#include "render/water_field.h"
#include "render/water_renderer.h"
#include "render_scenes.h"
#include "test_util.h"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <array>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <memory>
#include <random>
#include <thread>

namespace wp {
namespace {

using test::addDrop;
using test::runCli;
using test::TempDir;

constexpr int kW = 200, kH = 150;

class Render : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string error;
    ASSERT_TRUE(context_.create(error)) << error;
  }
  OffscreenGl context_;
};

Document smallPainting() {
  Document d;
  d.painting.canvas = {kW, kH};
  return d;
}

// Clear water on a level top is the sheet as it is, so the tests that look for water at
// every pixel of it tint it strongly: then every pixel of water differs from the sheet.
Document tintedPainting() {
  Document d = smallPainting();
  d.render.tint = {0.2f, 0.5f, 1.0f};
  d.render.tintStrength = 1;
  return d;
}

Image render(WaterRenderer& renderer, const Document& doc) {
  Image image;
  std::string error;
  EXPECT_TRUE(renderToImage(renderer, doc, kW, kH, image, error)) << error;
  return image;
}

int difference(const Image& a, const Image& b, int x, int y) {
  const std::size_t i = (static_cast<std::size_t>(y) * a.width + x) * 4;
  int d = 0;
  for (int c = 0; c < 3; ++c) d = std::max(d, std::abs(int(a.rgba[i + c]) - int(b.rgba[i + c])));
  return d;
}

// The sum of a pixel's red, green and blue.
int brightness(const Image& image, int x, int y) {
  const std::size_t i = (static_cast<std::size_t>(y) * image.width + x) * 4;
  return int(image.rgba[i]) + int(image.rgba[i + 1]) + int(image.rgba[i + 2]);
}

// Pixels that differ from `sheet` by more than a few levels.
int changedPixels(const Image& image, const Image& sheet) {
  int count = 0;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) count += difference(image, sheet, x, y) > 12;
  return count;
}

TEST_F(Render, WaterWhereTheDropIsSheetFarFromIt) {
  WaterRenderer renderer;
  ASSERT_EQ(renderer.path(), RenderPath::Water) << renderer.shaderLog();
  const Document empty = smallPainting();
  Document doc = empty;
  addDrop(doc.painting.water, 60, 75, 20, 0);
  const Image sheet = render(renderer, empty), water = render(renderer, doc);
  ASSERT_EQ(water.width, kW);
  ASSERT_EQ(water.height, kH);
  // The drop's rim (a few units from its centre) is shaded: dark edge, highlight, tint.
  int shaded = 0;
  for (int x = 45; x <= 75; ++x) shaded += difference(water, sheet, x, 75) > 12;
  EXPECT_GT(shaded, 5);
  // Far away (and away from the shadow, which falls down and right), untouched sheet.
  EXPECT_EQ(difference(water, sheet, 170, 20), 0);
  EXPECT_EQ(difference(water, sheet, 10, 140), 0);
  // The sheet is its colour, give or take the grain.
  const std::size_t far = (20u * kW + 170u) * 4;
  EXPECT_NEAR(sheet.rgba[far + 0], 255 * empty.sheet.color.r, 20);
  EXPECT_NEAR(sheet.rgba[far + 2], 255 * empty.sheet.color.b, 20);
}

// Paintings as the method leaves them, at the default settings (shadow included) but a
// strong tint: the pixel under every particle shows water, and every pixel farther than
// 2·d1 from all particles is the bare sheet, exactly.
TEST_F(Render, WaterUnderEveryParticleBareSheetFarFromAll) {
  WaterRenderer renderer;
  const Document empty = tintedPainting();
  const Image sheet = render(renderer, empty);
  const double far = 2 * empty.painting.params.firstActionDistance;
  std::vector<std::pair<const char*, Particles>> scenes;
  scenes.emplace_back("beaded drops", test::beadedWater(150, kW, kH, 5));
  Particles line;  // a line of water, particles L2 apart, wavy
  for (int k = 0; k < 40; ++k) line.add(Vec2(40 + 3 * k, 75 + 8 * std::sin(k * 0.3)), 0);
  scenes.emplace_back("a line", line);
  Particles lattice;  // a spread region on a lattice just under d2 apart
  for (int i = 0; i < 12; ++i)
    for (int j = 0; j < 12; ++j) lattice.add(Vec2(65 + 5.9 * i, 40 + 5.9 * j), 0);
  scenes.emplace_back("a lattice", lattice);
  Particles single;  // lone particles, each a region of its own
  for (int k = 0; k < 12; ++k) single.add(Vec2(30 + 13 * k, 40 + 70 * (k % 2)), k);
  scenes.emplace_back("lone particles", single);
  Particles drop;
  addDrop(drop, 100, 75, 40, 0);
  scenes.emplace_back("a drop of 40", drop);
  for (const auto& [name, water] : scenes) {
    Document doc = empty;
    doc.painting.water = water;
    const Image image = render(renderer, doc);
    int dryUnder = 0, wetFar = 0;
    for (const Vec2& p : water.position) {
      const int x = static_cast<int>(p.x()), y = static_cast<int>(p.y());
      if (x >= 0 && y >= 0 && x < kW && y < kH) dryUnder += difference(image, sheet, x, y) <= 12;
    }
    for (int y = 0; y < kH; ++y)
      for (int x = 0; x < kW; ++x) {
        double nearest = 1e9;
        for (const Vec2& p : water.position)
          nearest = std::min(nearest, (p - Vec2(x + 0.5, y + 0.5)).norm());
        wetFar += nearest > far && difference(image, sheet, x, y) != 0;
      }
    EXPECT_EQ(dryUnder, 0) << name;
    EXPECT_EQ(wetFar, 0) << name;
  }
}

// Two small drops 3·d1 apart have the bare sheet between them.
TEST_F(Render, TwoSmallDropsApartHaveBareSheetBetween) {
  WaterRenderer renderer;
  Document doc = tintedPainting();
  const Image sheet = render(renderer, doc);
  const double gap = 3 * doc.painting.params.firstActionDistance;
  addDrop(doc.painting.water, 100 - gap / 2, 75, 4, 0);
  addDrop(doc.painting.water, 100 + gap / 2, 75, 4, 1);
  const Image image = render(renderer, doc);
  EXPECT_GT(difference(image, sheet, static_cast<int>(100 - gap / 2), 75), 12);
  for (int x = 95; x <= 105; ++x) EXPECT_EQ(difference(image, sheet, x, 75), 0) << x;
}

// A region of 400 particles spread on a lattice, at spacings from L2 to just under d2, is
// water throughout its outline, without a hole, and its outline lies a particle radius
// or so outside its outer particles: water 1 rp out, bare sheet 4 rp out.
TEST_F(Render, ASpreadRegionHasNoHoleAndItsOutlineHugsIt) {
  WaterRenderer renderer;
  Document doc = tintedPainting();
  doc.render.shadow = 0;
  const Image sheet = render(renderer, doc);
  const double rp = doc.painting.params.particleRadius;
  for (double spacing : {3.0, 4.5, 5.9}) {
    Document d = doc;
    const double x0 = 100 - 9.5 * spacing, y0 = 75 - 9.5 * spacing;
    for (int i = 0; i < 20; ++i)
      for (int j = 0; j < 20; ++j)
        d.painting.water.add(Vec2(x0 + spacing * i, y0 + spacing * j), 0);
    const Image image = render(renderer, d);
    const double x1 = x0 + 19 * spacing, y1 = y0 + 19 * spacing;
    int holes = 0;
    for (int y = static_cast<int>(std::ceil(y0)); y <= static_cast<int>(y1); ++y)
      for (int x = static_cast<int>(std::ceil(x0)); x <= static_cast<int>(x1); ++x)
        if (x >= 0 && y >= 0 && x < kW && y < kH) holes += difference(image, sheet, x, y) <= 12;
    EXPECT_EQ(holes, 0) << "spacing " << spacing;
    if (x0 - 4 * rp >= 0) {
      EXPECT_GT(difference(image, sheet, static_cast<int>(x0 - rp), 75), 12) << spacing;
      EXPECT_EQ(difference(image, sheet, static_cast<int>(x0 - 4 * rp) - 1, 75), 0) << spacing;
    }
  }
}

TEST_F(Render, AContractedDropOfFortyCoversMoreThanOneOfTen) {
  WaterRenderer renderer;
  Document doc = tintedPainting();
  doc.render.shadow = 0;
  const Image sheet = render(renderer, doc);
  Document ten = doc, forty = doc;
  addDrop(ten.painting.water, 100, 75, 10, 0);
  addDrop(forty.painting.water, 100, 75, 40, 0);
  const int small = changedPixels(render(renderer, ten), sheet);
  const int large = changedPixels(render(renderer, forty), sheet);
  EXPECT_GT(small, 50);
  EXPECT_GT(large, 3 * small) << "four times the water, about four times the area";
  EXPECT_LT(large, 5 * small);
}

TEST_F(Render, MoreWaterMakesALargerDrop) {
  WaterRenderer renderer;
  Document doc = tintedPainting();
  doc.render.shadow = 0;  // count the water, not its shadow
  const Image sheet = render(renderer, doc);
  int covered[3] = {};
  const int counts[3] = {4, 16, 64};
  for (int k = 0; k < 3; ++k) {
    Document d = doc;
    // All within 1.5 units of the centre, as the method leaves a drop: only the amount
    // of water differs.
    addDrop(d.painting.water, 100, 75, counts[k], 0);
    covered[k] = changedPixels(render(renderer, d), sheet);
  }
  EXPECT_GT(covered[1], covered[0] * 2);
  EXPECT_GT(covered[2], covered[1] * 2);
}

// The passes after the field run on squares of screen tiles of several sizes: a pool that
// covers many of them must come out as one surface, with no seam or hole where two meet,
// up to the image's edges.
TEST_F(Render, APoolIsWaterThroughoutItsInterior) {
  WaterRenderer renderer;
  Document doc = tintedPainting();
  doc.render.shadow = 0;
  const Image sheet = render(renderer, doc);
  // Rows of particles 2 units apart, a region each (so each is drawn particle by
  // particle, as water just painted).
  // It runs past the bottom and right edges, where squares of tiles stick out.
  for (int row = 0; row <= 70; ++row)
    for (double x = 20; x <= 220; x += 2)
      doc.painting.water.add(Vec2(x, 25 + 2 * row), static_cast<RegionId>(row));
  const Image pool = render(renderer, doc);
  int dry = 0;
  for (int y = 35; y < kH; ++y)
    for (int x = 30; x < kW; ++x) dry += difference(pool, sheet, x, y) <= 12;
  EXPECT_EQ(dry, 0);
  EXPECT_EQ(difference(pool, sheet, 5, 5), 0) << "the corner far from it is dry";
}

// Water nearly everywhere is drawn in one pass over the whole frame, which reads the sheet
// itself (water.frag, WHOLE_FRAME): the sheet in a dry hole in the middle of it is the
// sheet, grain and all, as drawn with no water at all.
TEST_F(Render, TheSheetShowsThroughAHoleInWaterThatCoversTheFrame) {
  WaterRenderer renderer;
  Document doc = tintedPainting();
  doc.render.shadow = 0;
  const Image sheet = render(renderer, doc);
  for (double y = -10; y <= kH + 10; y += 2)
    for (double x = -10; x <= kW + 10; x += 2)
      if (std::abs(x - 100) > 25 || std::abs(y - 75) > 25)
        doc.painting.water.add(Vec2(x, y), static_cast<RegionId>(y + 10));
  const Image water = render(renderer, doc);
  EXPECT_GT(difference(water, sheet, 20, 20), 12) << "water around the hole";
  int off = 0;
  for (int y = 65; y < 85; ++y)
    for (int x = 90; x < 110; ++x) off += difference(water, sheet, x, y) > 2;
  EXPECT_EQ(off, 0);
}

TEST_F(Render, TwoDropsNotMergedReadAsTwo) {
  WaterRenderer renderer;
  Document doc = smallPainting();
  doc.render.shadow = 0;
  const Image sheet = render(renderer, doc);
  // Two drops of 12 particles (radius about 10 units) whose centres are 28 units apart.
  addDrop(doc.painting.water, 86, 75, 12, 0);
  addDrop(doc.painting.water, 114, 75, 12, 1);
  const Image water = render(renderer, doc);
  EXPECT_EQ(difference(water, sheet, 100, 75), 0) << "the gap between them is dry";
  EXPECT_GT(changedPixels(water, sheet), 200);
}

// Closer still, so that their water overlaps: one surface, as touching water is. Where the
// two meet there is water, and no darker line: the neck is as bright as the drops beside
// it. Two lines of water end to end are drawn exactly as one line of the same particles.
TEST_F(Render, TwoBodiesThatTouchAreOneSurface) {
  WaterRenderer renderer;
  Document doc = tintedPainting();
  doc.render.shadow = 0;
  const Image sheet = render(renderer, doc);
  // Radius about 12.6 units each (30 particles), centres 24 apart.
  addDrop(doc.painting.water, 88, 75, 30, 0);
  addDrop(doc.painting.water, 112, 75, 30, 1);
  const Image two = render(renderer, doc);
  EXPECT_GT(difference(two, sheet, 100, 75), 12) << "water where they meet";
  EXPECT_GE(brightness(two, 100, 75) + 15,
            std::min(brightness(two, 94, 75), brightness(two, 106, 75)))
      << "no dark line at the neck";

  Document lines = smallPainting();
  for (int k = 0; k < 20; ++k) lines.painting.water.add(Vec2(40 + 3 * k, 40), 0);
  for (int k = 0; k < 20; ++k) lines.painting.water.add(Vec2(100 + 3 * k, 40), 1);
  const Image apart = render(renderer, lines);
  for (RegionId& r : lines.painting.water.region) r = 0;
  EXPECT_EQ(apart.rgba, render(renderer, lines).rgba);
}

// The contact shadow darkens the sheet beside the drop on the side away from the light
// (down and right, by default), darkest where it touches the water and fading smoothly,
// with no step where the tiles of water and those of shadow alone meet; it nowhere
// lightens the sheet.
TEST_F(Render, TheContactShadowFallsAwayFromTheLight) {
  WaterRenderer renderer;
  Document doc = tintedPainting();
  const Image sheet = render(renderer, doc);
  addDrop(doc.painting.water, 90, 65, 80, 0);
  Document noShadow = doc;
  noShadow.render.shadow = 0;
  const Image shaded = render(renderer, doc), plain = render(renderer, noShadow);
  auto dry = [&](int x, int y) { return difference(plain, sheet, x, y) == 0; };
  auto dark = [&](int x, int y) { return brightness(plain, x, y) - brightness(shaded, x, y); };
  int away = 0, towards = 0, lighter = 0;
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) {
      if (!dry(x, y)) continue;  // water, or its edge
      lighter += dark(x, y) < -3;
      if (x > 90 && y > 65) away += std::max(dark(x, y), 0);
      if (x < 90 && y < 65) towards += std::max(dark(x, y), 0);
    }
  EXPECT_EQ(lighter, 0);
  EXPECT_GT(away, 4 * towards);
  // Out from the centre, down and right: the first dry pixel is in deep shadow, which
  // fades out over a few pixels, half of it at most from one pixel to the next.
  int rim = 0;
  while (!dry(90 + rim, 65 + rim)) ++rim;
  const int deepest = dark(90 + rim, 65 + rim);
  EXPECT_GT(deepest, 60);
  int last = deepest, fade = 0;
  for (int k = rim + 1; 90 + k < kW && 65 + k < kH && last > 0; ++k, ++fade) {
    const int d = dark(90 + k, 65 + k);
    EXPECT_LE(std::abs(d - last), deepest / 2)
        << "at " << k - rim << " pixels from the water: " << last << " then " << d;
    last = d;
  }
  EXPECT_EQ(last, 0) << "the shadow ends";
  EXPECT_GE(fade, 3);
}

// With WATERPAINT_RENDER_PICTURES set to a folder, the picture is written there as NAME.png
// (to look at; the tests check pixels).
void keep(const Image& image, const std::string& name) {
  if (const char* folder = std::getenv("WATERPAINT_RENDER_PICTURES")) {
    std::string error;
    EXPECT_TRUE(writePng(image, std::string(folder) + "/" + name + ".png", error)) << error;
  }
}

// The sky the water mirrors (docs/rendering.md, "Optics"). A drop's interior (out to 0.6 of
// its drawn radius) against the sheet just outside it (1.25 to 1.6 radii), by the mean of
// red, green and blue: what scripts/render-looks measures on the leaf scene and the photo.
double interiorOverSheet(const Image& image, double cx, double cy, double radius) {
  double inner = 0, ring = 0;
  int innerCount = 0, ringCount = 0;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const double d = std::hypot(x + 0.5 - cx, y + 0.5 - cy);
      const double v = brightness(image, x, y) / 3.0;
      if (d <= 0.6 * radius) {
        inner += v;
        ++innerCount;
      } else if (d >= 1.25 * radius && d <= 1.6 * radius) {
        ring += v;
        ++ringCount;
      }
    }
  return (inner / innerCount) / (ring / ringCount) - 1;
}

// Drops of 40 to 400 particles, one canvas unit a pixel, on `sheet`: the median of their
// interiors over the sheet beside them.
double medianDropBrightening(const Rgb& sheet) {
  constexpr int kWide = 560, kTall = 200;
  Document doc;
  doc.painting.canvas = {kWide, kTall};
  doc.sheet.color = sheet;
  doc.render.specular = 0;  // the highlight is a point of its own, not the sky's veil
  struct Spot {
    double x, y, r;
  };
  std::vector<Spot> spots;
  double x = 20;
  for (int n : {40, 70, 100, 150, 200, 300, 400}) {
    const double r = doc.render.dropSize * doc.painting.params.particleRadius * std::sqrt(n);
    spots.push_back({x + 1.7 * r, spots.size() % 2 ? 60.0 : 140.0, r});
    addDrop(doc.painting.water, spots.back().x, spots.back().y, n,
            static_cast<RegionId>(spots.size()));
    x += 1.9 * r;
  }
  WaterRenderer renderer;
  Image image;
  std::string error;
  EXPECT_TRUE(renderToImage(renderer, doc, kWide, kTall, image, error)) << error;
  keep(image, "drops-on-" + std::to_string(static_cast<int>(100 * sheet.g)));
  std::vector<double> over;
  for (const Spot& s : spots) over.push_back(interiorOverSheet(image, s.x, s.y, s.r));
  std::sort(over.begin(), over.end());
  return over[over.size() / 2];
}

// Under the default sky the same optics give bright domes on a leaf's green (the photo's
// drops: 20 % to 69 % brighter than the leaf by this measure, median 41 %) and a faint sheen
// on the default sheet, near white.
TEST_F(Render, DropsAreBrightDomesOnALeafAndAFaintSheenOnPaper) {
  const double green = medianDropBrightening({0.42f, 0.68f, 0.22f});
  EXPECT_GT(green, 0.20);
  EXPECT_LT(green, 0.55);
  const double paper = medianDropBrightening(SheetSettings{}.color);
  EXPECT_GT(paper, -0.03);
  EXPECT_LT(paper, 0.12);
  EXPECT_GT(green, 2 * paper) << "the darker the sheet, the more the sky shows";
}

// Seen small (zoom 0.5: drops of 1 to 4 particles are 2 to 5 pixels across), a drop is a
// dark edge on its far side and a glint, never a light blob: its darkest pixel at least 15
// levels below the sheet there, and over its whole area no lighter than the sheet.
TEST_F(Render, SmallDropsSeenSmallHaveADarkEdgeAndAreNoLightBlobs) {
  constexpr int kWide = 400, kTall = 200;
  Document doc;
  doc.painting.canvas = {kWide, kTall};
  struct Spot {
    double x, y, r;
  };
  std::vector<Spot> spots;
  RegionId region = 0;
  for (int n = 1; n <= 4; ++n)
    for (int k = 0; k < 6; ++k) {
      const double x = 30 + 60 * k + 7 * n, y = 30 + 40 * (n - 1) + 3 * k;
      addDrop(doc.painting.water, x, y, n, region++, 0.5, 7 + k);
      spots.push_back(
          {x, y, doc.render.dropSize * doc.painting.params.particleRadius * std::sqrt(n)});
    }
  WaterRenderer renderer;
  Image image, sheet;
  std::string error;
  ASSERT_TRUE(renderToImage(renderer, doc, kWide / 2, kTall / 2, image, error)) << error;
  Document bare = doc;
  bare.painting.water = Particles{};
  ASSERT_TRUE(renderToImage(renderer, bare, kWide / 2, kTall / 2, sheet, error)) << error;
  keep(image, "small-drops-at-half");
  for (const Spot& s : spots) {
    const double cx = s.x / 2, cy = s.y / 2, r = s.r / 2;  // pixels
    ASSERT_LE(2 * r, 5.0);
    int darkest = 255 * 3, sheetThere = 0, area = 0, sumDrop = 0, sumSheet = 0;
    for (int y = static_cast<int>(cy - 4); y <= static_cast<int>(cy + 4); ++y)
      for (int x = static_cast<int>(cx - 4); x <= static_cast<int>(cx + 4); ++x) {
        // The drop and its antialiased edge; a drop seen this small is drawn at least
        // kSmallestDropPixels in radius.
        if (std::hypot(x + 0.5 - cx, y + 0.5 - cy) > std::max(r, double{kSmallestDropPixels}) + 1)
          continue;
        const int b = brightness(image, x, y), b0 = brightness(sheet, x, y);
        if (b < darkest) {
          darkest = b;
          sheetThere = b0;
        }
        sumDrop += b;
        sumSheet += b0;
        ++area;
      }
    EXPECT_LE(darkest / 3.0, sheetThere / 3.0 - 15) << "a drop of " << s.r << " at " << s.x;
    EXPECT_LE(sumDrop, sumSheet) << "a drop of " << s.r << " at " << s.x << ", " << area
                                 << " pixels";
  }
}

TEST_F(Render, InterpolatesBetweenTheLastTwoSteps) {
  WaterRenderer renderer;
  Document doc = smallPainting();
  doc.render.shadow = 0;
  const Image sheet = render(renderer, doc);
  Particles before, after;
  addDrop(before, 40, 75, 16, 0);
  addDrop(after, 160, 75, 16, 0);
  RenderTarget target;
  std::string error;
  ASSERT_TRUE(target.create(kW, kH, error)) << error;
  const Document view = exportView(doc, kW, kH);
  target.bind();
  renderer.draw(before, after, 0.5f, view, kW, kH);
  Image halfway;
  target.read(halfway);
  // Halfway: water around x = 100, none where either state has it.
  int around = 0;
  for (int x = 85; x <= 115; ++x) around += difference(halfway, sheet, x, 75) > 12;
  EXPECT_GT(around, 3);
  EXPECT_EQ(difference(halfway, sheet, 40, 75), 0);
  EXPECT_EQ(difference(halfway, sheet, 160, 75), 0);
}

TEST_F(Render, ALargeDropCentredOffScreenStillShowsItsPart) {
  WaterRenderer renderer;
  Document doc = tintedPainting();
  doc.render.shadow = 0;
  // 800 particles: a drop of radius about 65 units, centred 50 units left of the image.
  addDrop(doc.painting.water, -50, 75, 800, 0);
  doc.view.zoom = 1;
  doc.view.centerX = kW / 2.0;
  doc.view.centerY = kH / 2.0;
  Document empty = doc;
  empty.painting.water.clear();
  RenderTarget target;
  std::string error;
  ASSERT_TRUE(target.create(kW, kH, error)) << error;
  Image sheet, water;
  target.bind();
  renderer.draw(empty.painting.water, empty.painting.water, 1, empty, kW, kH);
  target.read(sheet);
  target.bind();
  renderer.draw(doc.painting.water, doc.painting.water, 1, doc, kW, kH);
  target.read(water);
  EXPECT_GT(difference(water, sheet, 2, 75), 12);
  EXPECT_EQ(difference(water, sheet, 60, 75), 0);
}

TEST_F(Render, SamePaintingRendersIdentically) {
  Document doc = smallPainting();
  doc.painting.water = test::beadedWater(400, kW, kH, 11);
  WaterRenderer first;
  const Image a = render(first, doc), b = render(first, doc);
  WaterRenderer second;
  const Image c = render(second, doc);
  EXPECT_EQ(a.rgba, b.rgba);
  EXPECT_EQ(a.rgba, c.rgba);
}

// A pan of whole pixels moves the sheet drawn already and draws only the strips it uncovers
// (SheetCache::draw in sheet_cache.cpp), so a frame of a pan is not quite what a fresh renderer
// draws at the same view: the pixels kept were drawn for another centre, and where the
// canvas point, interpolated in float, rounds the other way, the grain differs by a level.
// At zooms and centres that are no round binary numbers, zoomed in (the grain bilinear) and
// out (trilinear), with the grain at its strongest: a few pixels in ten thousand differ, by
// at most 2 levels (measured at 1280x800: at most 356 of 1,024,000 pixels of a frame); the
// first frame at rest draws the sheet whole again, and is the fresh renderer's byte for
// byte. A pan of part of a pixel, or a new zoom, draws the sheet whole.
TEST_F(Render, APannedFrameIsWithinTwoLevelsOfOneDrawnAfreshAndAtRestTheSame) {
  for (const double zoom : {1.37, 0.61}) {
    SCOPED_TRACE(testing::Message() << "zoom " << zoom);
    Document doc = smallPainting();
    doc.painting.water = test::beadedWater(400, kW, kH, 5);
    doc.sheet.texture = 1;  // the grain at its strongest: a sheet pixel out of place shows
    doc.view.zoom = zoom;
    doc.view.centerX = 93.3;
    doc.view.centerY = 71.9;
    RenderTarget target;
    std::string error;
    ASSERT_TRUE(target.create(kW, kH, error)) << error;
    auto draw = [&](WaterRenderer& renderer) {
      target.bind();
      renderer.draw(doc.painting.water, doc.painting.water, 1, doc, kW, kH);
      Image image;
      target.read(image);
      return image;
    };
    auto drawAfresh = [&] {
      WaterRenderer fresh;
      return draw(fresh);
    };
    const std::size_t whole = static_cast<std::size_t>(kW) * kH;
    WaterRenderer panned;
    draw(panned);
    EXPECT_EQ(panned.sheetPixelsDrawn(), whole);
    // Every way (each sign of each axis, and none on one), a pixel at a time, and far (a
    // sixth of the frame's height).
    const int pans[][2] = {{3, 0},   {0, -5}, {-7, 2}, {1, 1},   {1, 1}, {-40, 25},
                           {12, -9}, {-4, 0}, {0, 6},  {-2, -3}, {2, 3}};
    for (const auto& [dx, dy] : pans) {
      SCOPED_TRACE(testing::Message() << "pan " << dx << ", " << dy);
      doc.view.centerX += dx / doc.view.zoom;
      doc.view.centerY += dy / doc.view.zoom;
      const Image moved = draw(panned);
      EXPECT_EQ(panned.sheetPixelsDrawn(),
                static_cast<std::size_t>(std::abs(dx) * kH + std::abs(dy) * (kW - std::abs(dx))));
      const Image afresh = drawAfresh();
      int differ = 0, most = 0;
      for (int y = 0; y < kH; ++y)
        for (int x = 0; x < kW; ++x) {
          const int d = difference(moved, afresh, x, y);
          differ += d > 0;
          most = std::max(most, d);
        }
      EXPECT_LE(most, 2);
      EXPECT_LE(differ, kW * kH / 1000);
    }
    // A pan that uncovers more than half the frame draws the sheet whole.
    doc.view.centerX += (kW * 2 / 3) / doc.view.zoom;
    EXPECT_EQ(draw(panned).rgba, drawAfresh().rgba);
    EXPECT_EQ(panned.sheetPixelsDrawn(), whole);
    doc.view.centerX -= 5 / doc.view.zoom;
    draw(panned);
    const Image still = draw(panned);
    EXPECT_EQ(panned.sheetPixelsDrawn(), whole);
    EXPECT_EQ(still.rgba, drawAfresh().rgba);
    draw(panned);
    EXPECT_EQ(panned.sheetPixelsDrawn(), 0u);
    doc.view.centerX += 0.5 / doc.view.zoom;
    EXPECT_EQ(draw(panned).rgba, drawAfresh().rgba);
    EXPECT_EQ(panned.sheetPixelsDrawn(), whole);
    doc.view.zoom *= 1.1;
    draw(panned);
    EXPECT_EQ(panned.sheetPixelsDrawn(), whole);
  }
}

TEST_F(Render, BrokenShaderFallsBackToDiscsAndKeepsTheLog) {
  ShaderSources broken = embeddedShaderSources();
  ASSERT_TRUE(broken.count("water.frag"));
  broken["water.frag"] = "#version 330 core\nout vec4 c;\nvoid main() { c = undefinedThing; }\n";
  WaterRenderer renderer(broken);
  EXPECT_EQ(renderer.path(), RenderPath::Discs);
  EXPECT_NE(renderer.shaderLog().find("water.frag"), std::string::npos) << renderer.shaderLog();
  EXPECT_NE(renderer.shaderLog().find("undefinedThing"), std::string::npos) << renderer.shaderLog();

  Document doc = smallPainting();
  addDrop(doc.painting.water, 100, 75, 30, 0);
  const Image image = render(renderer, doc);
  const Rgb& c = doc.sheet.color;
  auto at = [&](int x, int y, int channel) {
    return int(image.rgba[(static_cast<std::size_t>(y) * kW + x) * 4 + channel]);
  };
  // A plain disc where the drop is, the plain sheet colour elsewhere.
  EXPECT_GT(std::abs(at(100, 75, 0) - int(255 * c.r + 0.5f)), 20);
  EXPECT_NEAR(at(10, 10, 0), 255 * c.r, 1.0);
  EXPECT_NEAR(at(10, 10, 1), 255 * c.g, 1.0);
}

TEST_F(Render, DebugViewShowsParticlesInsteadOfWater) {
  WaterRenderer renderer;
  Document doc = smallPainting();
  const Image sheet = render(renderer, doc);
  doc.painting.water.add(Vec2(50, 50), 0);
  doc.painting.water.add(Vec2(150, 100), 1);
  doc.view.showParticles = true;
  doc.view.showWater = false;
  const Image dots = render(renderer, doc);
  EXPECT_GT(difference(dots, sheet, 50, 50), 40);
  EXPECT_GT(difference(dots, sheet, 150, 100), 40);
  // Regions get different colours.
  const std::size_t a = (50u * kW + 50u) * 4, b = (100u * kW + 150u) * 4;
  EXPECT_NE(std::vector<int>(dots.rgba.begin() + a, dots.rgba.begin() + a + 3),
            std::vector<int>(dots.rgba.begin() + b, dots.rgba.begin() + b + 3));
  // Without water, there is no shadow or rim beyond the dot itself.
  EXPECT_EQ(difference(dots, sheet, 60, 60), 0);
}

TEST_F(Render, UnderlayIsDrawnAndAMissingOneIsReported) {
  TempDir dir;
  // A black image as the underlay, at full opacity, darkens the whole sheet.
  Image black;
  black.width = 8;
  black.height = 8;
  black.rgba.assign(8 * 8 * 4, 0);
  for (std::size_t i = 3; i < black.rgba.size(); i += 4) black.rgba[i] = 255;
  std::string png, error;
  ASSERT_TRUE(encodePng(black, png, error)) << error;
  test::writeText(dir.file("under.png"), png);

  WaterRenderer renderer;
  renderer.setDocumentFolder(dir.path().string());
  Document doc = smallPainting();
  const Image plain = render(renderer, doc);
  doc.sheet.underlay = "under.png";  // relative: to the document's folder
  doc.sheet.underlayOpacity = 1.0f;
  const Image under = render(renderer, doc);
  EXPECT_EQ(renderer.underlayError(), "");
  EXPECT_LT(under.rgba[(75u * kW + 100u) * 4], 10);
  EXPECT_GT(plain.rgba[(75u * kW + 100u) * 4], 200);

  doc.sheet.underlay = "missing.png";
  const Image missing = render(renderer, doc);
  EXPECT_NE(renderer.underlayError().find("missing.png"), std::string::npos);
  EXPECT_EQ(missing.rgba, plain.rgba);

  // Put back while the painting is open: it shows within a second (the file is looked at
  // once a second at most, not at every frame).
  test::writeText(dir.file("missing.png"), png);
  std::this_thread::sleep_for(std::chrono::milliseconds(1100));
  const Image back = render(renderer, doc);
  EXPECT_EQ(renderer.underlayError(), "");
  EXPECT_EQ(back.rgba, under.rgba);
}

// A painting that carries its picture draws it exactly as the linked file is drawn, and
// goes on drawing it when the file is gone (a painting sent alone), also in a renderer of
// its own folder. Link back to the missing file: the bare sheet, and the file's message.
TEST_F(Render, APictureCarriedInsideIsDrawnAsTheLinkedFileWithoutTheFile) {
  TempDir dir;
  const std::string fish = std::string(WATERPAINT_ASSETS) + "/contour-fish.png";
  std::filesystem::copy_file(fish, dir.file("fish.png"));
  WaterRenderer renderer;
  renderer.setDocumentFolder(dir.path().string());
  Document doc = tintedPainting();
  const Image plain = render(renderer, doc);
  doc.sheet.underlay = "fish.png";
  doc.sheet.underlayOpacity = 1.0f;
  const Image linked = render(renderer, doc);
  EXPECT_GT(changedPixels(linked, plain), 500);
  std::string error;
  ASSERT_TRUE(readEmbeddablePicture(dir.file("fish.png"), doc.sheet.picture, error)) << error;
  std::filesystem::remove(dir.file("fish.png"));
  EXPECT_EQ(render(renderer, doc).rgba, linked.rgba);
  EXPECT_EQ(renderer.underlayError(), "");
  WaterRenderer elsewhere;  // another renderer, no folder
  EXPECT_EQ(render(elsewhere, doc).rgba, linked.rgba);
  doc.sheet.picture = PictureRef{};
  EXPECT_EQ(render(renderer, doc).rgba, plain.rgba);
  EXPECT_NE(renderer.underlayError().find("fish.png"), std::string::npos);
}

// An underlay that names a FIFO (or a device) is refused as not a regular file, at once:
// opening it for reading would wait for a writer for ever.
TEST_F(Render, AnUnderlayThatIsNotARegularFileIsRefusedWithoutWaiting) {
  TempDir dir;
  ASSERT_EQ(::mkfifo(dir.file("pipe.png").c_str(), 0600), 0);
  WaterRenderer renderer;
  renderer.setDocumentFolder(dir.path().string());
  Document doc = smallPainting();
  doc.sheet.underlay = "pipe.png";
  render(renderer, doc);
  EXPECT_NE(renderer.underlayError().find("not a regular file"), std::string::npos)
      << renderer.underlayError();
}

// A picture whose header declares more pixels than a picture may have (a decompression
// bomb: 30000x30000 in a file of a few dozen bytes), PNG or JPEG, is refused from its
// header, before a pixel is decoded, with the limit named; the water is drawn on the bare
// sheet.
TEST_F(Render, AnUnderlayBeyondThePictureLimitsIsRefusedFromItsHeader) {
  TempDir dir;
  test::writeText(dir.file("bomb.png"), test::pngDeclaring(30000, 30000));
  test::writeText(dir.file("bomb.jpg"), test::jpegDeclaring(30000, 30000));
  WaterRenderer renderer;
  renderer.setDocumentFolder(dir.path().string());
  Document doc = smallPainting();
  const Image plain = render(renderer, doc);
  for (const char* bomb : {"bomb.png", "bomb.jpg"}) {
    doc.sheet.underlay = bomb;
    const Image drawn = render(renderer, doc);
    EXPECT_NE(renderer.underlayError().find("30000x30000 pixels, larger than the limit"),
              std::string::npos)
        << bomb << ": " << renderer.underlayError();
    EXPECT_EQ(drawn.rgba, plain.rgba) << bomb;
  }
}

// Each look sets the sheet and the water's tint; a painting saved with it reopens with it.
// Ink tints the water and leaves the bare sheet alone; a coloured card changes both.
TEST_F(Render, LooksChangeThePictureAndThePaintingKeepsThem) {
  WaterRenderer renderer;
  Document doc = smallPainting();
  addDrop(doc.painting.water, 100, 75, 30, 0);
  const Image clear = render(renderer, doc);
  EXPECT_EQ(doc.sheet.color, kLooks[0].sheet) << "the first look is a new painting's";
  TempDir dir;
  for (const Look& look : kLooks) {
    Document d = doc;
    applyLook(look, d.sheet, d.render);
    std::string error;
    ASSERT_TRUE(saveDocument(dir.file("look.json"), d, error)) << error;
    Document back;
    ASSERT_TRUE(loadDocument(dir.file("look.json"), back, error)) << error;
    EXPECT_EQ(back.sheet.color, look.sheet) << look.name;
    EXPECT_EQ(back.render.tint, look.tint) << look.name;
    EXPECT_EQ(back.render.tintStrength, look.tintStrength) << look.name;
    const Image image = render(renderer, back);
    if (std::string(look.name) == "ink") {
      EXPECT_GT(difference(image, clear, 100, 75), 30) << "tinted water";
      EXPECT_EQ(difference(image, clear, 10, 10), 0) << "the same bare sheet";
    }
    if (std::string(look.name) == "coloured") {
      EXPECT_GT(difference(image, clear, 10, 10), 30);
    }
  }
  EXPECT_EQ(findLook("ink"), &kLooks[3]);
  EXPECT_EQ(findLook("sepia"), nullptr);
}

// Inks (docs/rendering.md, "Inks").
const Pigment kBlue = inkOfColour(*parseHexColour("#2060C0"));
const Pigment kYellow = inkOfColour(*parseHexColour("#F0D020"));

// Gives every particle of `water` from `first` on the pigment `ink`.
void ink(Particles& water, std::size_t first, const Pigment& pigment) {
  for (std::size_t i = first; i < water.size(); ++i) water.pigment[i] = pigment;
}

// A pixel's red, green and blue.
std::array<int, 3> rgb(const Image& image, int x, int y) {
  const std::size_t i = (static_cast<std::size_t>(y) * image.width + x) * 4;
  return {image.rgba[i], image.rgba[i + 1], image.rgba[i + 2]};
}

// Pixels that are green: G clearly above both R and B.
int greenPixels(const Image& image, int x0 = 0, int x1 = kW) {
  int count = 0;
  for (int y = 0; y < image.height; ++y)
    for (int x = x0; x < x1; ++x) {
      const auto c = rgb(image, x, y);
      count += c[1] > c[0] + 20 && c[1] > c[2] + 20;
    }
  return count;
}

// A blue drop and a yellow one that touch are one water, its ink mixed in the neck between
// them: green there (subtractive mixing); kept apart, neither shows a green pixel. Two
// regions (two drops within reach, each drawn as one), and one region (a pool painted blue
// on its left and yellow on its right, drawn particle by particle).
TEST_F(Render, BlueAndYellowInkMixGreenWhereTheirDropsTouchAndNotApart) {
  WaterRenderer renderer;
  Document two = smallPainting();
  addDrop(two.painting.water, 88, 75, 60, 0, 1.5, 1);
  ink(two.painting.water, 0, kBlue);
  const std::size_t second = two.painting.water.size();
  addDrop(two.painting.water, 112, 75, 60, 1, 1.5, 2);
  ink(two.painting.water, second, kYellow);
  Document one = smallPainting();
  // The inks' colours alone, under no sky: the sky's sheen over the pool's thinner film
  // lifts every channel alike and would hide how far the two mix.
  two.render.sky = one.render.sky = 0;
  for (int i = 0; i < 16; ++i)
    for (int j = 0; j < 6; ++j)
      one.painting.water.add(Vec2(70 + 4 * i, 65 + 4 * j), 0, i < 8 ? kBlue : kYellow);
  for (const auto& [name, doc] : {std::pair{"two regions", two}, std::pair{"one region", one}}) {
    const Image touching = render(renderer, doc);
    keep(touching, std::string("inks-touching-") + (doc.painting.water.region.back() ? "2" : "1"));
    // (the water is about 26 pixels tall: green at least a pixel and a half wide down it)
    EXPECT_GT(greenPixels(touching, 95, 105), 36) << name << ": the neck";
    EXPECT_EQ(greenPixels(touching, 0, 82), 0) << name << ": the blue side";
    EXPECT_EQ(greenPixels(touching, 118, kW), 0) << name << ": the yellow side";
    const auto neck = rgb(touching, 100, 75);
    EXPECT_GT(neck[1], neck[0] + 20) << name << ": " << neck[0] << " " << neck[1] << " " << neck[2];
    EXPECT_GT(neck[1], neck[2] + 20) << name << ": " << neck[0] << " " << neck[1] << " " << neck[2];
  }
  Document apart = smallPainting();
  addDrop(apart.painting.water, 40, 75, 60, 0, 1.5, 1);
  ink(apart.painting.water, 0, kBlue);
  const std::size_t yellow = apart.painting.water.size();
  addDrop(apart.painting.water, 160, 75, 60, 1, 1.5, 2);
  ink(apart.painting.water, yellow, kYellow);
  const Image image = render(renderer, apart);
  keep(image, "inks-apart");
  EXPECT_EQ(greenPixels(image), 0);
  // Each shows its own ink: blue, yellow.
  const auto blue = rgb(image, 40, 75), yellowMiddle = rgb(image, 160, 75);
  EXPECT_GT(blue[2], blue[0] + 60);
  EXPECT_GT(yellowMiddle[0], yellowMiddle[2] + 60);
}

// Light passes through more ink where the water is thicker: a large drop's middle is its
// ink's colour over the sheet (thickness 1: model/ink.h), deeper than its thinner rim. Under
// no sky: a sky's light, mirrored over the drop, lifts every ink's colour alike.
TEST_F(Render, AThickDropOfInkIsDeeperInItsMiddleThanAtItsRim) {
  WaterRenderer renderer;
  Document doc = smallPainting();
  doc.render.specular = 0;  // no highlight on the rim
  doc.render.sky = 0;
  const Image sheet = render(renderer, doc);
  addDrop(doc.painting.water, 100, 75, 100, 0);
  ink(doc.painting.water, 0, kBlue);
  const Image image = render(renderer, doc);
  keep(image, "inks-thick-drop");
  const double r = doc.render.dropSize * doc.painting.params.particleRadius * std::sqrt(100.0);
  const auto middle = rgb(image, 100, 75), paper = rgb(sheet, 100, 75);
  // The ink's colour: exp(−a) of the sheet, channel by channel, give or take the shading.
  for (int c = 0; c < 3; ++c)
    EXPECT_NEAR(middle[c], paper[c] * std::exp(-kBlue[c]), 0.06 * paper[c] + 4) << c;
  // Towards the rim, on each side, the red (the channel the blue ink takes most of) rises.
  for (int side : {-1, 1}) {
    const int rim = static_cast<int>(std::lround(side * 0.85 * r));
    EXPECT_GT(rgb(image, 100 + rim, 75)[0], middle[0] + 20) << side;
    EXPECT_GT(rgb(image, 100, 75 + rim)[0], middle[0] + 20) << side;
  }
}

// Inked frames leave nothing behind: clear water after them renders as a fresh renderer's.
TEST_F(Render, ClearWaterAfterInkedFramesRendersAsBefore) {
  WaterRenderer fresh, used;
  Document clear = smallPainting();
  clear.painting.water = test::beadedWater(200, kW, kH, 4);
  Document inked = clear;
  ink(inked.painting.water, 0, kYellow);
  inked.painting.water.stain.add(Vec2(50, 50), kBlue);
  const Image before = render(fresh, clear);
  EXPECT_GT(changedPixels(render(used, inked), before), 100);
  const Image after = render(used, clear);
  EXPECT_EQ(after.rgba, before.rgba);
}

// The stain: ink dried on the sheet, drawn under the water's optics. A ring of dots denser
// than its middle (as a drop that dried from its rim leaves) is darker on the ring than in
// the middle, with no water at all; the sheet far from it is as without a stain, exactly.
TEST_F(Render, AStainIsDrawnOnTheSheetDarkerWhereItsDotsAreDenser) {
  WaterRenderer renderer;
  Document doc = smallPainting();
  const Image clean = render(renderer, doc);
  Stain& stain = doc.painting.water.stain;
  for (int k = 0; k < 180; ++k) {
    const double a = 2 * kPi * k / 180;
    stain.add(Vec2(100 + 30 * std::cos(a), 75 + 30 * std::sin(a)), kBlue);
  }
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-20, 20);
  for (int k = 0; k < 30; ++k) stain.add(Vec2(100 + u(rng), 75 + u(rng)), kBlue);
  ASSERT_TRUE(doc.painting.water.empty());
  const Image image = render(renderer, doc);
  keep(image, "stain-ring");
  const int middle = brightness(image, 100, 75);
  EXPECT_LT(brightness(image, 130, 75), middle - 60);
  EXPECT_LT(brightness(image, 100, 45), middle - 60);
  EXPECT_LT(middle, brightness(clean, 100, 75) - 6) << "the middle holds a little ink";
  const auto ring = rgb(image, 70, 75);
  EXPECT_GT(ring[2], ring[0] + 40) << "blue";
  for (auto [x, y] : {std::pair{10, 10}, std::pair{190, 140}, std::pair{160, 75}})
    EXPECT_EQ(difference(image, clean, x, y), 0) << x << " " << y;
  // Gone again: the clean sheet as it was.
  EXPECT_EQ(render(renderer, smallPainting()).rgba, clean.rgba);
}

// The stain lies under the water: seen through a clear drop over it, bent by the lens,
// and the drop over the clean sheet is as without one.
TEST_F(Render, AStainIsSeenThroughTheWaterAboveIt) {
  WaterRenderer renderer;
  Document doc = smallPainting();
  addDrop(doc.painting.water, 100, 75, 80, 0);
  const Image clear = render(renderer, doc);
  for (int i = -6; i <= 6; ++i)
    for (int j = -6; j <= 6; ++j)
      doc.painting.water.stain.add(Vec2(100 + 3 * i, 75 + 3 * j), kBlue);
  const Image stained = render(renderer, doc);
  keep(stained, "stain-under-a-drop");
  const auto under = rgb(stained, 100, 75);
  EXPECT_GT(under[2], under[0] + 40) << "blue under the water";
  EXPECT_GT(difference(stained, clear, 100, 75), 60);
  EXPECT_EQ(difference(stained, clear, 10, 10), 0);
}

// A stain that does not change is drawn with the sheet once, not every frame; one dot more
// and the sheet is drawn again, whole.
TEST_F(Render, AStainThatDoesNotChangeIsNotDrawnAgain) {
  WaterRenderer renderer;
  Document doc = smallPainting();
  doc.painting.water = test::beadedWater(100, kW, kH, 8);
  for (int k = 0; k < 50; ++k) doc.painting.water.stain.add(Vec2(20 + 3 * k, 40), kBlue);
  const Document view = exportView(doc, kW, kH);
  RenderTarget target;
  std::string error;
  ASSERT_TRUE(target.create(kW, kH, error)) << error;
  const std::size_t whole = static_cast<std::size_t>(kW) * kH;
  target.bind();
  renderer.draw(view.painting.water, view.painting.water, 1, view, kW, kH);
  EXPECT_EQ(renderer.sheetPixelsDrawn(), whole);
  Image first, again;
  target.read(first);
  target.bind();
  renderer.draw(view.painting.water, view.painting.water, 1, view, kW, kH);
  EXPECT_EQ(renderer.sheetPixelsDrawn(), 0u);
  target.read(again);
  EXPECT_EQ(again.rgba, first.rgba);
  Document more = view;
  more.painting.water.stain.add(Vec2(100, 120), kYellow);
  target.bind();
  renderer.draw(more.painting.water, more.painting.water, 1, more, kW, kH);
  EXPECT_EQ(renderer.sheetPixelsDrawn(), whole);
  target.read(again);
  EXPECT_GT(difference(again, first, 100, 120), 20);
}

// Both backends draw inked water and a stain alike: as GoldenRender compares them, pixels
// more than 3 levels apart at most 1 %.
TEST_F(Render, BothBackendsDrawInksAndStainsAlike) {
  WaterRenderer cpu(loadShaderSources(), ShadingChoice::Cpu);
  WaterRenderer gpu(loadShaderSources(), ShadingChoice::Gpu);
  ASSERT_EQ(gpu.shading(), Shading::Gpu) << gpu.shaderLog();
  Document doc = smallPainting();
  doc.painting.water = test::beadedWater(300, kW, kH, 6);
  const Pigment inks[] = {kBlue, kYellow, inkOfColour(Rgb{0.8f, 0.2f, 0.3f}), Pigment::Zero()};
  for (std::size_t i = 0; i < doc.painting.water.size(); ++i)
    doc.painting.water.pigment[i] = inks[doc.painting.water.region[i] % 4];
  for (int k = 0; k < 400; ++k)
    doc.painting.water.stain.add(Vec2(20 + (k * 37) % 160, 15 + (k * 53) % 120),
                                 inks[(k / 7) % 3] * 0.5);
  const Image a = render(cpu, doc), b = render(gpu, doc);
  keep(a, "inks-beaded-cpu");
  keep(b, "inks-beaded-gpu");
  int apart = 0;
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) apart += difference(a, b, x, y) > 3;
  EXPECT_LE(apart, kW * kH / 100);
  RecordProperty("backends_apart", apart);
}

TEST(CliRender, WritesAPngAndPrintsOneJsonLine) {
  TempDir dir;
  Document doc = smallPainting();
  doc.painting.water = test::beadedWater(300, kW, kH, 2);
  std::string error;
  ASSERT_TRUE(saveDocument(dir.file("in.json"), doc, error)) << error;
  const auto r = runCli(
      "render " + dir.file("in.json") + " -o " + dir.file("out.png") + " --scale 2 --frames 2",
      dir);
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1);
  EXPECT_NE(r.out.find("\"ms_per_frame\":"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\"width\":400,\"height\":300,\"particles\":300"), std::string::npos)
      << r.out;
  const std::string png = test::readText(dir.file("out.png"));
  ASSERT_GT(png.size(), 24u);
  EXPECT_EQ(png.substr(1, 3), "PNG");
  // Width and height, big-endian, in the IHDR chunk.
  auto be32 = [&](std::size_t at) {
    return (unsigned(static_cast<unsigned char>(png[at])) << 24) |
           (unsigned(static_cast<unsigned char>(png[at + 1])) << 16) |
           (unsigned(static_cast<unsigned char>(png[at + 2])) << 8) |
           unsigned(static_cast<unsigned char>(png[at + 3]));
  };
  EXPECT_EQ(be32(16), 400u);
  EXPECT_EQ(be32(20), 300u);
}

TEST(CliRender, BadInputExitsOneWithOneErrorLineAndKeepsTheOutput) {
  TempDir dir;
  test::writeText(dir.file("out.png"), "old");
  test::writeText(dir.file("bad.json"), "{\"format\": \"waterpaint\"");
  Document doc = smallPainting();
  std::string error;
  ASSERT_TRUE(saveDocument(dir.file("ok.json"), doc, error)) << error;
  for (const std::string& args :
       {dir.file("missing.json"), dir.file("bad.json"), dir.file("ok.json") + " --width 0",
        dir.file("ok.json") + " --scale -1", dir.file("ok.json") + " --width 100000",
        dir.file("ok.json") + " --preset sepia"}) {
    const auto r = runCli("render " + args + " -o " + dir.file("out.png"), dir);
    EXPECT_EQ(r.exitCode, 1) << args << "\n" << r.err;
    EXPECT_EQ(r.err.rfind("error: ", 0), 0u) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_EQ(test::readText(dir.file("out.png")), "old");
  }
  const auto usage = runCli("render " + dir.file("ok.json"), dir);  // no -o
  EXPECT_EQ(usage.exitCode, 2);
}

}  // namespace
}  // namespace wp
