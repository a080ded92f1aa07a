#include "sim/particles.h"

#include <algorithm>
#include <limits>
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

constexpr std::uint32_t kUnlabelled = std::numeric_limits<std::uint32_t>::max();

std::uint32_t denseRegions(const std::vector<RegionId>& labels, std::vector<std::uint32_t>& dense,
                           std::vector<std::uint32_t>& scratch) {
  const std::size_t n = labels.size();
  dense.resize(n);
  std::uint32_t next = 0;
  bool canonical = true;
  for (RegionId r : labels) {
    if (r == next) {
      ++next;
    } else if (r > next) {
      canonical = false;
      break;
    }
  }
  if (canonical) {
    std::copy(labels.begin(), labels.end(), dense.begin());
    return next;
  }
  next = 0;
  const RegionId maxLabel = *std::max_element(labels.begin(), labels.end());
  if (maxLabel < 4 * n + 1024) {
    scratch.assign(static_cast<std::size_t>(maxLabel) + 1, kUnlabelled);
    for (std::size_t i = 0; i < n; ++i) {
      std::uint32_t& d = scratch[labels[i]];
      if (d == kUnlabelled) d = next++;
      dense[i] = d;
    }
    return next;
  }
  std::unordered_map<RegionId, std::uint32_t> map;
  for (std::size_t i = 0; i < n; ++i) {
    const auto [it, inserted] = map.try_emplace(labels[i], next);
    if (inserted) ++next;
    dense[i] = it->second;
  }
  return next;
}

bool samePartition(const std::vector<RegionId>& a, const std::vector<RegionId>& b) {
  if (a.size() != b.size()) return false;
  std::vector<RegionId> ca = a, cb = b;
  canonicalizeRegions(ca);
  canonicalizeRegions(cb);
  return ca == cb;
}

}  // namespace wp
