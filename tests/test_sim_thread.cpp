// The simulation thread (app/sim_thread.h) without a window: its steps give the stepper's
// bits, a replacement of the painting drops pending work, and a parameter change lands in
// the history after the step it interrupted. ThreadSanitizer runs these (scripts/test).
#include "app/sim_thread.h"
#include "replay/replay.h"
#include "sim/brush.h"
#include "sim/ink.h"
#include "sim/internal/reference_stepper.h"
#include "test_util.h"

#include <gtest/gtest.h>

#include <chrono>
#include <span>
#include <thread>

namespace wp {
namespace {

TEST(SimThread, StepsGiveTheSameBitsAsTheStepperAndBrushesActInPhaseTwo) {
  const Particles start = test::randomWater(60, 200, 200, 5, 6);
  Painting painting;
  painting.water = start;
  SimThread sim(painting, historyStartingAt(painting.water, painting.params, 0),
                StepperKind::Reference);  // paused
  const BrushSample paint{Vec2(50, 50), 10, BrushMode::Paint};
  const BrushSample push{Vec2(100, 100), 15, BrushMode::Push};
  sim.addSamples(1, std::span(&paint, 1));  // paused: acts at once, no step
  sim.waitIdle();
  EXPECT_EQ(sim.current()->step, 0u);
  sim.holdBrush(2, std::span(&push, 1));
  sim.requestSteps(3);
  sim.waitIdle();

  Particles expected = start;
  applyBrush(expected, paint, painting.params);
  for (int i = 0; i < 3; ++i) referenceStep(expected, painting.params, std::span(&push, 1));
  EXPECT_EQ(sim.current()->step, 3u);
  EXPECT_TRUE(test::sameBits(sim.current()->water, expected));
  EXPECT_EQ(sim.current()->water.region, expected.region);
}

TEST(SimThread, AReplacementDropsPendingWorkAndIsNeverBlendedAcross) {
  Painting painting;
  painting.water = test::randomWater(40, 100, 100, 2);
  SimThread sim(painting, historyStartingAt(painting.water, painting.params, 0), StepperKind::Fast,
                true);
  sim.setStepsPerSecond(500);
  Painting other;
  other.water = test::makeWater({{1, 2, 0}});
  other.step = 7;
  for (int i = 0; i < 20; ++i) sim.reset(other, historyStartingAt(other.water, other.params, 7));
  sim.setPlaying(false);
  sim.waitIdle();
  const SimFrame f = sim.frame();
  EXPECT_EQ(f.current->generation, f.previous->generation);
  EXPECT_EQ(f.current->water.size(), 1u);
  EXPECT_GE(f.current->step, 7u);
}

// A step runs with the parameters it started with; a change that comes while it runs
// acts from the next step, and the history says so (else a replay would differ).
TEST(SimThread, AParameterChangeDuringAStepComesAfterItInTheHistory) {
  Painting painting;
  painting.water = test::randomWater(30000, 1200, 800, 3);  // a step of several ms
  SimThread sim(painting, historyStartingAt(painting.water, painting.params, 0), StepperKind::Fast);
  Params stiffer = painting.params;
  stiffer.stiffness = 20;
  sim.requestSteps(1);
  std::this_thread::sleep_for(std::chrono::milliseconds(2));  // the step is running
  sim.setParams(stiffer);
  sim.requestSteps(1);
  sim.waitIdle();
  PaintingHistory history;
  const std::shared_ptr<const SimState> live = sim.current(history);
  ASSERT_EQ(live->step, 2u);
  EXPECT_EQ(live->params, stiffer);
  Replay replay(history);
  replay.runToEnd();
  EXPECT_TRUE(test::sameBits(replay.water(), live->water));
}

// Dry now: the water dried at once (sim/ink.h's dryAll), an event of the history after
// the steps and edits before it, which a replay repeats; a state restored from before it
// gives the water back bit for bit, and the history cut back with it.
TEST(SimThread, DryAllDriesTheWaterAsAnEventOfTheHistory) {
  Painting painting;
  painting.water = test::randomWater(80, 200, 200, 7, 5);
  for (std::size_t i = 0; i < painting.water.size(); i += 2)
    painting.water.pigment[i] = Pigment(0.25 * static_cast<double>(i % 7), 1.5, 0.125);
  SimThread sim(painting, historyStartingAt(painting.water, painting.params, 0),
                StepperKind::Fast);  // paused
  BrushSample paint{Vec2(150, 40), 6, BrushMode::Paint};
  paint.pigment = Pigment(0.5, 0.0, 2.0);
  sim.addSamples(1, std::span(&paint, 1));
  sim.requestSteps(2);
  sim.waitIdle();
  const Snapshot before = sim.snapshot();
  ASSERT_GT(before.water.size(), 80u);

  sim.dryAll();
  sim.waitIdle();
  Particles expected = before.water;
  dryAll(expected);
  const std::shared_ptr<const SimState> dried = sim.current();
  EXPECT_TRUE(dried->water.empty());
  EXPECT_TRUE(test::sameBits(dried->water, expected));
  EXPECT_EQ(dried->water.stain.size(), 41u) << "one dot for each inked particle";
  EXPECT_EQ(dried->step, before.step) << "no time passes";
  EXPECT_EQ(dried->historyLength, before.historyLength + 1);
  EXPECT_EQ(sim.frame().previous, dried) << "never blended with the water it dried";

  PaintingHistory history;
  sim.current(history);
  ASSERT_EQ(history.events.size(), dried->historyLength);
  EXPECT_EQ(history.events.back().kind, HistoryEventKind::DryAll);
  EXPECT_EQ(history.events.back().step, before.step);
  Replay replay(history);
  replay.runToEnd();
  EXPECT_TRUE(test::sameBits(replay.water(), dried->water));

  // Water painted on the dry sheet is a new body; restoring the snapshot taken before Dry
  // now gives that water back, the stain as it was, and the history without the event.
  sim.addSamples(1, std::span(&paint, 1));
  sim.waitIdle();
  EXPECT_EQ(sim.current()->water.size(), 1u);
  EXPECT_EQ(sim.current()->water.stain.size(), 41u);
  sim.restore(before);
  sim.waitIdle();
  EXPECT_TRUE(test::sameBits(sim.current()->water, before.water));
  EXPECT_EQ(sim.current()->water.region, before.water.region);
  EXPECT_EQ(sim.current()->water.stain.dryingSteps, before.water.stain.dryingSteps);
  sim.current(history);
  EXPECT_EQ(history.events.size(), before.historyLength);
  for (const HistoryEvent& e : history.events) EXPECT_NE(e.kind, HistoryEventKind::DryAll);
}

// The app's command line (app_args.h): `waterpaint [--shading auto|cpu|gpu] [FILE]`.

}  // namespace
}  // namespace wp
