// The `fast` stepper: the same bits as referenceStep (every position, every partition),
// for both readings of S8, instead of O(n²) per step. It skips only the pairs that the
// method lets it skip: different regions at D ≥ d1 (S3) and, with the default cohesion,
// one region at D ≥ d2 (S8). With the default a step costs about n times the particles
// within reach of one; with unbounded cohesion O(n + Σ region size²). The correctness
// arguments are written next to the code in fast_stepper.cpp.
#pragma once

#include "sim/brush.h"
#include "sim/ink.h"
#include "sim/internal/disjoint_sets.h"
#include "sim/params.h"
#include "sim/particles.h"
#include "sim/stepper.h"
#include "sim/tilt.h"

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <mutex>
#include <span>
#include <vector>

namespace wp {

class WorkerPool;

// How many threads phase 1 may use, and from what size a step is worth dividing: fewer
// particles than this a thread and the step runs on fewer threads (on one below twice it).
// Never more threads than the machine has cores, unless `beyondCores` (the threads wait
// for each other in the method's order, and one the system has put aside holds up the
// rest). Tests set the size to 0, allow more threads than cores and strips of any width,
// to divide even the smallest scenes 8 ways.
struct Threading {
  unsigned threads = 1;
  std::size_t minParticlesPerThread = 4096;
  bool beyondCores = false;
  bool anyWidth = false;  // divide however narrow the strips (tests: small scenes 8 ways)
  // From this many particles on, the threads share a step's set-up (the lanes' lists, the
  // grids' counting sorts), each taking a range of the particles. With fewer, waking them
  // costs more than it saves: the 20,000 pool on 2 threads took 2 % longer shared.
  std::size_t shareSetUpFrom = 50000;
};

class FastStepper final : public Stepper {
 public:
  explicit FastStepper(Threading threading = {});
  ~FastStepper() override;

  unsigned threads() const { return threading_.threads; }

  // Divisions of phase 1 between threads that ran, those of them that found they did not
  // hold (water that moved too far, regions joined where no thread expected it) and ran
  // again (once more divided, allowing a longer drift, or on one thread), and those that
  // held with the order kept in more than one segment along the cuts: how well the
  // division works (benchmarks, tests).
  struct Divisions {
    std::uint64_t divided = 0, redone = 0, segmented = 0;
  };
  Divisions divisions() const { return divisions_; }

  // One whole step (phases 1, 2, 3), bit for bit what referenceStep gives, regions
  // labelled canonically (0, 1, 2, ... in first-particle order) as the reference does.
  // Nothing is trusted from an earlier call: the buffers below only keep their capacity.
  void step(Particles& water, const Params& params, std::span<const BrushSample> brushes) override;

  // Bytes the stepper holds in its buffers (capacity × element size): its memory.
  std::size_t workspaceBytes() const;

 private:
  // One particle during phase 1: its position (the copy that the springs move), its
  // index, its region's label, the next particle of its region not yet swept (unbounded
  // cohesion) or its grid (divided between lanes: a GridPart), and the grid cell it is in
  // now. 32 bytes: what a pair visit touches, in one cache line.
  struct Node {
    Vec2 p;
    std::uint32_t index, label;
    union {
      std::uint32_t regionNext;
      std::uint32_t part;
    };
    std::uint32_t cell;
  };
  // One cell of phase 1's grid: its first node not yet swept, the end of its nodes, and
  // the first of the nodes that drifted into it (its overflow list).
  struct SweepCell {
    std::uint32_t first, end, overflow;
  };
  // One particle in a phase-3 grid cell: where it is, which particle, its region. Cells are
  // stored one after another (compressed rows), particles ascending within a cell, so a
  // query reads memory in order.
  struct Entry {
    double x, y;
    std::uint32_t index, region;
  };
  struct SweepGrid;  // phase 1's grid of the particles not yet swept (fast_stepper.cpp)
  struct GridPart;   // one grid of sweep cells over some of the nodes (fast_stepper.cpp)
  struct Lane;       // one thread's share of a divided phase 1 (fast_stepper.cpp)

