// Inks and drying (sim/ink.h, docs/method.md "Inks" and "Drying"): colour that never moves
// the water, bleed that conserves pigment and stays within bodies, drying from the rim into
// a ringed stain, Dry now.
#include "sim/ink.h"

#include "model/ink.h"
#include "sim/brush.h"
#include "sim/internal/fast_stepper.h"
#include "sim/internal/reference_stepper.h"
#include "support/scenes.h"
#include "test_util.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

namespace wp {
namespace {

using test::sameBits;
using test::someInk;

const Pigment kBlue = inkOfColour(Rgb{0x20 / 255.0f, 0x60 / 255.0f, 0xC0 / 255.0f});
const Pigment kYellow = inkOfColour(Rgb{0xF0 / 255.0f, 0xD0 / 255.0f, 0x20 / 255.0f});

// A drop of `count` particles about `center`, one region, of ink `ink`: laid as the
// dropper lays it, or with `spacing`, that far apart.
void addDrop(Particles& water, const Vec2& center, std::size_t count, const Pigment& ink,
             double spacing = 0) {
  const RegionId r = freshRegionId(water);
  const std::vector<Vec2> points = spacing > 0
                                       ? discPoints(center, count, dropRadius(count, spacing))
                                       : dropPoints(center, count, Params{});
  for (const Vec2& p : points) water.add(p, r, ink);
}

Pigment total(const std::vector<Pigment>& inks) {
  Pigment sum = Pigment::Zero();
  for (const Pigment& p : inks) sum += p;
  return sum;
}

double relativeError(const Pigment& a, const Pigment& b) {
  return ((a - b).abs() / b.abs().max(1e-300)).maxCoeff();
}

// Steps `water` n times with the fast stepper and `brushes` at every step.
void run(Particles& water, const Params& params, int steps,
         const std::vector<BrushSample>& brushes = {}) {
  FastStepper stepper;
  for (int s = 0; s < steps; ++s) stepper.step(water, params, brushes);
}

TEST(Inks, ColourNeverMovesTheWater) {
  // The same scenes and brushes, once clear and once inked with bleed: every position and
  // region of every step the same bits, with either stepper.
  Params inked;
  inked.bleed = 3;
  for (SceneKind kind : {SceneKind::Scattered, SceneKind::Contour, SceneKind::Pool}) {
    Particles clear = makeScene(kind, 300, 3, inked);
    Particles ink = clear;
    for (std::size_t i = 0; i < ink.size(); ++i) ink.pigment[i] = someInk(i);
    Particles refClear = clear, refInk = ink;
    FastStepper a, b;
    for (int s = 0; s < 80; ++s) {
      BrushSample paint{Vec2(20 + s, 30), 8, BrushMode::Paint, Vec2::Zero(), someInk(s)};
      BrushSample clearPaint = paint;
      clearPaint.pigment = Pigment::Zero();
      const BrushSample push{Vec2(40, 40 + s % 9), 10, BrushMode::Push};
      const std::vector<BrushSample> withInk{paint, push}, withoutInk{clearPaint, push};
      a.step(clear, Params{}, withoutInk);
      b.step(ink, inked, withInk);
      referenceStep(refClear, Params{}, withoutInk);
      referenceStep(refInk, inked, withInk);
      ASSERT_TRUE(test::sameBitsOf(clear.position, ink.position))
          << sceneName(kind) << " step " << s;
      ASSERT_EQ(clear.region, ink.region) << sceneName(kind) << " step " << s;
      ASSERT_TRUE(test::sameBitsOf(refInk.position, ink.position))
          << sceneName(kind) << " step " << s;
      ASSERT_EQ(refClear.region, refInk.region) << sceneName(kind) << " step " << s;
    }
    EXPECT_TRUE(anyPigment(ink));
  }
}

TEST(Inks, BleedConservesThePigment) {
  Params params;
  params.bleed = 4;
  Particles water = makeScene(SceneKind::Pool, 2000, 5, params);
  for (std::size_t i = 0; i < water.size(); ++i) water.pigment[i] = someInk(i / 40);
  const Pigment before = total(water.pigment);
  run(water, params, 200);
  EXPECT_LE(relativeError(total(water.pigment), before), 1e-9);
  for (const Pigment& p : water.pigment) EXPECT_TRUE((p >= 0).all());
  // And it mixed: the pool is one body, its inks now close to their mean.
  const Pigment mean = before / static_cast<double>(water.size());
  double spread = 0;
  for (const Pigment& p : water.pigment) spread = std::max(spread, ((p - mean).abs()).maxCoeff());
  EXPECT_LT(spread, 0.5 * mean.maxCoeff());
}

TEST(Inks, BlueAndYellowMakeGreenOnlyWhereTheyTouch) {
  Params params;
  params.bleed = 2;
  Particles touching;
  addDrop(touching, Vec2(100, 100), 60, kBlue);
  addDrop(touching, Vec2(110, 100), 60, kYellow);  // set down on the blue one's edge
  Particles apart;
  addDrop(apart, Vec2(100, 100), 60, kBlue);
  addDrop(apart, Vec2(200, 100), 60, kYellow);
  run(touching, params, 150);
  run(apart, params, 150);
  ASSERT_EQ(countRegions(touching), 1u) << "the drops ran together";
  ASSERT_EQ(countRegions(apart), 2u);
  // Where they touched the inks mixed, blue and yellow into green (model/ink.h's colour).
  int green = 0;
  for (const Pigment& p : touching.pigment) {
    const Rgb c = colourOfInk(p);
    green += c.g > c.r + 0.08f && c.g > c.b + 0.08f;
  }
  EXPECT_GT(green, 10);
  // Kept apart, each drop kept its own ink exactly: nothing crosses between bodies.
  for (std::size_t i = 0; i < apart.size(); ++i) {
    const Pigment& want = apart.position[i].x() < 150 ? kBlue : kYellow;
    EXPECT_LE(relativeError(apart.pigment[i], want), 1e-12) << i;
  }
}

TEST(Inks, ClearWaterPouredIntoInkDilutesIt) {
  Params params;
  params.bleed = 5;
  Particles water;
  addDrop(water, Vec2(50, 50), 40, kBlue);
  const RegionId r = water.region.front();
  for (const Vec2& p : discPoints(Vec2(50, 50), 80, dropRadius(80, 4.0)))
    if ((p - Vec2(50, 50)).norm() > dropRadius(40, 4.0) + 1) water.add(p, r);
  const std::size_t n = water.size();
  run(water, params, 300);
  ASSERT_EQ(water.size(), n);
  for (const Pigment& p : water.pigment) {
    EXPECT_LT(p.maxCoeff(), kBlue.maxCoeff() * 0.9);  // paler than the ink poured
    EXPECT_GT(p.maxCoeff(), 0);                       // and the clear water tinted
  }
}

TEST(Inks, WithoutBleedOrDryingTheStepIsTheMethods) {
  Particles water = makeScene(SceneKind::Pool, 400, 2, Params{});
  for (std::size_t i = 0; i < water.size(); ++i) water.pigment[i] = someInk(i);
  const std::vector<Pigment> before = water.pigment;
  EXPECT_FALSE(inkStepActs(water, Params{}));
  run(water, Params{}, 40);
  EXPECT_TRUE(test::sameBitsOf(water.pigment, before)) << "no bleed: each particle keeps its ink";
  EXPECT_TRUE(water.stain.empty());
}

TEST(Drying, WhatLeavesTheWaterEntersTheStain) {
  Params params;
  params.drying = 0.5;
  params.bleed = 1;
  Particles water = makeScene(SceneKind::Scattered, 600, 4, params);
  for (std::size_t i = 0; i < water.size(); ++i) water.pigment[i] = someInk(i);
  const Pigment before = total(water.pigment);
  const std::size_t n = water.size();
  run(water, params, 150);
  EXPECT_LT(water.size(), n) << "water dried";
  EXPECT_FALSE(water.stain.empty());
  EXPECT_LE(relativeError(total(water.pigment) + total(water.stain.pigment), before), 1e-9);
  EXPECT_EQ(water.pigment.size(), water.size());
  EXPECT_TRUE(isCanonical(water.region));
}

TEST(Drying, ClearWaterDriesWithoutATrace) {
  Params params;
  params.drying = 2;
  Particles water;
  addDrop(water, Vec2(100, 100), 120, Pigment::Zero());
  run(water, params, 2000);
  EXPECT_TRUE(water.empty()) << water.size() << " particles left";
  EXPECT_TRUE(water.stain.empty());
}

TEST(Drying, TheRimDriesFirst) {
  // A pool (spread water, its particles where its water is): what dries first is its edge.
  Params params;
  params.drying = 0.3;
  Particles water;
  addDrop(water, Vec2(100, 100), 900, kBlue, 3.0);  // spread water L2 apart, one body
  Vec2 centre = Vec2::Zero();
  for (const Vec2& p : water.position) centre += p;
  centre /= static_cast<double>(water.size());
  double reach = 0;
  for (const Vec2& p : water.position) reach = std::max(reach, (p - centre).norm());
  run(water, params, 10);
  ASSERT_FALSE(water.stain.empty());
  ASSERT_GT(water.size(), 700u) << "only a little has dried";
  std::size_t inside = 0;
  for (const Vec2& p : water.stain.position) inside += (p - centre).norm() < 0.6 * reach;
  EXPECT_EQ(inside, 0u) << "of " << water.stain.size() << " stain dots";
}

// Ink dried from a drop: a ring of stain denser than its middle, as a coffee drop leaves.
TEST(Drying, AnInkDropDriesIntoARing) {
  Particles water;
  addDrop(water, Vec2(200, 200), 120, kBlue);
  run(water, Params{}, 60);
  ASSERT_EQ(countRegions(water), 1u);
  Vec2 centre = Vec2::Zero();
  for (const Vec2& p : water.position) centre += p;
  centre /= static_cast<double>(water.size());
  double radius = 0;
  for (const Vec2& p : water.position) radius = std::max(radius, (p - centre).norm());
  Params params;
  params.drying = 0.5;
  params.bleed = 1;
  run(water, params, 3000);
  ASSERT_TRUE(water.empty()) << water.size() << " particles left";
  // Pigment per area: the ring (0.7 to 1.1 of the drop's radius) against the middle (within 0.5).
  double ring = 0, middle = 0;
  for (std::size_t i = 0; i < water.stain.size(); ++i) {
    const double r = (water.stain.position[i] - centre).norm() / radius;
    const double amount = water.stain.pigment[i].sum();
    if (r >= 0.7 && r < 1.1) ring += amount;
    if (r < 0.5) middle += amount;
  }
  const double ringDensity = ring / (kPi * (1.1 * 1.1 - 0.7 * 0.7));
  const double middleDensity = middle / (kPi * 0.5 * 0.5);
  std::printf("stain: ring %.3f, middle %.3f a unit of area (ratio %.2f)\n", ringDensity,
              middleDensity, ringDensity / middleDensity);
  EXPECT_GE(ringDensity, 1.5 * middleDensity);
}

TEST(Drying, DryNowLaysAllTheInkWhereItLies) {
  Particles water;
  addDrop(water, Vec2(50, 50), 30, kBlue);
  addDrop(water, Vec2(150, 50), 30, Pigment::Zero());
  const Pigment before = total(water.pigment);
  dryAll(water);
  EXPECT_TRUE(water.empty());
  EXPECT_EQ(water.stain.size(), 30u) << "only the inked drop leaves a stain";
  EXPECT_LE(relativeError(total(water.stain.pigment), before), 1e-15);
}

TEST(Inks, RatesAreValidated) {
  for (double bad : {-1.0, std::nan(""), static_cast<double>(INFINITY)}) {
    Params p;
    p.bleed = bad;
    EXPECT_NE(validate(p).find("bleed"), std::string::npos) << bad;
    p = Params{};
    p.drying = bad;
    EXPECT_NE(validate(p).find("drying"), std::string::npos) << bad;
  }
}

TEST(Inks, ColoursTurnIntoInksAndBack) {
  const Rgb c{0.2f, 0.5f, 0.9f};
  const Rgb back = colourOfInk(inkOfColour(c));
  EXPECT_NEAR(back.r, c.r, 1e-6);
  EXPECT_NEAR(back.g, c.g, 1e-6);
  EXPECT_NEAR(back.b, c.b, 1e-6);
  EXPECT_TRUE(isClear(inkOfColour(Rgb{1, 1, 1})));
  const Pigment white = inkOfColour(Rgb{1, 1, 1});
  EXPECT_TRUE(test::sameBitsOf(std::vector<Pigment>{white}, std::vector<Pigment>{Pigment::Zero()}))
      << "+0, not -0: clear water is Pigment::Zero() bit for bit, as files read it";
  EXPECT_EQ(hexColour(*parseHexColour("#20a0FF")), "#20A0FF");
  for (const char* bad : {"20A0FF", "#20A0F", "#20A0FG", "#20A0FF0", ""})
    EXPECT_FALSE(parseHexColour(bad)) << bad;
}

}  // namespace
}  // namespace wp
