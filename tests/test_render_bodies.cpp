// The renderer's CPU stages before the field (src/render/water_field.h): the positions
// drawn, the bodies of water and their splats. No GL: these run in waterpaint_field_tests.
#include "render/water_field.h"
#include "test_util.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

namespace wp {
namespace {

// The default sizes: rp 2, d2 6, one particle's drop 1.15 rp.
const SplatSizes kSizes{};

FrameWater bodiesOf(const Particles& water, const SplatSizes& sizes = kSizes) {
  FrameWater w;
  framePositions(water, water, 1.0f, w);
  buildBodies(water.region, sizes, w);
  buildSplats(sizes, w);
  return w;
}

// `count` particles in a ring of radius `reach` around (x, y), in region r.
void addRing(Particles& water, double x, double y, double reach, int count, RegionId r) {
  for (int k = 0; k < count; ++k) {
    const double a = 2 * std::numbers::pi * k / count;
    water.add(Vec2(x + reach * std::cos(a), y + reach * std::sin(a)), r);
  }
}

TEST(FramePositions, InterpolatesByIndexBetweenTheLastTwoSteps) {
  const Particles before = test::makeWater({{0, 0, 0}, {10, 20, 0}});
  const Particles now = test::makeWater({{4, 8, 0}, {10, 10, 0}});
  FrameWater w;
  framePositions(before, now, 0.25f, w);
  EXPECT_EQ(w.x, (std::vector<float>{1, 10}));
  EXPECT_EQ(w.y, (std::vector<float>{2, 17.5f}));
  framePositions(before, now, -1.0f, w);  // clamped: the previous step
  EXPECT_EQ(w.x, (std::vector<float>{0, 10}));
  EXPECT_EQ(w.y, (std::vector<float>{0, 20}));
  framePositions(before, now, 1.5f, w);  // the current step
  EXPECT_EQ(w.x, (std::vector<float>{4, 10}));
  EXPECT_EQ(w.y, (std::vector<float>{8, 10}));
}

TEST(FramePositions, DrawsTheCurrentStepWhenTheCountsDiffer) {
  const Particles before = test::makeWater({{0, 0, 0}});
  const Particles now = test::makeWater({{4, 8, 0}, {6, 2, 1}});
  FrameWater w;
  framePositions(before, now, 0.5f, w);
  EXPECT_EQ(w.x, (std::vector<float>{4, 6}));
  EXPECT_EQ(w.y, (std::vector<float>{8, 2}));
}

// Bodies are numbered in order of their first particle (canonicalLabels), whatever the
// region IDs, and each keeps its ID for the debug view's colour.
TEST(BuildBodies, OneBodyPerRegionInOrderOfFirstParticle) {
  Particles water;
  water.add(Vec2(10, 10), 70000);
  water.add(Vec2(50, 50), 3);
  water.add(Vec2(12, 10), 70000);
  water.add(Vec2(90, 20), 9);
  water.add(Vec2(52, 50), 3);
  const FrameWater w = bodiesOf(water);
  EXPECT_EQ(w.bodyOf, (std::vector<std::uint32_t>{0, 1, 0, 2, 1}));
  ASSERT_EQ(w.bodies.size(), 3u);
  EXPECT_EQ(w.bodies[0].region, 70000u);
  EXPECT_EQ(w.bodies[1].region, 3u);
  EXPECT_EQ(w.bodies[2].region, 9u);
  EXPECT_EQ(w.bodies[0].n, 2);
  EXPECT_EQ(w.bodies[0].cx, 11);
  EXPECT_EQ(w.bodies[0].cy, 10);
  EXPECT_EQ(w.bodies[0].cx, w.bodies[0].sx / w.bodies[0].n);
  EXPECT_FLOAT_EQ(w.bodies[0].reach, 1) << "squared distance of the farthest from the centre";
  EXPECT_EQ(w.bodies[2].n, 1);
}

// Within d2/2 of the centre a body is a compact drop (spread 0); beyond 0.7 d2 it is spread
// water (1); between, it fades smoothly (smoothstep). A lone particle is a drop of one.
TEST(BuildBodies, SpreadGoesFromCompactDropsToSpreadWater) {
  const double d2 = kSizes.secondActionDistance;
  Particles water;
  water.add(Vec2(5, 5), 0);                    // lone
  addRing(water, 100, 100, 0.45 * d2, 12, 1);  // compact
  addRing(water, 200, 100, 0.6 * d2, 12, 2);   // halfway between
  addRing(water, 300, 100, 2.0 * d2, 12, 3);   // spread
  const FrameWater w = bodiesOf(water);
  ASSERT_EQ(w.bodies.size(), 4u);
  EXPECT_EQ(w.bodies[0].spread, 0);
  EXPECT_EQ(w.bodies[1].spread, 0);
  EXPECT_NEAR(w.bodies[2].spread, 0.5, 1e-4);
  EXPECT_EQ(w.bodies[3].spread, 1);
}

// A compact drop is one splat at its centre whose visible radius grows with the square
// root of its count (its area with its water); its height is capped.
TEST(BuildSplats, ACompactDropIsOneSplatSizedByItsCount) {
  Particles water;
  addRing(water, 100, 50, 1.0, 10, 0);
  addRing(water, 200, 50, 1.0, 40, 1);
  const FrameWater w = bodiesOf(water);
  ASSERT_EQ(w.splats.size(), 2u);
  const FieldSplat& small = w.splats[0];
  const FieldSplat& large = w.splats[1];
  EXPECT_NEAR(small.x, 100, 1e-4);
  EXPECT_NEAR(small.y, 50, 1e-4);
  EXPECT_EQ(small.weight, 1);
  EXPECT_NEAR(small.radius * kEdgeAt, kSizes.oneDrop * std::sqrt(10.0f), 1e-4);
  EXPECT_NEAR(large.radius / small.radius, 2.0, 1e-5) << "four times the water, twice the radius";
  EXPECT_NEAR(small.height, 0.45f * kSizes.oneDrop * std::sqrt(10.0f), 1e-4);
  EXPECT_EQ(large.height, kSizes.heightCap()) << "0.45 · radius is over the cap";
}

// Spread water is a splat per particle, at the particle, reaching far enough that particles
// d2 apart leave no hole (0.9 d2), or 2.5 rp when that is larger.
TEST(BuildSplats, SpreadWaterIsASplatPerParticle) {
  Particles water;
  for (int k = 0; k < 6; ++k) water.add(Vec2(10 + 5.0 * k, 20), 4);
  const FrameWater w = bodiesOf(water);
  ASSERT_EQ(w.bodies.size(), 1u);
  ASSERT_EQ(w.bodies[0].spread, 1);
  ASSERT_EQ(w.splats.size(), 6u);
  for (int k = 0; k < 6; ++k) {
    EXPECT_EQ(w.splats[k].x, 10 + 5.0f * k);
    EXPECT_EQ(w.splats[k].y, 20);
    EXPECT_EQ(w.splats[k].radius, 0.9f * 6);
    EXPECT_EQ(w.splats[k].weight, 1);
    EXPECT_EQ(w.splats[k].height, kSpreadHeight * kSizes.heightCap()) << "spread water's mark";
  }
  SplatSizes large = kSizes;
  large.particleRadius = 4;
  EXPECT_EQ(bodiesOf(water, large).splats[0].radius, 2.5f * 4);
}

// A drop forming (between compact and spread) is both pictures, weighted so that they sum
// to one: the drop's splat first (bodies in order), then the particles' (particles in order).
TEST(BuildSplats, ADropFormingIsBothPicturesWeighted) {
  Particles water;
  water.add(Vec2(0, 0), 0);
  addRing(water, 100, 100, 0.6 * kSizes.secondActionDistance, 8, 1);
  water.add(Vec2(50, 0), 2);
  const FrameWater w = bodiesOf(water);
  ASSERT_EQ(w.splats.size(), 3u + 8u);
  EXPECT_EQ(w.splats[0].x, 0);   // the lone particle's drop
  EXPECT_EQ(w.splats[2].x, 50);  // the last body's
  const float spread = w.bodies[1].spread;
  EXPECT_NEAR(w.splats[1].weight, 1 - spread, 1e-6);
  for (std::size_t k = 3; k < w.splats.size(); ++k) {
    EXPECT_EQ(w.splats[k].weight, spread);
    EXPECT_EQ(w.splats[k].x, w.x[k - 2]) << "particle " << k - 2;
  }
}

// The buffers are kept between frames: a frame does not depend on those before it.
TEST(BuildSplats, AFrameDoesNotDependOnTheFramesBefore) {
  Particles first, other;
  addRing(first, 30, 30, 1.0, 7, 5);
  for (int k = 0; k < 9; ++k) first.add(Vec2(100 + 4.0 * k, 60), 2);
  for (int k = 0; k < 30; ++k) other.add(Vec2(3.0 * k, 7.0 * k), static_cast<RegionId>(k % 4));
  const FrameWater fresh = bodiesOf(first);
  FrameWater reused;
  for (const Particles* p : {&other, &first}) {
    framePositions(*p, *p, 1.0f, reused);
    buildBodies(p->region, kSizes, reused);
    buildSplats(kSizes, reused);
  }
  ASSERT_EQ(reused.splats.size(), fresh.splats.size());
  for (std::size_t k = 0; k < fresh.splats.size(); ++k) {
    EXPECT_EQ(reused.splats[k].x, fresh.splats[k].x);
    EXPECT_EQ(reused.splats[k].y, fresh.splats[k].y);
    EXPECT_EQ(reused.splats[k].radius, fresh.splats[k].radius);
    EXPECT_EQ(reused.splats[k].weight, fresh.splats[k].weight);
    EXPECT_EQ(reused.splats[k].height, fresh.splats[k].height);
  }
  EXPECT_EQ(reused.bodyOf, fresh.bodyOf);
}

}  // namespace
}  // namespace wp
