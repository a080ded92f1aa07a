// A painting's history: the water it started from and, in order, everything that was done
// to it. The steppers give the same bits every time, so replaying the history reproduces
// the painting exactly: a time-lapse of how it was made, a check of a file, or the same
// gestures under other parameters (a re-flow).
#pragma once

#include "sim/brush.h"
#include "sim/params.h"
#include "sim/particles.h"
#include "sim/stepper.h"

#include <cstdint>
#include <functional>
#include <memory>
#include <span>
#include <string>
#include <vector>

namespace wp {

enum class HistoryEventKind {
  Steps,     // `count` steps with no brush
  Step,      // one step whose phase 2 applies `brushes`, in order
  Edit,      // `brushes` applied while paused: phase 2 alone, no time passes
  Params,    // the parameters from here on (the cohesion reading is one of them)
  AddWater,  // `water` added as new bodies of water (an imported contour picture)
  DryAll,    // all the water dried at once ("Dry now", sim/ink.h's dryAll)
};

struct HistoryEvent {
  HistoryEventKind kind = HistoryEventKind::Steps;
  std::uint64_t step = 0;                  // the painting's step count when the event acts
  std::uint64_t count = 1;                 // Steps
  std::vector<BrushSample> brushes;        // Step, Edit
  Params params;                           // Params
  std::shared_ptr<const Particles> water;  // AddWater (shared: undo and copies keep one)
};

struct HistoryStart {
  Particles water;
  Params params;
  std::uint64_t step = 0;
};

struct PaintingHistory {
  HistoryStart start;
  std::vector<HistoryEvent> events;
};

// The history of a painting that has no events yet: it starts at `water`.
PaintingHistory historyStartingAt(const Particles& water, const Params& params, std::uint64_t step);

// The painting's step count after the last event.
std::uint64_t historyEndStep(const PaintingHistory& history);

// How long a replay of `events` takes, in ticks: one per step and one per paused edit, so
// that water painted while paused is seen going down too. Parameters and added water take
// no time.
std::uint64_t replayTicks(const std::vector<HistoryEvent>& events);

// Empty when `history` can be replayed; else one sentence naming the first event that
// cannot (`events[12]: ...`): a step out of order, an empty run of steps, a brush that
// is not finite, parameters that do not validate, added water that is not finite.
std::string checkHistory(const PaintingHistory& history);

// Appends one step, taken at `step`, with `brushes` in its phase 2. A step without a brush
// lengthens a run of such steps that ends there. (The app's simulation thread appends one
// event a step instead, so that undo can cut the history at any step.)
void appendStep(std::vector<HistoryEvent>& events, std::uint64_t step,
                std::span<const BrushSample> brushes);

// Appends the parameters from `step` on (a Params event).
void appendParamsChange(std::vector<HistoryEvent>& events, std::uint64_t step,
                        const Params& params);

// Adds `added` to `water` as new regions: each of its regions becomes one of its own,
// numbered after every region in use, the particles in order.
void appendWater(Particles& water, const Particles& added);

// The same history with every parameter set (the start's and each change) mapped by
// `adjust`: the same gestures under other parameters (a re-flow).
PaintingHistory withParams(PaintingHistory history,
                           const std::function<Params(const Params&)>& adjust);

}  // namespace wp
