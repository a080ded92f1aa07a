// Undo and redo: whole snapshots of what an edit can change (the water and the method's
// parameters), taken before each stroke or parameter change. Exact: restoring a snapshot
// gives back the particles bit for bit, and the painting's history as it was then.
#pragma once

#include "sim/history.h"
#include "sim/params.h"
#include "sim/particles.h"

#include <cstddef>
#include <cstdint>
#include <deque>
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

struct UndoLimits {
  std::size_t maxEntries = 100;                 // undo steps kept (the issue asks for 50)
  std::size_t maxBytes = std::size_t{1} << 30;  // all snapshots together; the oldest go first
};

class UndoHistory {
 public:
  explicit UndoHistory(UndoLimits limits = {}) : limits_(limits) {}

  // An edit is about to change `before`: it becomes the newest undo step; redo is cleared.
  void record(Snapshot before);
  // Undo: `current` goes to the redo list and the state to restore is written to `out`.
  // False (and `out` untouched) when there is nothing to undo.
  bool undo(Snapshot current, Snapshot& out);
  bool redo(Snapshot current, Snapshot& out);
  void clear();

  // The state the next undo, or redo, restores; null when there is none. Take the current
  // snapshot for undo or redo with its tail from that one's sharedLength().
  const Snapshot* nextUndo() const { return undo_.empty() ? nullptr : &undo_.back(); }
  const Snapshot* nextRedo() const { return redo_.empty() ? nullptr : &redo_.back(); }
  std::size_t undoCount() const { return undo_.size(); }
  std::size_t redoCount() const { return redo_.size(); }
  std::size_t bytes() const { return bytes_; }

 private:
  void trim();

  UndoLimits limits_;
  std::deque<Snapshot> undo_, redo_;
  std::size_t bytes_ = 0;
};

}  // namespace wp
