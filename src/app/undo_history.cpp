#include "app/undo_history.h"

#include <utility>

namespace wp {
namespace {

std::size_t sizeOf(const Snapshot& s) {
  std::size_t bytes = sizeof(Snapshot) + s.water.size() * (sizeof(Vec2) + sizeof(RegionId));
  for (const HistoryEvent& e : s.tail) bytes += sizeof(e) + e.brushes.size() * sizeof(BrushSample);
  return bytes;
}

}  // namespace

void UndoHistory::record(Snapshot before) {
  for (const Snapshot& s : redo_) bytes_ -= sizeOf(s);
  redo_.clear();
  bytes_ += sizeOf(before);
  undo_.push_back(std::move(before));
  trim();
}

bool UndoHistory::undo(Snapshot current, Snapshot& out) {
  if (undo_.empty()) return false;
  bytes_ += sizeOf(current);
  redo_.push_back(std::move(current));
  bytes_ -= sizeOf(undo_.back());
  out = std::move(undo_.back());
  undo_.pop_back();
  return true;
}

bool UndoHistory::redo(Snapshot current, Snapshot& out) {
  if (redo_.empty()) return false;
  bytes_ += sizeOf(current);
  undo_.push_back(std::move(current));
  bytes_ -= sizeOf(redo_.back());
  out = std::move(redo_.back());
  redo_.pop_back();
  trim();
  return true;
}

void UndoHistory::clear() {
  undo_.clear();
  redo_.clear();
  bytes_ = 0;
}

void UndoHistory::trim() {
  // The oldest undo steps go first; the newest one always stays, whatever its size.
  while (undo_.size() > 1 && (undo_.size() > limits_.maxEntries || bytes_ > limits_.maxBytes)) {
    bytes_ -= sizeOf(undo_.front());
    undo_.pop_front();
  }
}

}  // namespace wp
