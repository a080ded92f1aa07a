#include "sim/internal/fast_stepper.h"

#include "sim/counting_sort.h"
#include "sim/ink.h"
#include "sim/internal/disjoint_sets.h"
#include "sim/internal/reference_stepper.h"
#include "sim/internal/spring.h"

#include "sim/internal/worker_pool.h"

#include <algorithm>
#include <array>
#include <cassert>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <limits>
#include <thread>

namespace wp {
namespace {

constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();
constexpr std::uint32_t kListed = 1u << 31;  // see Node::cell (cells are fewer than 2^31)

// Phase-1 geometry, as fractions of d1 (see "Why a skipped pair is out of reach" below).
constexpr double kSlackOfD1 = 0.25;  // how far i may move before its candidates go stale
// The same for S8 within d2, where i moves little in its sweep (its springs reach only d2)
// and a smaller reach means fewer particles tested per query (chosen by measurement:
// docs/benchmarks.md, "The fast stepper's constants").
constexpr double kLocalSlackOfD1 = 0.1;
// The sweep grid's cells as a multiple of the query's reach: larger cells mean fewer cells
// per query and more particles tested in them. A query then meets about four cells (chosen
// by measurement, as above).
constexpr double kCellOfReach = 2.0;
// A same-region particle at most this many indices ahead is reached by testing every
// particle in between directly, instead of asking the grid.
constexpr std::uint32_t kDirectGap = 24;
// Rounding: distances computed in double are within a few ulps of the true ones. Inflating
// the reach by this factor makes every inequality below hold for the computed values too.
constexpr double kRoundingGuard = 1e-9;

bool tame(const Particles& water) {
  for (const Vec2& p : water.position) {
    if (!(std::abs(p.x()) <= kMaxFastPathCoordinate && std::abs(p.y()) <= kMaxFastPathCoordinate))
      return false;
  }
  return true;
}

double squaredDistance(const Vec2& a, const Vec2& b) {
  const double dx = a.x() - b.x();
  const double dy = a.y() - b.y();
  return dx * dx + dy * dy;
}

// A uniform grid over a box. Cell coordinates are clamped into the grid, so water that
// leaves the box lands in a border cell. Clamping then flooring is monotone and never
// widens a gap: two points less than one cell apart along an axis still get cell
// coordinates at most 1 apart (phase 3 looks in the 3x3 cells around), and a range of
// coordinates found for an interval of positions still holds every position in it.
struct GridShape {
  double x0 = 0, y0 = 0, cellSize = 1, invCell = 1;
  std::uint32_t w = 1, h = 1;

  std::uint32_t cx(double x) const {
    return static_cast<std::uint32_t>(std::clamp((x - x0) * invCell, 0.0, w - 1.0));
  }
  std::uint32_t cy(double y) const {
    return static_cast<std::uint32_t>(std::clamp((y - y0) * invCell, 0.0, h - 1.0));
  }
  std::uint32_t cell(double x, double y) const { return cy(y) * w + cx(x); }
  std::uint32_t cells() const { return w * h; }

  // Calls fn(row, firstColumn, lastColumn) for rows of cells that together hold every
  // point within r of (qx, qy): in each row, the columns that the disc's chord through
  // the row spans. Row bounds are widened by 1 % of a cell, which covers the rounding of
  // both the bounds and the cell coordinates; border rows reach to infinity (clamping).
  template <class Fn>
  [[gnu::always_inline]] void forCellsNear(double qx, double qy, double r, Fn fn) const {
    const double guard = 0.01 * cellSize;
    const std::uint32_t ya = cy(qy - r - guard), yb = cy(qy + r + guard);
    for (std::uint32_t y = ya; y <= yb; ++y) {
      double dy = 0;
      if (y > 0 && qy < y0 + y * cellSize) dy = y0 + y * cellSize - qy;
      if (y + 1 < h && qy > y0 + (y + 1) * cellSize) dy = qy - (y0 + (y + 1) * cellSize);
      dy = std::max(0.0, dy - guard);
      const double half = std::sqrt(std::max(0.0, r * r - dy * dy)) + guard;
      fn(y, cx(qx - half), cx(qx + half));
    }
  }
};

// Cells at least `minCell` wide over the box of `points`, grown when the box would need
// more than `maxCells` of them (scattered far-apart water must not cost memory).
template <class PointOf>
GridShape shapeGrid(std::size_t n, PointOf point, double minCell, double maxCells) {
  double xmin = point(0).x(), xmax = xmin, ymin = point(0).y(), ymax = ymin;
  for (std::size_t i = 1; i < n; ++i) {
    const Vec2& p = point(i);
    xmin = std::min(xmin, p.x());
    xmax = std::max(xmax, p.x());
    ymin = std::min(ymin, p.y());
    ymax = std::max(ymax, p.y());
  }
  double cell = minCell;
  double w = 1, h = 1;
  for (;;) {
    w = std::floor((xmax - xmin) / cell) + 1;
    h = std::floor((ymax - ymin) / cell) + 1;
    if (w * h <= maxCells) break;
    cell *= std::max(1.01, std::sqrt(w * h / maxCells));
  }
  GridShape g;
  g.x0 = xmin;
  g.y0 = ymin;
  g.cellSize = cell;
  g.invCell = 1.0 / cell;
  g.w = static_cast<std::uint32_t>(w);
  g.h = static_cast<std::uint32_t>(h);
  return g;
}

// Fills `entries` with one entry per particle, cell after cell, ascending within a cell
// (a counting sort, shared between lanes as countingSortOnLanes shares it); cellStart[c] ..
// cellStart[c + 1] are cell c's entries.
template <class ForLanes, class PointOf, class RegionOf, class Entry>
void fillCells(ForLanes forLanes, unsigned lanes, const GridShape& grid, std::size_t n,
               PointOf point, RegionOf region, std::vector<Entry>& entries,
               std::vector<std::uint32_t>& cellStart, std::vector<std::uint32_t>& fill) {
  entries.resize(n);
  countingSortOnLanes(
      forLanes, lanes, n, static_cast<std::size_t>(grid.cells()),
      [&](std::size_t i) { return grid.cell(point(i).x(), point(i).y()); },
      [&](std::uint32_t slot, std::size_t i) {
        const Vec2& p = point(i);
        entries[slot] = Entry{p.x(), p.y(), static_cast<std::uint32_t>(i), region(i)};
      },
      cellStart, fill);
}

// S9–S14 as applyBrush does it, with a cheaper test first: a particle whose squared
// distance to the centre is clearly beyond (rb + rp)² has a computed D > rb + rp too, and
// pushParticle would leave it alone (S10). Every other particle goes through pushParticle.
void pushBrush(Particles& water, const BrushSample& brush, const Params& params) {
  const double reach = (brush.radius + params.particleRadius) * (1.0 + kRoundingGuard);
  const double reach2 = reach * reach;
  if (!std::isfinite(reach2)) return applyBrush(water, brush, params);
  for (Vec2& p : water.position) {
    if (!(squaredDistance(p, brush.center) > reach2)) pushParticle(p, brush, params);
  }
}

template <class T>
std::size_t capacityBytes(const std::vector<T>& v) {
  return v.capacity() * sizeof(T);
}

}  // namespace

namespace {
// How far a node may move along the cuts' axis in one step before the division stops
// holding, as a fraction of d1: at least the first (settled water moves far less), at most
// the second. Between them the stepper follows what the water did (driftOfD1_): half as
// much again as the farthest move of the last divided step, twice as far after a step
// that had to run again. Only the speed depends on it, never the bits.
constexpr double kLeastDriftOfD1 = 0.25, kMostDriftOfD1 = 1.0;
constexpr std::size_t kCutSample = 8;        // see dividedPairPhase's cuts
constexpr unsigned kMaxLanes = kMaxThreads;  // parts (2 · lanes − 1) fit a 64-bit mask
static_assert(2 * kMaxLanes - 1 <= 64);
// The order is kept segment by segment along the cuts (see "Phase 1 on several threads"):
// at most this many segments (a sweep's segment fits in a byte).
constexpr unsigned kMaxSegments = 64;

// A lane that waits for another spins this many times, then gives its core away this many
// times more, then sleeps until woken: threads that share the cores with other work must
// not spin on one that the system has put aside.
constexpr unsigned kSpins = 2048, kYields = 64;
constexpr std::chrono::microseconds kNap{500};  // the longest a lane sleeps without looking
void pause() {
#if defined(__x86_64__) || defined(__i386__)
  __builtin_ia32_pause();
#endif
}
}  // namespace

struct FastStepper::Lane {
  // Some of its particles, from one range of them (see assignLanes). A line of its own: the
  // ranges' threads write their pieces of every lane at once (sharing a line, each
  // push_back waited for the other core: assignLanes took three times as long).
  struct alignas(64) Piece {
    std::vector<std::uint32_t> sweeps, waits;
    std::vector<std::uint8_t> waitSegment;
    void clear() {
      sweeps.clear();
      waits.clear();
      waitSegment.clear();
    }
    std::size_t capacityBytes() const {
      return wp::capacityBytes(sweeps) + wp::capacityBytes(waits) + wp::capacityBytes(waitSegment);
    }
  };
  std::array<Piece, kMaxLanes> from;         // the pieces of each range
  std::vector<std::uint32_t> sweeps;         // the particles it sweeps, ascending
  std::vector<std::uint32_t> waits;          // those whose sweep may need the order, ascending
  std::vector<std::uint8_t> waitSegment;     // each one's segment along the cuts
  std::vector<std::uint32_t> nextInSegment;  // each one's next wait in its segment, or kNone
  std::vector<std::uint64_t> candidates;
  DisjointSets view;                 // the regions as this lane has joined them
  std::vector<std::uint32_t> span;   // per root of view: a spanning region it holds, or kNone
  std::vector<std::uint64_t> joins;  // every join it made, a << 32 | b
  std::vector<SpanningEvent> log;    // its tests and joins of two spanning regions
  // Per segment, its first sweep not yet done among `waits` (kNone: none left), for the
  // lanes beside it.
  alignas(64) std::array<std::atomic<std::uint32_t>, kMaxSegments> nextWait{};
  // Lanes asleep until some nextWait changes, and what they sleep on.
  alignas(64) std::atomic<unsigned> sleepers{0};
  std::mutex sleep;
  std::condition_variable woken;
  std::size_t passed = 0;  // of its waits, those done (read by its own thread only)
  // Per segment, the nextWait it last read of the lanes before and after it (0 and 1).
  // Within a step they only grow, so one already past a sweep needs no new read of a line
  // that the other core keeps writing (hundreds of ns each: docs/benchmarks.md).
  std::array<std::array<std::uint32_t, kMaxSegments>, 2> seen;

