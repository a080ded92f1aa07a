// A painting's history (sim/history.h) and its section of the painting file
// (io/history_json.cpp): a replay gives the same bits as the gestures applied by hand, a
// history that cannot be replayed is refused naming its first bad event, and the file keeps
// every event bit for bit, so that a saved history replays to the saved water.
#include "sim/history.h"

#include "io/painting_file.h"
#include "replay/replay.h"
#include "sim/brush.h"
#include "sim/stepper.h"
#include "test_util.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <functional>
#include <limits>
#include <memory>
#include <random>
#include <string>
#include <utility>
#include <vector>

namespace wp {
namespace {

using test::randomWater;
using test::sameBits;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

BrushSample brush(BrushMode mode, double x, double y, double radius) {
  BrushSample b;
  b.mode = mode;
  b.center = Vec2(x, y);
  b.radius = radius;
  return b;
}

using test::sameDouble;
using test::sameParams;

bool sameBrushes(const std::vector<BrushSample>& a, const std::vector<BrushSample>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a[i].mode != b[i].mode || !sameDouble(a[i].radius, b[i].radius) ||
        !sameDouble(a[i].center.x(), b[i].center.x()) ||
        !sameDouble(a[i].center.y(), b[i].center.y()) ||
        !sameDouble(a[i].motion.x(), b[i].motion.x()) ||
        !sameDouble(a[i].motion.y(), b[i].motion.y()) || a[i].needle != b[i].needle) {
      return false;
    }
  }
  return true;
}

// The parameters of the re-flow tests: S8 at any distance and a wider d2, so that a replay
// that missed the change would go elsewhere.
Params unboundedWiderD2() {
  Params p;
  p.cohesion = Cohesion::Unbounded;
  p.secondActionDistance = 8.0;
  return p;
}

// Does each gesture to the water directly, with the reference stepper, applyBrush and
// appendWater as the method defines them, and records it as an event the way the app does.
// The water it ends with is what a replay of its history must give: the replay reads the
// events, this never does.
class ByHand {
 public:
  ByHand(const Particles& start, const Params& startParams, std::uint64_t startStep)
      : history(historyStartingAt(start, startParams, startStep)),
        water(start),
        params(startParams),
        step(startStep) {}

  void steps(std::uint64_t count) {
    HistoryEvent& e = record(HistoryEventKind::Steps);
    e.count = count;
    for (std::uint64_t s = 0; s < count; ++s) stepper_->step(water, params, {});
    step += count;
  }
  void stepWith(std::vector<BrushSample> brushes) {
    stepper_->step(water, params, brushes);
    record(HistoryEventKind::Step).brushes = std::move(brushes);
    ++step;
  }
  void edit(std::vector<BrushSample> brushes) {
    for (const BrushSample& b : brushes) applyBrush(water, b, params);
    record(HistoryEventKind::Edit).brushes = std::move(brushes);
  }
  void change(const Params& p) {
    params = p;
    record(HistoryEventKind::Params).params = p;
  }
  void addWater(const Particles& added) {
    appendWater(water, added);
    record(HistoryEventKind::AddWater).water = std::make_shared<const Particles>(added);
  }

  PaintingHistory history;
  Particles water;
  Params params;
  std::uint64_t step;

 private:
  std::unique_ptr<Stepper> stepper_ = makeStepper(StepperKind::Reference);

  HistoryEvent& record(HistoryEventKind kind) {
    HistoryEvent& e = history.events.emplace_back();
    e.kind = kind;
    e.step = step;
    return e;
  }
};

// A little of everything: water added before anything else, runs of steps, steps that
// paint, push and erase, an edit while paused, a parameter change, more water, and a
// parameter change at the very end. No two brushless events are adjacent, so the file
// keeps every event as it is. Regions of the start and added water are not canonical.
ByHand everyKindOfGesture() {
  ByHand h(randomWater(120, 100, 70, 5, 25), Params{}, 7);
  h.addWater(randomWater(15, 30, 20, 6, 4));
  h.steps(5);
  h.stepWith({brush(BrushMode::Paint, 40, 30, 4), brush(BrushMode::Paint, 42.5, 31, 4)});
  h.stepWith({brush(BrushMode::Push, 50, 35, 15)});
  h.steps(3);
  h.edit({brush(BrushMode::Erase, 20, 20, 6), brush(BrushMode::Paint, 21, 21, 3)});
  h.stepWith({brush(BrushMode::Erase, 70, 50, 8)});
  h.change(unboundedWiderD2());
  h.steps(4);
  Particles more = randomWater(10, 20, 20, 7, 3);
  for (Vec2& p : more.position) p += Vec2(60, 10);
  h.addWater(more);
  h.stepWith({brush(BrushMode::Paint, 30, 60, 4), brush(BrushMode::Push, 55, 20, 12),
              brush(BrushMode::Erase, 10, 10, 5)});
  h.steps(2);
  Params last = unboundedWiderD2();
  last.stiffness = 8.0;
  h.change(last);
  return h;
}

// ---- Replay ----

TEST(Replay, ReproducesTheGesturesAppliedByHandBitForBit) {
  const ByHand byHand = everyKindOfGesture();
  ASSERT_EQ(checkHistory(byHand.history), "");
  Replay replay(byHand.history, StepperKind::Reference);
  replay.runToEnd();
  EXPECT_TRUE(sameBits(replay.water(), byHand.water));
  EXPECT_TRUE(samePartition(replay.water().region, byHand.water.region));
  EXPECT_TRUE(sameParams(replay.params(), byHand.params));
  EXPECT_EQ(replay.step(), byHand.step);
  EXPECT_EQ(replay.step(), historyEndStep(byHand.history));
  EXPECT_EQ(historyEndStep(byHand.history), 7u + 5 + 1 + 1 + 3 + 1 + 4 + 1 + 2);
}

TEST(Replay, ReferenceAndFastReplaysAgreeBitForBit) {
  const ByHand byHand = everyKindOfGesture();
  Replay reference(byHand.history, StepperKind::Reference);
  Replay fast(byHand.history, StepperKind::Fast);
  // Tick by tick, so that a difference is caught where it starts.
  for (std::uint64_t tick = 0;; ++tick) {
    const bool more = reference.tick();
    ASSERT_EQ(fast.tick(), more) << "tick " << tick;
    ASSERT_TRUE(sameBits(reference.water(), fast.water())) << "tick " << tick;
    ASSERT_TRUE(samePartition(reference.water().region, fast.water().region)) << "tick " << tick;
    if (!more) break;
  }
  EXPECT_TRUE(sameBits(fast.water(), byHand.water));
}

