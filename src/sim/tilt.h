// The card's tilt (docs/method.md, "Tilt"), beside the patent's method: gravity along a
// tilted card. A flat card (Params::tilt 0) leaves every bit of the method as it is.
#pragma once

#include "sim/params.h"
#include "sim/particles.h"

#include <cstdint>
#include <vector>

namespace wp {

// What pins a body's edge, against its weight along the card: a body of N particles runs
// once N·sin(tilt) > kPinning·√N (its weight grows with N, its contact line with √N), so
// bodies larger than (kPinning / sin(tilt))² run and smaller ones stay where they are:
// 36 particles at 30°, 12 at 60°, 298 at 10°.
inline constexpr double kPinning = 3.0;
// How fast a body runs, canvas units a second, times what its weight has over its pinning
// per particle: sin(tilt) − kPinning/√N.
inline constexpr double kRunSpeed = 60.0;
// A running body's rear edge stays pinned: its particles within this of its rearmost
// (along the slope, canvas units) keep where the step found them.
inline constexpr double kPinnedRear = 0.3;

inline bool tiltActs(const Params& params) {
  return params.tilt > 0;
}

// The smallest body that runs at `params`' tilt (0 when flat: none runs).
double runningSize(const Params& params);

// The tilt's part of a step, in two halves around phase 1, the same in both steppers.
class TiltStep {
 public:
  // Before phase 1: which bodies run and how far this step, and which particles pin
  // their rears (and where they are). Nothing when the card is flat.
  void prepare(const Particles& water, const Params& params);
  // After phase 1: each running body moved downhill by its run, its pinned rear put back
  // where it was.
  void apply(Particles& water) const;
  std::size_t capacityBytes() const;  // what its buffers hold

 private:
  Vec2 downhill_ = Vec2::Zero();
  std::vector<RegionId> label_;  // each particle's body, numbered 0, 1, 2, ...
  std::vector<std::uint32_t> scratch_;
  std::vector<double> run_;   // each body's move this step (0: it stays)
  std::vector<double> rear_;  // each body's rearmost point along the slope
  std::vector<std::uint32_t> count_;
  std::vector<std::uint32_t> pinned_;  // particles pinned at their rears
  std::vector<Vec2> pinnedAt_;         // and where they were
};

}  // namespace wp
