// Phase 2: S9–S14 for every branch, with rb = 10, rp = 2, α = 0.1; paint and erase.
#include "sim/brush.h"
#include "sim/stepper.h"

#include "test_util.h"

#include <algorithm>
#include <cmath>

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

// The needle (docs/method.md, "pull"): over no water it does nothing; a drop alone on it
// is at once the line's first, set on its rim straight behind it.
TEST(Pull, OverNoWaterNothingAndALoneDropGoesBehindIt) {
  Particles none;
  applyBrush(none, BrushSample{Vec2(0, 0), 10, BrushMode::Pull, Vec2(4, -2)}, Params{});
  EXPECT_TRUE(none.empty());
  Particles w = test::makeWater({{0, 0, 3}, {30, 0, 4}});
  applyBrush(w, BrushSample{Vec2(0, 0), 5, BrushMode::Pull, Vec2(10, 0)}, Params{});
  EXPECT_EQ(w.position[0], Vec2(-5, 0));
  EXPECT_EQ(w.position[1], Vec2(30, 0)) << "beyond the needle's reach";
  EXPECT_EQ(w.region, (std::vector<RegionId>{3, 4})) << "it moves water, nothing more";
}

// Drawn out of the end of a body of water (a row, 1 apart), the needle carries what it holds
// of the water on it, the drops farthest ahead, and lays a line behind it: drops half way
// between L2 and d2 apart (4.5 to 5 at the default parameters), joined to the body, until
// the water on it runs out. The rest of the body stays where it lies.
TEST(Pull, DrawsALineOfDropsOutOfABody) {
  Particles w;
  for (int x = -40; x <= 4; ++x) w.add(Vec2(x, 0), 0);
  const Params params;
  const double spacing = 0.5 * (params.secondRestDistance + params.secondActionDistance);
  ASSERT_EQ(needleCapacity(5, params), 4u) << "a drop of radius 5 at 2 rp = 4 apart";
  // By the rule of files before version 7 (no gathering first), which such files replay by.
  BrushSample pull{Vec2(0, 0), 5, BrushMode::Pull, Vec2(60, 0)};
  pull.needle = NeedleRule::Version5;
  applyBrush(w, pull, params);
  ASSERT_EQ(w.size(), 45u);
  std::vector<double> xs;
  for (std::size_t i = 0; i < w.size(); ++i) {
    EXPECT_EQ(w.position[i].y(), 0) << i;
    xs.push_back(w.position[i].x());
  }
  std::sort(xs.begin(), xs.end());
  // The body stays as it was, but for the four drops ahead (1 to 4) the needle held.
  for (int k = 0; k < 41; ++k) EXPECT_EQ(xs[static_cast<std::size_t>(k)], -40 + k);
  // Those four are the line, each gap from the body on between the spacing and d2: one
  // body of water.
  for (std::size_t k = 41; k < xs.size(); ++k) {
    EXPECT_GE(xs[k] - xs[k - 1], spacing - 1e-9) << k;
    EXPECT_LT(xs[k] - xs[k - 1], params.secondActionDistance) << k;
  }
  EXPECT_LT(xs.back(), 60 - 5) << "all of it laid before the needle stopped: it ran dry";
}

// The needle holds as much water as a dropper's drop of its radius, at least one drop.
TEST(Pull, HoldsADropOfItsOwnSize) {
  const Params params;  // rp 2: the lattice 4 apart
  EXPECT_EQ(needleCapacity(0.5, params), 1u);
  EXPECT_EQ(needleCapacity(8, params), 12u);  // floor(pi * 2^2)
  EXPECT_EQ(needleCapacity(12, params), 28u);
  EXPECT_EQ(needleCapacity(1e6, params), kMaxDropParticles);
  // A drop larger than the needle, pulled through its middle and out: no more water leaves
  // it than the needle holds, and most of that lies outside it as a line (a drop or so is
  // set down in the channel the needle cut through the drop on its way).
  Particles w;
  const double rim = dropRadius(200, 4);
  for (const Vec2& p : discPoints(Vec2(0, 0), 200, rim)) w.add(p, 0);
  applyBrush(w, BrushSample{Vec2(0, 0), 8, BrushMode::Pull, Vec2(rim + 60, 0)}, params);
  std::size_t outside = 0;
  for (const Vec2& p : w.position) outside += p.norm() > rim + 1 ? 1 : 0;
  EXPECT_LE(outside, needleCapacity(8, params));
  EXPECT_GE(outside, needleCapacity(8, params) * 3 / 4);
}

