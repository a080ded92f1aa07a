// The simulation thread (app/sim_thread.h) without a window: its steps give the stepper's
// bits, a replacement of the painting drops pending work, and a parameter change lands in
// the history after the step it interrupted. ThreadSanitizer runs these (scripts/test).
#include "app/sim_thread.h"
#include "replay/replay.h"
#include "sim/brush.h"
#include "sim/reference_stepper.h"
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

// The app's command line (app_args.h): `waterpaint [--shading auto|cpu|gpu] [FILE]`.

}  // namespace
}  // namespace wp
