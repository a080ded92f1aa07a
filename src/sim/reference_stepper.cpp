#include "sim/internal/reference_stepper.h"

#include "sim/ink.h"
#include "sim/internal/disjoint_sets.h"
#include "sim/internal/spring.h"
#include "sim/tilt.h"

#include <cstddef>
#include <unordered_map>
#include <utility>

namespace wp {
namespace {

using RegionSizes = std::unordered_map<RegionId, std::size_t>;

RegionSizes measureRegions(const Particles& water) {
  RegionSizes sizes;
  for (RegionId r : water.region) ++sizes[r];
  return sizes;
}

// S7: every particle of the smaller region takes the other region's ID; on a tie, i's
// region takes j's. Sizes are those of this moment.
void mergeRegions(Particles& water, RegionSizes& sizes, RegionId regionI, RegionId regionJ) {
  RegionId from = regionI;
  RegionId to = regionJ;
  if (sizes[regionJ] < sizes[regionI]) std::swap(from, to);
  for (RegionId& r : water.region) {
    if (r == from) r = to;
  }
  sizes[to] += sizes[from];
  sizes.erase(from);
}

}  // namespace

void referencePairPhase(Particles& water, const Params& params) {
  const double alpha = springFactor(params);
  RegionSizes sizes = measureRegions(water);
  const std::size_t n = water.size();
  for (std::size_t i = 0; i + 1 < n; ++i) {
    for (std::size_t j = i + 1; j < n; ++j) {
      Vec2& pi = water.position[i];
      Vec2& pj = water.position[j];
      double d = distance(pi, pj);                                   // S1
      if (water.region[i] == water.region[j]) {                      // S2
        if (cohesionActs(params, d)) {                               // S8: within d2, or any
          applySpring(pi, pj, d, params.secondRestDistance, alpha);  // distance (unbounded)
        }
        continue;
      }
      if (d >= params.firstActionDistance) continue;              // S3
      if (d > params.firstRestDistance) {                         // S4
        applySpring(pi, pj, d, params.firstRestDistance, alpha);  // S5
        d = distance(pi, pj);                                     // S6
        if (!(d < params.secondActionDistance)) continue;
      }
      mergeRegions(water, sizes, water.region[i], water.region[j]);  // S7
    }
  }
}

void referenceSplitPhase(Particles& water, const Params& params) {
  const std::size_t n = water.size();
  if (inkStepActs(water, params)) {  // the same pairs, handed to the ink step (sim/ink.h)
    BodyPairs pairs;
    for (std::size_t i = 0; i < n; ++i) {
      for (std::size_t j = i + 1; j < n; ++j) {
        if (water.region[i] == water.region[j] &&
            distance(water.position[i], water.position[j]) < params.secondActionDistance) {
          pairs.push_back(std::uint64_t{i} << 32 | j);
        }
      }
    }
    inkStep(water, params, pairs);
    return;
  }
  DisjointSets parts(n);
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 1; j < n; ++j) {
      if (water.region[i] != water.region[j]) continue;
      if (distance(water.position[i], water.position[j]) < params.secondActionDistance) {
        parts.unite(static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(j));
      }
    }
  }
  for (std::size_t i = 0; i < n; ++i) water.region[i] = parts.find(static_cast<std::uint32_t>(i));
  canonicalizeRegions(water.region);
}

void referenceStep(Particles& water, const Params& params, std::span<const BrushSample> brushes) {
  referencePairPhase(water, params);
  TiltStep().apply(water, params);  // beside the method: a tilted card's gravity (sim/tilt.h)
  for (const BrushSample& brush : brushes) applyBrush(water, brush, params);
  referenceSplitPhase(water, params);
}

}  // namespace wp
