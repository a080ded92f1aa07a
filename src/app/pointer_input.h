// Pointers (the mouse and each finger) to brush samples for the simulation thread. Every
// pointer is its own brush with its own stroke; a stroke of the painting (one undo step)
// lasts from the first pointer down to the last pointer up. Each sample is applied at the
// brush's symmetric positions too (BrushSettings::symmetry, sim/brush.h).
#pragma once

#include "app/sim_thread.h"
#include "app/stroke.h"
#include "model/document.h"

#include <limits>
#include <map>
#include <optional>

namespace wp {

// What a touch's pressure scales, where the device reports one that varies (the View panel).
enum class PressureScales { Radius, Flow, Nothing };

inline constexpr PointerId kMousePointer = std::numeric_limits<PointerId>::min();

// The dropper: how many particles a drop held for `seconds` holds. One at a click, then
// growing with the time held, so that its disc reaches the brush's radius after
// kDropGrowSeconds; the brush's disc is the cap (and kMaxDropParticles).
inline constexpr double kDropGrowSeconds = 1.5;
std::size_t dropCount(double seconds, const BrushSettings& brush, const Params& params);

class PointerInput {
 public:
  // True when this pointer starts a stroke of the painting (no other pointer was down).
  // `seconds`: the time now, for the dropper.
  bool down(PointerId id, const Vec2& canvasPoint, const BrushSettings& brush, const Params& params,
            SimThread& sim, double seconds = 0);
  void move(PointerId id, const Vec2& canvasPoint, SimThread& sim);
  // True when this was the last pointer down: the painting's stroke has ended. A dropper's
  // drop is laid now, of the size the time held gives.
  bool up(PointerId id, SimThread& sim, double seconds = 0);
  // Every pointer up at once, keeping what each has painted (`lay`: a drop held is laid;
  // not when the painting under it is being replaced).
  void upAll(SimThread& sim, double seconds = 0, bool lay = true);

  bool has(PointerId id) const { return pointers_.count(id) != 0; }
  bool active() const { return !pointers_.empty(); }

  // A drop being held (the mouse's, else any): its centre and the radius it will have, for
  // the preview circle.
  struct DropPreview {
    Vec2 center;
    double radius = 0;
  };
  std::optional<DropPreview> dropPreview(double seconds) const;

 private:
  struct Pointer {
    BrushSettings brush;
    Params params;
    Pigment pigment;  // inkOfColour(brush.ink): what its Paint samples lay
    StrokeSampler sampler;
    Vec2 last;               // the needle's last sample
    double downSeconds = 0;  // the dropper's press
    double carried = 0;      // a beaded line's path since its last bead
  };
  void handOver(PointerId id, const Pointer& p, SimThread& sim);
  void layDrop(PointerId id, const Pointer& p, SimThread& sim, double seconds);
  void layBead(PointerId id, const Pointer& p, const Vec2& at, SimThread& sim);
  static bool beaded(const BrushSettings& b) {
    return b.beadSpacing > 0 && (b.tool == Tool::Paint || b.tool == Tool::Dropper);
  }
  std::map<PointerId, Pointer> pointers_;
  std::vector<BrushSample> scratch_, copies_;
};

}  // namespace wp