// A disc's points: evenly spread over it, none outside, the first nearest its centre.
TEST(Drop, DiscPointsFillTheDiscEvenly) {
  const Vec2 c(100.5, 40);
  const std::vector<Vec2> one = discPoints(c, 1, 4);
  ASSERT_EQ(one.size(), 1u);
  EXPECT_LE((one[0] - c).norm(), 4 * std::sqrt(0.5) + 1e-12);
  const double radius = dropRadius(400, 4);
  const std::vector<Vec2> many = discPoints(c, 400, radius);
  ASSERT_EQ(many.size(), 400u);
  double nearestSum = 0, farthest = 0, closest = 1e9;
  for (std::size_t i = 0; i < many.size(); ++i) {
    double nearest = 1e9;
    for (std::size_t j = 0; j < many.size(); ++j)
      if (j != i) nearest = std::min(nearest, (many[i] - many[j]).norm());
    nearestSum += nearest;
    closest = std::min(closest, nearest);
    farthest = std::max(farthest, (many[i] - c).norm());
    if (i > 0) {
      EXPECT_GE((many[i] - c).norm(), (many[i - 1] - c).norm()) << i;
    }
  }
  EXPECT_LE(farthest, radius);
  EXPECT_GT(farthest, radius - 1) << "the whole disc";
  // A sunflower's spiral: its neighbours about the spacing apart, none crowded.
  EXPECT_NEAR(nearestSum / 400, 4, 0.6);
  EXPECT_GT(closest, 2);
}

// The dropper lays a drop within 0.4 d2, so that every pair is within d2: S8 binds the
// whole drop from its first step.
TEST(Drop, TheDropperLaysEveryPairWithinD2) {
  Params params;
  params.secondActionDistance = 7;
  params.firstActionDistance = 14;
  const std::vector<Vec2> drop = dropPoints(Vec2(10, 20), 800, params);
  ASSERT_EQ(drop.size(), 800u);
  for (const Vec2& p : drop) EXPECT_LE((p - Vec2(10, 20)).norm(), kDropCore * 7 + 1e-12);
}

// A drop of any size the dropper lays stays one body (before the spiral, 200 particles laid on the
// paint brush's lattice gave 5 bodies, 400 gave 8, 800 gave 16, 200 steps on), in both
// steppers alike.
TEST(Drop, ALargeDropStaysOneBody) {
  const Params params;
  for (const std::size_t n : {40u, 200u, 400u, 800u}) {
    Particles fast, reference;
    std::vector<BrushSample> laid;
    for (const Vec2& p : dropPoints(Vec2(300, 200), n, params))
      laid.push_back(BrushSample{p, 4, BrushMode::Paint});
    const auto f = makeStepper(StepperKind::Fast);
    const auto r = makeStepper(StepperKind::Reference);
    f->step(fast, params, laid);
    r->step(reference, params, laid);
    for (int s = 0; s < 240; ++s) {
      f->step(fast, params, {});
      if (n <= 400) r->step(reference, params, {});
    }
    EXPECT_EQ(countRegions(fast), 1u) << n << " particles";
    if (n <= 400) {
      EXPECT_EQ(fast.position, reference.position) << n;
      EXPECT_EQ(fast.region, reference.region) << n;
    }
  }
}

