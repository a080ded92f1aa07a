#include "sim/ink.h"

#include "sim/counting_sort.h"
#include "sim/internal/disjoint_sets.h"
#include "sim/internal/spring.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstddef>

namespace wp {
namespace {

// Water flows towards the rim as it evaporates there and carries pigment with it (the
// coffee ring): a particle that dries lays its own pigment and this many times its wet
// neighbours' mean pigment more, drawn from them. A drop's remaining ink then thins as
// (water left)^kRimDraw while its rim shrinks, so its stain's density grows with the
// radius as r^(2 kRimDraw): at 0.5 the ring (0.7 to 1.1 of the radius) is about 3 times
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

// Exchanges of pigment are summed in fixed point, 2^-40 of a unit, in 64-bit integers:
// integer sums do not depend on their order, so the ink step's result is the same bits
// however the pairs are listed, and what one particle gives another takes exactly.
// Pigments are at most kMaxPigment-like sizes (1e6 · 2^40 < 2^63), and a particle gives
// at most half of its own in a step.
constexpr double kFixed = 0x1.0p40;
using FixedInk = std::array<std::int64_t, 3>;

// `amount` (>= 0 or not) in fixed point, rounded towards zero: never more than it is.
FixedInk toFixed(const Pigment& amount) {
  return {static_cast<std::int64_t>(amount[0] * kFixed),
          static_cast<std::int64_t>(amount[1] * kFixed),
          static_cast<std::int64_t>(amount[2] * kFixed)};
}

void add(FixedInk& to, const FixedInk& v) {
  for (int c = 0; c < 3; ++c) to[c] += v[c];
}
void subtract(FixedInk& from, const FixedInk& v) {
  for (int c = 0; c < 3; ++c) from[c] -= v[c];
}

// `ink` changed by `change` (fixed point), never below 0 (rounding could take a last bit).
void applyChange(Pigment& ink, const FixedInk& change) {
  for (int c = 0; c < 3; ++c) {
    if (change[c] != 0) ink[c] = std::max(0.0, ink[c] + static_cast<double>(change[c]) / kFixed);
  }
}

std::uint32_t first(std::uint64_t pair) {
  return static_cast<std::uint32_t>(pair >> 32);
}
std::uint32_t second(std::uint64_t pair) {
  return static_cast<std::uint32_t>(pair);
}

// Bleed: each pair moves its two pigments towards each other by share_ij of their
// difference, share_ij = `share` / the larger of the two particles' neighbour counts
// (`degree`), all from the pigments before the step's bleed. A particle's shares add up to
// at most `share` <= 1/2, so it moves at most half way to its neighbours' mean and stays
// >= 0; two particles alone close their difference by 2 `share` a step.
void bleed(std::vector<Pigment>& ink, const BodyPairs& pairs,
           const std::vector<std::uint32_t>& degree, double share) {
  const std::size_t n = ink.size();
  std::vector<double> shareOf(n);  // share / degree: a pair's is the smaller of its two
  for (std::size_t i = 0; i < n; ++i) shareOf[i] = degree[i] ? share / degree[i] : 0.0;
  std::vector<FixedInk> change(n, FixedInk{0, 0, 0});
  for (const std::uint64_t pair : pairs) {
    const std::uint32_t i = first(pair), j = second(pair);
    const FixedInk move = toFixed(std::min(shareOf[i], shareOf[j]) * (ink[j] - ink[i]));
    add(change[i], move);  // from j to i
    subtract(change[j], move);
  }
  for (std::size_t i = 0; i < n; ++i) applyChange(ink[i], change[i]);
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
  for (const std::uint64_t pair : pairs) bodies.unite(first(pair), second(pair));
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
// with as much again as kRimDraw times its wet neighbours' mean pigment, drawn from them:
// across each pair of a drying particle and a wet one, kRimDraw / the larger of the drying
// one's wet neighbours and the wet one's drying neighbours, of the wet one's pigment (so a
// wet particle gives at most kRimDraw of its own in all).
void drawIntoStain(Particles& water, const BodyPairs& pairs, const std::vector<char>& dries,
                   const std::vector<Vec2>& at) {
  const std::size_t n = water.size();
  std::vector<std::uint32_t> across(n, 0);  // neighbours on the other side: wet or drying
  auto crossing = [&](std::uint64_t pair, auto fn) {
    const std::uint32_t i = first(pair), j = second(pair);
    if (dries[i] != dries[j]) fn(dries[i] ? i : j, dries[i] ? j : i);
  };
  for (const std::uint64_t pair : pairs) {
    crossing(pair, [&](std::uint32_t to, std::uint32_t from) {
      ++across[to];
      ++across[from];
    });
  }
  std::vector<FixedInk> change(n, FixedInk{0, 0, 0});
  for (const std::uint64_t pair : pairs) {
    crossing(pair, [&](std::uint32_t to, std::uint32_t from) {
      const FixedInk drawn =
          toFixed((kRimDraw / std::max(across[to], across[from])) * water.pigment[from]);
      add(change[to], drawn);
      subtract(change[from], drawn);
    });
  }
  for (std::size_t i = 0; i < n; ++i) {
    Pigment laid = water.pigment[i];
    applyChange(dries[i] ? laid : water.pigment[i], change[i]);
    if (dries[i] && !isClear(laid)) water.stain.add(at[i], laid);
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
  // Which particles dry depends on the positions and the pairs only, not on the pigment.
  std::vector<char> dries;
  std::vector<Vec2> laidAt;
  std::size_t dried = 0;
  if (params.drying > 0) {
    dries.assign(n, 0);
    dried = chooseDrying(water, params, pairs, dries, laidAt);
    ++water.stain.dryingSteps;
  }
  // One pass over the pairs: each particle's neighbours (for bleed), and phase 3's joins of
  // the pairs between particles that are still water.
  const bool bleeding = inked && params.bleed > 0;
  std::vector<std::uint32_t> degree(bleeding ? n : 0, 0);
  DisjointSets parts(n);
  for (const std::uint64_t pair : pairs) {
    const std::uint32_t i = first(pair), j = second(pair);
    if (bleeding) {
      ++degree[i];
      ++degree[j];
    }
    if (dried == 0 || (!dries[i] && !dries[j])) parts.unite(i, j);
  }
  if (bleeding)
    bleed(water.pigment, pairs, degree, 0.5 * (1.0 - std::exp(-params.bleed * params.interval)));
  if (dried > 0 && inked) drawIntoStain(water, pairs, dries, laidAt);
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