TEST(Replay, TicksOnePerStepAndPerEditAndStopsAtTheEnd) {
  const ByHand byHand = everyKindOfGesture();
  const PaintingHistory& history = byHand.history;
  // Steps 5, 1, 1, 3, the edit, 1, 4, 1, 2: the parameters and added water take no time.
  EXPECT_EQ(replayTicks(history.events), 19u);
  Replay replay(history, StepperKind::Reference);
  EXPECT_EQ(replay.ticks(), 0u);
  EXPECT_EQ(replay.step(), 7u);
  EXPECT_FALSE(replay.done());
  std::uint64_t ticks = 0;
  std::uint64_t previousStep = replay.step();
  while (replay.tick()) {
    ++ticks;
    EXPECT_EQ(replay.ticks(), ticks);
    // A tick is one step, or an edit that leaves the step count where it was.
    EXPECT_LE(replay.step() - previousStep, 1u) << "tick " << ticks;
    previousStep = replay.step();
  }
  EXPECT_EQ(ticks, replayTicks(history.events));
  EXPECT_EQ(replay.ticks(), replayTicks(history.events));
  EXPECT_TRUE(replay.done());
  EXPECT_EQ(replay.step(), historyEndStep(history));
  // After the end nothing more happens.
  const Particles atEnd = replay.water();
  EXPECT_FALSE(replay.tick());
  EXPECT_FALSE(replay.tick());
  EXPECT_EQ(replay.ticks(), ticks);
  EXPECT_TRUE(sameBits(replay.water(), atEnd));
  EXPECT_TRUE(sameBits(replay.water(), byHand.water));
}

TEST(Replay, TimelessEventsAtTheStartAndTheEndAreApplied) {
  const ByHand byHand = everyKindOfGesture();
  Replay replay(byHand.history, StepperKind::Reference);
  // The first tick adds the water recorded before the first step, then steps.
  ASSERT_TRUE(replay.tick());
  EXPECT_EQ(replay.water().size(), 120u + 15u);
  EXPECT_EQ(replay.step(), 8u);
  // The change recorded after the last step belongs to the last tick: once it has run the
  // replay is done, with the change in force, before tick() is asked for more.
  const std::uint64_t ticks = replayTicks(byHand.history.events);
  for (std::uint64_t t = 1; t + 1 < ticks; ++t) {
    ASSERT_TRUE(replay.tick()) << "tick " << t;
    EXPECT_EQ(replay.params().stiffness, 10.0) << "tick " << t;
  }
  EXPECT_FALSE(replay.done());
  ASSERT_TRUE(replay.tick());  // the last one
  EXPECT_EQ(replay.ticks(), ticks);
  EXPECT_TRUE(replay.done());
  EXPECT_EQ(replay.params().stiffness, 8.0);
  EXPECT_EQ(replay.params().cohesion, Cohesion::Unbounded);
  EXPECT_FALSE(replay.tick());

  // A history of timeless events alone: no tick, yet all of them applied.
  ByHand timeless(randomWater(20, 50, 50, 8), Params{}, 3);
  timeless.change(unboundedWiderD2());
  timeless.addWater(randomWater(4, 10, 10, 9));
  Replay none(timeless.history, StepperKind::Reference);
  EXPECT_FALSE(none.tick());
  EXPECT_TRUE(none.done());
  EXPECT_EQ(none.ticks(), 0u);
  EXPECT_EQ(none.step(), 3u);
  EXPECT_TRUE(sameParams(none.params(), unboundedWiderD2()));
  EXPECT_TRUE(sameBits(none.water(), timeless.water));
  EXPECT_TRUE(samePartition(none.water().region, timeless.water.region));
}

TEST(Replay, AHistoryWithoutEventsIsItsStart) {
  const Particles water = randomWater(30, 50, 50, 10, 5);
  const PaintingHistory history = historyStartingAt(water, unboundedWiderD2(), 42);
  EXPECT_EQ(historyEndStep(history), 42u);
  EXPECT_EQ(replayTicks(history.events), 0u);
  EXPECT_EQ(checkHistory(history), "");
  Replay replay(history);
  EXPECT_TRUE(replay.done());
  replay.runToEnd();
  EXPECT_TRUE(sameBits(replay.water(), water));
  EXPECT_EQ(replay.water().region, water.region);
  EXPECT_EQ(replay.step(), 42u);
  EXPECT_TRUE(sameParams(replay.params(), unboundedWiderD2()));
}

TEST(AppendWater, AddedRegionsAreNewBodiesNumberedAfterEveryRegionInUse) {
  Particles water = test::makeWater({{0, 0, 3}, {1, 0, 7}, {2, 0, 3}});
  const Particles added = test::makeWater({{5, 5, 1}, {6, 5, 0}, {7, 5, 1}});
  appendWater(water, added);
  ASSERT_EQ(water.size(), 6u);
  EXPECT_EQ(water.region, (std::vector<RegionId>{3, 7, 3, 9, 8, 9}));
  EXPECT_EQ(water.position[3], Vec2(5, 5));
  EXPECT_EQ(water.position[5], Vec2(7, 5));
  EXPECT_EQ(countRegions(water), 4u);
}

// ---- checkHistory ----

struct HistoryCase {
  const char* what;
  std::function<void(PaintingHistory&)> spoil;
  const char* expected;
};

