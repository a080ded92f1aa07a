#include "app/replay_mode.h"

namespace wp {

void ReplayMode::start(SimThread& sim) {
  playAfter_ = sim.playing();
  sim.setPlaying(false);
  sim.waitIdle();
  PaintingHistory history;
  const std::shared_ptr<const SimState> live = sim.current(history);
  player_ = std::make_unique<ReplayPlayer>(std::move(history), live->water.size(), sim.threads());
}

void ReplayMode::leave(SimThread& sim) {
  if (!player_) return;
  player_.reset();
  sim.setPlaying(playAfter_);
}

}  // namespace wp
