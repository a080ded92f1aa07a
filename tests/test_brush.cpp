// Phase 2: S9–S14 for every branch, with rb = 10, rp = 2, α = 0.1; paint and erase.
#include "sim/brush.h"

#include "test_util.h"

#include <gtest/gtest.h>

namespace wp {
namespace {

const BrushSample kPush{Vec2(0, 0), 10.0, BrushMode::Push};

Vec2 pushed(Vec2 p) {
  pushParticle(p, kPush, Params{});
  return p;
}

TEST(Push, S10BeyondRimPlusParticleRadiusNothing) {
  EXPECT_EQ(pushed(Vec2(12.5, 0)), Vec2(12.5, 0));
  EXPECT_EQ(pushed(Vec2(0, -100)), Vec2(0, -100));
}

TEST(Push, S13JustOutsideTheRimSpringsTowardsIt) {
  // D = 11: p −= α(D − rb)û = 0.1 · 1 · (1, 0).
  const Vec2 p = pushed(Vec2(11, 0));
  EXPECT_NEAR(p.x(), 10.9, 1e-12);
  EXPECT_EQ(p.y(), 0.0);
  // D = rb + rp exactly is not beyond reach: 12 → 11.8.
  EXPECT_NEAR(pushed(Vec2(12, 0)).x(), 11.8, 1e-12);
}

TEST(Push, S14InsideMovesStraightOutToTheRim) {
  const Vec2 p = pushed(Vec2(3, 4));  // D = 5, direction (0.6, 0.8)
  EXPECT_NEAR(p.x(), 6, 1e-12);
  EXPECT_NEAR(p.y(), 8, 1e-12);
}

TEST(Push, S14AtTheCentreMovesAlongX) {
  EXPECT_EQ(pushed(Vec2(0, 0)), Vec2(10, 0));
}

TEST(Push, OnTheRimExactlyNothing) {
  EXPECT_EQ(pushed(Vec2(6, 8)), Vec2(6, 8));  // D = 10 exactly
  EXPECT_EQ(pushed(Vec2(-10, 0)), Vec2(-10, 0));
}

TEST(Paint, AppendsOneParticleInARegionOfItsOwn) {
  Particles w = test::makeWater({{0, 0, 0}, {1, 0, 3}});
  applyBrush(w, {Vec2(5, 6), 12.0, BrushMode::Paint}, Params{});
  ASSERT_EQ(w.size(), 3u);
  EXPECT_EQ(w.position[2], Vec2(5, 6));
  EXPECT_EQ(w.region[2], 4u);
}

TEST(Erase, RemovesInsideAndKeepsTheOrderOfTheRest) {
  Particles w = test::makeWater({{0, 0, 0}, {20, 0, 1}, {3, 0, 2}, {5, 0, 3}, {30, 0, 4}});
  applyBrush(w, {Vec2(0, 0), 5.0, BrushMode::Erase}, Params{});
  // D < 5 goes (0 and 3); D = 5 exactly stays.
  ASSERT_EQ(w.size(), 3u);
  EXPECT_EQ(w.position[0], Vec2(20, 0));
  EXPECT_EQ(w.position[1], Vec2(5, 0));
  EXPECT_EQ(w.position[2], Vec2(30, 0));
  EXPECT_EQ(w.region, (std::vector<RegionId>{1, 3, 4}));
}

TEST(BrushMode, NamesRoundTrip) {
  for (BrushMode m : {BrushMode::Push, BrushMode::Paint, BrushMode::Erase}) {
    EXPECT_EQ(parseBrushMode(brushModeName(m)), m);
  }
  EXPECT_FALSE(parseBrushMode("smudge"));
}

}  // namespace
}  // namespace wp