TEST(CheckHistory, NamesTheFirstEventThatCannotBeReplayed) {
  // From step 10: AddWater, Steps 2, Step (paint), Edit (push), Params, Step (no brush).
  ByHand base(randomWater(10, 30, 30, 11), Params{}, 10);
  base.addWater(randomWater(3, 10, 10, 12));
  base.steps(2);
  base.stepWith({brush(BrushMode::Paint, 5, 5, 3), brush(BrushMode::Erase, 8, 8, 2)});
  base.edit({brush(BrushMode::Push, 10, 10, 6)});
  base.change(unboundedWiderD2());
  base.stepWith({});
  ASSERT_EQ(checkHistory(base.history), "") << "a step without a brush is fine (one a step live)";

  const HistoryCase cases[] = {
      {"a step out of order", [](PaintingHistory& h) { h.events[2].step = 11; },
       "events[2]: step 11 is out of order: the painting is at step 12 there"},
      {"an edit that counts as a step",
       [](PaintingHistory& h) {
         h.events[4].step = 14;
         h.events[5].step = 14;
       },
       "events[4]: step 14 is out of order: the painting is at step 13 there"},
      {"the first of two bad events",
       [](PaintingHistory& h) {
         h.events[3].brushes.clear();
         h.events[1].count = 0;
       },
       "events[1]: a run of zero steps"},
      {"an edit with no brush", [](PaintingHistory& h) { h.events[3].brushes.clear(); },
       "events[3]: an edit with no brush"},
      {"a NaN centre", [](PaintingHistory& h) { h.events[2].brushes[1].center.y() = kNaN; },
       "events[2]: brush 1 has a centre, radius or motion that is not usable"},
      {"an infinite centre",
       [](PaintingHistory& h) {
         h.events[3].brushes[0].center.x() = std::numeric_limits<double>::infinity();
       },
       "events[3]: brush 0 has a centre, radius or motion that is not usable"},
      {"a zero radius", [](PaintingHistory& h) { h.events[2].brushes[0].radius = 0; },
       "events[2]: brush 0 has a centre, radius or motion that is not usable"},
      {"a negative radius", [](PaintingHistory& h) { h.events[3].brushes[0].radius = -4; },
       "events[3]: brush 0 has a centre, radius or motion that is not usable"},
      {"a NaN radius", [](PaintingHistory& h) { h.events[2].brushes[1].radius = kNaN; },
       "events[2]: brush 1 has a centre, radius or motion that is not usable"},
      {"a pull's NaN motion",
       [](PaintingHistory& h) {
         h.events[2].brushes[1].mode = BrushMode::Pull;
         h.events[2].brushes[1].motion.x() = kNaN;
       },
       "events[2]: brush 1 has a centre, radius or motion that is not usable"},
      {"d2 greater than d1",
       [](PaintingHistory& h) { h.events[4].params.secondActionDistance = 13; },
       "events[4]: parameters: the distances must satisfy d1 > d2 > L1 > L2 > 0"},
      {"an unstable step", [](PaintingHistory& h) { h.events[4].params.stiffness = 100; },
       "events[4]: parameters: k*dt^2 must be at most 0.5"},
      {"no water to add", [](PaintingHistory& h) { h.events[0].water = nullptr; },
       "events[0]: no water to add"},
      {"added water with NaN",
       [](PaintingHistory& h) {
         Particles w = *h.events[0].water;
         w.position[2].x() = kNaN;
         h.events[0].water = std::make_shared<const Particles>(w);
       },
       "events[0]: added water with a position that is not finite"},
      {"more steps than a count holds",
       [](PaintingHistory& h) { h.events[1].count = std::numeric_limits<std::uint64_t>::max(); },
       "events[1]: too many steps"},
      {"invalid start parameters",
       [](PaintingHistory& h) {
         h.start.params.secondActionDistance = 20;
         h.events[1].count = 0;  // the start is named before any event
       },
       "start.params: the distances must satisfy d1 > d2 > L1 > L2 > 0"},
      {"a start at another step", [](PaintingHistory& h) { h.start.step = 9; },
       "events[0]: step 10 is out of order: the painting is at step 9 there"},
  };
  for (const HistoryCase& c : cases) {
    PaintingHistory h = base.history;
    c.spoil(h);
    const std::string problem = checkHistory(h);
    EXPECT_EQ(problem.rfind(c.expected, 0), 0u) << c.what << "\n gave: " << problem;
  }
}

// ---- The painting file ----

// A document whose water is its history replayed, as the app saves it.
Document documentOf(const PaintingHistory& history) {
  Replay replay(history, StepperKind::Reference);
  replay.runToEnd();
  Document d;
  d.painting.canvas = {320, 240};
  d.painting.water = replay.water();
  d.painting.params = replay.params();
  d.painting.step = historyEndStep(history);
  d.history = history;
  return d;
}

Document readBack(const std::string& text) {
  Document d;
  std::string error;
  EXPECT_TRUE(parseDocument(text, d, error)) << error;
  return d;
}

// Equal event by event, every field of each event's kind bit for bit; added water by
// position and partition (the file relabels regions canonically).
void expectSameEvents(const std::vector<HistoryEvent>& read,
                      const std::vector<HistoryEvent>& written) {
  ASSERT_EQ(read.size(), written.size());
  for (std::size_t i = 0; i < read.size(); ++i) {
    const HistoryEvent& a = read[i];
    const HistoryEvent& b = written[i];
    ASSERT_EQ(a.kind, b.kind) << "events[" << i << "]";
    EXPECT_EQ(a.step, b.step) << "events[" << i << "]";
    switch (a.kind) {
      case HistoryEventKind::Steps: EXPECT_EQ(a.count, b.count) << "events[" << i << "]"; break;
      case HistoryEventKind::Step:
      case HistoryEventKind::Edit:
        EXPECT_TRUE(sameBrushes(a.brushes, b.brushes)) << "events[" << i << "]";
        break;
      case HistoryEventKind::Params:
        EXPECT_TRUE(sameParams(a.params, b.params)) << "events[" << i << "]";
        break;
      case HistoryEventKind::AddWater:
        ASSERT_TRUE(a.water && b.water) << "events[" << i << "]";
        EXPECT_TRUE(sameBits(*a.water, *b.water)) << "events[" << i << "]";
        EXPECT_TRUE(samePartition(a.water->region, b.water->region)) << "events[" << i << "]";
        break;
      case HistoryEventKind::DryAll: break;
    }
  }
}

TEST(HistoryFile, EveryEventRoundTripsAndTheReadHistoryReplaysToTheSavedWater) {
  const Document saved = documentOf(everyKindOfGesture().history);
  const std::string text = serializeDocument(saved);
  EXPECT_NE(text.find("\"history\": {"), std::string::npos);
  const Document back = readBack(text);
  const PaintingHistory& h = back.history;
  EXPECT_EQ(h.start.step, 7u);
  EXPECT_TRUE(sameBits(h.start.water, saved.history.start.water));
  EXPECT_TRUE(samePartition(h.start.water.region, saved.history.start.water.region));
  EXPECT_TRUE(sameParams(h.start.params, saved.history.start.params));
  expectSameEvents(h.events, saved.history.events);
  EXPECT_EQ(checkHistory(h), "");
  for (StepperKind kind : {StepperKind::Reference, StepperKind::Fast}) {
    Replay replay(h, kind);
    replay.runToEnd();
    EXPECT_TRUE(sameBits(replay.water(), saved.painting.water)) << stepperName(kind);
    EXPECT_TRUE(samePartition(replay.water().region, saved.painting.water.region))
        << stepperName(kind);
    EXPECT_TRUE(sameBits(replay.water(), back.painting.water)) << stepperName(kind);
    EXPECT_EQ(replay.step(), back.painting.step);
    EXPECT_TRUE(sameParams(replay.params(), back.painting.params));
  }
  // Written again and read again, it is the same text: nothing drifts from save to save.
  const std::string again = serializeDocument(back);
  EXPECT_EQ(serializeDocument(readBack(again)), again);
}

