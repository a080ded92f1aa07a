// Inks and drying, beside the patent's method (docs/method.md, "Inks" and "Drying"). They
// act after phase 3's pairs are known and never move a particle: with drying off, every
// position and region of every step is the method's, bit for bit, inks or no inks.
#pragma once

#include "sim/params.h"
#include "sim/particles.h"

#include <cstdint>
#include <vector>

namespace wp {

// The pairs of one region closer than d2 after phase 2, the ones phase 3 joins, each once
// as first << 32 | second, in any order: everything the ink step computes from them is
// the same bits whatever their order (exchanges are summed in fixed point, sim/ink.cpp), so
// each stepper lists them as it finds them.
using BodyPairs = std::vector<std::uint64_t>;

// True when the ink step has anything to do: pigment to bleed, or water to dry.
bool inkStepActs(const Particles& water, const Params& params);

// Phase 3 with inks and drying, in place of the plain split: bleed, the flow towards the
// drying rim, drying (particles removed, their pigment laid into the stain), then each
// region split into its connected parts under the pairs left, labelled canonically, as
// phase 3 labels them. `pairs` are those of `water` as it is (see BodyPairs).
void inkStep(Particles& water, const Params& params, const BodyPairs& pairs);

// "Dry now": all the water dried at once, its pigment laid into the stain where it lies.
void dryAll(Particles& water);

// The chance that a particle on a body's rim dries in one step, 1 - exp(-drying * dt)
// (docs/method.md, "Drying").
double dryingChance(const Params& params);

}  // namespace wp
