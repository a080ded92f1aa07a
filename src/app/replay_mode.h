// File > Replay in the app: the painting's history plays in the window (ReplayPlayer,
// src/replay/replay_player.h) while the painting waits, paused, and is shown again as it was
// on leaving, playing again if it played before. What the replay holds and what it put on
// hold are kept together here, so that leaving it restores what starting it stopped.
#pragma once

#include "app/sim_thread.h"
#include "replay/replay_player.h"

#include <memory>

namespace wp {

class ReplayMode {
 public:
  // The replay of the history `sim` holds; the simulation pauses first and stays paused.
  void start(SimThread& sim);
  // Back to the painting, playing if it played before the replay.
  void leave(SimThread& sim);
  bool active() const { return player_ != nullptr; }
  ReplayPlayer* player() const { return player_.get(); }
  // The replay playing or seeking (the frame is drawn again).
  bool moving() const { return player_ && player_->moving(); }

 private:
  std::unique_ptr<ReplayPlayer> player_;
  bool playAfter_ = false;
};

}  // namespace wp