  // A new nextWait for segment g, and the lanes asleep woken. A plain store: the lanes
  // beside read it as they spin, and a fence here, to be sure of seeing a lane that has
  // just gone to sleep, stalled every sweep that may wait (a 2-thread step of 100,000
  // scattered particles took 1.5 % longer with it). A sleeper this misses wakes by itself
  // within kNap.
  void publish(unsigned g, std::uint32_t next) {
    nextWait[g].store(next, std::memory_order_release);
    if (sleepers.load(std::memory_order_relaxed) > 0) {
      std::lock_guard lock(sleep);
      woken.notify_all();
    }
  }
  // Until nextWait[g] is past i, woken by publish or after kNap, whichever comes first.
  void sleepUntilPast(unsigned g, std::uint32_t i) {
    std::unique_lock lock(sleep);
    sleepers.fetch_add(1);
    woken.wait_for(lock, kNap, [&] { return nextWait[g].load(std::memory_order_acquire) > i; });
    sleepers.fetch_sub(1);
  }

  // Ready for a step: its sweeps and those that may wait, from the `ranges` pieces that
  // assignLanes left in `from`, and its view of the regions, of which those marked in
  // `spanning` span lanes; each of its `segments` first sweep that may wait published.
  void prepare(unsigned ranges, std::span<const std::uint8_t> spanning, unsigned segments) {
    sweeps.clear();
    waits.clear();
    waitSegment.clear();
    for (unsigned l = 0; l < ranges; ++l) {
      sweeps.insert(sweeps.end(), from[l].sweeps.begin(), from[l].sweeps.end());
      waits.insert(waits.end(), from[l].waits.begin(), from[l].waits.end());
      waitSegment.insert(waitSegment.end(), from[l].waitSegment.begin(), from[l].waitSegment.end());
    }
    std::array<std::uint32_t, kMaxSegments> first;
    first.fill(kNone);
    nextInSegment.resize(waits.size());
    for (std::size_t k = waits.size(); k-- > 0;) {
      nextInSegment[k] = first[waitSegment[k]];
      first[waitSegment[k]] = waits[k];
    }
    const auto regions = static_cast<std::uint32_t>(spanning.size());
    view.reset(regions);
    span.resize(regions);
    for (std::uint32_t r = 0; r < regions; ++r) span[r] = spanning[r] ? r : kNone;
    joins.clear();
    log.clear();
    passed = 0;
    for (auto& side : seen) side.fill(0);
    for (unsigned g = 0; g < segments; ++g) publish(g, first[g]);
  }
  // Whether the sweep of i is the next that may wait, and that sweep's segment.
  bool mayWait(std::uint32_t i) const { return passed < waits.size() && waits[passed] == i; }
  unsigned segment() const { return waitSegment[passed]; }
  // That sweep is done: the lanes beside may go on to the next of its segment.
  void passWait() {
    const unsigned g = waitSegment[passed];
    publish(g, nextInSegment[passed++]);
  }
  // Nothing more to wait for in any of the segments.
  void finish(unsigned segments) {
    for (unsigned g = 0; g < segments; ++g) publish(g, kNone);
  }

  std::size_t capacityBytes() const {
    std::size_t bytes = 0;
    for (const Piece& piece : from) bytes += piece.capacityBytes();
    return bytes + wp::capacityBytes(sweeps) + wp::capacityBytes(waits) +
           wp::capacityBytes(waitSegment) + wp::capacityBytes(nextInSegment) +
           wp::capacityBytes(candidates) + view.capacityBytes() + wp::capacityBytes(span) +
           wp::capacityBytes(joins) + wp::capacityBytes(log);
  }
};

namespace {
template <class Lanes>
std::size_t lanesBytes(const Lanes& lanes) {
  std::size_t bytes = 0;
  for (const auto& lane : lanes) bytes += lane->capacityBytes();
  return bytes;
}
}  // namespace

void FastStepper::step(Particles& water, const Params& params,
                       std::span<const BrushSample> brushes) {
  if (!validate(params).empty() || !tame(water) || water.size() >= kNone) {
    referenceStep(water, params, brushes);
    return;
  }
  if (water.size() >= 2) pairPhase(water, params);
  tilt_.apply(water, params);                 // beside the method: a tilted card's gravity
  for (const BrushSample& brush : brushes) {  // phase 2
    if (brush.mode == BrushMode::Push) {
      pushBrush(water, brush, params);
    } else {
      applyBrush(water, brush, params);
    }
  }
  splitPhase(water, params);
}

std::size_t FastStepper::workspaceBytes() const {
  return capacityBytes(node_) + capacityBytes(slot_) + capacityBytes(region_) +
         regions_.capacityBytes() + parts_.capacityBytes() + capacityBytes(regionHead_) +
         capacityBytes(regionTail_) + capacityBytes(scratch_) + capacityBytes(sweepCells_) +
         capacityBytes(homeCell_) + capacityBytes(overflowNext_) + capacityBytes(overflowPrev_) +
         capacityBytes(candidates_) + capacityBytes(entries_) + capacityBytes(cellStart_) +
         capacityBytes(pairList_) + tilt_.capacityBytes() + capacityBytes(gridParts_) +
         capacityBytes(partOf_) + capacityBytes(spanning_) + capacityBytes(metIn_) +
         capacityBytes(events_) + capacityBytes(cuts_) + capacityBytes(coordinates_) +
         spanningSets_.capacityBytes() + lanesBytes(lanes_);
}

// Phase 1, S1–S8: which pairs must be visited depends on S8's range (Params::cohesion).
void FastStepper::pairPhase(Particles& water, const Params& params) {
  if (params.cohesion == Cohesion::Unbounded) {
    unboundedPairPhase(water, params);  // on one thread: regions join at any distance
  } else {
    // A division that found the water moving farther than it allowed is tried once more,
    // with the wider drift it then chose, before one thread does the phase.
    bool done = false;
    if (lanesFor(water.size()) >= 2) {
      const double drift = driftOfD1_;
      done = dividedPairPhase(water, params);
      if (!done && driftOfD1_ > drift) done = dividedPairPhase(water, params);
    }
    if (!done) localPairPhase(water, params);
  }
}

namespace {

// What both pair phases read of the parameters: the spring factor, the distances, and the
// reach of a query, d1 plus a slack that i may move before its candidates go stale.
struct PairConstants {
  double alpha, d1, d2, rest1, rest2, slack, reach, slack2;
  PairConstants(const Params& p, double slackOfD1)
      : alpha(springFactor(p)),
        d1(p.firstActionDistance),
        d2(p.secondActionDistance),
        rest1(p.firstRestDistance),
        rest2(p.secondRestDistance),
        slack(slackOfD1 * d1),
        reach((d1 + slack) * (1.0 + kRoundingGuard)),
        slack2(slack * slack) {}
};

}  // namespace

// One grid of phase 1's sweep cells, over some of the nodes: with one thread a single grid
// over all of them; divided between lanes, one over each lane's strip and one over the zone
// around each cut (see "Phase 1 on several threads"). Its cells are those of `shape`, stored
// from sweepCells_[cellBase]; its nodes stay between lo and hi along the axis of the cuts
// during the step (a node that would leave says the division does not hold).
struct FastStepper::GridPart {
  GridShape shape;
  std::uint32_t cellBase = 0;
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool zone = false;  // a zone's grid: its nodes also stay within drift of their start across
  std::uint32_t cell(const Vec2& p) const { return cellBase + shape.cell(p.x(), p.y()); }
};

// One division of phase 1: the axis the water is cut across, the lanes, and the distances
// the schedule is drawn with (all from drift, the farthest a node may move in the step).
struct FastStepper::Division {
  GridShape whole;  // the grid over all of the water, which the strips' and zones' divide
  int axis = 0;
  unsigned lanes = 0;
  double drift = 0;
  double half = 0;  // w: a zone's half-width around a cut
  double band = 0;  // a sweep that starts this close to a cut may wait for the order
  Segments segments;
  unsigned ranges = 1;  // the lanes that share the set-up (Threading::shareSetUpFrom)
};

// The lanes of `lanes` that share a set-up of n particles (Threading::shareSetUpFrom).
unsigned FastStepper::setUpLanes(std::size_t n, unsigned lanes) const {
  return n >= threading_.shareSetUpFrom ? lanes : 1;
}

// work(l) for each lane l < lanes: on the pool's threads at once, or on this one for one.
template <class Work>
void FastStepper::onLanes(unsigned lanes, Work work) {
  if (lanes < 2) return work(0u);
  pool_->run([&](unsigned member) {
    if (member < lanes) work(member);
  });
}

// Defined here, where GridPart is complete (gridParts_ is a vector of them).
FastStepper::FastStepper(Threading threading) : threading_(threading) {
  threading_.threads = std::clamp(threading_.threads, 1u, kMaxLanes);
  driftOfD1_ = kLeastDriftOfD1;
  if (threading_.threads > 1) pool_ = std::make_unique<WorkerPool>(threading_.threads);
}

FastStepper::~FastStepper() = default;

// The grid that phase 1 asks for the particles near i that its sweep has not visited yet.
//
// Why it returns every unvisited j with |q − p_j| < R. The grid is built at the start of
// the step; nodes are stored cell after cell (ascending index within a cell), so a query
// reads memory in order and a drop's particles lie close together; slot_ maps a
// particle's index to its node. After every spring that moves j, if j has crossed into
// another cell it is listed in that cell's overflow list (and taken out of the one it was
// listed in). So at any moment every particle not yet swept is stored in, or listed in,
// the cell that holds its current position; the query looks in every cell that meets the
// disc of radius R around q (GridShape::forCellsNear) and tests each particle there at
// its current position. A particle that has left the cell it is stored in may be offered
// twice, or from a cell it is no longer in: it is tested at its current position like any
// other, and a visited pair runs the reference's test anyway. Swept particles lead each
// cell (ascending index) and are stepped over once, through SweepCell::first. A cell's
// bounds and overflow list share one SweepCell, so a query loads one cache line a cell.
// With several grids (GridPart) each node belongs to one of them for the whole step, and
// all of the above holds in each.
struct FastStepper::SweepGrid {
  FastStepper& s;
  std::span<const GridPart> parts;
  std::uint32_t n;
  std::uint32_t regions = 0;  // at the start of the step, numbered densely (region_)
  int axis = 0;               // the coordinate that GridPart::lo and hi bound
  // Divided: each particle where the step started, and how far a zone's node may move
  // from there across the cuts' axis (GridPart::zone).
  const Vec2* start = nullptr;
  double wander = std::numeric_limits<double>::infinity();

