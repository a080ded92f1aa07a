// A snapshot of what an edit can change: the water, the method's parameters, the step and
// where the painting's history stood. The simulation thread takes and restores them
// (SimThread::snapshot, restore); the undo history keeps them (undo_history.h).
#pragma once

#include "sim/history.h"
#include "sim/params.h"
#include "sim/particles.h"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace wp {

struct Snapshot {
  Particles water;
  Params params;
  std::uint64_t step = 0;
  // How many events of the painting's history lead to this state. Restoring it cuts the
  // history back to the first sharedLength() of them, which it shares with the history it
  // is restored into, and puts back the rest (`tail`, the last of those `historyLength`):
  // the events that were cut when it was left. A redo step has a tail (what the undo
  // cut), and so does the undo step a redo leaves when the water flowed on after the undo
  // (those steps are cut by the redo).
  std::size_t historyLength = 0;
  std::vector<HistoryEvent> tail;
  std::size_t sharedLength() const { return historyLength - tail.size(); }
};

}  // namespace wp
