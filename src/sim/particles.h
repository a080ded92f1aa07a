// The water: particles with positions and region IDs (shared/METHOD.md, "What is simulated").
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <type_traits>
#include <unordered_map>
#include <vector>

namespace wp {

using Vec2 = Eigen::Vector2d;

// Particles that share a RegionId are one body of water. Only the partition matters;
// the values carry no meaning.
using RegionId = std::uint32_t;

// Structure of arrays, in creation order. The method's result depends on that order
// (pairs i < j are visited in it), so it is kept through save, load and erase.
struct Particles {
  std::vector<Vec2> position;
  std::vector<RegionId> region;

  std::size_t size() const { return position.size(); }
  bool empty() const { return position.empty(); }
  void add(const Vec2& p, RegionId r) {
    position.push_back(p);
    region.push_back(r);
  }
  void clear() {
    position.clear();
    region.clear();
  }
};

// One more than the largest ID in use (0 when there is no water): a region of its own.
RegionId freshRegionId(const Particles& water);

// How many bodies of water there are.
std::size_t countRegions(const Particles& water);

// Labels 0, 1, 2, ... in order of each ID's first appearance: equal IDs get equal labels and
// distinct IDs distinct ones, so the partition is kept and equal partitions get equal
// labels. Any integer ID type (a painting file's IDs are read as 64-bit: painting_file.cpp).
// `labels` may be `ids` itself (each ID is read before its label is written).
template <class Id>
void canonicalLabels(const std::vector<Id>& ids, std::vector<RegionId>& labels) {
  static_assert(std::is_integral_v<Id>, "region IDs are integers");
  std::unordered_map<Id, RegionId> label;
  label.reserve(ids.size());
  labels.resize(ids.size());
  for (std::size_t i = 0; i < ids.size(); ++i) {
    labels[i] = label.try_emplace(ids[i], static_cast<RegionId>(label.size())).first->second;
  }
}

// Relabels regions 0, 1, 2, ... in order of each region's first particle (canonicalLabels
// in place). The partition is unchanged; labels of equal partitions can be compared directly.
void canonicalizeRegions(std::vector<RegionId>& region);

// The regions of `labels` numbered 0, 1, ... in order of first appearance into `dense`;
// returns how many there are. Labels that are already so numbered (as every stepper and
// the file reader leave them) are copied as they are; `scratch` is reused between calls.
std::uint32_t denseRegions(const std::vector<RegionId>& labels, std::vector<std::uint32_t>& dense,
                           std::vector<std::uint32_t>& scratch);

// True when the two labelings group the particles the same way.
bool samePartition(const std::vector<RegionId>& a, const std::vector<RegionId>& b);

}  // namespace wp