  // Nodes for `water` in the cells of s.gridParts_ (each particle in the grid s.partOf_ names,
  // or all in the one grid); each node's label its region's dense number (region_, found
  // by the caller), its regionNext kNone (one grid) or its part its grid's; regions_ the
  // union-find over the regions, each of them on its own. The nodes are sorted into their
  // cells by `lanes` lanes at once (FastStepper::onLanes).
  SweepGrid(FastStepper& stepper, const Particles& water, std::uint32_t regionCount, int cutAxis,
            unsigned lanes = 1)
      : s(stepper),
        parts(stepper.gridParts_),
        n(static_cast<std::uint32_t>(water.size())),
        regions(regionCount),
        axis(cutAxis),
        start(water.position.data()) {
    const bool single = parts.size() == 1;
    auto cellOf = [&](std::size_t i) {
      return parts[single ? 0 : s.partOf_[i]].cell(water.position[i]);
    };
    const std::uint32_t cells = parts.back().cellBase + parts.back().shape.cells();
    s.slot_.resize(n);
    s.node_.resize(n);
    s.homeCell_.resize(n);
    countingSortOnLanes([&](auto work) { s.onLanes(lanes, work); }, lanes, n, cells, cellOf,
                        [&](std::uint32_t slot, std::size_t i) { s.slot_[i] = slot; }, s.cellStart_,
                        s.scratch_);
    auto fill = [&](std::uint32_t i) {
      Node& nd = s.node_[s.slot_[i]];
      nd.p = water.position[i];
      nd.cell = cellOf(i);
      nd.index = i;
      nd.label = s.region_[i];
      if (single) {
        nd.regionNext = kNone;
      } else {
        nd.part = s.partOf_[i];
      }
    };
    s.sweepCells_.resize(cells);
    auto fillCells = [&](std::uint32_t from, std::uint32_t to) {
      for (std::uint32_t c = from; c < to; ++c) {
        s.sweepCells_[c] = {s.cellStart_[c], s.cellStart_[c + 1], kNone};
        for (std::uint32_t e = s.cellStart_[c]; e < s.cellStart_[c + 1]; ++e) s.homeCell_[e] = c;
      }
    };
    if (single) {
      for (std::uint32_t i = 0; i < n; ++i) fill(i);
      fillCells(0, cells);
    } else {
      // Each division lane's nodes (the particles it sweeps) and the cells of its strip and
      // of the zone after it are written on the thread that sweeps them, so that its
      // sweeps find them in its own cache: a line the other core wrote last costs hundreds
      // of ns to read at random (docs/benchmarks.md; about 1 % of a 2-thread step of
      // 100,000 scattered particles). In a loop of its own after the sort: in the sort's,
      // fewer of the nodes' scattered stores are under way at once.
      const auto divisionLanes = static_cast<unsigned>(parts.size() + 1) / 2;
      s.onLanes(lanes, [&](unsigned l) {
        for (unsigned t = l; t < divisionLanes; t += lanes) {
          for (unsigned r = 0; r < lanes; ++r)
            for (std::uint32_t i : s.lanes_[t]->from[r].sweeps) fill(i);
          for (unsigned p : {t, divisionLanes + t}) {
            if (p >= parts.size()) continue;
            fillCells(parts[p].cellBase, parts[p].cellBase + parts[p].shape.cells());
          }
        }
      });
    }
    // The union-find over those regions, by size, through which S7 merges them.
    s.regions_.reset(regions, 0);
    for (std::uint32_t r : s.region_) s.regions_.addWeight(r, 1);
    s.overflowNext_.resize(n);
    s.overflowPrev_.resize(n);
    assert(invariantsHold());
  }

  // The sweep grid of one thread: one grid over all the nodes.
  static SweepGrid overAll(FastStepper& s, const Particles& water, double reach) {
    const std::size_t n = water.size();
    s.gridParts_.assign(1, GridPart{});
    s.gridParts_[0].shape = shapeGrid(
        n, [&](std::size_t i) -> const Vec2& { return water.position[i]; }, kCellOfReach* reach,
        std::max(2.0 * static_cast<double>(n), 1024.0));
    const std::uint32_t regions = canonicalLabels(water.region, s.region_, s.scratch_);
    return SweepGrid(s, water, regions, 0);
  }

  // A node's grid. kDivided: there are several (else the one is taken without looking).
  template <bool kDivided>
  const GridPart& partOf(std::uint32_t slot) const {
    if constexpr (kDivided) {
      return parts[s.node_[slot].part];
    } else {
      return parts[0];
    }
  }

  // What the sweep relies on, checked in debug builds (the sanitizer build runs them):
  // every node in its home cell, each cell's nodes in ascending index (so that swept
  // nodes lead it and SweepCell::first can pass them), every region label below
  // `regions`, and the regions' weights adding up to the particles.
  bool invariantsHold() const {
    const std::uint32_t cells = static_cast<std::uint32_t>(s.sweepCells_.size());
    for (std::uint32_t c = 0; c < cells; ++c) {
      for (std::uint32_t e = s.cellStart_[c]; e < s.cellStart_[c + 1]; ++e) {
        if (s.homeCell_[e] != c || (s.node_[e].cell & ~kListed) != c) return false;
        if (e > s.cellStart_[c] && s.node_[e - 1].index >= s.node_[e].index) return false;
      }
    }
    std::size_t weight = 0;
    for (std::uint32_t r = 0; r < regions; ++r) weight += s.regions_.weight(r);
    for (std::uint32_t i = 0; i < n; ++i) {
      if (s.region_[i] >= regions || s.node_[s.slot_[i]].index != i) return false;
    }
    return weight == n && s.cellStart_[cells] == n;
  }

  // Node::cell is the cell the particle is in now; kListed marks one that has left the
  // cell it is stored in and is listed in the overflow list of the cell it is in.
  void link(std::uint32_t j) {
    const std::uint32_t c = s.node_[j].cell & ~kListed;
    s.overflowPrev_[j] = kNone;
    s.overflowNext_[j] = s.sweepCells_[c].overflow;
    if (s.overflowNext_[j] != kNone) s.overflowPrev_[s.overflowNext_[j]] = j;
    s.sweepCells_[c].overflow = j;
  }
  void unlink(std::uint32_t j) {
    const std::uint32_t next = s.overflowNext_[j], prev = s.overflowPrev_[j];
    if (prev != kNone) {
      s.overflowNext_[prev] = next;
    } else {
      s.sweepCells_[s.node_[j].cell & ~kListed].overflow = next;
    }
    if (next != kNone) s.overflowPrev_[next] = prev;
  }
  // After a spring moved node j: when it has crossed into another cell, list it there
  // (its stored place still offers it wherever it is: candidates may be too many, never
  // too few, and each is tested at its position of the moment). False, and j left where
  // it was listed, when j has left its grid's bounds (never with one grid).
  template <bool kDivided = false>
  bool moved(std::uint32_t j) {
    Node& nd = s.node_[j];
    const GridPart& part = partOf<kDivided>(j);
    if (kDivided) {
      if (!(nd.p[axis] >= part.lo && nd.p[axis] <= part.hi)) return false;
      const int across = 1 - axis;
      if (part.zone && !(std::abs(nd.p[across] - start[nd.index][across]) <= wander)) return false;
    }
    const std::uint32_t c = part.cell(nd.p);
    if (c != (nd.cell & ~kListed)) {
      if (nd.cell & kListed) unlink(j);
      nd.cell = c | kListed;
      link(j);
    }
    return true;
  }
  // S4 to S6 for i (at pi) and node sj of another region, at distance d < d1: true when
  // they are to merge (S7), at once within L1 or after the spring of rest length L1 has
  // brought them closer than d2. `inBounds` turns false when the spring moved sj out of
  // its grid's bounds.
  template <bool kDivided = false>
  bool attract(Vec2& pi, std::uint32_t sj, double d, const PairConstants& c, bool& inBounds) {
    if (d <= c.rest1) return true;                        // S4
    applySpring(pi, s.node_[sj].p, d, c.rest1, c.alpha);  // S5
    inBounds = moved<kDivided>(sj);
    return distance(pi, s.node_[sj].p) < c.d2;  // S6
  }