// The needle's pulls and a symmetry make a version 5 file (docs/file-format.md); the pulls
// round-trip with their motions and replay to the saved water with both steppers. A
// painting without them is written exactly as before, as version 3.
TEST(HistoryFile, PullsAndASymmetryAreVersion5AndReplayBitForBit) {
  ByHand h(randomWater(60, 60, 40, 13, 10), Params{}, 0);
  h.steps(2);
  BrushSample pull = brush(BrushMode::Pull, 30, 30, 9);
  pull.motion = Vec2(1.25, -0.5);
  pull.needle = NeedleRule::Version5;  // the needle's rule before version 7
  BrushSample again = pull;
  again.center = Vec2(31.25, 29.5);
  again.motion = Vec2(0.1, 0.3);
  h.stepWith({pull, again, brush(BrushMode::Paint, 20, 20, 4)});
  h.edit({pull});
  h.steps(3);
  const Document plain = documentOf(everyKindOfGesture().history);
  EXPECT_NE(serializeDocument(plain).find("\"version\": 3,"), std::string::npos);
  Document saved = documentOf(h.history);
  const std::string text = serializeDocument(saved);
  EXPECT_NE(text.find("\"version\": 5,"), std::string::npos);
  EXPECT_NE(text.find("\"dxy\": [1.25,-0.5,0.1,0.3]"), std::string::npos) << text;
  const Document back = readBack(text);
  expectSameEvents(back.history.events, saved.history.events);
  for (StepperKind kind : {StepperKind::Reference, StepperKind::Fast}) {
    Replay replay(back.history, kind);
    replay.runToEnd();
    EXPECT_TRUE(sameBits(replay.water(), saved.painting.water)) << stepperName(kind);
  }
  Document symmetric = plain;
  symmetric.brush.symmetry.kind = Symmetry::Kind::Radial;
  symmetric.brush.symmetry.folds = 6;
  symmetric.brush.symmetry.mirror = true;
  symmetric.brush.symmetry.center = Vec2(320.5, 200);
  const std::string withSymmetry = serializeDocument(symmetric);
  EXPECT_NE(withSymmetry.find("\"version\": 5,"), std::string::npos);
  EXPECT_EQ(readBack(withSymmetry).brush.symmetry, symmetric.brush.symmetry);
}

// The needle's three rules side by side (a painting of version 5 or 7 reopened and drawn on
// again): each pull keeps its rule, in the file and in a replay, bit for bit; a version-7
// file's pulls are version 7's unless they say "gather": false, a version-5 file's the first.
TEST(HistoryFile, PullsKeepTheNeedlesRuleTheyWereMadeWith) {
  ByHand h(randomWater(60, 60, 40, 13, 10), Params{}, 0);
  BrushSample old = brush(BrushMode::Pull, 30, 30, 9);
  old.motion = Vec2(1.25, -0.5);
  old.needle = NeedleRule::Version5;
  BrushSample gathering = old;
  gathering.needle = NeedleRule::Version7;
  BrushSample today = old;
  today.needle = NeedleRule::Version8;
  h.stepWith({old, gathering, today});
  h.steps(2);
  h.stepWith({today});
  Document saved = documentOf(h.history);
  const std::string text = serializeDocument(saved);
  EXPECT_NE(text.find("\"version\": 8,"), std::string::npos);
  EXPECT_EQ(text.find("\"gather\": false"), text.rfind("\"gather\": false")) << "only the old one";
  EXPECT_EQ(text.find("\"needle_rule\": 7"), text.rfind("\"needle_rule\": 7")) << "one of 7's";
  const Document back = readBack(text);
  expectSameEvents(back.history.events, saved.history.events);
  ASSERT_EQ(back.history.events.front().brushes.size(), 3u);
  EXPECT_EQ(back.history.events.front().brushes[0].needle, NeedleRule::Version5);
  EXPECT_EQ(back.history.events.front().brushes[1].needle, NeedleRule::Version7);
  EXPECT_EQ(back.history.events.front().brushes[2].needle, NeedleRule::Version8);
  for (StepperKind kind : {StepperKind::Reference, StepperKind::Fast}) {
    Replay replay(back.history, kind);
    replay.runToEnd();
    EXPECT_TRUE(sameBits(replay.water(), saved.painting.water)) << stepperName(kind);
  }
  // Without today's pulls the file is version 7, which version 7's builds read as they wrote
  // it (they skip "needle_rule"): version 7's rule unless "gather": false.
  Document seven = saved;
  seven.history.events.front().brushes.pop_back();
  seven.history.events.back().brushes.back() = gathering;
  const std::string v7 = serializeDocument(seven);
  EXPECT_NE(v7.find("\"version\": 7,"), std::string::npos);
  std::string asWritten = v7;  // by a build of version 7
  while (asWritten.find(", \"needle_rule\": 7") != std::string::npos)
    asWritten.erase(asWritten.find(", \"needle_rule\": 7"), 18);
  for (const std::string& file : {v7, asWritten}) {
    const Document seven_back = readBack(file);
    EXPECT_EQ(seven_back.history.events.front().brushes[0].needle, NeedleRule::Version5);
    EXPECT_EQ(seven_back.history.events.front().brushes[1].needle, NeedleRule::Version7);
    EXPECT_EQ(seven_back.history.events.back().brushes[0].needle, NeedleRule::Version7);
  }
  // The same file as version 5 (no gather fields, as it was written then): the first rule.
  std::string v5 = v7;
  v5.replace(v5.find("\"version\": 7,"), 13, "\"version\": 5,");
  while (v5.find(", \"gather\": false") != std::string::npos)
    v5.erase(v5.find(", \"gather\": false"), 17);
  for (const HistoryEvent& e : readBack(v5).history.events)
    for (const BrushSample& b : e.brushes) EXPECT_EQ(b.needle, NeedleRule::Version5);
}

