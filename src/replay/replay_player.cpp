#include "replay/replay_player.h"

#include "replay/time_lapse.h"

#include <algorithm>
#include <chrono>
#include <cmath>

namespace wp {
namespace {

// All checkpoints together stay within this (a 20,000-particle painting: 500 KB each).
constexpr double kCheckpointBytes = 256.0 * (1 << 20);

}  // namespace

ReplayPlayer::ReplayPlayer(PaintingHistory history, std::size_t particles, unsigned threads)
    : history_(std::move(history)),
      replay_(history_, StepperKind::Fast, threads),
      total_(replayTicks(history_.events)) {
  const double bytes = static_cast<double>(std::max<std::size_t>(particles, 1)) * 24;
  const double most = std::max(8.0, std::floor(kCheckpointBytes / bytes));
  every_ = std::max<std::uint64_t>(
      20, static_cast<std::uint64_t>(std::ceil(static_cast<double>(total_) / most)));
  checkpoints_.push_back(replay_.position());
}

void ReplayPlayer::seek(std::uint64_t tick) {
  target_ = static_cast<double>(std::min(tick, total_));
  if (tick < replay_.ticks()) {
    const std::size_t k = std::min<std::size_t>(tick / every_, checkpoints_.size() - 1);
    replay_.moveTo(checkpoints_[k]);
  }
}

bool ReplayPlayer::moving() const {
  return (playing && replay_.ticks() < total_) ||
         static_cast<double>(replay_.ticks()) < std::floor(target_);
}

void ReplayPlayer::update(double seconds, double budgetMs) {
  if (playing) {
    target_ = std::min(static_cast<double>(total_),
                       std::max(target_, static_cast<double>(replay_.ticks())) +
                           seconds * speed * kReplayTicksPerSecond);
  }
  const auto start = std::chrono::steady_clock::now();
  while (static_cast<double>(replay_.ticks()) < std::floor(target_) && replay_.tick()) {
    if (replay_.ticks() % every_ == 0 && replay_.ticks() / every_ == checkpoints_.size()) {
      checkpoints_.push_back(replay_.position());
    }
    const double ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    if (ms > budgetMs) break;
  }
  if (replay_.ticks() >= total_) {
    replay_.runToEnd();  // what follows the last tick
    playing = false;     // at the end: play starts again from the start
  }
}

}  // namespace wp
