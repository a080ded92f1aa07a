// File > Replay: the painting's history played back in the window from its start, with
// play and pause, a speed of 1x to 50x and a scrubber. The painting itself is
// not touched: leaving the replay shows it as it was.
#pragma once

#include "replay/replay.h"

#include <cstdint>
#include <vector>

namespace wp {

class ReplayPlayer {
 public:
  // `particles`: about how many the painting has, to keep the scrubber's checkpoints
  // within memory.
  ReplayPlayer(PaintingHistory history, std::size_t particles, unsigned threads = 1);
  ReplayPlayer(const ReplayPlayer&) = delete;
  ReplayPlayer& operator=(const ReplayPlayer&) = delete;

  // Moves on by `seconds` of real time while playing (speed 1: kReplayTicksPerSecond ticks
  // a second), and towards the tick sought. Works at most `budgetMs` a call, so that the
  // window stays responsive on a big painting; the rest follows in the next calls.
  void update(double seconds, double budgetMs = 25);
  // Shows `tick` (the scrubber): from the last checkpoint before it, or on from here.
  void seek(std::uint64_t tick);
  // Still moving: playing, or not yet at the tick sought.
  bool moving() const;

  bool playing = true;
  double speed = 4;  // as a time-lapse exports by default (TimeLapseOptions)
  std::uint64_t tick() const { return replay_.ticks(); }
  std::uint64_t totalTicks() const { return total_; }
  const Particles& water() const { return replay_.water(); }
  const Params& params() const { return replay_.params(); }
  std::uint64_t step() const { return replay_.step(); }

 private:
  PaintingHistory history_;  // first: replay_ reads its events
  Replay replay_;
  std::uint64_t total_;
  std::uint64_t every_;                        // ticks between checkpoints
  std::vector<Replay::Position> checkpoints_;  // at ticks 0, every_, 2 every_, ... so far
  double target_ = 0;                          // the tick to show
};

}  // namespace wp