  // Phase 1 is over: the nodes' positions and regions (through regions_) into `water`. On
  // one thread, in the nodes' order, which reads them as a stream; the divided phase uses
  // the one below.
  void writeBack(Particles& water) {
    for (const Node& nd : s.node_) {
      water.position[nd.index] = nd.p;
      water.region[nd.index] = s.regions_.find(nd.label);
    }
  }
  // The same for the particles `items` (by index), which other threads may write back at
  // once: each writes a range of the water, and the regions are only read. Returns the
  // farthest any of them moved along either axis in phase 1. The nodes are read at random,
  // many of them written last by the other core: asked for well ahead.
  double writeBack(Particles& water, LaneItems items) const {
    constexpr std::size_t kAhead = 32;
    double farthest = 0;
    for (std::size_t i = items.first; i < items.end; ++i) {
      if (i + kAhead < items.end) __builtin_prefetch(&s.node_[s.slot_[i + kAhead]]);
      const Node& nd = s.node_[s.slot_[i]];
      Vec2& p = water.position[i];
      farthest = std::max({farthest, std::abs(nd.p.x() - p.x()), std::abs(nd.p.y() - p.y())});
      p = nd.p;
      water.region[i] = s.regions_.root(nd.label);
    }
    return farthest;
  }

  // The sweep of node `si` starts: it leaves the grid. Its stored place is passed over at
  // once: every particle before it in its home cell has a smaller index and has been swept
  // already, so si is its cell's first, and a query never reads a swept node.
  void leave(std::uint32_t si) {
    if (s.node_[si].cell & kListed) unlink(si);
    SweepCell& home = s.sweepCells_[s.homeCell_[si]];
    assert(home.first == si);
    home.first = si + 1;
  }

  // The sweep goes in index order, which for scattered water jumps about the grid: ask
  // the memory for what the next sweeps will read before they need it, in three stages
  // (each reads only what the one before fetched): the node `far` (16 sweeps ahead); the
  // cells around `mid` (8 ahead); the nodes stored in the cells around `near` (4 ahead).
  // The box of cells is the query's bounding box, which holds its disc. kNone: none.
  template <bool kDivided>
  void prefetch(std::uint32_t far, std::uint32_t mid, std::uint32_t near, double reach) const {
    if (far != kNone) __builtin_prefetch(&s.node_[s.slot_[far]]);
    auto rows = [&](std::uint32_t ahead, auto fn) {
      if (ahead == kNone) return;
      const std::uint32_t slot = s.slot_[ahead];
      const Vec2& p = s.node_[slot].p;
      const GridPart& part = partOf<kDivided>(slot);
      const GridShape& g = part.shape;
      const std::uint32_t xa = g.cx(p.x() - reach), xb = g.cx(p.x() + reach);
      for (std::uint32_t y = g.cy(p.y() - reach); y <= g.cy(p.y() + reach); ++y)
        fn(part.cellBase + y * g.w + xa, part.cellBase + y * g.w + xb);
    };
    rows(mid, [&](std::uint32_t a, std::uint32_t b) {
      __builtin_prefetch(&s.sweepCells_[a]);
      __builtin_prefetch(&s.sweepCells_[b]);
    });
    rows(near, [&](std::uint32_t a, std::uint32_t b) {
      const Node* from = s.node_.data() + s.sweepCells_[a].first;
      const Node* to = s.node_.data() + s.sweepCells_[b].end;
      for (const char* line = reinterpret_cast<const char*>(from);
           line < reinterpret_cast<const char*>(to); line += 64)
        __builtin_prefetch(line);
    });
  }
  void prefetch(std::uint32_t i, double reach) const {
    auto ahead = [&](std::uint32_t k) { return i + k < n ? i + k : kNone; };
    prefetch<false>(ahead(16), ahead(8), ahead(4), reach);
  }

