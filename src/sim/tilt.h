// The card's tilt (docs/method.md, "The card's tilt"), beside the patent's method: gravity
// along a tilted card. A flat card (Params::tilt 0) leaves every bit of the method as it is.
#pragma once

#include "sim/params.h"
#include "sim/particles.h"

#include <cstddef>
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
// A running body leaves a drop behind each time its rear crosses one of the lines
// kTrailSpacing apart across the slope: its kTrailShare rearmost particles (at least one),
// set down d1 behind where they were, out of its reach.
inline constexpr double kTrailSpacing = 24.0;
inline constexpr double kTrailShare = 0.04;

inline bool tiltActs(const Params& params) {
  return params.tilt > 0;
}

// The smallest body that runs at `params`' tilt (0 when flat: none runs).
double runningSize(const Params& params);

// The tilt's part of a step, after phase 1 and before phase 2, the same in both steppers.
// Its buffers keep their capacity between steps; it trusts nothing else from one to the next.
class TiltStep {
 public:
  // Each body larger than the running size moved downhill by its run, shedding a drop
  // behind it where its rear crosses a trail line. Nothing when the card is flat.
  void apply(Particles& water, const Params& params);
  std::size_t capacityBytes() const;  // what its buffers hold

 private:
  std::vector<RegionId> label_;  // each particle's body, numbered 0, 1, 2, ...
  std::vector<std::uint32_t> scratch_;
  std::vector<double> run_;   // each body's move this step (0: it stays)
  std::vector<double> rear_;  // each body's rearmost point along the slope
  std::vector<std::uint32_t> count_;
  std::vector<std::uint32_t> shedding_;  // per body: how many particles it sets down now
  std::vector<std::uint32_t> rearmost_;  // particles of shedding bodies, for the choice
  std::vector<char> setDown_;            // per particle: set down behind this step
};

}  // namespace wp