TEST(HistoryFile, ConsecutiveBrushlessStepsAreWrittenAsOneRun) {
  // As the app records them, one event a step, mixed with runs of steps.
  ByHand h(randomWater(60, 60, 40, 13, 10), Params{}, 0);
  h.steps(3);
  h.stepWith({});
  h.stepWith({});
  h.steps(2);
  h.stepWith({});
  h.stepWith({brush(BrushMode::Paint, 20, 20, 4)});
  h.stepWith({});
  h.stepWith({});
  h.edit({brush(BrushMode::Push, 30, 20, 10)});
  h.stepWith({});
  ASSERT_EQ(h.history.events.size(), 10u);
  const Document saved = documentOf(h.history);
  const std::string text = serializeDocument(saved);
  EXPECT_NE(text.find(R"({"step": 0, "steps": 8})"), std::string::npos) << text;
  EXPECT_NE(text.find(R"({"step": 9, "steps": 2})"), std::string::npos) << text;
  EXPECT_NE(text.find(R"({"step": 11, "steps": 1})"), std::string::npos) << text;

  const Document back = readBack(text);
  const std::vector<HistoryEvent>& events = back.history.events;
  ASSERT_EQ(events.size(), 5u);
  EXPECT_EQ(events[0].kind, HistoryEventKind::Steps);
  EXPECT_EQ(events[0].count, 8u);
  EXPECT_EQ(events[1].kind, HistoryEventKind::Step);
  EXPECT_EQ(events[1].step, 8u);
  EXPECT_EQ(events[2].kind, HistoryEventKind::Steps);
  EXPECT_EQ(events[2].count, 2u);
  EXPECT_EQ(events[3].kind, HistoryEventKind::Edit);
  EXPECT_EQ(events[3].step, 11u);
  EXPECT_EQ(events[4].kind, HistoryEventKind::Steps);
  EXPECT_EQ(events[4].count, 1u);
  EXPECT_EQ(historyEndStep(back.history), 12u);
  // The runs replay as the single steps did.
  Replay replay(back.history, StepperKind::Reference);
  replay.runToEnd();
  EXPECT_TRUE(sameBits(replay.water(), h.water));
  EXPECT_TRUE(samePartition(replay.water().region, h.water.region));
  EXPECT_EQ(replay.ticks(), replayTicks(h.history.events));
  EXPECT_EQ(replay.step(), 12u);
}

// `count` belongs to Steps events: a Step is one step whatever its count holds, for
// checkHistory, historyEndStep and the replay alike, so the file must write it as one too.
TEST(HistoryFile, ABrushlessStepIsOneStepWhateverItsCountField) {
  ByHand h(randomWater(30, 40, 40, 19, 6), Params{}, 0);
  h.steps(2);
  h.stepWith({});
  h.history.events.back().count = 0;
  h.stepWith({});
  h.history.events.back().count = 7;
  ASSERT_EQ(checkHistory(h.history), "");
  ASSERT_EQ(historyEndStep(h.history), 4u);
  const std::string text = serializeDocument(documentOf(h.history));
  EXPECT_NE(text.find(R"({"step": 0, "steps": 4})"), std::string::npos) << text;
  Document back;
  std::string error;
  ASSERT_TRUE(parseDocument(text, back, error)) << error;
  EXPECT_EQ(historyEndStep(back.history), 4u);
}

TEST(HistoryFile, BrushesOfMixedModesAndRadiiKeepTheirOrder) {
  ByHand h(randomWater(60, 60, 40, 14, 10), Params{}, 0);
  const std::vector<BrushSample> mixed = {
      brush(BrushMode::Paint, 10, 10, 4), brush(BrushMode::Paint, 11, 10, 4),
      brush(BrushMode::Push, 20, 15, 10), brush(BrushMode::Paint, 12, 10, 4),
      brush(BrushMode::Erase, 30, 20, 6), brush(BrushMode::Erase, 31, 20, 6.5),
      brush(BrushMode::Erase, 32, 20, 6), brush(BrushMode::Paint, 13, 10, 4)};
  h.stepWith(mixed);
  h.edit(mixed);
  const Document saved = documentOf(h.history);
  const std::string text = serializeDocument(saved);
  // Runs of one mode and radius are one group; a change of either starts the next.
  EXPECT_NE(text.find(R"({"mode": "paint", "radius": 4, "xy": [10,10,11,10]}, )"
                      R"({"mode": "push", "radius": 10, "xy": [20,15]}, )"
                      R"({"mode": "paint", "radius": 4, "xy": [12,10]}, )"
                      R"({"mode": "erase", "radius": 6, "xy": [30,20]}, )"
                      R"({"mode": "erase", "radius": 6.5, "xy": [31,20]}, )"
                      R"({"mode": "erase", "radius": 6, "xy": [32,20]}, )"
                      R"({"mode": "paint", "radius": 4, "xy": [13,10]}])"),
            std::string::npos)
      << text;
  const Document back = readBack(text);
  ASSERT_EQ(back.history.events.size(), 2u);
  EXPECT_TRUE(sameBrushes(back.history.events[0].brushes, mixed));
  EXPECT_TRUE(sameBrushes(back.history.events[1].brushes, mixed));
  Replay replay(back.history, StepperKind::Reference);
  replay.runToEnd();
  EXPECT_TRUE(sameBits(replay.water(), h.water));
}

TEST(HistoryFile, ADocumentWithoutEventsWritesNoHistoryAndStartsAtItsOwnWater) {
  Document d;
  d.painting.water = randomWater(40, 100, 100, 15, 8);
  canonicalizeRegions(d.painting.water.region);
  d.painting.params = unboundedWiderD2();
  d.painting.step = 42;
  // An empty history, whatever its start says, is not written.
  d.history = historyStartingAt(randomWater(3, 10, 10, 16), Params{}, 5);
  const std::string text = serializeDocument(d);
  EXPECT_EQ(text.find("\"history\""), std::string::npos) << text;
  const Document back = readBack(text);
  EXPECT_TRUE(back.history.events.empty());
  EXPECT_EQ(back.history.start.step, 42u);
  EXPECT_TRUE(sameBits(back.history.start.water, d.painting.water));
  EXPECT_EQ(back.history.start.water.region, d.painting.water.region);
  EXPECT_TRUE(sameParams(back.history.start.params, unboundedWiderD2()));
}

TEST(HistoryFile, AwkwardNumbersReadBackExactly) {
  const double tenths = 0.1 + 0.2;  // 0.30000000000000004
  Particles start = randomWater(20, 50, 50, 17, 4);
  start.position[0] = Vec2(-0.0, tenths);
  start.position[1] = Vec2(5e-324, 123456789.123456789);
  Params params;
  params.interval = 0.1 + 0.2 - 0.2;  // not 0.1
  ByHand h(start, params, 0);
  h.stepWith({brush(BrushMode::Push, tenths, -0.0, tenths + 5),
              brush(BrushMode::Paint, -0.0, tenths, 1.0 / 3.0)});
  h.edit({brush(BrushMode::Paint, 1.0 / 3.0, -1e-300, tenths)});
  Params changed = unboundedWiderD2();
  changed.secondActionDistance = 6 + tenths;
  changed.particleRadius = 2.0 / 3.0;
  h.change(changed);
  h.addWater(test::makeWater({{-0.0, -0.0, 0}, {tenths, 1e-310, 1}}));
  h.steps(1);
  const Document saved = documentOf(h.history);
  const Document back = readBack(serializeDocument(saved));
  EXPECT_TRUE(sameParams(back.history.start.params, params));
  EXPECT_TRUE(sameBits(back.history.start.water, start));
  EXPECT_TRUE(std::signbit(back.history.start.water.position[0].x()));
  expectSameEvents(back.history.events, h.history.events);
  ASSERT_EQ(back.history.events.size(), 5u);
  EXPECT_TRUE(std::signbit(back.history.events[0].brushes[0].center.y()));
  EXPECT_TRUE(std::signbit(back.history.events[0].brushes[1].center.x()));
  EXPECT_TRUE(std::signbit(back.history.events[3].water->position[0].y()));
  Replay replay(back.history, StepperKind::Reference);
  replay.runToEnd();
  EXPECT_TRUE(sameBits(replay.water(), h.water));
}