// Radial symmetry of 6: six copies, each the last turned by 60 degrees about the centre,
// a pull's motion turned with it; mirror "both": four, in a fixed order.
TEST(Symmetry, RadialSixGivesSixCopiesSixtyDegreesApart) {
  Symmetry s;
  s.kind = Symmetry::Kind::Radial;
  s.folds = 6;
  s.center = Vec2(300, 200);
  const BrushSample pull{Vec2(350, 200), 8, BrushMode::Pull, Vec2(0, 10)};
  std::vector<BrushSample> out;
  appendSymmetric(pull, s, out);
  ASSERT_EQ(out.size(), 6u);
  ASSERT_EQ(symmetryCopies(s), 6);
  EXPECT_EQ(out[0].center, pull.center);
  const double pi = 3.14159265358979323846;
  for (int k = 0; k < 6; ++k) {
    const double t = pi / 3 * k;
    EXPECT_NEAR(out[k].center.x(), 300 + 50 * std::cos(t), 1e-9) << k;
    EXPECT_NEAR(out[k].center.y(), 200 + 50 * std::sin(t), 1e-9) << k;
    EXPECT_NEAR(out[k].motion.x(), -10 * std::sin(t), 1e-9) << k;
    EXPECT_NEAR(out[k].motion.y(), 10 * std::cos(t), 1e-9) << k;
    EXPECT_EQ(out[k].radius, 8);
    EXPECT_EQ(out[k].mode, BrushMode::Pull);
  }
  s.mirror = true;
  out.clear();
  appendSymmetric(pull, s, out);
  EXPECT_EQ(out.size(), 12u);
  EXPECT_NEAR(out[6].center.x(), 250, 1e-9) << "the first mirror image, about the vertical";

  Symmetry both;
  both.kind = Symmetry::Kind::Mirror;
  both.axes = Symmetry::Axes::Both;
  both.center = Vec2(100, 100);
  out.clear();
  appendSymmetric(BrushSample{Vec2(110, 130), 5, BrushMode::Paint}, both, out);
  ASSERT_EQ(out.size(), 4u);
  EXPECT_EQ(out[0].center, Vec2(110, 130));
  EXPECT_EQ(out[1].center, Vec2(90, 130));
  EXPECT_EQ(out[2].center, Vec2(110, 70));
  EXPECT_EQ(out[3].center, Vec2(90, 70));
}

TEST(BrushMode, NamesRoundTrip) {
  for (BrushMode m : {BrushMode::Push, BrushMode::Paint, BrushMode::Erase, BrushMode::Pull}) {
    EXPECT_EQ(parseBrushMode(brushModeName(m)), m);
  }
  EXPECT_FALSE(parseBrushMode("smudge"));
}

}  // namespace
}  // namespace wp

