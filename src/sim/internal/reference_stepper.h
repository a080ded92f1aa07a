// The method as written: a plain transcription of the method (docs/method.md), O(n²) per step.
// It is the oracle that every faster stepper is tested against, bit for bit, so it stays
// simple: no grids, no caches, doubles throughout.
#pragma once

#include "sim/brush.h"
#include "sim/params.h"
#include "sim/particles.h"

#include <span>

namespace wp {

// Phase 1: every pair i < j in order, updates in place (S1–S8).
void referencePairPhase(Particles& water, const Params& params);

// Phase 3: each region split into its connected parts under d2. Regions come out
// labelled 0, 1, 2, ... in order of their first particle (see canonicalizeRegions). With
// inks to bleed or water drying, the inks' step (sim/ink.h) comes first, on the same pairs.
void referenceSplitPhase(Particles& water, const Params& params);

// One whole step: phase 1, phase 2 (the brush samples in order), phase 3.
void referenceStep(Particles& water, const Params& params, std::span<const BrushSample> brushes);

}  // namespace wp