// The example at the top of io/history_json.cpp, in a painting: it reads as it says.
TEST(HistoryFile, TheFormatsExampleReadsAsDescribed) {
  const std::string params =
      R"({"first_action_distance": 12, "second_action_distance": 6, "first_rest_distance": 5, "second_rest_distance": 3, "stiffness": 10, "interval": 0.1, "particle_radius": 2, "cohesion": "second_action_distance"})";
  const std::string text = R"({"format": "waterpaint", "version": 3,
    "canvas": {"width": 200, "height": 150}, "params": )" +
                           params + R"(, "step": 36,
    "particles": {"x": [1, 2], "y": [3, 4], "region": [0, 1]},
    "history": {
      "start": {"step": 0, "params": )" +
                           params + R"(, "particles": {"x": [], "y": [], "region": []}},
      "events": [
        {"step": 0, "steps": 35},
        {"step": 35, "brushes": [{"mode": "paint", "radius": 12, "xy": [100, 80, 104, 80]}]},
        {"step": 36, "edit": [{"mode": "erase", "radius": 5, "xy": [100, 80]}]},
        {"step": 36, "params": )" +
                           params + R"(},
        {"step": 36, "add_water": {"x": [7, 8], "y": [9, 10], "region": [4, 4]}}
      ]}})";
  const Document d = readBack(text);
  const std::vector<HistoryEvent>& e = d.history.events;
  ASSERT_EQ(e.size(), 5u);
  EXPECT_EQ(e[0].kind, HistoryEventKind::Steps);
  EXPECT_EQ(e[0].count, 35u);
  EXPECT_EQ(e[1].kind, HistoryEventKind::Step);
  EXPECT_TRUE(sameBrushes(
      e[1].brushes, {brush(BrushMode::Paint, 100, 80, 12), brush(BrushMode::Paint, 104, 80, 12)}));
  EXPECT_EQ(e[2].kind, HistoryEventKind::Edit);
  EXPECT_TRUE(sameBrushes(e[2].brushes, {brush(BrushMode::Erase, 100, 80, 5)}));
  EXPECT_EQ(e[3].kind, HistoryEventKind::Params);
  EXPECT_TRUE(sameParams(e[3].params, Params{}));
  EXPECT_EQ(e[4].kind, HistoryEventKind::AddWater);
  ASSERT_TRUE(e[4].water);
  EXPECT_TRUE(sameBits(*e[4].water, test::makeWater({{7, 9, 0}, {8, 10, 0}})));
  EXPECT_EQ(e[4].water->region, (std::vector<RegionId>{0, 0}));
  EXPECT_EQ(historyEndStep(d.history), 36u);
}

// A version-3 painting at `step` whose history starts at step 0 and has `events` (JSON text).
std::string paintingWithHistory(const std::string& events, int step) {
  const std::string params =
      R"({"first_action_distance": 12, "second_action_distance": 6, "first_rest_distance": 5, "second_rest_distance": 3, "stiffness": 10, "interval": 0.1, "particle_radius": 2, "cohesion": "unbounded"})";
  return R"({"format": "waterpaint", "version": 3, "canvas": {"width": 100, "height": 80}, "params": )" +
         params + R"(, "step": )" + std::to_string(step) +
         R"(, "particles": {"x": [1, 2], "y": [3, 4], "region": [0, 1]}, "history": {"start": {"step": 0, "params": )" +
         params + R"(, "particles": {"x": [1, 2], "y": [3, 4], "region": [0, 1]}}, "events": [)" +
         events + "]}}";
}

struct BadHistory {
  std::string text;
  const char* expected;
};

