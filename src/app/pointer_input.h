// Pointers (the mouse and each finger) to brush samples for the simulation thread. Every
// pointer is its own brush with its own stroke; a stroke of the painting (one undo step)
// lasts from the first pointer down to the last pointer up.
#pragma once

#include "app/sim_thread.h"
#include "app/stroke.h"
#include "model/document.h"

#include <limits>
#include <map>

namespace wp {

inline constexpr PointerId kMousePointer = std::numeric_limits<PointerId>::min();

class PointerInput {
 public:
  // True when this pointer starts a stroke of the painting (no other pointer was down).
  bool down(PointerId id, const Vec2& canvasPoint, const BrushSettings& brush, const Params& params,
            SimThread& sim);
  void move(PointerId id, const Vec2& canvasPoint, SimThread& sim);
  // True when this was the last pointer down: the painting's stroke has ended.
  bool up(PointerId id, SimThread& sim);
  // Every pointer up at once, keeping what each has painted.
  void upAll(SimThread& sim);

  bool has(PointerId id) const { return pointers_.count(id) != 0; }
  bool active() const { return !pointers_.empty(); }

 private:
  struct Pointer {
    BrushMode mode;
    StrokeSampler sampler;
  };
  std::map<PointerId, Pointer> pointers_;
  std::vector<BrushSample> scratch_;
};

}  // namespace wp