namespace wp {
namespace {

// A dropper's drop of `count` at (300, 200), `steps` after it was laid.
Particles settledDrop(Stepper& stepper, std::size_t count, int steps) {
  const Params params;
  Particles water;
  std::vector<BrushSample> laid;
  for (const Vec2& p : dropPoints(Vec2(300, 200), count, params))
    laid.push_back(BrushSample{p, 4, BrushMode::Paint});
  stepper.step(water, params, laid);
  for (int s = 0; s < steps; ++s) stepper.step(water, params, {});
  return water;
}

// A settled dropper's drop of `count` at (300, 200), then a needle of `radius` pulled from
// its centre `length` units along +y at `speed` units a step, and 20 steps more. Returns
// how far the water's far end (its greatest y) moved.
double needleDraw(Stepper& stepper, std::size_t count, double radius, double length, double speed,
                  Particles* out = nullptr) {
  const Params params;
  Particles water = settledDrop(stepper, count, 40);
  auto farEnd = [&] {
    double y = -1e9;
    for (const Vec2& p : water.position) y = std::max(y, p.y());
    return y;
  };
  const double before = farEnd();
  for (double at = 0; at < length;) {
    const double move = std::min(speed, length - at);
    const BrushSample pull{Vec2(300, 200 + at), radius, BrushMode::Pull, Vec2(0, move)};
    stepper.step(water, params, std::span<const BrushSample>(&pull, 1));
    at += move;
  }
  for (int s = 0; s < 20; ++s) stepper.step(water, params, {});
  if (out) *out = water;
  return farEnd() - before;
}

// Before the needle gathered, a slow pull drew nothing (2 units a step moved a 37-particle
// drop's end 5.2 units, 4 units a step 58). The needle now gathers what it holds to its front
// first.
TEST(Needle, DrawsWaterOutOfADropAtAnySpeed) {
  const auto stepper = makeStepper(StepperKind::Fast);
  for (const std::size_t count : {37u, 120u}) {
    for (const double speed : {1.0, 2.0, 3.0, 8.0}) {
      Particles water;
      EXPECT_GE(needleDraw(*stepper, count, 8, 30, speed, &water), 20)
          << count << " particles, " << speed << " units a step";
      if (count == 120 && speed > 1) {
        EXPECT_GE(countRegions(water), 2u) << "drawn out of the drop, not carried: " << speed;
      }
    }
  }
}

// A needle in the hand, as the app records it: the pointer moves by whole pixels, so the
// samples turn between 0° and 45° (here one in three goes down too), and one step in four
// has none. Version 7's rule laid the line behind each sample's own move, zig-zag, and a
// 19-particle drop reeled it back in whole; version 8 lays it behind what the needle holds.
// Returns the water's width along the pull (x), 80 steps after it.
double handHeldPull(Stepper& stepper, std::size_t count, double offset, NeedleRule rule,
                    Particles* out = nullptr) {
  const Params params;
  Particles water = settledDrop(stepper, count, 60);
  Vec2 at(300 + offset, 200);
  for (int s = 0, k = 0; k < 60; ++s) {
    if (s % 4 == 3) {
      stepper.step(water, params, {});
      continue;
    }
    BrushSample pull{at, 8.3, BrushMode::Pull, Vec2(-1.44, k % 3 == 2 ? 1.44 : 0)};
    pull.needle = rule;
    stepper.step(water, params, std::span<const BrushSample>(&pull, 1));
    at += pull.motion;
    ++k;
  }
  for (int s = 0; s < 80; ++s) stepper.step(water, params, {});
  double lo = 1e9, hi = -1e9;
  for (const Vec2& p : water.position) {
    lo = std::min(lo, p.x());
    hi = std::max(hi, p.x());
  }
  if (out) *out = water;
  return hi - lo;
}

TEST(Needle, AHandHeldNeedlesLineStaysDrawn) {
  const auto fast = makeStepper(StepperKind::Fast);
  const auto reference = makeStepper(StepperKind::Reference);
  for (const std::size_t count : {19u, 37u}) {
    for (const double offset : {0.0, 6.0}) {  // from the drop's centre, or its edge
      Particles a, b;
      EXPECT_GE(handHeldPull(*fast, count, offset, NeedleRule::Version8, &a), 40)
          << count << " particles, the needle " << offset << " from the centre";
      handHeldPull(*reference, count, offset, NeedleRule::Version8, &b);
      EXPECT_EQ(a.position, b.position) << count << ", " << offset;
      EXPECT_EQ(a.region, b.region) << count << ", " << offset;
    }
  }
  EXPECT_LT(handHeldPull(*fast, 19, 0, NeedleRule::Version7), 10) << "version 7's rule, kept";
}

// The needle's rule is phase 2's, the same in both steppers: bit for bit at every speed.
TEST(Needle, BothSteppersAgreeBitForBitAtEverySpeed) {
  const auto fast = makeStepper(StepperKind::Fast);
  const auto reference = makeStepper(StepperKind::Reference);
  for (const double speed : {1.0, 2.0, 4.0, 8.0}) {
    Particles a, b;
    needleDraw(*fast, 60, 8, 24, speed, &a);
    needleDraw(*reference, 60, 8, 24, speed, &b);
    EXPECT_EQ(a.position, b.position) << speed;
    EXPECT_EQ(a.region, b.region) << speed;
  }
}

// A pull of the rule before version 7 (NeedleRule::Version5) is what it was: from a
// settled drop a slow one draws nothing, as it did.
TEST(Needle, ThePullsOfOldFilesKeepTheirRule) {
  const Params params;
  Particles water;
  for (const Vec2& p : dropPoints(Vec2(300, 200), 37, params)) water.add(p, 0);
  const auto stepper = makeStepper(StepperKind::Fast);
  for (int s = 0; s < 40; ++s) stepper->step(water, params, {});
  Particles old = water;
  for (int k = 0; k < 15; ++k) {
    BrushSample pull{Vec2(300, 200 + 2 * k), 8, BrushMode::Pull, Vec2(0, 2)};
    pull.needle = NeedleRule::Version5;
    stepper->step(old, params, std::span<const BrushSample>(&pull, 1));
  }
  double farEnd = 0;
  for (const Vec2& p : old.position) farEnd = std::max(farEnd, p.y() - 200);
  EXPECT_LT(farEnd, 10);
}

}  // namespace
}  // namespace wp
