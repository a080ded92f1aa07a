// Turns a pointer's path into brush samples, spaced evenly along the path whatever the
// pointer's speed (a fast drag and a slow one release the same water).
#pragma once

#include "model/document.h"
#include "sim/brush.h"

#include <cstdint>
#include <unordered_set>
#include <vector>

namespace wp {

// How far past the radius a lattice point still counts as under the brush: points exactly
// on the rim must not depend on rounding in how the path was cut into moves.
inline constexpr double kReach = 1e-7;

// Distance between the particles a paint stroke releases: 2·rp at flow 1, so that painted
// neighbours (closer than L1 for the defaults) join one body of water at once (S4, S7);
// a flow of f puts f times as many particles on the same area.
double paintSpacing(const BrushSettings& brush, const Params& params);

// The points every `spacing` along the path from `from` to `to`, appended to `out`, the
// first `spacing - carried` from `from` (`carried`: the path since the last point, from
// the moves before). Returns the path after the last point, to carry into the next move:
// the same points however a path is cut into moves.
double pointsAlong(const Vec2& from, const Vec2& to, double spacing, double carried,
                   std::vector<Vec2>& out);

class StrokeSampler {
 public:
  // `spacing`: for paint, the lattice step of the released particles; push and erase
  // samples are a quarter of the radius apart, so the brush sweeps without gaps.
  StrokeSampler(BrushMode mode, double radius, double spacing);

  // The first point of the stroke, then each new pointer position. Appends the samples
  // for the path since the last point to `out`.
  void begin(const Vec2& start, std::vector<BrushSample>& out);
  void moveTo(const Vec2& to, std::vector<BrushSample>& out);

  const Vec2& last() const { return last_; }
  BrushSample sampleAt(const Vec2& p) const { return BrushSample{p, radius_, mode_}; }

 private:
  void sweepPaint(const Vec2& from, const Vec2& to, std::vector<BrushSample>& out);

  BrushMode mode_;
  double radius_, spacing_;
  Vec2 origin_ = Vec2::Zero(), last_ = Vec2::Zero();
  double carried_ = 0;                      // path length since the last push/erase sample
  std::vector<Vec2> points_;                // scratch for pointsAlong
  std::unordered_set<std::uint64_t> laid_;  // lattice points this paint stroke has filled
};

}  // namespace wp