TEST(HistoryFile, BadHistoriesAreRefusedNamingTheFieldAndChangeNothing) {
  const std::string badParams =
      R"({"first_action_distance": 5, "second_action_distance": 6, "first_rest_distance": 5, "second_rest_distance": 3, "stiffness": 10, "interval": 0.1, "particle_radius": 2, "cohesion": "unbounded"})";
  const std::string noCohesion =
      R"({"first_action_distance": 12, "second_action_distance": 6, "first_rest_distance": 5, "second_rest_distance": 3, "stiffness": 10, "interval": 0.1, "particle_radius": 2})";
  const std::string steps2 = R"({"step": 0, "steps": 2}, )";
  const std::string painting = paintingWithHistory("", 0);
  auto version8 = [](std::string text) {  // the needle's rule fields are read from version 7
    return text.replace(text.find(R"("version": 3)"), 12, R"("version": 8)");
  };
  const std::string pull =
      R"({"step": 0, "brushes": [{"mode": "pull", "radius": 4, "xy": [1, 2], "dxy": [1, 0], )";
  const BadHistory cases[] = {
      {version8(paintingWithHistory(pull + R"("needle_rule": 6}]})", 1)),
       "history.events[0].brushes[0].needle_rule: must be 7 (or left out)"},
      {version8(paintingWithHistory(pull + R"("gather": "no"}]})", 1)),
       "history.events[0].brushes[0].gather: must be true or false"},
      {paintingWithHistory(R"({"step": 0, "smudge": 1})", 0),
       "history.events[0]: an unknown event"},
      {paintingWithHistory(steps2 + R"({"step": 2, "smudge": 1})", 2),
       "history.events[1]: an unknown event"},
      {paintingWithHistory(steps2 + R"({"step": 3, "brushes": []})", 3),
       "history: events[1]: step 3 is out of order: the painting is at step 2 there"},
      {paintingWithHistory(
           R"({"step": 0, "brushes": [{"mode": "smudge", "radius": 4, "xy": [1, 2]}]})", 1),
       "history.events[0].brushes[0].mode: unknown mode \"smudge\""},
      {paintingWithHistory(
           R"({"step": 0, "brushes": [{"mode": "paint", "radius": 4, "xy": [1, 2]}, {"mode": "push", "radius": 4, "xy": [1, 2, 3]}]})",
           1),
       "history.events[0].brushes[1].xy: must hold x, y pairs, but has an odd length"},
      {paintingWithHistory(R"({"step": 0, "edit": [{"mode": "erase", "radius": 0, "xy": [1, 2]}]})",
                           0),
       "history.events[0].edit[0].radius: must be greater than 0"},
      {paintingWithHistory(
           R"({"step": 0, "brushes": [{"mode": "paint", "radius": 4, "xy": [1, "2"]}]})", 1),
       "history.events[0].brushes[0].xy[1]: must be a number, not string"},
      {paintingWithHistory(
           R"({"step": 0, "brushes": [{"mode": "paint", "radius": 4, "xy": [1e300, 2]}]})", 1),
       "history.events[0].brushes[0].xy[0]: coordinate out of range"},
      {paintingWithHistory(R"({"step": 0, "brushes": {}})", 1),
       "history.events[0].brushes: must be an array"},
      {paintingWithHistory(R"({"step": 0, "edit": []})", 0),
       "history.events[0].edit: an edit needs at least one brush"},
      {paintingWithHistory(R"({"step": 0, "steps": 0})", 0),
       "history.events[0].steps: 0 is out of range"},
      {paintingWithHistory(R"({"step": 0, "steps": 2})", 3),
       "history: it ends at step 2 but the painting is at step 3"},
      {paintingWithHistory(R"({"step": 0, "params": )" + badParams + "}", 0),
       "history.events[0].params: the distances must satisfy d1 > d2 > L1 > L2 > 0"},
      {paintingWithHistory(R"({"step": 0, "params": )" + noCohesion + "}", 0),
       "history.events[0].params.cohesion: missing"},
      {paintingWithHistory(R"({"step": 0, "add_water": {"x": [1], "y": [], "region": [0]}})", 0),
       "history.events[0].add_water: x, y and region must have equal lengths"},
      {paintingWithHistory(R"({"steps": 2})", 2), "history.events[0].step: missing"},
      {paintingWithHistory("7", 0), "history.events[0]: must be an object, not a whole number"},
      {std::string(painting).replace(painting.find(R"("events": [])"), 12, R"("events": {})"),
       "history.events: must be an array"},
      {std::string(painting).replace(painting.find(R"("start": {"step": 0)"), 19,
                                     R"("start": {"step": -1)"),
       "history.start.step: -1 is out of range"},
      {std::string(painting).replace(painting.find(R"("history": {)"), 12,
                                     R"("history": [], "was": {)"),
       "history: must be an object, not array"},
  };
  for (const BadHistory& c : cases) {
    Document d;
    d.painting.water.add(Vec2(42, 42), 0);
    d.history.events.emplace_back();
    std::string error;
    EXPECT_FALSE(parseDocument(c.text, d, error)) << c.text;
    EXPECT_NE(error.find(c.expected), std::string::npos) << c.text << "\n gave: " << error;
    EXPECT_EQ(d.painting.water.size(), 1u) << "a refused file must leave the document untouched";
    EXPECT_EQ(d.history.events.size(), 1u) << "a refused file must leave the history untouched";
  }
  // The template itself, with a valid event, is fine.
  Document d;
  std::string error;
  EXPECT_TRUE(parseDocument(paintingWithHistory(R"({"step": 0, "steps": 2})", 2), d, error))
      << error;
  EXPECT_EQ(d.history.events.size(), 1u);
}

TEST(HistoryFile, AVersion2FileNeedsNoHistory) {
  const std::string text =
      R"({"format": "waterpaint", "version": 2, "canvas": {"width": 100, "height": 80}, "params": {"first_action_distance": 12, "second_action_distance": 6, "first_rest_distance": 5, "second_rest_distance": 3, "stiffness": 10, "interval": 0.1, "particle_radius": 2, "cohesion": "unbounded"}, "step": 9, "particles": {"x": [1, 2, 3], "y": [3, 4, 5], "region": [6, 1, 6]}})";
  const Document d = readBack(text);
  EXPECT_TRUE(d.history.events.empty());
  EXPECT_EQ(d.history.start.step, 9u);
  EXPECT_TRUE(sameBits(d.history.start.water, d.painting.water));
  EXPECT_EQ(d.history.start.water.region, (std::vector<RegionId>{0, 1, 0}));
  EXPECT_EQ(d.history.start.params.cohesion, Cohesion::Unbounded);
  // Saved again, it is version 3 and still without a history section.
  const std::string resaved = serializeDocument(d);
  EXPECT_NE(resaved.find(R"("version": 3)"), std::string::npos);
  EXPECT_EQ(resaved.find("\"history\""), std::string::npos);
}

// ---- Parameter changes for a re-flow ----

TEST(HistoryReflow, APartialChangeSetsOnlyItsFields) {
  test::TempDir dir;
  std::string error;
  ParamsChange change;
  test::writeText(dir.file("d2.json"), R"({"second_action_distance": 8})");
  ASSERT_TRUE(loadParamsChange(dir.file("d2.json"), change, error)) << error;
  Params expected = Params{};
  expected.secondActionDistance = 8;
  EXPECT_TRUE(sameParams(change.applied(Params{}), expected));
  EXPECT_FALSE(change.cohesion);
  // Unbounded cohesion stays unbounded: the change did not name it.
  EXPECT_EQ(change.applied(unboundedWiderD2()).cohesion, Cohesion::Unbounded);

  test::writeText(dir.file("cohesion.json"), R"({"cohesion": "unbounded"})");
  ASSERT_TRUE(loadParamsChange(dir.file("cohesion.json"), change, error)) << error;
  EXPECT_TRUE(change.values.empty());
  expected = Params{};
  expected.cohesion = Cohesion::Unbounded;
  EXPECT_TRUE(sameParams(change.applied(Params{}), expected));

  test::writeText(dir.file("empty.json"), "{}");
  ASSERT_TRUE(loadParamsChange(dir.file("empty.json"), change, error)) << error;
  EXPECT_TRUE(sameParams(change.applied(unboundedWiderD2()), unboundedWiderD2()));
}

TEST(HistoryReflow, APaintingFileGivesAllOfItsParameters) {
  test::TempDir dir;
  Document d;
  d.painting.params.firstActionDistance = 14.25;
  d.painting.params.secondActionDistance = 0.1 + 6.2;
  d.painting.params.stiffness = 12.345678901234567;
  d.painting.params.interval = 0.15;
  d.painting.params.particleRadius = 1.0 / 3.0;
  d.painting.params.cohesion = Cohesion::Unbounded;
  std::string error;
  ASSERT_TRUE(saveDocument(dir.file("a.json"), d, error)) << error;
  ParamsChange change;
  ASSERT_TRUE(loadParamsChange(dir.file("a.json"), change, error)) << error;
  Params other;
  other.firstRestDistance = 4;
  other.secondRestDistance = 2;
  EXPECT_TRUE(sameParams(change.applied(other), d.painting.params));
}

