// The card's tilt (sim/tilt.h, docs/method.md "Tilt"): bodies above the running size run
// downhill and leave small drops behind, smaller ones stay, and a flat card is the method.
#include "sim/brush.h"
#include "sim/history.h"
#include "sim/stepper.h"
#include "sim/tilt.h"

#include <algorithm>
#include <cmath>
#include <map>

#include <gtest/gtest.h>

namespace wp {
namespace {

struct Body {
  std::size_t size = 0;
  Vec2 centre = Vec2::Zero();
};

// Every body, largest first.
std::vector<Body> bodiesOf(const Particles& water) {
  std::map<RegionId, Body> by;
  for (std::size_t i = 0; i < water.size(); ++i) {
    Body& b = by[water.region[i]];
    ++b.size;
    b.centre += water.position[i];
  }
  std::vector<Body> out;
  for (auto& [id, b] : by) {
    b.centre /= static_cast<double>(b.size);
    out.push_back(b);
  }
  std::stable_sort(out.begin(), out.end(),
                   [](const Body& a, const Body& b) { return a.size > b.size; });
  return out;
}

Vec2 centreOf(const Particles& water) {
  Vec2 c = Vec2::Zero();
  for (const Vec2& p : water.position) c += p;
  return c / static_cast<double>(water.size());
}

// A dropper's drop of `count` at `at`, settled for 40 steps flat.
Particles settledDrop(const Vec2& at, std::size_t count, Stepper& stepper) {
  Particles water;
  std::vector<BrushSample> laid;
  for (const Vec2& p : dropPoints(at, count, Params{}))
    laid.push_back(BrushSample{p, 4, BrushMode::Paint});
  stepper.step(water, Params{}, laid);
  for (int s = 0; s < 40; ++s) stepper.step(water, Params{}, {});
  return water;
}

void run(Particles& water, const Params& params, int steps, Stepper& stepper) {
  for (int s = 0; s < steps; ++s) stepper.step(water, params, {});
}

Params tilted(double angle, double direction = 90) {
  Params p;
  p.tilt = angle;
  p.tiltDirection = direction;
  return p;
}

TEST(Tilt, TheRunningSizeFallsAsTheTiltGrows) {
  EXPECT_EQ(runningSize(Params{}), 0.0) << "flat: nothing runs";
  EXPECT_NEAR(runningSize(tilted(30)), 36, 1e-9);
  EXPECT_GT(runningSize(tilted(10)), runningSize(tilted(30)));
  EXPECT_GT(runningSize(tilted(30)), runningSize(tilted(60)));
}

// At 30° along +y a big drop runs at least 40 units downhill in 200 steps and leaves small
// drops behind on its way; a drop of 10 stays where it is; at 10° the big one runs less.
TEST(Tilt, ABigDropRunsAndLeavesSmallDropsBehindWhileASmallOneStays) {
  const auto stepper = makeStepper(StepperKind::Fast);
  const Particles big = settledDrop(Vec2(300, 200), 400, *stepper);
  Particles steep = big, gentle = big;
  run(steep, tilted(30), 200, *stepper);
  run(gentle, tilted(10), 200, *stepper);
  const double steepRun = centreOf(steep).y() - centreOf(big).y();
  const double gentleRun = centreOf(gentle).y() - centreOf(big).y();
  EXPECT_GE(steepRun, 40);
  EXPECT_LT(gentleRun, steepRun);
  EXPECT_NEAR(centreOf(steep).x(), centreOf(big).x(), 5) << "straight downhill";
  const std::vector<Body> bodies = bodiesOf(steep);
  ASSERT_GE(bodies.size(), 2u) << "small drops left behind";
  for (std::size_t k = 1; k < bodies.size(); ++k) {
    EXPECT_LT(static_cast<double>(bodies[k].size), runningSize(tilted(30))) << k;
    EXPECT_LT(bodies[k].centre.y(), bodies[0].centre.y()) << "behind the running drop";
  }
  EXPECT_EQ(steep.size(), big.size()) << "no water lost";

  const Particles small = settledDrop(Vec2(300, 200), 10, *stepper);
  Particles held = small;
  run(held, tilted(30), 200, *stepper);
  EXPECT_LT((centreOf(held) - centreOf(small)).norm(), 0.5);
  EXPECT_EQ(held.position, [&] {
    Particles flat = small;
    run(flat, Params{}, 200, *stepper);
    return flat.position;
  }()) << "a body below the running size: as if flat";
}

// Downhill is the tilt's direction: 0° runs along +x.
TEST(Tilt, TheDirectionSaysWhereDownhillIs) {
  const auto stepper = makeStepper(StepperKind::Fast);
  const Particles big = settledDrop(Vec2(300, 200), 200, *stepper);
  Particles water = big;
  run(water, tilted(45, 0), 60, *stepper);
  const Vec2 moved = centreOf(water) - centreOf(big);
  EXPECT_GT(moved.x(), 10);
  EXPECT_LT(std::abs(moved.y()), 0.2 * moved.x());
}

// The card laid flat again: from then on the water moves as on a card never tilted, in
// whatever direction the tilt had pointed.
TEST(Tilt, LaidFlatAgainNothingMovesThatWouldNotFlat) {
  const auto stepper = makeStepper(StepperKind::Fast);
  Particles water = settledDrop(Vec2(300, 200), 400, *stepper);
  run(water, tilted(40), 50, *stepper);
  Particles flat = water, levelled = water;
  run(flat, Params{}, 100, *stepper);
  Params level = tilted(0, 17);
  run(levelled, level, 100, *stepper);
  EXPECT_EQ(levelled.position, flat.position);
  EXPECT_EQ(levelled.region, flat.region);
}

// Both steppers give the same bits on a tilted card: running drops, their trails, drops
// that stay, with brushes.
TEST(Tilt, BothSteppersAgreeBitForBit) {
  const auto fast = makeStepper(StepperKind::Fast);
  const auto reference = makeStepper(StepperKind::Reference);
  Particles a = settledDrop(Vec2(300, 200), 300, *fast);
  const Particles small = settledDrop(Vec2(330, 220), 8, *fast);
  appendWater(a, small);
  Particles b = a;
  for (const double angle : {30.0, 60.0}) {
    const Params p = tilted(angle, 75);
    for (int s = 0; s < 60; ++s) {
      const BrushSample push{Vec2(300 + s, 260), 6, BrushMode::Push};
      fast->step(a, p, std::span<const BrushSample>(&push, 1));
      reference->step(b, p, std::span<const BrushSample>(&push, 1));
    }
  }
  EXPECT_EQ(a.position, b.position);
  EXPECT_EQ(a.region, b.region);
  EXPECT_GT(bodiesOf(a).size(), 2u);
}

}  // namespace
}  // namespace wp
