#include "replay/reflow.h"

#include "replay/replay.h"
#include "sim/history.h"

#include <utility>

namespace wp {

bool reflow(Document& d, const std::function<Params(const Params&)>& adjust, std::string& error,
            unsigned threads) {
  const PaintingHistory old = historyOf(d);
  if (const std::string problem = checkHistory(old); !problem.empty()) {
    error = "the painting's history cannot be replayed: " + problem;
    return false;
  }
  PaintingHistory h = withParams(old, adjust);
  if (const std::string problem = checkHistory(h); !problem.empty()) {
    error = "the history cannot be replayed with these parameters: " + problem;
    return false;
  }
  Replay replay(h, StepperKind::Fast, threads);
  replay.runToEnd();
  d.painting.water = replay.water();
  d.painting.params = replay.params();
  d.painting.step = replay.step();
  d.history = std::move(h);
  return true;
}

}  // namespace wp