  // During a sweep: every particle j > last not yet swept, in the grids of `partMask` (bit
  // p for parts[p]), that `wanted` accepts, with |q − p_j|² < reach², as index << 32 |
  // node, sorted by index (in `cand`, which keeps the largest size it has needed). The
  // test is written without branches (each node is stored, and kept when it passes), as
  // most nodes of dense water are tested and many pass.
  template <class Wanted>
  std::span<const std::uint64_t> gather(std::uint32_t last, const Vec2& q, double reach,
                                        Wanted wanted, std::uint64_t partMask,
                                        std::vector<std::uint64_t>& cand) {
    const double reach2 = reach * reach;
    std::uint32_t count = 0;
    auto room = [&](std::size_t more) {
      if (cand.size() < count + more) cand.resize(std::max(2 * cand.size(), count + more));
    };
    auto offer = [&](std::uint32_t slot) {
      const Node& no = s.node_[slot];
      // Bitwise, not &&: no branch in the hottest loop of the step.
      const unsigned keep = unsigned{no.index > last} & unsigned{wanted(no)} &
                            unsigned{squaredDistance(q, no.p) < reach2};
      cand[count] = std::uint64_t{no.index} << 32 | slot;
      count += keep;
    };
    for (std::uint32_t p = 0; p < parts.size(); ++p) {
      if (!(partMask >> p & 1)) continue;
      const GridShape& grid = parts[p].shape;
      const std::uint32_t base = parts[p].cellBase;
      grid.forCellsNear(
          q.x(), q.y(), reach, [&](std::uint32_t y, std::uint32_t xa, std::uint32_t xb) {
            for (std::uint32_t c = base + y * grid.w + xa; c <= base + y * grid.w + xb; ++c) {
              const SweepCell& cell = s.sweepCells_[c];
              std::uint32_t e = cell.first;
              const std::uint32_t end = cell.end;
              room(end - e);
              for (; e < end; ++e) offer(e);
              for (std::uint32_t o = cell.overflow; o != kNone; o = s.overflowNext_[o]) {
                room(1);
                offer(o);
              }
            }
          });
    }
    if (count <= 64) {  // the common case: an insertion sort, without std::sort's set-up
      for (std::uint32_t a = 1; a < count; ++a) {
        const std::uint64_t v = cand[a];
        std::uint32_t b = a;
        for (; b > 0 && cand[b - 1] > v; --b) cand[b] = cand[b - 1];
        cand[b] = v;
      }
    } else {
      std::sort(cand.begin(), cand.begin() + count);
    }
    return {cand.data(), count};
  }
};

namespace {

// One sweep of the default cohesion's phase 1 through its candidates, for one thread or a
// lane: ask(last, q, cand) asks the grid at q for the particles after `last` (false stops
// the sweep), first and again whenever i has moved slack or more from where it last asked
// (checked before every visit and before the sweep ends); visit(sj, j, d) runs each j
// after the last visited, in index order, with D < d1 (false stops the sweep). Candidates
// are index << 32 | node, sorted by index; a particle that has left the cell it is stored
// in can be offered twice, the second time with an index ≤ last, and is passed over.
// False when ask or visit stopped the sweep.
template <class Nodes, class Ask, class Visit>
bool sweepPairs(const Nodes& nodes, std::uint32_t i, Vec2& pi, const PairConstants& c, Ask ask,
                Visit visit) {
  // Nothing for either kind of pair at D ≥ d1 (d2 < d1). A squared distance beyond
  // d1²(1 + guard) has a computed D ≥ d1 too, so its square root is not taken.
  // Copies: springs write doubles, which the compiler must assume could be c's.
  const double d1 = c.d1, slack2 = c.slack2;
  const double farD1Squared = d1 * d1 * (1.0 + kRoundingGuard);
  Vec2 q = pi;
  std::uint32_t last = i;  // the last j visited
  std::span<const std::uint64_t> cand;
  if (!ask(last, q, cand)) return false;
  for (std::size_t k = 0;;) {
    if (squaredDistance(pi, q) >= slack2) {
      q = pi;
      if (!ask(last, q, cand)) return false;
      k = 0;
    }
    if (k == cand.size()) return true;
    const auto j = static_cast<std::uint32_t>(cand[k] >> 32);
    const auto sj = static_cast<std::uint32_t>(cand[k]);
    ++k;
    if (j <= last) continue;
    last = j;
    if (!(squaredDistance(pi, nodes[sj].p) < farD1Squared)) continue;
    const double d = distance(pi, nodes[sj].p);  // S1
    if (d < d1 && !visit(sj, j, d)) return false;
  }
}

}  // namespace

// Phase 1 with S8 within d2 (the default cohesion).
//
// What must be visited. A pair acts only if its particles are of one region at D < d2
// (S8) or of different regions at D < d1 (S3). Both need D < d1, since d2 < d1; every other
// pair does nothing whatever its regions, so this stepper visits, for each i in order,
// every j > i with D < d1 in ascending order, and only those, running exactly the
// reference's code on exactly the reference's operands: the same bits. Regions are tested
// when the pair is visited, through a union-find over the regions at the step's start
// (S7 joins two of them), so a merge is seen by every later pair as in the reference.
// Which region takes whose ID does not matter: only the partition affects the dynamics,
// and phase 3 relabels canonically.
//
// Why a skipped pair is out of reach. During the sweep of i, the only particles that move
// are i and the j being visited: a j that has not been visited yet in this sweep sits
// where it sat when the sweep reached it. So when the grid is asked at point q = p_i, it
// returns every unvisited j with |q − p_j| < R, R = d1 + slack, at p_j's current (hence
// visit-time) position. While i stays within slack of q, any unvisited j not returned has
// D = |p_i − p_j| ≥ |q − p_j| − |p_i − q| > R − slack = d1: nothing to do (S3, and S8 at
// D ≥ d1 > d2). When i has moved slack or more away from q, the candidates are stale and
// the grid is asked again at i's new position, for j after the last visited one.
//
// So a step costs about n times the particles within d1 + slack of one: it grows with the
// number of particles and their density, never with a region's size squared.
//
// Rounding: distances are computed, not exact. R is inflated by kRoundingGuard (relative
// 1e-9, against errors of a few 1e-16 relative), and the cells looked in are widened by
// 1 % of a cell, so the computed D of a skipped pair is still ≥ d1 and no cell is missed.
void FastStepper::localPairPhase(Particles& water, const Params& params) {
  const PairConstants c(params, kLocalSlackOfD1);
  const double d2 = c.d2, rest2 = c.rest2, alpha = c.alpha;  // see sweepPairs
  SweepGrid sweep = SweepGrid::overAll(*this, water, c.reach);
  auto anyRegion = [](const Node&) { return true; };
  bool inBounds = true;  // always, with one grid
  for (std::uint32_t i = 0; i < sweep.n; ++i) {
    sweep.prefetch(i, c.reach);
    const std::uint32_t si = slot_[i];
    sweep.leave(si);
    Vec2& pi = node_[si].p;
    // i's region: it changes only through a merge of i's own (S7 below).
    std::uint32_t ri = regions_.find(node_[si].label);
    auto ask = [&](std::uint32_t last, const Vec2& q, std::span<const std::uint64_t>& cand) {
      cand = sweep.gather(last, q, c.reach, anyRegion, 1, candidates_);
      return true;
    };
    sweepPairs(node_, i, pi, c, ask, [&](std::uint32_t sj, std::uint32_t, double d) {
      Node& nj = node_[sj];
      const std::uint32_t rj = regions_.find(nj.label);
      if (ri == rj) {  // S2: same region
        if (d < d2) {  // S8, within d2
          applySpring(pi, nj.p, d, rest2, alpha);
          sweep.moved(sj);
        }
      } else if (sweep.attract(pi, sj, d, c, inBounds)) {  // S3 (d < d1) to S6; S7
        ri = regions_.joinRoots(ri, rj);                   // union by size
      }
      return true;
    });
  }
  sweep.writeBack(water);
}

// Phase 1 on several threads.
//
// The method updates particles in place, pair by pair, in a fixed order: for each i
// ascending, the j > i ascending. Two updates that share no particle commute exactly, as
// each reads and writes only its own two particles; so any schedule that keeps, for every
// particle, the order of the updates that touch it gives the reference's bits. What else
// a visit reads is the regions, which a merge anywhere in a body can change.
//
// The schedule. The water is cut across its longer axis into one strip a lane (a thread),
// each with about as many particles; a zone of half-width w = R + 2.25·drift lies around each
// cut. Each node belongs to one grid for the step (GridPart): its strip's, or, when it
// starts within w of a cut, that zone's. A lane sweeps the particles that start in its
// strip, zones' included, in ascending index, and touches only its own strip's grid and the
// zones beside it. A strip's nodes are touched by its lane alone, in the method's order. A
// zone's nodes are touched by the two lanes beside it, and there the order is kept segment
// by segment: the strips' length is cut into segments (Segments), and a sweep whose query
// meets a zone's grid, or that sweeps a zone's node, first waits until each lane beside it
// has finished every sweep before i that may do the same in i's segment or the two next to
// it (Lane::nextWait), and those after i in those segments wait for it.
//
// Why the segments next to it are enough. Everything such a sweep reads or writes of a
// zone (nodes, their cells, the overflow lists) lies within F = R + 2·cell + 4·drift of its
// segment, across the cuts' axis: its queries stay within drift of the segment (checked),
// reach R, and read whole cells (one more); the nodes read or moved, and the cells they
// are stored or listed in, are within drift of where they started (checked for a zone's
// nodes; a cell more for the cells). Segments are at least 2F long, so two sweeps two or
// more segments apart touch nothing in common and commute; those nearer are ordered as
// the method orders them. Lanes that are not beside each other share no node at all.
//
// What must hold, and is checked as the step goes (else the whole phase runs again on one
// thread, from the untouched water, and gives the same bits that way):
//  - Every node stays in its grid's bounds: a strip's nodes within drift of their strip,
//    a zone's within drift of its zone, and a zone's within drift of where it started
//    across the cuts' axis too (SweepGrid::moved). So a query that does not meet a grid's
//    bounds cannot miss a node of it, and a lane never needs another lane's strip: a query
//    from a zone's node on its side reaches at most drift + R past the cut, short of the
//    other strip's bounds at w − drift, by a quarter of drift. (Zones of R + 3·drift put
//    more sweeps on the lists to wait for: a 2-thread step of 100,000 scattered particles
//    took 1 to 2 % longer.)
//  - A sweep that needs the order was expected to (Lane::waits): it starts within
//    w + 2·drift + R of a cut, or in a zone. The sweeps that may wait, and their
//    segments, are known before the step, so a lane can tell the others which of its
//    sweeps they must wait for; and such a sweep's queries that meet a zone stay within
//    drift of its segment.
//
// The regions. A region is spanning when it has nodes in a zone or in two strips at the
// step's start; any other belongs to one lane, which alone can visit its nodes. Each lane
// joins regions in its own union-find (Lane::view), whose roots remember a spanning region
// they hold (Lane::span). Two particles are of one region when their roots are one; of
// different regions when one of them holds no spanning region (its nodes are this lane's
// alone, and every join it took part in is this lane's); otherwise spanningSets_, where
// every join of two spanning regions is made as the lanes go (S7 between roots that both
// hold one), gives a guess, logged with its pair: at the end the guesses and joins are
// replayed in the method's order (spanningGuessesHeld), and one that the order does not
// give runs the phase again on one thread. A lane's merge that adds its own region to a
// spanning one changes no other lane's test: none of them meets that region's nodes. At
// the end all joins go into regions_, and the partition is the reference's.
unsigned FastStepper::lanesFor(std::size_t n) const {
  unsigned lanes = threading_.threads;
  if (!threading_.beyondCores) lanes = std::min(lanes, hardwareThreads());
  if (threading_.minParticlesPerThread > 0) {
    lanes =
        static_cast<unsigned>(std::min<std::size_t>(lanes, n / threading_.minParticlesPerThread));
  }
  return std::clamp(lanes, 1u, kMaxLanes);
}

// Phase 1 with S8 within d2, divided between lanes as written above. False when it did not
// run (too few particles a lane, strips too narrow) or found that the division did not
// hold; the water is then as it was.
bool FastStepper::dividedPairPhase(Particles& water, const Params& params) {
  const std::size_t n = water.size();
  const PairConstants c(params, kLocalSlackOfD1);
  Division d;
  d.drift = driftOfD1_ * c.d1;
  d.half = c.reach + 2.25 * d.drift;        // w: a zone's half-width
  d.band = d.half + 2 * d.drift + c.reach;  // a sweep that starts this close may wait
  auto position = [&](std::size_t i) -> const Vec2& { return water.position[i]; };
  d.whole = shapeGrid(n, position, kCellOfReach * c.reach,
                      std::max(2.0 * static_cast<double>(n), 1024.0));
  d.axis = d.whole.w >= d.whole.h ? 0 : 1;
  d.segments = segmentsAlong(d, c.reach);
  d.lanes = cutStrips(water, d);
  if (d.lanes < 2) return false;
  d.ranges = setUpLanes(n, d.lanes);
  shapeGridParts(d);
  const std::uint32_t regions = assignLanes(water, d);

  SweepGrid sweep(*this, water, regions, d.axis, d.ranges);
  sweep.wander = d.drift;
  spanningSets_.reset(regions);
  for (unsigned l = 0; l < d.lanes; ++l) {
    for (unsigned g = 0; g < d.segments.count; ++g)
      lanes_[l]->nextWait[g].store(0, std::memory_order_relaxed);
  }
  failed_.store(false, std::memory_order_relaxed);
  onLanes(d.lanes, [&](unsigned t) { sweepLane(sweep, d, t, params); });
  ++divisions_.divided;
  if (failed_.load(std::memory_order_relaxed)) {
    ++divisions_.redone;
    driftOfD1_ = std::min(kMostDriftOfD1, 2 * driftOfD1_);
    return false;
  }
  if (!spanningGuessesHeld(d.lanes, regions)) {
    ++divisions_.redone;
    return false;
  }
  for (unsigned l = 0; l < d.lanes; ++l) {
    for (std::uint64_t j : lanes_[l]->joins)
      regions_.unite(static_cast<std::uint32_t>(j >> 32), static_cast<std::uint32_t>(j));
  }
  if (d.segments.count > 1) ++divisions_.segmented;
  std::array<double, kMaxLanes> farthestOf{};
  onLanes(d.ranges,
          [&](unsigned l) { farthestOf[l] = sweep.writeBack(water, itemsOfLane(n, l, d.ranges)); });
  const double farthest = *std::max_element(farthestOf.begin(), farthestOf.end());
  driftOfD1_ = std::clamp(1.5 * farthest / c.d1, kLeastDriftOfD1, kMostDriftOfD1);
  return true;
}

// The strips' length in segments of at least twice a sweep's footprint beyond its segment
// (see "Phase 1 on several threads"): from the reach of a query, widened by a cell on each
// side for the cells it reads and writes, and by the drift of the sweep, of what it reads
// and of where that is stored.
FastStepper::Segments FastStepper::segmentsAlong(const Division& d, double reach) {
  const GridShape& g = d.whole;
  const double beyond = reach + 2 * g.cellSize + 4 * d.drift;
  const double length = (d.axis == 0 ? g.h : g.w) * g.cellSize;
  Segments segments;
  segments.origin = d.axis == 0 ? g.y0 : g.x0;
  segments.count = static_cast<unsigned>(
      std::clamp(std::floor(length / (2 * beyond)), 1.0, static_cast<double>(kMaxSegments)));
  segments.size = length / segments.count;
  return segments;
}

unsigned FastStepper::Segments::of(double u) const {
  return static_cast<unsigned>(std::clamp(std::floor((u - origin) / size), 0.0, count - 1.0));
}
double FastStepper::Segments::lo(unsigned g) const {
  return g == 0 ? -std::numeric_limits<double>::infinity() : origin + g * size;
}
double FastStepper::Segments::hi(unsigned g) const {
  return g + 1 == count ? std::numeric_limits<double>::infinity() : origin + (g + 1) * size;
}

// The cuts (cuts_): quantiles of the coordinate along the axis, for as many lanes as the
// water divides into, each strip wider than the two bands beside it (unless
// Threading::anyWidth). Returns the lanes: under 2 when dividing is not worth it.
unsigned FastStepper::cutStrips(const Particles& water, const Division& d) {
  const std::size_t n = water.size();
  unsigned lanes = lanesFor(n);
  for (; lanes >= 2; --lanes) {
    // Quantiles of every kCutSample-th particle: strips of as many particles to within a
    // few per cent, for a fraction of sorting them all.
    coordinates_.clear();
    for (std::size_t i = 0; i < n; i += kCutSample)
      coordinates_.push_back(water.position[i][d.axis]);
    const std::size_t sampled = coordinates_.size();
    cuts_.clear();
    std::size_t from = 0;
    for (unsigned k = 1; k < lanes; ++k) {
      const std::size_t at = sampled * k / lanes;
      std::nth_element(coordinates_.begin() + static_cast<std::ptrdiff_t>(from),
                       coordinates_.begin() + static_cast<std::ptrdiff_t>(at), coordinates_.end());
      cuts_.push_back(coordinates_[at]);
      from = at;
    }
    if (threading_.anyWidth) break;
    bool wide = true;
    for (unsigned k = 1; k + 1 < lanes; ++k) wide = wide && cuts_[k] - cuts_[k - 1] > 4 * d.band;
    if (wide) break;
  }
  return lanes;
}

// The grids (gridParts_): one a strip, then one a zone, each a range of the whole grid's
// columns (or rows) that covers its bounds.
void FastStepper::shapeGridParts(const Division& d) {
  const GridShape& whole = d.whole;
  const double inf = std::numeric_limits<double>::infinity();
  const unsigned lanes = d.lanes;
  gridParts_.assign(2 * lanes - 1, GridPart{});
  for (unsigned p = 0; p < gridParts_.size(); ++p) {
    GridPart& part = gridParts_[p];
    if (p < lanes) {
      part.lo = p == 0 ? -inf : cuts_[p - 1] + d.half - d.drift;
      part.hi = p + 1 == lanes ? inf : cuts_[p] - d.half + d.drift;
    } else {
      part.lo = cuts_[p - lanes] - d.half - d.drift;
      part.hi = cuts_[p - lanes] + d.half + d.drift;
    }
    part.shape = whole;
    part.zone = p >= lanes;
    // Strips closer than 2w leave a strip's own grid empty (no node starts in it): a grid
    // of one column (or row) that no query needs.
    if (part.lo > part.hi) part.lo = part.hi = inf;
    if (d.axis == 0) {
      const std::uint32_t a = whole.cx(part.lo), b = std::max(a, whole.cx(part.hi));
      part.shape.x0 = whole.x0 + a * whole.cellSize;
      part.shape.w = b - a + 1;
    } else {
      const std::uint32_t a = whole.cy(part.lo), b = std::max(a, whole.cy(part.hi));
      part.shape.y0 = whole.y0 + a * whole.cellSize;
      part.shape.h = b - a + 1;
    }
    part.cellBase = p == 0 ? 0 : gridParts_[p - 1].cellBase + gridParts_[p - 1].shape.cells();
  }
}

// Each particle's grid (partOf_); each lane's sweeps, those that may wait for the order and
// their segments (Lane::from); and which regions span lanes (spanning_). d.ranges lanes
// share the work, one range of the particles each, so that the lists of a lane's ranges,
// one after another, ascend. Returns the regions' count (region_ holds their canonical
// labels).
std::uint32_t FastStepper::assignLanes(const Particles& water, const Division& d) {
  const std::size_t n = water.size();
  const unsigned lanes = d.lanes, ranges = d.ranges;
  const std::uint32_t regions = canonicalLabels(water.region, region_, scratch_);
  partOf_.resize(n);
  while (lanes_.size() < lanes) lanes_.push_back(std::make_unique<Lane>());
  // Per range and region: the strip it was met in, kSpans once met in a zone or in a
  // second strip, kUnmet before.
  constexpr std::uint8_t kUnmet = 0xFF, kSpans = 0xFE;
  metIn_.assign(std::size_t{ranges} * regions, kUnmet);
  onLanes(ranges, [&](unsigned l) {
    std::array<Lane::Piece*, kMaxLanes> pieces;
    for (unsigned t = 0; t < lanes; ++t) {
      pieces[t] = &lanes_[t]->from[l];
      pieces[t]->clear();
    }
    std::uint8_t* met = metIn_.data() + std::size_t{l} * regions;
    const LaneItems items = itemsOfLane(n, l, ranges);
    for (auto i = static_cast<std::uint32_t>(items.first); i < items.end; ++i) {
      const double x = water.position[i][d.axis];
      const auto s =
          static_cast<unsigned>(std::upper_bound(cuts_.begin(), cuts_.end(), x) - cuts_.begin());
      unsigned part = s;
      if (s > 0 && x - cuts_[s - 1] < d.half) part = lanes + s - 1;
      if (s + 1 < lanes && cuts_[s] - x < d.half) part = lanes + s;
      partOf_[i] = static_cast<std::uint8_t>(part);
      Lane::Piece& piece = *pieces[s];
      piece.sweeps.push_back(i);
      if (part >= lanes || (s > 0 && x - cuts_[s - 1] < d.band) ||
          (s + 1 < lanes && cuts_[s] - x < d.band)) {
        piece.waits.push_back(i);
        piece.waitSegment.push_back(
            static_cast<std::uint8_t>(d.segments.of(water.position[i][1 - d.axis])));
      }
      std::uint8_t& m = met[region_[i]];
      m = part >= lanes || (m != kUnmet && m != s) ? kSpans : static_cast<std::uint8_t>(s);
    }
  });
  spanning_.resize(regions);
  for (std::uint32_t r = 0; r < regions; ++r) {
    std::uint8_t first = kUnmet;
    bool spans = false;
    for (unsigned l = 0; l < ranges; ++l) {
      const std::uint8_t m = metIn_[std::size_t{l} * regions + r];
      if (m == kUnmet) continue;
      spans = spans || m == kSpans || (first != kUnmet && first != m);
      first = m;
    }
    spanning_[r] = spans;
  }
  return regions;
}

// Every test of two spanning regions that a lane made gave what the method's order gives:
// the lanes' tests and joins of spanning regions, replayed in the method's order (the pair,
// then a test before the join it led to).
bool FastStepper::spanningGuessesHeld(unsigned lanes, std::uint32_t regions) {
  events_.clear();
  for (unsigned l = 0; l < lanes; ++l)
    events_.insert(events_.end(), lanes_[l]->log.begin(), lanes_[l]->log.end());
  if (events_.empty()) return true;
  std::sort(events_.begin(), events_.end(), [](const SpanningEvent& x, const SpanningEvent& y) {
    return x.when != y.when ? x.when < y.when : x.kind < y.kind;
  });
  spanningSets_.reset(regions);
  for (const SpanningEvent& e : events_) {
    const bool same = spanningSets_.find(e.a) == spanningSets_.find(e.b);
    if (e.kind == SpanningEvent::Join) {
      if (same) return false;
      spanningSets_.joinRoots(spanningSets_.find(e.a), spanningSets_.find(e.b));
    } else if (same != (e.kind == SpanningEvent::Same)) {
      return false;
    }
  }
  return true;
}

// One lane's sweeps, as dividedPairPhase describes; each pair is visited as localPairPhase
// visits it, with the regions as written there.
void FastStepper::sweepLane(SweepGrid& sweep, const Division& division, unsigned t,
                            const Params& params) {
  Lane& lane = *lanes_[t];
  const Segments& segments = division.segments;
  lane.prepare(division.ranges, std::span<const std::uint8_t>(spanning_.data(), sweep.regions),
               segments.count);
  // However the lane ends (done, or found that the division does not hold), no other
  // waits for it any more.
  struct Done {
    Lane& lane;
    unsigned segments;
    ~Done() { lane.finish(segments); }
  } done{lane, segments.count};

  const PairConstants c(params, kLocalSlackOfD1);
  const double d2 = c.d2, rest2 = c.rest2, alpha = c.alpha;  // see sweepPairs
  const double guard = 0.01 * gridParts_[0].shape.cellSize;
  auto anyRegion = [](const Node&) { return true; };
  // The grids this lane may read (its strip's and the zones beside it), and those zones.
  const std::uint64_t own = gridsOfLane(t, division.lanes), zones = own & ~(std::uint64_t{1} << t);
  auto fail = [&] { failed_.store(true, std::memory_order_relaxed); };

  for (std::size_t k = 0; k < lane.sweeps.size(); ++k) {
    if (failed_.load(std::memory_order_relaxed)) return;
    const std::uint32_t i = lane.sweeps[k];
    const bool mayWait = lane.mayWait(i);
    bool inOrder = false;
    auto takeOrder = [&] {
      if (!inOrder && !mayWait) fail();
      inOrder = inOrder || (mayWait && awaitOrder(division, t, i, lane.segment()));
      return inOrder;
    };
    // Ahead of time, what the next sweeps will read (positions only of this lane's own).
    auto ahead = [&](std::size_t d, bool reads) {
      if (k + d >= lane.sweeps.size()) return kNone;
      const std::uint32_t next = lane.sweeps[k + d];
      return !reads || node_[slot_[next]].part == t ? next : kNone;
    };
    sweep.prefetch<true>(ahead(16, false), ahead(8, true), ahead(4, true), c.reach);

    const std::uint32_t si = slot_[i];
    if (node_[si].part != t && !takeOrder()) return;  // a zone's node
    sweep.leave(si);
    Vec2& pi = node_[si].p;
    auto ask = [&](std::uint32_t last, const Vec2& q, std::span<const std::uint64_t>& cand) {
      const double at = q[sweep.axis];
      const std::uint64_t mask = gridsNear(at - c.reach - guard, at + c.reach + guard);
      if (mask & ~own) {
        fail();
        return false;
      }
      if (mask & zones) {
        if (!takeOrder()) return false;
        // A query that meets a zone stays within drift of its sweep's segment.
        const unsigned g = lane.segment();
        const double u = q[1 - sweep.axis];
        if (!(u >= segments.lo(g) - division.drift && u <= segments.hi(g) + division.drift)) {
          fail();
          return false;
        }
      }
      cand = sweep.gather(last, q, c.reach, anyRegion, mask, lane.candidates);
      return true;
    };
    std::uint32_t ri = lane.view.find(node_[si].label);
    const bool swept =
        sweepPairs(node_, i, pi, c, ask, [&](std::uint32_t sj, std::uint32_t j, double d) {
          Node& nj = node_[sj];
          const std::uint32_t rj = lane.view.find(nj.label);
          bool inBounds = true;
          auto cohere = [&] {  // S8, within d2
            if (d < d2) {
              applySpring(pi, nj.p, d, rest2, alpha);
              inBounds = sweep.moved<true>(sj);
            }
          };
          if (ri == rj) {  // S2: one root, one region
            cohere();
          } else {
            // Two roots that both hold a spanning region: a guess, checked at the end.
            const std::uint64_t when = std::uint64_t{i} << 32 | j;
            const std::uint32_t a = lane.span[ri], b = lane.span[rj];  // spanning regions held
            if (a != kNone && b != kNone && spanningSame(lane, when, a, b)) {
              cohere();
            } else if (sweep.attract<true>(pi, sj, d, c, inBounds)) {  // S3 to S6; S7
              ri = laneJoin(lane, when, ri, rj, a, b);
            }
          }
          if (!inBounds) fail();
          return inBounds;
        });
    if (!swept) return;
    if (mayWait) lane.passWait();
  }
}

// Lane t waits until each lane beside it has done its sweeps before i that may wait in
// segments g − 1 .. g + 1: spins, then yields, then sleeps. False when a lane found that
// the division does not hold: that lane stops, and no longer holds up the others, so those
// waiting for it stop too, before touching what it left undone.
bool FastStepper::awaitOrder(const Division& d, unsigned t, std::uint32_t i, unsigned g) {
  const unsigned g0 = g > 0 ? g - 1 : 0, g1 = std::min(g + 1, d.segments.count - 1);
  Lane& lane = *lanes_[t];
  for (unsigned side = 0; side < 2; ++side) {
    const unsigned u = side == 0 ? t - 1 : t + 1;  // t − 1 wraps past the lanes for t = 0
    if (u >= d.lanes) continue;
    Lane& other = *lanes_[u];
    for (unsigned h = g0; h <= g1; ++h) {
      std::uint32_t& seen = lane.seen[side][h];
      for (unsigned spins = 0;
           seen <= i && (seen = other.nextWait[h].load(std::memory_order_acquire)) <= i; ++spins) {
        if (failed_.load(std::memory_order_relaxed)) return false;
        if (spins < kSpins) {
          pause();
        } else if (spins < kSpins + kYields) {
          std::this_thread::yield();
        } else {
          other.sleepUntilPast(h, i);
        }
      }
    }
  }
  return !failed_.load(std::memory_order_relaxed);
}

// Whether spanning regions a and b are one now, as the lanes have joined them so far: a
// guess, logged with its pair (`when`) for spanningGuessesHeld.
bool FastStepper::spanningSame(Lane& lane, std::uint64_t when, std::uint32_t a, std::uint32_t b) {
  bool same;
  {
    std::lock_guard lock(spanningLock_);
    same = spanningSets_.find(a) == spanningSets_.find(b);
  }
  lane.log.push_back({when, a, b, same ? SpanningEvent::Same : SpanningEvent::Different});
  return same;
}

// S7 made by a lane at its pair `when`, between the regions of roots ri and rj of its
// view, whose spanning regions are a and b (kNone: none): returns the joined root. When
// both hold one, those are joined too (in spanningSets_), and the join logged.
std::uint32_t FastStepper::laneJoin(Lane& lane, std::uint64_t when, std::uint32_t ri,
                                    std::uint32_t rj, std::uint32_t a, std::uint32_t b) {
  if (a != kNone && b != kNone) {
    {
      std::lock_guard lock(spanningLock_);
      spanningSets_.unite(a, b);
    }
    lane.log.push_back({when, a, b, SpanningEvent::Join});
  }
  lane.joins.push_back(std::uint64_t{ri} << 32 | rj);
  const std::uint32_t root = lane.view.joinRoots(ri, rj);
  lane.span[root] = a != kNone ? a : b;
  return root;
}

// The grids lane t of `lanes` may read: its strip's and the zones beside it, as bits.
std::uint64_t FastStepper::gridsOfLane(unsigned t, unsigned lanes) {
  std::uint64_t own = std::uint64_t{1} << t;
  if (t > 0) own |= std::uint64_t{1} << (lanes + t - 1);
  if (t + 1 < lanes) own |= std::uint64_t{1} << (lanes + t);
  return own;
}

// The grids whose bounds meet lo .. hi along the cuts' axis, as bits.
std::uint64_t FastStepper::gridsNear(double lo, double hi) const {
  std::uint64_t mask = 0;
  for (std::uint32_t p = 0; p < gridParts_.size(); ++p) {
    if (gridParts_[p].hi >= lo && gridParts_[p].lo <= hi) mask |= std::uint64_t{1} << p;
  }
  return mask;
}

namespace {
constexpr std::uint32_t kEnd = kNone;  // ends a region list
}  // namespace

// Unbounded cohesion: the lists of the regions' particles at the start of the step, in
// index order, linked through Node::regionNext from regionHead_.
void FastStepper::listRegions(std::uint32_t regions) {
  regionHead_.assign(regions, kEnd);
  regionTail_.assign(regions, kEnd);
  for (std::uint32_t i = 0; i < slot_.size(); ++i) {
    const std::uint32_t si = slot_[i];
    const std::uint32_t r = region_[i];
    if (regionHead_[r] == kEnd) {
      regionHead_[r] = si;
    } else {
      assert(node_[regionTail_[r]].index < i);
      node_[regionTail_[r]].regionNext = si;
    }
    regionTail_[r] = si;
  }
}

// S7 for the region `ri` of node si (being swept) and another region `rj`: one region,
// whose list of particles not yet swept is the sorted merge of both lists (i's list starts
// at si). The smaller region (by size) takes the larger's label; its particles not yet
// swept are relabelled (small into large: O(n log n) a step at worst), so a region test is
// one load; swept ones are found through regions_ at the end. Returns the label.
std::uint32_t FastStepper::mergeRegions(std::uint32_t si, std::uint32_t ri, std::uint32_t rj) {
  std::uint32_t a = node_[si].regionNext;
  std::uint32_t b = regionHead_[rj];
  const std::uint32_t to = regions_.joinRoots(ri, rj);
  for (std::uint32_t m = to == ri ? b : si; m != kEnd; m = node_[m].regionNext) node_[m].label = to;
  regionHead_[to] = si;
  std::uint32_t last = si;
  while (a != kEnd && b != kEnd) {
    assert(node_[last].index < std::min(node_[a].index, node_[b].index));  // lists ascend
    if (node_[a].index < node_[b].index) {
      node_[last].regionNext = a;
      last = a;
      a = node_[a].regionNext;
    } else {
      node_[last].regionNext = b;
      last = b;
      b = node_[b].regionNext;
    }
  }
  node_[last].regionNext = a != kEnd ? a : b;
  return to;
}

// Phase 1 with S8 at any distance (unbounded cohesion, version-1 paintings).
//
// What must be visited. Pair (i, j) does something only if i and j are in one region when
// it is visited (S8, at any distance) or if they are in different regions at D < d1 (S3).
// All other pairs are skipped; every pair that is visited runs exactly the reference's
// code on exactly the reference's operands, in the reference's order (i ascending, then j
// ascending), so positions and merges come out the same bits.
//
// Same-region pairs: each region keeps a list of its particles not yet swept (index ≥ i),
// in ascending order, linked through Node::regionNext. When i is swept, its region's list
// starts at i, and s = the first list entry after the last visited j. Any j between the
// last visited one and s is therefore in another region, and j == s is in i's region. A
// merge (S7) at (i, j) merges j's region's list into i's (a sorted-list merge, which stops
// as soon as one list runs out), after which s = the entry after j: later particles of
// j's old region are now visited as same-region pairs, as in the reference. Which region
// takes whose ID is irrelevant: only the partition affects the dynamics, and phase 3
// relabels canonically.
//
// Different-region pairs at D < d1: found with the sweep grid, by the argument written at
// localPairPhase (a j of another region not returned at q is beyond d1 while i stays
// within slack of q). A j that was in i's region when asked is left out of the
// candidates; it stays in i's region, so it is in the list and visited through s. When
// the next same-region particle s is only a few indices ahead, the particles in between
// are tested directly instead (D < d1 computed exactly as the reference does), which
// keeps long same-region runs, such as a contour line, from asking the grid after every
// move of i.
void FastStepper::unboundedPairPhase(Particles& water, const Params& params) {
  const PairConstants c(params, kSlackOfD1);
  const double alpha = c.alpha, d1 = c.d1, rest2 = c.rest2;
  const double reach = c.reach, slack2 = c.slack2;
  SweepGrid sweep = SweepGrid::overAll(*this, water, reach);
  const std::uint32_t n = sweep.n;
  bool inBounds = true;  // always, with one grid

  listRegions(sweep.regions);
  auto indexOf = [&](std::uint32_t slot) { return slot == kEnd ? n : node_[slot].index; };

  std::span<const std::uint64_t> cand;  // index << 32 | slot, by index
  for (std::uint32_t i = 0; i < n; ++i) {
    sweep.prefetch(i, reach);
    const std::uint32_t si = slot_[i];
    sweep.leave(si);
    std::uint32_t root = node_[si].label;
    Vec2& pi = node_[si].p;
    std::uint32_t s = node_[si].regionNext;  // next particle of i's region (its node)
    std::uint32_t sIndex = indexOf(s);       // and its index (n: none)
    std::uint32_t last = i;                  // the last j visited
    bool asked = false;                      // cand holds the grid's answer at q
    Vec2 q = pi;
    std::size_t k = 0;
    for (;;) {
      std::uint32_t j = sIndex, sj = s;
      if (asked && squaredDistance(pi, q) >= slack2) asked = false;
      if (!asked) {
        if (sIndex - last - 1 <= kDirectGap) {
          // Test the few particles before s directly; they are all of other regions.
          for (j = last + 1; j < sIndex; ++j) {
            sj = slot_[j];
            if (distance(pi, node_[sj].p) < d1) break;
          }
          if (j == sIndex) sj = s;
        } else {
          q = pi;
          cand = sweep.gather(
              last, q, reach, [&](const Node& no) { return no.label != root; }, 1, candidates_);
          asked = true;
          k = 0;
        }
      }
      if (asked) {
        while (k < cand.size() && (cand[k] >> 32) <= last) ++k;
        if (k < cand.size() && (cand[k] >> 32) < sIndex) {
          j = static_cast<std::uint32_t>(cand[k] >> 32);
          sj = static_cast<std::uint32_t>(cand[k]);
        }
      }
      if (j >= n) break;

      Node& nj = node_[sj];
      double d = distance(pi, nj.p);             // S1
      if (sj == s) {                             // S2: same region
        applySpring(pi, nj.p, d, rest2, alpha);  // S8: any distance
        sweep.moved(sj);
        s = nj.regionNext;
        sIndex = indexOf(s);
      } else if (d < d1) {                            // S3
        if (sweep.attract(pi, sj, d, c, inBounds)) {  // S4 to S6; S7
          root = mergeRegions(si, root, nj.label);
          s = nj.regionNext;
          sIndex = indexOf(s);
        }
      }
      last = j;
    }
    regionHead_[root] = node_[si].regionNext;  // i is swept: its region's list moves on
  }

  sweep.writeBack(water);
}

// Phase 3: each region split into its connected parts under d2, through a grid of cells
// at least d2 wide (a pair at computed D < d2 lies in neighbouring cells), labelled
// canonically as the reference labels them.
namespace {

// Phase 3's walk over its grid of entries (cells one after another, cellStart[c] ..
// cellStart[c + 1] being cell c's): rows y0 .. y1 - 1, each cell against itself and its
// four neighbours ahead (right, and the three below), so that each pair is seen once,
// calling visit(e, f, pa, pb) for every pair of entries of one region closer than d2
// (computed exactly as the reference does it; distance() is symmetric to the bit).
template <class Entries>
struct PartWalk {
  const GridShape& grid;
  const Entries& entries;
  const std::vector<std::uint32_t>& cellStart;
  double near2;  // a computed distance below d2 has its squared distance below this