TEST(HistoryReflow, UnknownKeysAndNonNumbersAreRefusedNamingThem) {
  test::TempDir dir;
  const std::pair<const char*, const char*> cases[] = {
      {R"({"second_action_distance": 8, "stifness": 3})", "stifness: not a parameter"},
      {R"({"stiffness": "3"})", "stiffness: must be a number, not string"},
      {R"({"interval": null})", "interval: must be a number, not null"},
      {R"({"cohesion": "sticky"})", "cohesion: unknown cohesion \"sticky\""},
      {R"({"cohesion": 1})", "cohesion: must be a string"},
      {"[8]", "must be an object, not array"},
      {R"({"second_action_distance": 8)", "not valid JSON"},
  };
  for (const auto& [text, expected] : cases) {
    test::writeText(dir.file("change.json"), text);
    ParamsChange change;
    change.cohesion = Cohesion::Unbounded;
    std::string error;
    EXPECT_FALSE(loadParamsChange(dir.file("change.json"), change, error)) << text;
    EXPECT_EQ(error.rfind(dir.file("change.json") + ": ", 0), 0u) << error;
    EXPECT_NE(error.find(expected), std::string::npos) << text << "\n gave: " << error;
    EXPECT_TRUE(change.values.empty()) << "a refused change must leave `out` untouched";
    EXPECT_EQ(change.cohesion, Cohesion::Unbounded);
  }
  ParamsChange change;
  std::string error;
  EXPECT_FALSE(loadParamsChange(dir.file("nothing.json"), change, error));
  EXPECT_NE(error.find("nothing.json"), std::string::npos) << error;
}

TEST(HistoryReflow, WithParamsMapsTheStartAndEveryChangeAndNothingElse) {
  const ByHand byHand = everyKindOfGesture();
  const PaintingHistory& original = byHand.history;
  ParamsChange change;
  change.values.emplace_back(&Params::secondActionDistance, 7.0);
  const PaintingHistory reflowed =
      withParams(original, [&](const Params& p) { return change.applied(p); });
  EXPECT_EQ(reflowed.start.params.secondActionDistance, 7.0);
  EXPECT_TRUE(sameBits(reflowed.start.water, original.start.water));
  EXPECT_EQ(reflowed.start.step, original.start.step);
  ASSERT_EQ(reflowed.events.size(), original.events.size());
  int changes = 0;
  for (std::size_t i = 0; i < original.events.size(); ++i) {
    const HistoryEvent& a = reflowed.events[i];
    const HistoryEvent& b = original.events[i];
    ASSERT_EQ(a.kind, b.kind);
    EXPECT_EQ(a.step, b.step);
    if (a.kind == HistoryEventKind::Params) {
      ++changes;
      Params expected = b.params;
      expected.secondActionDistance = 7.0;
      EXPECT_TRUE(sameParams(a.params, expected)) << "events[" << i << "]";
      EXPECT_EQ(a.params.cohesion, Cohesion::Unbounded) << "the rest of the change is kept";
    } else {
      EXPECT_EQ(a.count, b.count);
      EXPECT_TRUE(sameBrushes(a.brushes, b.brushes));
      EXPECT_EQ(a.water, b.water);
    }
  }
  EXPECT_EQ(changes, 2);
  // The same gestures under other parameters give another painting.
  ASSERT_EQ(checkHistory(reflowed), "");
  Replay replay(reflowed, StepperKind::Reference);
  replay.runToEnd();
  EXPECT_EQ(replay.step(), byHand.step);
  EXPECT_FALSE(sameBits(replay.water(), byHand.water));
  // A change that breaks the parameters is caught before any replay, at the start.
  ParamsChange tooWide;
  tooWide.values.emplace_back(&Params::secondActionDistance, 20.0);
  const std::string problem =
      checkHistory(withParams(original, [&](const Params& p) { return tooWide.applied(p); }));
  EXPECT_EQ(problem.rfind("start.params: the distances must satisfy", 0), 0u) << problem;
}

// ---- Size ----

// Two hours of painting at 20 steps a second, recorded as the app does (one event a step);
// one step in three carries two to four paint or push samples, on the 1/16 grid the app
// rounds brush centres and radii to. The format's promise: a long evening stays a few MB.
TEST(HistorySize, ALongEveningOfPaintingStaysAFewMegabytes) {
  constexpr std::uint64_t kSteps = 2 * 60 * 60 * 20;
  std::mt19937_64 rng(18);
  const auto grid = [&](double lo, double hi) {
    return std::round(std::uniform_real_distribution<double>(lo, hi)(rng) * 16) / 16;
  };
  Document d;
  d.history = historyStartingAt(d.painting.water, d.painting.params, 0);
  std::uint64_t samples = 0;
  for (std::uint64_t s = 0; s < kSteps; ++s) {
    HistoryEvent& e = d.history.events.emplace_back();
    e.kind = HistoryEventKind::Step;
    e.step = s;
    if (rng() % 3 != 0) continue;
    // One stroke a step: one mode and radius, its samples close together.
    const BrushMode mode = rng() % 2 ? BrushMode::Paint : BrushMode::Push;
    const double radius = grid(4, 40);
    double x = grid(0, 1280), y = grid(0, 800);
    const std::uint64_t n = 2 + rng() % 3;
    for (std::uint64_t k = 0; k < n; ++k) {
      e.brushes.push_back(brush(mode, x, y, radius));
      x += grid(-3, 3);
      y += grid(-3, 3);
    }
    samples += n;
  }
  d.painting.step = historyEndStep(d.history);
  ASSERT_EQ(checkHistory(d.history), "");
  Document without = d;
  without.history.events.clear();
  const std::string text = serializeDocument(d);
  const std::size_t bytes = text.size() - serializeDocument(without).size();
  std::printf("history of %llu steps, %llu brush samples: %zu bytes (%.2f MB)\n",
              static_cast<unsigned long long>(kSteps), static_cast<unsigned long long>(samples),
              bytes, bytes / 1e6);
  EXPECT_LT(bytes, 16u << 20);
  // And it reads back whole.
  const Document back = readBack(text);
  EXPECT_EQ(historyEndStep(back.history), kSteps);
  std::uint64_t readSamples = 0;
  for (const HistoryEvent& e : back.history.events) readSamples += e.brushes.size();
  EXPECT_EQ(readSamples, samples);
}

}  // namespace
}  // namespace wp
