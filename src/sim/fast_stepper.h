// The `fast` stepper: the same bits as referenceStep (every position, every partition),
// in about O(n + Σ region size²) per step instead of O(n²). Only pairs of different
// regions at D ≥ d1 are skipped (S3), which is all that the method lets a stepper skip;
// the correctness argument is written next to the code in fast_stepper.cpp.
#pragma once

#include "sim/brush.h"
#include "sim/params.h"
#include "sim/particles.h"
#include "sim/stepper.h"

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace wp {

class FastStepper final : public Stepper {
 public:
  // One whole step (phases 1, 2, 3), bit for bit what referenceStep gives, regions
  // labelled canonically (0, 1, 2, ... in first-particle order) as the reference does.
  // Nothing is trusted from an earlier call: the buffers below only keep their capacity.
  void step(Particles& water, const Params& params,
            std::span<const BrushSample> brushes) override;

  // Bytes the stepper holds in its buffers (capacity × element size): its memory.
  std::size_t workspaceBytes() const;

  // One particle during phase 1: its position (the copy that the springs move), the point
  // it is binned at in the grid, its place in its grid cell's list and in its region's
  // list of particles not yet swept. One record keeps what a pair visit touches together.
  struct Node {
    Vec2 p;
    double gx, gy;
    std::uint32_t cell, cellNext, cellPrev, regionNext;
  };

 private:
  void pairPhase(Particles& water, const Params& params);
  void splitPhase(Particles& water, const Params& params);

  // Phase 1.
  std::vector<Node> node_;
  std::vector<std::uint32_t> region_;      // each particle's region at the step's start
  std::vector<std::uint32_t> parent_;      // union-find over those regions (S7 merges)
  std::vector<std::uint32_t> regionHead_;  // per root: its first particle not yet swept
  std::vector<std::uint32_t> scratch_;     // region list tails while building; label map
  std::vector<std::uint32_t> cellHead_;    // per grid cell: its first particle
  std::vector<std::uint32_t> candidates_;  // particles that a sweep may reach (S3)
  // Phase 3.
  std::vector<std::uint32_t> cellStart_, cellItems_, partLabel_;
};

}  // namespace wp
