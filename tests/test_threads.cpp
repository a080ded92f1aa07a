// The fast stepper on several threads: the same bits as the reference and as one thread,
// on the stepper tests' scenes, on paintings laid stroke by stroke, with inks, drying and
// the card tilted, and where many small regions merge across the cuts between the
// threads' strips. scripts/test runs these under ThreadSanitizer too.
#include "sim/internal/fast_stepper.h"
#include "sim/internal/reference_stepper.h"
#include "sim/stepper.h"
#include "support/scenes.h"
#include "test_brushes.h"
#include "test_util.h"

#include <gtest/gtest.h>

#include <string>

namespace wp {
namespace {

using test::sameBits;
using test::Script;

// Divides every step, however small (the tests' scenes are small), between as many
// threads as asked, whatever the cores, and shares its set-up between them.
Threading dividing(unsigned threads) {
  return Threading{.threads = threads,
                   .minParticlesPerThread = 0,
                   .beyondCores = true,
                   .anyWidth = true,
                   .shareSetUpFrom = 0};
}

constexpr unsigned kThreadCounts[] = {1, 2, 3, 8};

// Steps `start` by the script with `expected` and with the fast stepper on each thread
// count, comparing every position, pigment, stain and region after every step. Adds to
// `held` the steps, over all thread counts above 1, whose division held (ran divided to
// the end), and to `segmented` those of them kept in order in more than one segment.
void expectSameOnEveryThreadCount(const Particles& start, const Params& params,
                                  const Script& script, Stepper& expected, const std::string& what,
                                  std::uint64_t& held, std::uint64_t* segmented = nullptr) {
  std::vector<Particles> after(script.size());
  Particles truth = start;
  for (std::size_t s = 0; s < script.size(); ++s) {
    expected.step(truth, params, script[s]);
    after[s] = truth;
  }
  for (unsigned threads : kThreadCounts) {
    FastStepper stepper(dividing(threads));
    Particles water = start;
    for (std::size_t s = 0; s < script.size(); ++s) {
      stepper.step(water, params, script[s]);
      ASSERT_TRUE(sameBits(after[s], water))
          << what << ", " << threads << " threads: differ after step " << s;
      ASSERT_EQ(after[s].region, water.region)
          << what << ", " << threads << " threads: regions differ after step " << s;
    }
    if (threads > 1) held += stepper.divisions().divided - stepper.divisions().redone;
    if (segmented) *segmented += stepper.divisions().segmented;
  }
}

class ReferenceStepper final : public Stepper {
 public:
  void step(Particles& water, const Params& params, std::span<const BrushSample> b) override {
    referenceStep(water, params, b);
  }
};

class Threads : public ::testing::TestWithParam<Cohesion> {};
INSTANTIATE_TEST_SUITE_P(BothCohesions, Threads,
                         ::testing::Values(Cohesion::SecondActionDistance, Cohesion::Unbounded),
                         [](const ::testing::TestParamInfo<Cohesion>& p) {
                           return std::string(p.param == Cohesion::Unbounded ? "Unbounded"
                                                                             : "WithinD2");
                         });

// The stepper tests' three scenes, with brushes of every mode: the reference's bits on 1,
// 2, 3 and 8 threads.
TEST_P(Threads, SameBitsAsTheReferenceOnEveryScene) {
  const Params params{.cohesion = GetParam()};
  ReferenceStepper reference;
  std::uint64_t held = 0;
  unsigned seed = 1;
  for (SceneKind kind : {SceneKind::Scattered, SceneKind::Contour, SceneKind::Pool}) {
    for (std::size_t n : {700, 2500}) {
      const Particles start = makeScene(kind, n, seed, params);
      expectSameOnEveryThreadCount(start, params, test::randomScript(start, 25, seed++), reference,
                                   std::string(sceneName(kind)) + " n=" + std::to_string(n), held);
    }
  }
  // With S8 within d2 the steps divide (with unbounded cohesion phase 1 runs on one).
  if (GetParam() == Cohesion::SecondActionDistance) {
    EXPECT_GT(held, 100u);
  }
}

// A painting laid stroke by stroke with every tool, in symmetry, drops set down as it goes:
// merges every step, all over the card.
TEST_P(Threads, SameBitsWhileAPaintingIsLaid) {
  const Params params{.cohesion = GetParam()};
  const auto laid = laidPainting(900, 500, 260, 7);
  // The drops go in between steps, as the history's AddWater events do.
  auto run = [&](Stepper& stepper, std::vector<Particles>& states, auto check) {
    Particles water;
    for (std::size_t s = 0; s < laid.size(); ++s) {
      const RegionId region = static_cast<RegionId>(water.size());
      for (const Vec2& p : laid[s].drop) water.add(p, region);
      stepper.step(water, params, laid[s].brushes);
      check(s, water);
      states.push_back(water);
    }
  };
  std::vector<Particles> truth;
  ReferenceStepper reference;
  run(reference, truth, [](std::size_t, const Particles&) {});
  ASSERT_GT(truth.back().size(), 1000u);
  std::uint64_t held = 0;
  for (unsigned threads : kThreadCounts) {
    FastStepper stepper(dividing(threads));
    std::vector<Particles> states;
    run(stepper, states, [&](std::size_t s, const Particles& water) {
      ASSERT_TRUE(sameBits(truth[s], water)) << threads << " threads: differ after step " << s;
      ASSERT_EQ(truth[s].region, water.region) << threads << " threads: regions, step " << s;
    });
    if (threads > 1) held += stepper.divisions().divided - stepper.divisions().redone;
  }
  if (GetParam() == Cohesion::SecondActionDistance) {
    EXPECT_GT(held, 200u);
  }
}

// Inks that bleed, water that dries into stains, and the card tilted: the same bits.
TEST_P(Threads, SameBitsWithInksDryingAndTilt) {
  Params params{.cohesion = GetParam()};
  params.bleed = 2;
  params.drying = 0.02;
  params.tilt = 25;
  params.tiltDirection = 30;
  ReferenceStepper reference;
  Particles start = makeScene(SceneKind::Pool, 1800, 3, params);
  for (std::size_t i = 0; i < start.size(); ++i) start.pigment[i] = test::someInk(i / 40);
  std::uint64_t held = 0;
  expectSameOnEveryThreadCount(start, params, test::randomScript(start, 40, 5, 0.7, true),
                               reference, "inked pool", held);
}

// Rows of three-particle drops 1.5 d2 apart, every other row set off by half a gap, in
// shuffled order (so that the sweeps of neighbours come far apart in index, on different
// threads), two particles a region: each drop joins its neighbours in the first steps.
Particles rowsOfDrops(int rows, int columns, const Params& params, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::vector<Vec2> points;
  const double gap = 1.5 * params.secondActionDistance;
  for (int row = 0; row < rows; ++row) {
    for (int col = 0; col < columns; ++col) {
      const Vec2 c(col * gap + (row % 2) * gap / 2, row * gap * 0.9);
      for (const Vec2& p : dropPoints(c, 3, params)) points.push_back(p);
    }
  }
  std::shuffle(points.begin(), points.end(), rng);
  Particles start;
  for (std::size_t i = 0; i < points.size(); ++i)
    start.add(points[i], static_cast<RegionId>(i / 2));
  return start;
}

// Many small regions merging across the cuts: rowsOfDrops, each row across the whole card,
// pulled together in the first steps; then the bodies they make, pushed about. Regions
// spanning strips merge again and again.
TEST_P(Threads, SameBitsWhereManySmallRegionsMergeAcrossTheCuts) {
  const Params params{.cohesion = GetParam()};
  // Unbounded, the rows become bodies whose springs reach across them (the reference's n²
  // a step): fewer rows, as the threads divide only phase 3 then.
  const Particles start = rowsOfDrops(GetParam() == Cohesion::Unbounded ? 4 : 14, 60, params, 11);
  ReferenceStepper reference;
  Script script = test::randomScript(start, 30, 13, 0.4);
  for (std::size_t s = 0; s < 6; ++s) script[s].clear();  // first the merges, untouched
  std::uint64_t held = 0;
  expectSameOnEveryThreadCount(start, params, script, reference, "merging rows", held);
  if (GetParam() == Cohesion::SecondActionDistance) {
    EXPECT_GT(held, 20u);
  }
}

// The same along the cuts as well as across them: a square card of three-particle drops,
// so that the strips are long enough to be kept in order segment by segment, and regions
// merge in every segment at once, on both sides of every cut. Against one thread (which
// the tests above hold to the reference's), as the card is too big for the reference.
TEST(ThreadsAtScale, SameBitsWhereRegionsMergeInEverySegment) {
  const Params params;
  const Particles start = rowsOfDrops(64, 64, params, 5);
  Script script = test::randomScript(start, 24, 17, 0.4);
  for (std::size_t s = 0; s < 6; ++s) script[s].clear();  // first the merges, untouched
  auto one = makeStepper(StepperKind::Fast);
  std::uint64_t held = 0, segmented = 0;
  expectSameOnEveryThreadCount(start, params, script, *one, "merging card", held, &segmented);
  EXPECT_GT(held, 24u);
  EXPECT_GT(segmented, 24u);  // the order was kept in more than one segment
}

// Bigger scenes, where each of 8 threads has a strip of its own: the bits of one thread
// (which the tests above hold to the reference's).
TEST(ThreadsAtScale, SameBitsAsOneThread) {
  const Params params;
  auto one = makeStepper(StepperKind::Fast);
  for (SceneKind kind : {SceneKind::Scattered, SceneKind::Pool}) {
    const Particles start = makeScene(kind, 30000, 2, params);
    std::uint64_t held = 0;
    expectSameOnEveryThreadCount(start, params, test::randomScript(start, 8, 3, 0.5), *one,
                                 sceneName(kind), held);
    EXPECT_GT(held, 12u) << sceneName(kind);
  }
}

// What makeStepper gives: the threads asked for, auto's count, and one for the reference.
TEST(ThreadsAtScale, MakeStepperPassesTheThreadsOn) {
  auto fast = makeStepper(StepperKind::Fast, 3);
  ASSERT_NE(dynamic_cast<FastStepper*>(fast.get()), nullptr);
  EXPECT_EQ(dynamic_cast<FastStepper*>(fast.get())->threads(), 3u);
  EXPECT_EQ(FastStepper(Threading{.threads = 0}).threads(), 1u);
  EXPECT_EQ(FastStepper(Threading{.threads = 1000}).threads(), kMaxThreads);
}

}  // namespace
}  // namespace wp