  void pairPhase(Particles& water, const Params& params);         // S1–S8, either cohesion
  void localPairPhase(Particles& water, const Params& params);    // S8 within d2
  bool dividedPairPhase(Particles& water, const Params& params);  // the same on threads
  // The strips' length cut into segments, in which the order is kept (fast_stepper.cpp):
  // segment g spans origin + g·size .. origin + (g + 1)·size along the cuts, the first and
  // the last reaching on to infinity.
  struct Segments {
    double origin = 0, size = 1;
    unsigned count = 1;
    unsigned of(double u) const;
    double lo(unsigned g) const;
    double hi(unsigned g) const;
  };
  struct Division;  // its axis, lanes, distances and segments (fast_stepper.cpp)
  unsigned lanesFor(std::size_t n) const;
  unsigned setUpLanes(std::size_t n, unsigned lanes) const;
  template <class Work>
  void onLanes(unsigned lanes, Work work);
  static Segments segmentsAlong(const Division& d, double reach);
  unsigned cutStrips(const Particles& water, const Division& d);
  void shapeGridParts(const Division& d);
  std::uint32_t assignLanes(const Particles& water, const Division& d);
  void sweepLane(SweepGrid& sweep, const Division& division, unsigned lane, const Params& params);
  bool awaitOrder(const Division& d, unsigned lane, std::uint32_t i, unsigned segment);
  bool spanningSame(Lane& lane, std::uint64_t when, std::uint32_t a, std::uint32_t b);
  std::uint32_t laneJoin(Lane& lane, std::uint64_t when, std::uint32_t ri, std::uint32_t rj,
                         std::uint32_t a, std::uint32_t b);
  static std::uint64_t gridsOfLane(unsigned lane, unsigned lanes);
  std::uint64_t gridsNear(double lo, double hi) const;
  bool spanningGuessesHeld(unsigned lanes, std::uint32_t regions);
  void unboundedPairPhase(Particles& water, const Params& params);  // S8 at any distance
  void listRegions(std::uint32_t regions);  // unbounded: each region's particles, in order
  std::uint32_t mergeRegions(std::uint32_t si, std::uint32_t ri, std::uint32_t rj);  // S7
  void splitPhase(Particles& water, const Params& params);

  // Phase 1.
  std::vector<Node> node_;                 // cell after cell of the grid
  std::vector<std::uint32_t> slot_;        // per particle index: its node
  std::vector<std::uint32_t> region_;      // each particle's region at the step's start
  DisjointSets regions_;                   // union-find over those regions (S7 merges)
  std::vector<std::uint32_t> regionHead_;  // per label: its first node not yet swept (unbounded)
  std::vector<std::uint32_t> regionTail_;  // per label: its last node (listRegions)
  std::vector<std::uint32_t> scratch_;     // counting sorts' fill points, relabelling
  std::vector<std::uint32_t> overflowNext_, overflowPrev_;
  std::vector<SweepCell> sweepCells_;      // phase 1's cells
  std::vector<std::uint32_t> homeCell_;    // per node: the cell it is stored in
  std::vector<std::uint64_t> candidates_;  // particles that a sweep may reach (S3)
  std::vector<GridPart> gridParts_;        // the grids of sweep cells: one, or one a lane and cut
  std::vector<std::uint8_t> partOf_;       // per particle index: its grid (several grids only)
  // The grid's cells: cellStart_[c] .. cellStart_[c + 1] are cell c's nodes (phase 1) or
  // entries (phase 3).
  std::vector<Entry> entries_;
  std::vector<std::uint32_t> cellStart_;
  // Phase 3.
  DisjointSets parts_;  // each region's connected parts under d2
  BodyPairs pairList_;  // phase 3 with inks: the pairs found, for the ink step
  TiltStep tilt_;       // beside the method: a tilted card (sim/tilt.h)
  // Phase 1 on several threads (see "Phase 1 on several threads" in fast_stepper.cpp).
  Threading threading_;
  std::unique_ptr<WorkerPool> pool_;
  std::vector<std::unique_ptr<Lane>> lanes_;
  std::vector<std::uint8_t> spanning_;   // per region: met by more than one lane (or a zone)
  std::vector<std::uint8_t> metIn_;      // per range of particles and region: scratch
  std::vector<std::uint32_t> bandRows_;  // phase 3 on lanes: the first row of each band
  std::vector<double> cuts_;             // where the lanes' strips meet, ascending
  std::vector<double> coordinates_;      // scratch for choosing the cuts
  // S7 between spanning regions, made by any lane as it goes (so tests of them are
  // guesses, checked at the end against the events replayed in the method's order).
  struct SpanningEvent {
    std::uint64_t when;  // the pair: i << 32 | j
    std::uint32_t a, b;  // the spanning regions
    enum Kind : std::uint32_t { Different, Same, Join } kind;
  };
  DisjointSets spanningSets_;
  std::mutex spanningLock_;
  std::vector<SpanningEvent> events_;
  double driftOfD1_ = 0;  // see kLeastDriftOfD1 (fast_stepper.cpp)
  // A lane found that the division does not hold. Every sweep reads it: on a line of its
  // own, which the lanes' locking of spanningLock_ does not take from them.
  alignas(64) std::atomic<bool> failed_{false};
  alignas(64) Divisions divisions_;
};

}  // namespace wp
