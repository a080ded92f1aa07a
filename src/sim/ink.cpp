#include "sim/ink.h"

#include "sim/counting_sort.h"
#include "sim/disjoint_sets.h"
#include "sim/spring.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstddef>

namespace wp {
namespace {

// Water flows towards the rim as it evaporates there and carries pigment with it (the
// coffee ring): a particle that dries lays its own pigment and this many times its wet
// neighbours' mean pigment more, drawn from them. A drop's remaining ink then thins as
// (water left)^kRimDraw while its rim shrinks, so its stain's density grows with the
// radius as r^(2 kRimDraw): at 0.5 the ring (0.7 to 1.1 of the radius) is about 2.5 times
// as dense as the middle (within 0.5; docs/method.md, "Drying").
constexpr double kRimDraw = 0.5;

// A number in [0, 1) from a particle's position and the drying's step count, the same for
// the same bits: whether it dries this step. Positions are the same bits in both steppers,
// so this is a fair, repeatable draw; the count makes water that lies still draw anew.
double dryingDraw(const Vec2& p, std::uint64_t step) {
  auto mix = [](std::uint64_t z) {  // SplitMix64's finaliser
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
  };
  const std::uint64_t h =
      mix(std::bit_cast<std::uint64_t>(p.x()) ^
          mix(std::bit_cast<std::uint64_t>(p.y()) ^ mix(step + 0x9e3779b97f4a7c15ull)));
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

// Which particles dry this step, into `dries`; returns how many. Each body (the particles
// joined by `pairs`) dries along its rim: its m particles farthest from its centre, m the
// drops that fit along the rim (pi R / rp), R the body's reach from its centre or, for a
// compact drop, the radius of the disc its water covers (2 rp sqrt(n / pi), as the paint
// brush lays it). Each of them dries with dryingChance; where it lies on that rim, seen from
// the centre, is where its stain is laid (`at`): a drop's stain rings the drop as it was.
std::size_t chooseDrying(const Particles& water, const Params& params, const BodyPairs& pairs,
                         std::vector<char>& dries, std::vector<Vec2>& at) {
  const std::size_t n = water.size();
  DisjointSets bodies(n);
  for (std::size_t i = 0; i < n; ++i) {
    for (std::uint32_t k = pairs.start[i]; k < pairs.start[i + 1]; ++k)
      bodies.unite(static_cast<std::uint32_t>(i), pairs.other[k]);
  }
  std::vector<RegionId> body(n);
  for (std::size_t i = 0; i < n; ++i) body[i] = bodies.find(static_cast<std::uint32_t>(i));
  const std::uint32_t count = canonicalLabels(body, body);
  std::vector<Vec2> centre(count, Vec2::Zero());
  std::vector<std::uint32_t> size(count, 0);
  for (std::size_t i = 0; i < n; ++i) {
    centre[body[i]].x() += water.position[i].x();
    centre[body[i]].y() += water.position[i].y();
    ++size[body[i]];
  }
  for (std::uint32_t b = 0; b < count; ++b) centre[b] /= static_cast<double>(size[b]);
  std::vector<double> reach(count, 0.0), away(n);
  for (std::size_t i = 0; i < n; ++i) {
    away[i] = distance(water.position[i], centre[body[i]]);
    reach[body[i]] = std::max(reach[body[i]], away[i]);
  }
  // Each body's particles, farthest from its centre first (ties: in index order).
  std::vector<std::uint32_t> start, next, order(n);
  countingSort(
      n, count, [&](std::size_t i) { return body[i]; },
      [&](std::uint32_t slot, std::size_t i) { order[slot] = static_cast<std::uint32_t>(i); },
      start, next);
  const double rp = params.particleRadius, chance = dryingChance(params);
  at.assign(n, Vec2::Zero());
  std::size_t dried = 0;
  for (std::uint32_t b = 0; b < count; ++b) {
    const auto first = order.begin() + start[b], last = order.begin() + start[b + 1];
    std::stable_sort(first, last,
                     [&](std::uint32_t i, std::uint32_t j) { return away[i] > away[j]; });
    const double covered = 2 * rp * std::sqrt(size[b] / kPi);
    const double radius = std::max(reach[b], covered);
    const auto rim =
        static_cast<std::ptrdiff_t>(std::min<double>(size[b], std::ceil(kPi * radius / rp)));
    for (auto it = first; it != first + rim; ++it) {
      const std::uint32_t i = *it;
      if (!(dryingDraw(water.position[i], water.stain.dryingSteps) < chance)) continue;
      dries[i] = 1;
      ++dried;
      at[i] = centre[b] + radius * direction(water.position[i], centre[b], away[i]);
    }
  }
  return dried;
}

// The pigment of the particles that dry into the stain, each at its place on the rim (`at`),
// with as much again as kRimDraw times its neighbours' mean pigment, drawn from each of the
// neighbours that do not dry in equal shares (pairs in order).
void drawIntoStain(Particles& water, const BodyPairs& pairs, const std::vector<char>& dries,
                   const std::vector<Vec2>& at) {
  const std::size_t n = water.size();
  std::vector<std::uint32_t> wet(n, 0);  // a drying particle's neighbours that stay water
  auto eachCrossingPair = [&](auto fn) {
    for (std::size_t i = 0; i < n; ++i) {
      for (std::uint32_t k = pairs.start[i]; k < pairs.start[i + 1]; ++k) {
        const std::uint32_t j = pairs.other[k];
        if (dries[i] != dries[j]) fn(dries[i] ? i : j, dries[i] ? j : i);
      }
    }
  };
  eachCrossingPair([&](std::size_t to, std::size_t) { ++wet[to]; });
  std::vector<Pigment> laid(water.pigment);
  eachCrossingPair([&](std::size_t to, std::size_t from) {
    const Pigment drawn = (kRimDraw / wet[to]) * water.pigment[from];
    laid[to] += drawn;
    water.pigment[from] -= drawn;
  });
  for (std::size_t i = 0; i < n; ++i) {
    if (dries[i] && !isClear(laid[i])) water.stain.add(at[i], laid[i]);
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
  std::vector<Vec2> laidAt;
  const std::size_t n = water.size();
  const bool inked = anyPigment(water);
  if (inked && params.bleed > 0) {
    bleed(water.pigment, pairs, 0.5 * (1.0 - std::exp(-params.bleed * params.interval)));
  }

  std::vector<char> dries(n, 0);
  if (params.drying > 0) {
    const std::size_t dried = chooseDrying(water, params, pairs, dries, laidAt);
    if (dried > 0 && inked) drawIntoStain(water, pairs, dries, laidAt);
    ++water.stain.dryingSteps;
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
  water.keepIf([&](std::size_t i) { return !dries[i]; });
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
