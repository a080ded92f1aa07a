#include "sim/tilt.h"

#include <algorithm>
#include <cmath>

namespace wp {
namespace {

double slopeOf(const Params& params) {
  return std::sin(params.tilt * kPi / 180.0);
}

}  // namespace

double runningSize(const Params& params) {
  if (!tiltActs(params)) return 0.0;
  const double per = kPinning / slopeOf(params);
  return per * per;
}

void TiltStep::apply(Particles& water, const Params& params) {
  if (!tiltActs(params) || water.empty()) return;
  const double direction = params.tiltDirection * kPi / 180.0;
  const Vec2 downhill(std::cos(direction), std::sin(direction));
  const std::size_t n = water.size();
  const std::uint32_t bodies = canonicalLabels(water.region, label_, scratch_);
  count_.assign(bodies, 0);
  rear_.assign(bodies, INFINITY);
  for (std::size_t i = 0; i < n; ++i) {
    const RegionId b = label_[i];
    ++count_[b];
    rear_[b] = std::min(rear_[b], water.position[i].dot(downhill));
  }
  // Each body's run this step: what its weight along the card has over its pinning, per
  // particle, times kRunSpeed and the interval; none at the running size or below. A body
  // whose rear crosses a trail line sheds its kTrailShare rearmost particles.
  const double slope = slopeOf(params);
  run_.assign(bodies, 0.0);
  shedding_.assign(bodies, 0);
  bool any = false, sheds = false;
  for (std::uint32_t b = 0; b < bodies; ++b) {
    const double over = slope - kPinning / std::sqrt(static_cast<double>(count_[b]));
    if (!(over > 0)) continue;
    run_[b] = kRunSpeed * params.interval * over;
    any = true;
    if (std::floor((rear_[b] + run_[b]) / kTrailSpacing) > std::floor(rear_[b] / kTrailSpacing)) {
      shedding_[b] = static_cast<std::uint32_t>(
          std::max(1.0, std::floor(kTrailShare * static_cast<double>(count_[b]))));
      sheds = true;
    }
  }
  if (!any) return;
  // The particles set down behind: of each shedding body, its rearmost (least along the
  // slope; of those as far, the first in order).
  setDown_.assign(sheds ? n : 0, 0);
  if (sheds) {
    rearmost_.clear();
    for (std::size_t i = 0; i < n; ++i)
      if (shedding_[label_[i]] > 0) rearmost_.push_back(static_cast<std::uint32_t>(i));
    std::stable_sort(rearmost_.begin(), rearmost_.end(), [&](std::uint32_t a, std::uint32_t b) {
      if (label_[a] != label_[b]) return label_[a] < label_[b];
      return water.position[a].dot(downhill) < water.position[b].dot(downhill);
    });
  }
  const double back = params.firstActionDistance;
  std::size_t next = 0;  // into rearmost_: each body's first shedding_[b] are set down
  for (std::size_t k = 0; sheds && k < rearmost_.size(); k = next) {
    const RegionId b = label_[rearmost_[k]];
    for (next = k; next < rearmost_.size() && label_[rearmost_[next]] == b;) ++next;
    for (std::size_t m = k; m < k + shedding_[b] && m < next; ++m) {
      Vec2& p = water.position[rearmost_[m]];
      p = Vec2(p.x() - back * downhill.x(), p.y() - back * downhill.y());
      setDown_[rearmost_[m]] = 1;
    }
  }
  // Every other particle of a running body runs.
  for (std::size_t i = 0; i < n; ++i) {
    const double run = run_[label_[i]];
    if (!(run > 0) || (sheds && setDown_[i])) continue;
    Vec2& p = water.position[i];
    p = Vec2(p.x() + run * downhill.x(), p.y() + run * downhill.y());
  }
}

std::size_t TiltStep::capacityBytes() const {
  return label_.capacity() * sizeof(RegionId) + scratch_.capacity() * sizeof(std::uint32_t) +
         run_.capacity() * sizeof(double) + rear_.capacity() * sizeof(double) +
         count_.capacity() * sizeof(std::uint32_t) + shedding_.capacity() * sizeof(std::uint32_t) +
         rearmost_.capacity() * sizeof(std::uint32_t) + setDown_.capacity();
}

}  // namespace wp
