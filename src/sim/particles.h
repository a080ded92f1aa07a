// The water: particles with positions and region IDs (docs/method.md, "Water as particles").
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <type_traits>
#include <unordered_map>
#include <utility>
#include <vector>

namespace wp {

using Vec2 = Eigen::Vector2d;

inline constexpr double kPi = 3.14159265358979323846;

// The ink a particle carries (docs/method.md, "Inks"): three absorbances, red, green and
// blue, each >= 0, per unit of the water's thickness; clear water carries 0. Inks mix by
// adding absorbances (subtractive mixing: blue and yellow make green).
using Pigment = Eigen::Array3d;

// What water that dried left on the sheet (docs/method.md, "Drying"): one dot where each
// inked particle dried, with the pigment it held. Clear water leaves no dot.
struct Stain {
  std::vector<Vec2> position;
  std::vector<Pigment> pigment;
  // Steps taken with drying on: which particles dry is drawn from it and their positions
  // (sim/ink.cpp), so water that lies still still dries, the same in every replay.
  std::uint64_t dryingSteps = 0;

  std::size_t size() const { return position.size(); }
  bool empty() const { return position.empty(); }
  // Nothing laid and no step dried: as a painting that never dried.
  bool untouched() const { return empty() && dryingSteps == 0; }
  void add(const Vec2& p, const Pigment& ink) {
    position.push_back(p);
    pigment.push_back(ink);
  }
};

// True when the pigment is clear water's.
inline bool isClear(const Pigment& ink) {
  return ink[0] == 0 && ink[1] == 0 && ink[2] == 0;
}

// Particles that share a RegionId are one body of water. Only the partition matters;
// the values carry no meaning.
using RegionId = std::uint32_t;

// Structure of arrays, in creation order. The method's result depends on that order
// (pairs i < j are visited in it), so it is kept through save, load and erase. Every
// particle has a position, a region and a pigment; the stain lies under the water, on the
// sheet, and goes wherever the water goes (undo, files, replay, the renderer).
struct Particles {
  std::vector<Vec2> position;
  std::vector<RegionId> region;
  std::vector<Pigment> pigment;  // one per particle; Pigment::Zero() for clear water
  Stain stain;

  std::size_t size() const { return position.size(); }
  bool empty() const { return position.empty(); }
  void add(const Vec2& p, RegionId r, const Pigment& ink = Pigment::Zero()) {
    position.push_back(p);
    region.push_back(r);
    pigment.push_back(ink);
  }
  // The water and the stain.
  void clear() {
    position.clear();
    region.clear();
    pigment.clear();
    stain = Stain{};
  }
  // Keeps the particles for which keep(i) is true, in order.
  template <class Keep>
  void keepIf(Keep keep) {
    std::size_t kept = 0;
    for (std::size_t i = 0; i < size(); ++i) {
      if (!keep(i)) continue;
      position[kept] = position[i];
      region[kept] = region[i];
      pigment[kept] = pigment[i];
      ++kept;
    }
    position.resize(kept);
    region.resize(kept);
    pigment.resize(kept);
  }
};

// True when any particle carries ink.
bool anyPigment(const Particles& water);

// One more than the largest ID in use (0 when there is no water): a region of its own.
RegionId freshRegionId(const Particles& water);

// How many bodies of water there are.
std::size_t countRegions(const Particles& water);

// Labels 0, 1, 2, ... in order of each ID's first appearance, into `labels`; returns how
// many there are. Equal IDs get equal labels and distinct IDs distinct ones, so the
// partition is kept and equal partitions get equal labels. The one relabelling of the
// project: the steppers, phase 3, the file reader and the renderer all number regions so.
// Any integer ID type (a painting file's IDs are read as 64-bit: painting_file.cpp).
// `labels` may be `ids` itself (each ID is read before its label is written); `scratch`
// keeps its capacity between calls. IDs already so numbered, as every stepper and the file
// reader leave them, are copied as they are; small IDs go through a table, others a map.
template <class Id>
std::uint32_t canonicalLabels(const std::vector<Id>& ids, std::vector<RegionId>& labels,
                              std::vector<std::uint32_t>& scratch) {
  static_assert(std::is_integral_v<Id>, "region IDs are integers");
  const std::size_t n = ids.size();
  std::uint32_t next = 0;
  bool canonical = true;
  for (Id id : ids) {
    if (std::cmp_equal(id, next)) {
      ++next;
    } else if (!std::cmp_less(id, next)) {
      canonical = false;
      break;
    }
  }
  if (canonical) {
    if (static_cast<const void*>(&ids) != static_cast<const void*>(&labels))
      labels.assign(ids.begin(), ids.end());
    return next;
  }
  labels.resize(n);
  next = 0;
  const auto [lo, hi] = std::minmax_element(ids.begin(), ids.end());
  constexpr std::uint32_t kUnlabelled = ~std::uint32_t{0};
  if (std::cmp_greater_equal(*lo, 0) && std::cmp_less(*hi, 4 * n + 1024)) {
    scratch.assign(static_cast<std::size_t>(*hi) + 1, kUnlabelled);
    for (std::size_t i = 0; i < n; ++i) {
      std::uint32_t& label = scratch[static_cast<std::size_t>(ids[i])];
      if (label == kUnlabelled) label = next++;
      labels[i] = label;
    }
    return next;
  }
  std::unordered_map<Id, RegionId> label;
  label.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    labels[i] = label.try_emplace(ids[i], static_cast<RegionId>(label.size())).first->second;
  }
  return static_cast<std::uint32_t>(label.size());
}

template <class Id>
std::uint32_t canonicalLabels(const std::vector<Id>& ids, std::vector<RegionId>& labels) {
  std::vector<std::uint32_t> scratch;
  return canonicalLabels(ids, labels, scratch);
}

// True when the labels are 0, 1, 2, ... in order of first appearance, as canonicalLabels
// leaves them (what every stepper and the file reader promise; checked in debug builds).
bool isCanonical(const std::vector<RegionId>& labels);

// Relabels regions 0, 1, 2, ... in order of each region's first particle (canonicalLabels
// in place). The partition is unchanged; labels of equal partitions can be compared directly.
void canonicalizeRegions(std::vector<RegionId>& region);

// True when the two labelings group the particles the same way.
bool samePartition(const std::vector<RegionId>& a, const std::vector<RegionId>& b);

}  // namespace wp
