#include "sim/ink.h"

#include "sim/disjoint_sets.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstddef>

namespace wp {
namespace {

// Same-region neighbours within d2 at which a particle counts as wholly inside its body,
// sheltered from the air: a drop's inner particles have 9 to 12 (measured on painted and
// dropped water at the default parameters), its rim 4 to 7, a line 2.
constexpr double kSheltered = 9.0;

// Of each neighbour that is not drying itself, the share of pigment a particle that dries
// draws with it into the stain: water flows towards the rim as it evaporates there and
// carries pigment with it (the coffee ring). Chosen by measurement: a dried drop's ring is
// then 2 to 3 times as dense as its middle (docs/method.md, "Drying").
constexpr double kRimDraw = 0.35;

// A number in [0, 1) from a particle's position, the same for the same bits: whether it
// dries this step. Positions are the same bits in both steppers and change every step, so
// this is a fair, repeatable draw with no state of its own.
double positionDraw(const Vec2& p) {
  auto mix = [](std::uint64_t z) {  // SplitMix64's finaliser
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
  };
  const std::uint64_t h = mix(std::bit_cast<std::uint64_t>(p.x()) ^
                              mix(std::bit_cast<std::uint64_t>(p.y()) + 0x9e3779b97f4a7c15ull));
  return static_cast<double>(h >> 11) * 0x1.0p-53;
}

// Each pair of `pairs` in order: the two pigments move towards each other by `share` of
// their difference. share <= 0.5 keeps both between them, hence >= 0; the sum is kept.
void bleed(std::vector<Pigment>& ink, const BodyPairs& pairs, double share) {
  const std::size_t n = ink.size();
  for (std::size_t i = 0; i < n; ++i) {
    for (std::uint32_t k = pairs.start[i]; k < pairs.start[i + 1]; ++k) {
      Pigment& a = ink[i];
      Pigment& b = ink[pairs.other[k]];
      const Pigment move = share * (b - a);
      a += move;
      b -= move;
    }
  }
}

}  // namespace

double dryingChance(const Params& params) {
  return 1.0 - std::exp(-params.drying * params.interval);
}

bool inkStepActs(const Particles& water, const Params& params) {
  if (water.empty()) return false;
  return params.drying > 0 || (params.bleed > 0 && anyPigment(water));
}

void inkStep(Particles& water, const Params& params, const BodyPairs& pairs) {
  const std::size_t n = water.size();
  const bool inked = anyPigment(water);
  if (inked && params.bleed > 0) {
    bleed(water.pigment, pairs, 0.5 * (1.0 - std::exp(-params.bleed * params.interval)));
  }

  // Drying: a particle dries with a chance that grows with how exposed it is (fewer
  // neighbours: the rim first), taking with it kRimDraw of each neighbour's pigment.
  std::vector<char> dries(n, 0);
  std::size_t dried = 0;
  if (params.drying > 0) {
    std::vector<std::uint32_t> neighbours(n, 0);
    for (std::size_t i = 0; i < n; ++i) {
      for (std::uint32_t k = pairs.start[i]; k < pairs.start[i + 1]; ++k) {
        ++neighbours[i];
        ++neighbours[pairs.other[k]];
      }
    }
    const double chance = dryingChance(params);
    for (std::size_t i = 0; i < n; ++i) {
      const double exposure = std::max(0.0, 1.0 - neighbours[i] / kSheltered);
      if (positionDraw(water.position[i]) < chance * exposure) {
        dries[i] = 1;
        ++dried;
      }
    }
  }
  if (dried > 0) {
    std::vector<Pigment> laid;  // what each drying particle lays into the stain
    if (inked) {
      laid = water.pigment;
      for (std::size_t i = 0; i < n; ++i) {
        for (std::uint32_t k = pairs.start[i]; k < pairs.start[i + 1]; ++k) {
          const std::uint32_t j = pairs.other[k];
          if (dries[i] == dries[j]) continue;
          const std::size_t to = dries[i] ? i : j, from = dries[i] ? j : i;
          const Pigment drawn = kRimDraw * water.pigment[from];
          laid[to] += drawn;
          water.pigment[from] -= drawn;
        }
      }
      for (std::size_t i = 0; i < n; ++i) {
        if (dries[i] && !isClear(laid[i])) water.stain.add(water.position[i], laid[i]);
      }
    }
  }

  // Phase 3 on what is left: each region's connected parts under the pairs between
  // particles that are still water.
  DisjointSets parts(n);
  for (std::size_t i = 0; i < n; ++i) {
    if (dries[i]) continue;
    for (std::uint32_t k = pairs.start[i]; k < pairs.start[i + 1]; ++k) {
      const std::uint32_t j = pairs.other[k];
      if (!dries[j]) parts.unite(static_cast<std::uint32_t>(i), j);
    }
  }
  for (std::size_t i = 0; i < n; ++i) water.region[i] = parts.find(static_cast<std::uint32_t>(i));
  if (dried > 0) water.keepIf([&](std::size_t i) { return !dries[i]; });
  canonicalizeRegions(water.region);
}

void dryAll(Particles& water) {
  for (std::size_t i = 0; i < water.size(); ++i) {
    if (!isClear(water.pigment[i])) water.stain.add(water.position[i], water.pigment[i]);
  }
  Stain stain = std::move(water.stain);
  water.clear();
  water.stain = std::move(stain);
}

}  // namespace wp
