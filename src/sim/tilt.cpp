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

void TiltStep::prepare(const Particles& water, const Params& params) {
  pinned_.clear();
  pinnedAt_.clear();
  run_.clear();
  if (!tiltActs(params) || water.empty()) return;
  const double direction = params.tiltDirection * kPi / 180.0;
  downhill_ = Vec2(std::cos(direction), std::sin(direction));
  const std::size_t n = water.size();
  const std::uint32_t bodies = canonicalLabels(water.region, label_, scratch_);
  count_.assign(bodies, 0);
  rear_.assign(bodies, INFINITY);
  for (std::size_t i = 0; i < n; ++i) {
    const RegionId b = label_[i];
    ++count_[b];
    rear_[b] = std::min(rear_[b], water.position[i].dot(downhill_));
  }
  // Each body's run this step: what its weight along the card has over its pinning, per
  // particle, times kRunSpeed and the interval; none below the running size.
  const double slope = slopeOf(params);
  run_.assign(bodies, 0.0);
  bool any = false;
  for (std::uint32_t b = 0; b < bodies; ++b) {
    const double over = slope - kPinning / std::sqrt(static_cast<double>(count_[b]));
    if (over > 0) {
      run_[b] = kRunSpeed * params.interval * over;
      any = true;
    }
  }
  if (!any) {
    run_.clear();
    return;
  }
  for (std::size_t i = 0; i < n; ++i) {
    const RegionId b = label_[i];
    if (run_[b] > 0 && water.position[i].dot(downhill_) <= rear_[b] + kPinnedRear) {
      pinned_.push_back(static_cast<std::uint32_t>(i));
      pinnedAt_.push_back(water.position[i]);
    }
  }
}

void TiltStep::apply(Particles& water) const {
  if (run_.empty()) return;
  for (std::size_t i = 0; i < water.size(); ++i) {
    const double run = run_[label_[i]];
    if (run > 0) water.position[i] += run * downhill_;
  }
  for (std::size_t k = 0; k < pinned_.size(); ++k) water.position[pinned_[k]] = pinnedAt_[k];
}

}  // namespace wp

namespace wp {

std::size_t TiltStep::capacityBytes() const {
  return label_.capacity() * sizeof(RegionId) + scratch_.capacity() * sizeof(std::uint32_t) +
         run_.capacity() * sizeof(double) + rear_.capacity() * sizeof(double) +
         count_.capacity() * sizeof(std::uint32_t) + pinned_.capacity() * sizeof(std::uint32_t) +
         pinnedAt_.capacity() * sizeof(Vec2);
}

}  // namespace wp