  template <class Visit>
  void operator()(std::uint32_t y0, std::uint32_t y1, Visit visit) const {
    auto pair = [&](std::uint32_t e, std::uint32_t f) {
      const auto &a = entries[e], &b = entries[f];
      const Vec2 pa(a.x, a.y), pb(b.x, b.y);
      if (a.region != b.region || !(squaredDistance(pa, pb) < near2)) return;
      visit(e, f, pa, pb);
    };
    for (std::uint32_t y = y0; y < y1; ++y) {
      for (std::uint32_t x = 0; x < grid.w; ++x) {
        const std::uint32_t c = y * grid.w + x;
        const std::uint32_t begin = cellStart[c], end = cellStart[c + 1];
        for (std::uint32_t e = begin; e < end; ++e) {
          for (std::uint32_t f = e + 1; f < end; ++f) pair(e, f);
        }
        auto against = [&](std::uint32_t other) {
          for (std::uint32_t e = begin; e < end; ++e) {
            for (std::uint32_t f = cellStart[other]; f < cellStart[other + 1]; ++f) pair(e, f);
          }
        };
        if (x + 1 < grid.w) against(c + 1);
        if (y + 1 < grid.h) {
          if (x > 0) against(c + grid.w - 1);
          against(c + grid.w);
          if (x + 1 < grid.w) against(c + grid.w + 1);
        }
      }
    }
  }
};

// Bands of rows with about as many of the n entries each, one a lane: bands[l] is band
// l's first row, bands[lanes] the grid's height.
void bandsOfRows(const GridShape& grid, const std::vector<std::uint32_t>& cellStart, std::size_t n,
                 unsigned lanes, std::vector<std::uint32_t>& bands) {
  auto rowOfEntry = [&](std::size_t e) {  // the first row whose cells start at e or after
    std::uint32_t y = 0;
    while (y < grid.h && cellStart[y * grid.w] < e) ++y;
    return y;
  };
  bands.assign(lanes + 1, grid.h);
  bands[0] = 0;
  for (unsigned l = 1; l < lanes; ++l) bands[l] = rowOfEntry(n * l / lanes);
}

}  // namespace

void FastStepper::splitPhase(Particles& water, const Params& params) {
  const std::size_t n = water.size();
  if (n == 0) return;
  if (!tame(water)) {  // a brush may have painted far away: let the reference split
    referenceSplitPhase(water, params);
    return;
  }
  const double d2 = params.secondActionDistance;
  // A computed distance below d2 has a true one below d2·(1 + 1e-15): the pair is in
  // neighbouring cells, and its squared distance is below this.
  const double near2 = d2 * d2 * (1.0 + kRoundingGuard);
  const GridShape grid = shapeGrid(
      n, [&](std::size_t i) -> const Vec2& { return water.position[i]; }, d2 * 1.01,
      std::max(2.0 * static_cast<double>(n), 1024.0));
  const unsigned sorters = setUpLanes(n, lanesFor(n));
  fillCells([&](auto work) { onLanes(sorters, work); }, sorters, grid, n,
            [&](std::size_t i) -> const Vec2& { return water.position[i]; },
            [&](std::size_t i) { return water.region[i]; }, entries_, cellStart_, scratch_);

  // Every pair of one region closer than d2 joins two parts. The order of joins does not
  // change the parts, so cells are walked in memory order (PartWalk). With inks to bleed
  // or water drying, every such pair is listed instead, for the ink step (sim/ink.h),
  // which splits the regions itself.
  const PartWalk<std::vector<Entry>> walk{grid, entries_, cellStart_, near2};
  if (inkStepActs(water, params)) {
    pairList_.clear();  // BodyPairs: in the order found
    walk(0, grid.h, [&](std::uint32_t e, std::uint32_t f, const Vec2& pa, const Vec2& pb) {
      if (!(distance(pa, pb) < d2)) return;
      const std::uint32_t a = entries_[e].index, b = entries_[f].index;
      pairList_.push_back(std::uint64_t{std::min(a, b)} << 32 | std::max(a, b));
    });
    inkStep(water, params, pairList_);
    return;
  }
  // The parts, over the entries (cells' slots). On several lanes each walks a band of rows
  // with about as many entries, joining the pairs within it, and lists the pairs that reach
  // into the next band's first row, joined after: a lane's joins touch only its own slots.
  parts_.reset(n);
  const unsigned lanes = std::min(lanesFor(n), grid.h / 2);
  auto join = [&](std::uint32_t e, std::uint32_t f, const Vec2& pa, const Vec2& pb) {
    const std::uint32_t ra = parts_.find(e), rb = parts_.find(f);
    if (ra != rb && distance(pa, pb) < d2) parts_.joinRoots(ra, rb);
  };
  if (lanes < 2) {
    walk(0, grid.h, join);
  } else {
    bandsOfRows(grid, cellStart_, n, lanes, bandRows_);
    while (lanes_.size() < lanes) lanes_.push_back(std::make_unique<Lane>());
    onLanes(lanes, [&](unsigned l) {
      std::vector<std::uint64_t>& across = lanes_[l]->joins;
      across.clear();
      const std::uint32_t y1 = bandRows_[l + 1];
      const std::uint32_t end = y1 < grid.h ? cellStart_[y1 * grid.w] : cellStart_[grid.cells()];
      walk(bandRows_[l], y1, [&](std::uint32_t e, std::uint32_t f, const Vec2& pa, const Vec2& pb) {
        if (f < end) return join(e, f, pa, pb);
        if (distance(pa, pb) < d2) across.push_back(std::uint64_t{e} << 32 | f);
      });
    });
    for (unsigned l = 0; l < lanes; ++l) {
      for (std::uint64_t ef : lanes_[l]->joins)
        parts_.unite(static_cast<std::uint32_t>(ef >> 32), static_cast<std::uint32_t>(ef));
    }
  }
  for (std::uint32_t e = 0; e < n; ++e) water.region[entries_[e].index] = parts_.find(e);
  canonicalLabels(water.region, water.region, scratch_);
  assert(isCanonical(water.region));
}

}  // namespace wp
