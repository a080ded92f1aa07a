#include "sim/particles.h"

#include <algorithm>
#include <unordered_map>

namespace wp {

RegionId freshRegionId(const Particles& water) {
  if (water.empty()) return 0;
  return *std::max_element(water.region.begin(), water.region.end()) + 1;
}

std::size_t countRegions(const Particles& water) {
  std::vector<RegionId> ids = water.region;
  std::sort(ids.begin(), ids.end());
  return static_cast<std::size_t>(std::unique(ids.begin(), ids.end()) - ids.begin());
}

void canonicalizeRegions(std::vector<RegionId>& region) {
  canonicalLabels(region, region);
}

bool isCanonical(const std::vector<RegionId>& labels) {
  RegionId next = 0;
  for (RegionId r : labels) {
    if (r > next) return false;
    if (r == next) ++next;
  }
  return true;
}

bool anyPigment(const Particles& water) {
  return std::any_of(water.pigment.begin(), water.pigment.end(),
                     [](const Pigment& ink) { return !isClear(ink); });
}

bool samePartition(const std::vector<RegionId>& a, const std::vector<RegionId>& b) {
  if (a.size() != b.size()) return false;
  std::vector<RegionId> ca = a, cb = b;
  canonicalizeRegions(ca);
  canonicalizeRegions(cb);
  return ca == cb;
}

}  // namespace wp
