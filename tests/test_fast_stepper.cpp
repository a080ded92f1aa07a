// The fast stepper against the reference, bit for bit: every coordinate of every particle
// and every region label (both label canonically), after every step, brushes included,
// under both readings of S8 (every test of FastStepperMatches runs once for each).
#include "sim/internal/fast_stepper.h"

#include "sim/internal/reference_stepper.h"
#include "sim/internal/spring.h"
#include "sim/stepper.h"
#include "support/scenes.h"
#include "test_brushes.h"
#include "test_util.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <random>
#include <string>
#include <vector>

namespace wp {
namespace {

using test::makeWater;
using test::randomScript;
using test::randomWater;
using test::sameBits;
using test::Script;

// Steps a copy of `start` with each stepper, comparing after every step. The fast stepper
// object is reused across steps, as the app uses it.
void expectSameAsReference(const Particles& start, const Params& params, const Script& script,
                           const std::string& what) {
  Particles ref = start, fast = start;
  FastStepper stepper;
  for (std::size_t s = 0; s < script.size(); ++s) {
    referenceStep(ref, params, script[s]);
    stepper.step(fast, params, script[s]);
    ASSERT_EQ(ref.size(), fast.size()) << what << ", step " << s;
    ASSERT_TRUE(sameBits(ref, fast)) << what << ": positions differ after step " << s;
    ASSERT_EQ(ref.region, fast.region) << what << ": regions differ after step " << s;
  }
}

void expectSameAsReference(const Particles& start, const Params& params, int steps, unsigned seed,
                           const std::string& what) {
  expectSameAsReference(start, params, randomScript(start, steps, seed), what);
}

class FastStepperMatches : public ::testing::TestWithParam<Cohesion> {
 protected:
  // `p` with this test's cohesion.
  Params with(Params p = {}) const {
    p.cohesion = GetParam();
    return p;
  }
};

INSTANTIATE_TEST_SUITE_P(BothCohesions, FastStepperMatches,
                         ::testing::Values(Cohesion::SecondActionDistance, Cohesion::Unbounded),
                         [](const ::testing::TestParamInfo<Cohesion>& p) {
                           return p.param == Cohesion::Unbounded ? "Unbounded" : "WithinD2";
                         });

TEST_P(FastStepperMatches, ReferenceOnEveryScene) {
  const Params params = with();
  unsigned seed = 1;
  for (SceneKind kind : {SceneKind::Scattered, SceneKind::Contour, SceneKind::Pool}) {
    for (std::size_t n : {150, 400}) {
      const int scenes = n < 300 ? 3 : 1;
      for (int k = 0; k < scenes; ++k, ++seed) {
        expectSameAsReference(makeScene(kind, n, seed, params), params, 60, seed,
                              std::string(sceneName(kind)) + " n=" + std::to_string(n) +
                                  " seed=" + std::to_string(seed));
        if (HasFatalFailure()) return;
      }
    }
  }
}

// Inks, bleed and drying (sim/ink.h): the pigment and the stain bit for bit too, and the
// particles that dry and the regions they leave, on every scene of the test above.
TEST_P(FastStepperMatches, ReferenceWithInksBleedAndDrying) {
  unsigned seed = 500;
  for (const auto& [bleed, drying] : {std::pair{2.0, 0.0}, {0.0, 0.8}, {5.0, 0.8}}) {
    Params params = with();
    params.bleed = bleed;
    params.drying = drying;
    for (SceneKind kind : {SceneKind::Scattered, SceneKind::Contour, SceneKind::Pool}) {
      for (std::size_t n : {150, 400}) {
        ++seed;
        Particles water = makeScene(kind, n, seed, params);
        for (std::size_t i = 0; i < water.size(); ++i)
          water.pigment[i] = test::someInk(i * 7 + seed);
        const std::string what = std::string(sceneName(kind)) + " n=" + std::to_string(n) +
                                 " bleed=" + std::to_string(bleed) +
                                 " drying=" + std::to_string(drying);
        expectSameAsReference(water, params, randomScript(water, 60, seed, 0.7, true), what);
        if (HasFatalFailure()) return;
      }
    }
  }
}

TEST_P(FastStepperMatches, ReferenceWithoutBrushes) {
  const Params params = with();
  for (SceneKind kind : {SceneKind::Scattered, SceneKind::Contour}) {
    expectSameAsReference(makeScene(kind, 500, 7, params), params, Script(50),
                          std::string(sceneName(kind)) + " n=500");
  }
}

// Few large regions spread over the whole box, their particles interleaved in index
// order: same-region springs at long range move i far during its sweep, so candidate
// lists go stale and are asked for again, and merges join lists mid-sweep.
TEST_P(FastStepperMatches, ReferenceWithLargeInterleavedRegions) {
  const Params params = with();
  unsigned seed = 100;
  for (RegionId regions : {2u, 40u}) {
    for (double side : {80.0, 400.0}) {
      ++seed;
      expectSameAsReference(randomWater(200, side, side, seed, regions), params, 50, seed,
                            "regions=" + std::to_string(regions) + " side=" + std::to_string(side));
      if (HasFatalFailure()) return;
    }
  }
}

// Particles exactly d1, d2, L1, L2 apart (and coincident), on lattices where those
// distances are exact in floating point: the boundary cases of S3, S4, S6.
TEST_P(FastStepperMatches, ReferenceOnThresholdDistances) {
  const Params params = with();
  const double gaps[] = {params.firstActionDistance,
                         params.secondActionDistance,
                         params.firstRestDistance,
                         params.secondRestDistance,
                         0.0,
                         10.0,
                         7.5};
  unsigned seed = 200;
  for (double gx : gaps) {
    for (double gy : {params.firstActionDistance, 0.0}) {
      Particles w;
      for (int y = 0; y < 8; ++y) {
        for (int x = 0; x < 12; ++x) w.add(Vec2(16 + x * gx, 16 + y * gy), 0);
      }
      for (std::size_t i = 0; i < w.size(); ++i) w.region[i] = static_cast<RegionId>(i);
      ++seed;
      expectSameAsReference(w, params, 50, seed,
                            "gap " + std::to_string(gx) + " x " + std::to_string(gy));
      if (HasFatalFailure()) return;
    }
  }
}

// Push brushes with particles exactly on their rim (D = rb) and exactly at rb + rp
// (S10, S12): integer lattices and 3-4-5 distances are exact in floating point.
TEST_P(FastStepperMatches, ReferenceOnBrushBoundaries) {
  const Params params = with();  // rp = 2
  Particles w;
  for (int y = 0; y < 13; ++y) {
    for (int x = 0; x < 13; ++x) w.add(Vec2(x, y), static_cast<RegionId>(w.size()));
  }
  Script script(50);
  for (std::size_t s = 0; s < script.size(); ++s) {
    const double c = 3.0 + static_cast<double>(s % 7);
    script[s].push_back(BrushSample{Vec2(c, c), 3.0, BrushMode::Push});  // rims at 3 and 5
    if (s % 3 == 0) script[s].push_back(BrushSample{Vec2(c, 6), 5.0, BrushMode::Push});
    if (s % 7 == 0) script[s].push_back(BrushSample{Vec2(2, c), 3.0, BrushMode::Erase});
  }
  expectSameAsReference(w, params, script, "lattice under brushes");
}

// The needle's pulls (an action beside S9-S14, applied by both steppers in phase 2): over
// water, at the canvas's edge and beyond it, over no water, and with the other brushes.
TEST_P(FastStepperMatches, ReferenceWithTheNeedlesPulls) {
  const Params params = with();
  unsigned seed = 40;
  for (SceneKind kind : {SceneKind::Scattered, SceneKind::Contour, SceneKind::Pool}) {
    const Particles water = makeScene(kind, 300, seed, params);
    Script script = randomScript(water, 40, seed);
    std::mt19937_64 rng(seed++);
    std::uniform_real_distribution<double> u(-1, 1);
    for (std::size_t s = 0; s < script.size(); ++s) {
      // A needle drawn across the scene, from its edge out past it, a small step a sample.
      const Vec2 at = water.position[s % water.size()];
      script[s].push_back(
          BrushSample{at, 6 + 4 * std::abs(u(rng)), BrushMode::Pull, Vec2(3 * u(rng), 3 * u(rng))});
      script[s].push_back(BrushSample{Vec2(-5.0 - static_cast<double>(s), 0), 8, BrushMode::Pull,
                                      Vec2(-2, 1)});  // at and past the canvas's edge
    }
    expectSameAsReference(water, params, script, std::string("pulls on ") + sceneName(kind));
    if (HasFatalFailure()) return;
  }
  Script overNothing(5, {BrushSample{Vec2(10, 10), 8, BrushMode::Pull, Vec2(1, 1)}});
  expectSameAsReference(Particles{}, params, overNothing, "pulls over no water");
}

TEST_P(FastStepperMatches, ReferenceOnCoincidentParticles) {
  const Params params = with();
  std::mt19937_64 rng(5);
  Particles w;
  for (int i = 0; i < 300; ++i) {
    // Five spots, each holding many particles at exactly the same point.
    const int spot = static_cast<int>(rng() % 5);
    w.add(Vec2(20.0 * spot, spot % 2 == 0 ? 0.0 : 11.0), static_cast<RegionId>(i % 7));
  }
  expectSameAsReference(w, params, 50, 6, "coincident");
}

TEST_P(FastStepperMatches, ReferenceOnLargeRegions) {
  const Params params = with();
  // A pool that becomes one region of 500 particles, and 250 in a single region
  // from the start, spread wide (all-pairs springs at long range).
  expectSameAsReference(makeScene(SceneKind::Pool, 500, 3, params), params, 50, 8, "pool 500");
  expectSameAsReference(randomWater(250, 900, 500, 9, 1), params, 50, 10, "one wide region");
}

TEST_P(FastStepperMatches, ReferenceOnOtherParameters) {
  unsigned seed = 300;
  for (const Params& params :
       {with(Params{.firstActionDistance = 30.0}),
        with(Params{.firstActionDistance = 6.5, .secondActionDistance = 6.0}),
        with(Params{.stiffness = 50.0}), with(Params{.secondRestDistance = 0.5, .interval = 0.05}),
        with(Params{
            .firstActionDistance = 14.0, .secondActionDistance = 8.0, .firstRestDistance = 6.0})}) {
    for (SceneKind kind : {SceneKind::Scattered, SceneKind::Contour}) {
      ++seed;
      expectSameAsReference(makeScene(kind, 250, seed, params), params, 50, seed,
                            std::string(sceneName(kind)) + " seed " + std::to_string(seed));
      if (HasFatalFailure()) return;
    }
  }
}

// Phase 3 (the split) where its grid's cells matter: lattices with diagonal neighbours at
// d2 apart, give or take rounding; pairs of one region just over d2 apart, which must
// split wherever they lie across the cells; clusters so far apart that the grids grow
// wider cells.
TEST_P(FastStepperMatches, ReferenceWhereTheSplitGridMatters) {
  const Params params = with();
  const double d2 = params.secondActionDistance;
  unsigned seed = 500;
  for (double gap : {d2 * std::sqrt(0.5), d2 * std::sqrt(0.5) * (1 - 1e-4), d2 / 2, d2}) {
    Particles w;
    for (int y = 0; y < 10; ++y) {
      for (int x = 0; x < 10; ++x) w.add(Vec2(7 + x * gap, 3 + y * gap), (x + y) % 3);
    }
    ++seed;
    expectSameAsReference(w, params, 50, seed, "lattice gap " + std::to_string(gap));
    if (HasFatalFailure()) return;
  }
  // Pairs of one region just over d2 apart diagonally, and further than d1 from the rest
  // (packed closely enough for the grid to keep its cells small): with S8 within d2
  // nothing moves them, and each must split in two, wherever it lies across the cells.
  Particles pairs;
  const double g = d2 * std::sqrt(0.5) * (1 + 1e-12);
  for (int k = 0; k < 40; ++k) {
    const Vec2 at(18.0 * (k % 8) + 0.37 * k, 18.0 * (k / 8) + 0.23 * k);
    pairs.add(at, 2 * k);
    pairs.add(at + Vec2(g, k % 2 == 0 ? g : -g), 2 * k);
  }
  expectSameAsReference(pairs, params, 5, 520, "diagonal pairs");
  if (HasFatalFailure()) return;
  Particles sparse;
  for (int cluster = 0; cluster < 6; ++cluster) {
    const Particles drop = randomWater(40, 20, 20, 600 + cluster, 4);
    for (std::size_t i = 0; i < drop.size(); ++i) {
      sparse.add(drop.position[i] + Vec2(1e7 * cluster, -3e6 * (cluster % 2)),
                 drop.region[i] + 10 * cluster);
    }
  }
  expectSameAsReference(sparse, params, 50, 610, "clusters far apart");
}

// Labels as files or other code may leave them: not canonical, sparse, huge.
TEST_P(FastStepperMatches, ReferenceWhateverTheLabels) {
  const Params params = with();
  Particles w = randomWater(200, 120, 120, 11, 30);
  for (RegionId& r : w.region) r = r * 7 + 3;
  expectSameAsReference(w, params, 50, 12, "sparse labels");
  for (RegionId& r : w.region) r = 4000000000u - r;
  expectSameAsReference(w, params, 50, 13, "huge labels");
}

// What the fast path does not cover falls back to the reference, and must still agree.
TEST_P(FastStepperMatches, ReferenceOnUnusualInput) {
  const Params params = with();
  expectSameAsReference(Particles{}, params, 5, 14, "empty");
  expectSameAsReference(makeWater({{3, 4, 9}}), params, 20, 15, "one particle");
  expectSameAsReference(makeWater({{0, 0, 1}, {6.2, 0, 2}}), params, 20, 16, "two particles");

  Params invalid = with();
  invalid.secondActionDistance = 20;  // d2 > d1: not valid, stepped as written anyway
  expectSameAsReference(makeScene(SceneKind::Scattered, 200, 17, invalid), invalid, 20, 17,
                        "invalid parameters");

  Particles far = makeScene(SceneKind::Scattered, 200, 18, params);
  far.position[5] = Vec2(3e13, -2e13);  // beyond the fast path's coordinate bound
  expectSameAsReference(far, params, 20, 18, "far particle");

  Particles painted = makeScene(SceneKind::Contour, 200, 19, params);
  Script script = randomScript(painted, 20, 19);
  script[3].push_back(BrushSample{Vec2(5e13, 5e13), 10, BrushMode::Paint});
  script[4].push_back(BrushSample{Vec2(5e13, 5e13), 10, BrushMode::Erase});
  expectSameAsReference(painted, params, script, "paint far away");
}

// The stepper keeps buffers between calls but no state: any water, any order.
TEST_P(FastStepperMatches, TrustsNothingFromTheLastCall) {
  const Params params = with();
  FastStepper stepper;
  Particles a = makeScene(SceneKind::Scattered, 500, 20, params);
  Particles b = makeScene(SceneKind::Contour, 300, 21, params);
  Particles refA = a, refB = b;
  for (int s = 0; s < 10; ++s) {
    stepper.step(a, params, {});
    referenceStep(refA, params, {});
    stepper.step(b, params, {});
    referenceStep(refB, params, {});
    // Someone else moves the water between steps.
    a.position[static_cast<std::size_t>(s)] += Vec2(3.0, -1.0);
    refA.position[static_cast<std::size_t>(s)] += Vec2(3.0, -1.0);
    b.region[static_cast<std::size_t>(s)] = 0;
    refB.region[static_cast<std::size_t>(s)] = 0;
  }
  EXPECT_TRUE(sameBits(a, refA));
  EXPECT_TRUE(sameBits(b, refB));
  EXPECT_TRUE(samePartition(a.region, refA.region));
  EXPECT_TRUE(samePartition(b.region, refB.region));
}

TEST_P(FastStepperMatches, IsWhatMakeStepperGivesForFast) {
  const Params params = with();
  Particles w = makeScene(SceneKind::Scattered, 400, 22, params), ref = w;
  const auto fast = makeStepper(StepperKind::Fast);
  ASSERT_NE(dynamic_cast<FastStepper*>(fast.get()), nullptr);
  for (int s = 0; s < 5; ++s) {
    fast->step(w, params, {});
    referenceStep(ref, params, {});
  }
  EXPECT_TRUE(sameBits(w, ref));
  EXPECT_EQ(w.region, ref.region);
}

// Lines of water, one particle wide and one region: chains exactly L2, d2 and just
// under d2 apart, straight and bent, and two chains crossing. With S8 within d2 the
// next-but-one particle of a chain L2 apart sits exactly at d2 (2 · 3 = 6).
TEST_P(FastStepperMatches, ReferenceOnChains) {
  const Params params = with();
  unsigned seed = 400;
  for (double gap : {params.secondRestDistance, params.secondActionDistance, 5.999, 4.5}) {
    Particles w;
    for (int k = 0; k < 120; ++k) w.add(Vec2(10 + k * gap, 50), 0);                  // straight
    for (int k = 0; k < 120; ++k) w.add(Vec2(10 + k * gap, 90 + (k % 2) * gap), 1);  // zigzag
    for (int k = 0; k < 60; ++k) w.add(Vec2(10 + 30 * gap, 20 + k * gap), 2);        // crossing
    ++seed;
    expectSameAsReference(w, params, 50, seed, "chain gap " + std::to_string(gap));
    if (HasFatalFailure()) return;
  }
}

TEST(Scenes, AreDeterministicAndOfTheAskedSize) {
  for (SceneKind kind : {SceneKind::Scattered, SceneKind::Contour, SceneKind::Pool}) {
    const Particles a = makeScene(kind, 1234, 5), b = makeScene(kind, 1234, 5);
    const Particles c = makeScene(kind, 1234, 6);
    EXPECT_EQ(a.size(), 1234u) << sceneName(kind);
    EXPECT_TRUE(sameBits(a, b)) << sceneName(kind);
    EXPECT_FALSE(sameBits(a, c)) << sceneName(kind);
    EXPECT_EQ(countRegions(a), a.size()) << sceneName(kind) << ": each particle its own region";
    EXPECT_EQ(parseSceneKind(sceneName(kind)), kind);
  }
}

// The scenes are what their names say: scattered at a mean nearest spacing of about d2,
// outlines whose neighbours lie between d2 and d1, a pool closer than L1.
TEST(Scenes, HaveTheSpacingTheyPromise) {
  const Params params;
  auto nearest = [](const Particles& w, std::size_t i) {
    double best = 1e300;
    for (std::size_t j = 0; j < w.size(); ++j) {
      if (j != i) best = std::min(best, distance(w.position[i], w.position[j]));
    }
    return best;
  };
  const Particles contour = makeScene(SceneKind::Contour, 800, 1, params);
  for (std::size_t i = 0; i + 1 < contour.size(); ++i) {
    const double d = nearest(contour, i);
    EXPECT_GT(d, params.secondActionDistance) << i;
    EXPECT_LT(d, params.firstActionDistance) << i;
  }
  const Particles pool = makeScene(SceneKind::Pool, 800, 1, params);
  for (std::size_t i = 0; i < pool.size(); ++i) {
    EXPECT_LT(nearest(pool, i), params.firstRestDistance) << i;
  }
  const Particles scattered = makeScene(SceneKind::Scattered, 800, 1, params);
  const double side = params.secondActionDistance * std::sqrt(800.0);
  for (const Vec2& p : scattered.position) {
    EXPECT_TRUE(p.x() >= 0 && p.x() < side && p.y() >= 0 && p.y() < side);
  }
}

}  // namespace
}  // namespace wp
