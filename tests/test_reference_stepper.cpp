// The reference stepper, one method step at a time, against numbers worked out by hand
// with the default parameters: d1 = 12, d2 = 6, L1 = 5, L2 = 3, α = k·Δt² = 0.1, and S8
// within d2 (the default cohesion) or at any distance (kUnbounded).
#include "sim/internal/reference_stepper.h"

#include "test_util.h"

#include <gtest/gtest.h>

namespace wp {
namespace {

using test::makeWater;

constexpr double kEps = 1e-12;
const Params kUnbounded{.cohesion = Cohesion::Unbounded};

void expectAt(const Particles& w, std::size_t i, double x, double y) {
  EXPECT_NEAR(w.position[i].x(), x, kEps) << "particle " << i;
  EXPECT_NEAR(w.position[i].y(), y, kEps) << "particle " << i;
}

TEST(PairPhase, S3DifferentRegionsAtFirstActionDistanceDoNothing) {
  Particles w = makeWater({{0, 0, 1}, {12, 0, 2}});  // D = d1 exactly
  referencePairPhase(w, Params{});
  expectAt(w, 0, 0, 0);
  expectAt(w, 1, 12, 0);
  EXPECT_NE(w.region[0], w.region[1]);
}

TEST(PairPhase, S3JustInsideFirstActionDistanceAttracts) {
  Particles w = makeWater({{0, 0, 1}, {11.5, 0, 2}});
  referencePairPhase(w, Params{});
  // α(D − L1) = 0.1 · 6.5 = 0.65 each, towards each other; D becomes 10.2: no merge.
  expectAt(w, 0, 0.65, 0);
  expectAt(w, 1, 10.85, 0);
  EXPECT_NE(w.region[0], w.region[1]);
}

TEST(PairPhase, S4AtOrBelowFirstRestDistanceMergesWithoutMoving) {
  for (double d : {5.0, 4.0, 0.0}) {
    Particles w = makeWater({{1, 1, 7}, {1 + d, 1, 9}});
    referencePairPhase(w, Params{});
    expectAt(w, 0, 1, 1);
    expectAt(w, 1, 1 + d, 1);
    // A tie in size: i's region takes j's ID.
    EXPECT_EQ(w.region[0], 9u) << "D = " << d;
    EXPECT_EQ(w.region[1], 9u);
  }
}

TEST(PairPhase, S5SpringOfFirstRestDistance) {
  Particles w = makeWater({{0, 0, 1}, {6, 8, 2}});  // D = 10
  referencePairPhase(w, Params{});
  // Each end moves α(D − L1) = 0.5 along the line: (0.3, 0.4) and (5.7, 7.6); D = 9.
  expectAt(w, 0, 0.3, 0.4);
  expectAt(w, 1, 5.7, 7.6);
  EXPECT_NE(w.region[0], w.region[1]);
}

TEST(PairPhase, S6MergesOnTheRecomputedDistance) {
  // D = 6.2 ≥ d2 before, 6.2 − 2·0.1·1.2 = 5.96 < d2 after S5: merge.
  Particles merged = makeWater({{0, 0, 1}, {6.2, 0, 2}});
  referencePairPhase(merged, Params{});
  expectAt(merged, 0, 0.12, 0);
  expectAt(merged, 1, 6.08, 0);
  EXPECT_EQ(merged.region[0], merged.region[1]);
  EXPECT_EQ(merged.region[0], 2u);  // tie: i takes j's ID

  // D = 6.3 → 6.04 after S5: still ≥ d2, no merge.
  Particles apart = makeWater({{0, 0, 1}, {6.3, 0, 2}});
  referencePairPhase(apart, Params{});
  expectAt(apart, 0, 0.13, 0);
  expectAt(apart, 1, 6.17, 0);
  EXPECT_NE(apart.region[0], apart.region[1]);
}

TEST(PairPhase, S7SmallerRegionTakesTheLargerOnesIdAndLaterPairsSeeIt) {
  // Particle 0 alone in region 5; particles 1 and 2 in region 8. Pair (0, 1) is at D = 4:
  // immediate merge, and region 5 (1 particle) takes ID 8 (2 particles) though it is i's.
  // Pair (0, 2) is then a same-region pair: unbounded, S8 acts at D = 100, far beyond d1.
  Particles w = makeWater({{0, 0, 5}, {4, 0, 8}, {100, 0, 8}});
  referencePairPhase(w, kUnbounded);
  EXPECT_EQ(w.region, (std::vector<RegionId>{8, 8, 8}));
  // (0, 2): move α(100 − 3) = 9.7 each: 0 → 9.7, 2 → 90.3.
  // (1, 2): D = 86.3, move 8.33 each: 1 → 12.33, 2 → 81.97.
  expectAt(w, 0, 9.7, 0);
  expectAt(w, 1, 12.33, 0);
  expectAt(w, 2, 81.97, 0);
}

TEST(PairPhase, S7LaterPairsSeeTheMergeWithinSecondActionDistance) {
  // As above with S8 within d2: (0, 1) merges at D = 4 (S4, no move); (0, 2) is then a
  // same-region pair at D = 5.5 < d2: move α(5.5 − 3) = 0.25 each, towards each other
  // (0 → −0.25, 2 → 5.25, along −y); (1, 2) at D = √(16 + 5.25²) = 6.6 ≥ d2: nothing.
  Particles w = makeWater({{0, 0, 5}, {4, 0, 8}, {0, -5.5, 8}});
  referencePairPhase(w, Params{});
  EXPECT_EQ(w.region, (std::vector<RegionId>{8, 8, 8}));
  expectAt(w, 0, 0, -0.25);
  expectAt(w, 1, 4, 0);
  expectAt(w, 2, 0, -5.25);
}

TEST(PairPhase, S7LargerRegionOfIKeepsItsId) {
  // i's region (2 particles) is larger: j's region takes i's ID.
  Particles w = makeWater({{0, 0, 3}, {0, 1, 3}, {4, 0, 4}});
  referencePairPhase(w, Params{});
  EXPECT_EQ(w.region, (std::vector<RegionId>{3, 3, 3}));
}

TEST(PairPhase, S7MergesEveryParticleOfTheSmallerRegion) {
  // Region 1 has three particles far apart; region 2 one particle next to its first.
  // Region 2 is smaller, so it becomes 1; nothing of region 1 changes ID.
  Particles w = makeWater({{0, 0, 2}, {3, 0, 1}, {500, 0, 1}, {-500, 0, 1}});
  referencePairPhase(w, Params{});
  EXPECT_EQ(w.region, (std::vector<RegionId>{1, 1, 1, 1}));
}

TEST(PairPhase, S8UnboundedActsAtAnyDistance) {
  Particles far = makeWater({{0, 0, 1}, {1000, 0, 1}});
  referencePairPhase(far, kUnbounded);
  expectAt(far, 0, 99.7, 0);
  expectAt(far, 1, 900.3, 0);
}

TEST(PairPhase, S8WithinSecondActionDistanceActsOnlyBelowIt) {
  // Just below d2 = 6: move α(5.9 − 3) = 0.29 each, towards each other.
  Particles below = makeWater({{0, 0, 1}, {5.9, 0, 1}});
  referencePairPhase(below, Params{});
  expectAt(below, 0, 0.29, 0);
  expectAt(below, 1, 5.61, 0);
  // At d2 exactly and just beyond it: nothing, however long the pair stays one region.
  for (double d : {6.0, 6.1, 11.9, 1000.0}) {
    Particles w = makeWater({{0, 0, 1}, {d, 0, 1}});
    referencePairPhase(w, Params{});
    expectAt(w, 0, 0, 0);
    expectAt(w, 1, d, 0);
  }
}

TEST(PairPhase, S8UnboundedActsAtAndBeyondSecondActionDistance) {
  // The same pairs as above, unbounded: α(6 − 3) = 0.3 and α(6.1 − 3) = 0.31 each.
  Particles below = makeWater({{0, 0, 1}, {5.9, 0, 1}});
  referencePairPhase(below, kUnbounded);
  expectAt(below, 0, 0.29, 0);
  expectAt(below, 1, 5.61, 0);
  Particles at = makeWater({{0, 0, 1}, {6, 0, 1}});
  referencePairPhase(at, kUnbounded);
  expectAt(at, 0, 0.3, 0);
  expectAt(at, 1, 5.7, 0);
  Particles beyond = makeWater({{0, 0, 1}, {6.1, 0, 1}});
  referencePairPhase(beyond, kUnbounded);
  expectAt(beyond, 0, 0.31, 0);
  expectAt(beyond, 1, 5.79, 0);
}

TEST(PairPhase, S8PushesApartBelowSecondRestDistance) {
  Particles close = makeWater({{0, 0, 1}, {1, 0, 1}});
  referencePairPhase(close, Params{});
  expectAt(close, 0, -0.2, 0);
  expectAt(close, 1, 1.2, 0);
}

TEST(PairPhase, S8CoincidentParticlesSeparateAlongX) {
  Particles same = makeWater({{2, 3, 1}, {2, 3, 1}});
  referencePairPhase(same, Params{});
  // û = (1, 0), move = α(0 − 3) = −0.3: i goes +x, j goes −x.
  expectAt(same, 0, 2.3, 3);
  expectAt(same, 1, 1.7, 3);
}

TEST(PairPhase, UpdatesInPlaceInPairOrder) {
  // Three particles of one region on a line; each pair sees the previous pair's moves.
  Particles w = makeWater({{0, 0, 1}, {10, 0, 1}, {20, 0, 1}});
  referencePairPhase(w, kUnbounded);
  // (0,1): D 10 → move 0.7: 0.7, 9.3.  (0,2): D 19.3 → move 1.63: 2.33, 18.37.
  // (1,2): D 9.07 → move 0.607: 9.907, 17.763.
  expectAt(w, 0, 2.33, 0);
  expectAt(w, 1, 9.907, 0);
  expectAt(w, 2, 17.763, 0);
}

TEST(PairPhase, WithinSecondActionDistanceUpdatesInPlaceInPairOrder) {
  // A chain of one region 5 apart: (0,1) D 5 → move 0.2: 0.2, 4.8. (0,2) D 9.8 ≥ d2:
  // nothing. (1,2): D 5.2, seen only because (0,1) moved 1 → move 0.22: 5.02, 9.78.
  Particles w = makeWater({{0, 0, 1}, {5, 0, 1}, {10, 0, 1}});
  referencePairPhase(w, Params{});
  expectAt(w, 0, 0.2, 0);
  expectAt(w, 1, 5.02, 0);
  expectAt(w, 2, 9.78, 0);
}

TEST(SplitPhase, RegionPulledApartSplitsIntoConnectedParts) {
  // One region: 0–5 within d2 (connected), 20 far away; and 30–35–40 connected only
  // transitively (30–40 is 10 apart).
  Particles w = makeWater({{0, 0, 4}, {5, 0, 4}, {20, 0, 4}, {30, 0, 4}, {35, 0, 4}, {40, 0, 4}});
  referenceSplitPhase(w, Params{});
  EXPECT_EQ(w.region, (std::vector<RegionId>{0, 0, 1, 2, 2, 2}));
}

TEST(SplitPhase, ExactlySecondActionDistanceIsNotConnected) {
  Particles w = makeWater({{0, 0, 1}, {6, 0, 1}});
  referenceSplitPhase(w, Params{});
  EXPECT_NE(w.region[0], w.region[1]);
}

TEST(SplitPhase, DifferentRegionsStayApartWhenClose) {
  Particles w = makeWater({{0, 0, 1}, {1, 0, 2}});
  referenceSplitPhase(w, Params{});
  EXPECT_NE(w.region[0], w.region[1]);
}

TEST(Step, BrushPullsARegionApartAndPhaseThreeSplitsIt) {
  Particles w = makeWater({{-1, 0, 3}, {1, 0, 3}});
  const BrushSample brush{Vec2(0, 0), 10.0, BrushMode::Push};
  referenceStep(w, Params{}, std::span(&brush, 1));
  // Phase 1, S8 at D = 2: move −0.1 each → ∓1.1. Phase 2 pushes both to the rim at ±10.
  expectAt(w, 0, -10, 0);
  expectAt(w, 1, 10, 0);
  EXPECT_NE(w.region[0], w.region[1]);
}

TEST(Step, RegionsComeOutCanonical) {
  Particles w = makeWater({{0, 0, 9}, {100, 0, 4}, {200, 0, 9}});
  referenceStep(w, Params{}, {});
  // 0 and 2 share region 9 but are ~180 apart after S8: split. Labels 0, 1, 2 in order.
  EXPECT_EQ(w.region, (std::vector<RegionId>{0, 1, 2}));
}

TEST(Step, IsDeterministic) {
  const Params params;
  Particles a = test::randomWater(300, 200, 150, 42, 40);
  Particles b = a;
  const BrushSample brushes[] = {{Vec2(100, 70), 15, BrushMode::Push},
                                 {Vec2(30, 30), 1, BrushMode::Paint},
                                 {Vec2(150, 100), 8, BrushMode::Erase}};
  for (int s = 0; s < 5; ++s) {
    referenceStep(a, params, brushes);
    referenceStep(b, params, brushes);
  }
  EXPECT_TRUE(test::sameBits(a, b));
  EXPECT_EQ(a.region, b.region);
}

TEST(Step, ManyStepsStayFiniteAndBead) {
  // Unbounded, a pool of one region contracts: after a few steps its particles sit near
  // its centre.
  Particles w = test::randomWater(200, 60, 60, 7, 1);
  for (int s = 0; s < 30; ++s) referenceStep(w, kUnbounded, {});
  for (const Vec2& p : w.position) {
    ASSERT_TRUE(std::isfinite(p.x()) && std::isfinite(p.y()));
  }
  Vec2 c = Vec2::Zero();
  for (const Vec2& p : w.position) c += p;
  c /= static_cast<double>(w.size());
  for (const Vec2& p : w.position) EXPECT_LT((p - c).norm(), 10.0);
}

TEST(Step, WithinSecondActionDistanceAPoolBreaksUpWithinItsOwnArea) {
  // The same pool with S8 within d2 does not gather at its centre: it breaks up into
  // several drops that stay where the pool was (within d1 of its square).
  Particles w = test::randomWater(200, 60, 60, 7, 1);
  for (int s = 0; s < 30; ++s) referenceStep(w, Params{}, {});
  double farthest = 0;
  Vec2 c = Vec2::Zero();
  for (const Vec2& p : w.position) c += p;
  c /= static_cast<double>(w.size());
  for (const Vec2& p : w.position) {
    ASSERT_TRUE(std::isfinite(p.x()) && std::isfinite(p.y()));
    EXPECT_GT(p.x(), -12.0);
    EXPECT_LT(p.x(), 72.0);
    EXPECT_GT(p.y(), -12.0);
    EXPECT_LT(p.y(), 72.0);
    farthest = std::max(farthest, (p - c).norm());
  }
  EXPECT_GT(farthest, 20.0);  // not one drop at the centre
  EXPECT_GT(countRegions(w), 3u);
}

}  // namespace
}  // namespace wp
