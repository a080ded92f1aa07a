// A painting's history (sim/history.h) replayed: the app's replay and its time-lapse, the
// command line's --check, and the re-flow all step through one. Simulation only: no GL.
#pragma once

#include "sim/history.h"
#include "sim/params.h"
#include "sim/particles.h"
#include "sim/stepper.h"

#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

namespace wp {

// Replays a history tick by tick (the app's replay, the video export) or to its end
// (the command line's --check and re-flow). The history must pass checkHistory and
// outlive the replay.
class Replay {
 public:
  explicit Replay(const PaintingHistory& history, StepperKind stepper = StepperKind::Fast,
                  unsigned threads = 1);

  // Runs the next tick: the events that take no time up to and including the next step or
  // edit. False when the history has ended (the events after its last tick are applied).
  bool tick();
  // Runs ticks until the history has ended.
  void runToEnd();

  // Where the replay is: kept, it can be gone back to (the app's scrubber).
  struct Position {
    Particles water;
    Params params;
    std::uint64_t step = 0, ticks = 0, stepsDone = 0;
    std::size_t next = 0;
  };
  Position position() const { return {water_, params_, step_, ticks_, stepsDone_, next_}; }
  void moveTo(const Position& p);

  bool done() const { return next_ == events_.size(); }
  std::uint64_t ticks() const { return ticks_; }  // ticks run so far
  const Particles& water() const { return water_; }
  const Params& params() const { return params_; }
  std::uint64_t step() const { return step_; }

 private:
  bool applyTimeless();  // Params and AddWater events at `next_`; false at a timed one

  const std::vector<HistoryEvent>& events_;
  std::unique_ptr<Stepper> stepper_;
  Particles water_;
  Params params_;
  std::uint64_t step_;
  std::size_t next_ = 0;         // the next event
  std::uint64_t stepsDone_ = 0;  // of the Steps event at `next_`
  std::uint64_t ticks_ = 0;
};

}  // namespace wp
