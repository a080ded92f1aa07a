// Undo and redo: whole snapshots (app/snapshot.h) of what an edit can change, taken before
// each stroke or parameter change. Exact: restoring a snapshot gives back the particles bit
// for bit, and the painting's history as it was then.
#pragma once

#include "app/snapshot.h"

#include <cstddef>
#include <deque>

namespace wp {

struct UndoLimits {
  std::size_t maxEntries = 100;                 // undo steps kept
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
