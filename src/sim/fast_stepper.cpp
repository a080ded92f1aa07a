#include "sim/fast_stepper.h"

#include "sim/counting_sort.h"
#include "sim/disjoint_sets.h"
#include "sim/ink.h"
#include "sim/reference_stepper.h"
#include "sim/spring.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>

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
  void forCellsNear(double qx, double qy, double r, Fn fn) const {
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
// (a counting sort); cellStart[c] .. cellStart[c + 1] are cell c's entries.
template <class PointOf, class RegionOf, class Entry>
void fillCells(const GridShape& grid, std::size_t n, PointOf point, RegionOf region,
               std::vector<Entry>& entries, std::vector<std::uint32_t>& cellStart,
               std::vector<std::uint32_t>& fill) {
  entries.resize(n);
  countingSort(
      n, static_cast<std::size_t>(grid.cells()),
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
         capacityBytes(pairList_) + tilt_.capacityBytes();
}

// Phase 1, S1–S8: which pairs must be visited depends on S8's range (Params::cohesion).
void FastStepper::pairPhase(Particles& water, const Params& params) {
  if (params.cohesion == Cohesion::Unbounded) {
    unboundedPairPhase(water, params);
  } else {
    localPairPhase(water, params);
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
struct FastStepper::SweepGrid {
  FastStepper& s;
  GridShape grid;
  std::uint32_t n;
  std::uint32_t regions = 0;  // at the start of the step, numbered densely (region_)

  // Nodes for `water` in cells at least kCellOfReach · reach wide; each node's label is its
  // region's dense number (region_), its regionNext kNone; regions_ the
  // union-find over the regions, each of them on its own.
  SweepGrid(FastStepper& stepper, const Particles& water, double reach)
      : s(stepper), n(static_cast<std::uint32_t>(water.size())) {
    grid = shapeGrid(
        n, [&](std::size_t i) -> const Vec2& { return water.position[i]; }, kCellOfReach* reach,
        std::max(2.0 * n, 1024.0));
    s.slot_.resize(n);
    countingSort(
        n, static_cast<std::size_t>(grid.cells()),
        [&](std::size_t i) { return grid.cell(water.position[i].x(), water.position[i].y()); },
        [&](std::uint32_t slot, std::size_t i) { s.slot_[i] = slot; }, s.cellStart_, s.scratch_);
    s.sweepCells_.resize(grid.cells());
    s.homeCell_.resize(n);
    for (std::uint32_t c = 0; c < grid.cells(); ++c) {
      s.sweepCells_[c] = {s.cellStart_[c], s.cellStart_[c + 1], kNone};
      for (std::uint32_t e = s.cellStart_[c]; e < s.cellStart_[c + 1]; ++e) s.homeCell_[e] = c;
    }
    regions = canonicalLabels(water.region, s.region_, s.scratch_);
    // The union-find over those regions, by size, through which S7 merges them.
    s.regions_.reset(regions, 0);
    for (std::uint32_t r : s.region_) s.regions_.addWeight(r, 1);
    s.node_.resize(n);
    for (std::uint32_t i = 0; i < n; ++i) {
      Node& nd = s.node_[s.slot_[i]];
      nd.p = water.position[i];
      nd.cell = grid.cell(nd.p.x(), nd.p.y());
      nd.index = i;
      nd.label = s.region_[i];
      nd.regionNext = kNone;
    }
    s.overflowNext_.resize(n);
    s.overflowPrev_.resize(n);
    assert(invariantsHold());
  }

  // What the sweep relies on, checked in debug builds (the sanitizer build runs them):
  // every node in its home cell, each cell's nodes in ascending index (so that swept
  // nodes lead it and SweepCell::first can pass them), every region label below
  // `regions`, and the regions' weights adding up to the particles.
  bool invariantsHold() const {
    for (std::uint32_t c = 0; c < grid.cells(); ++c) {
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
    return weight == n && s.cellStart_[grid.cells()] == n;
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
  // too few, and each is tested at its position of the moment).
  void moved(std::uint32_t j) {
    Node& nd = s.node_[j];
    const std::uint32_t c = grid.cell(nd.p.x(), nd.p.y());
    if (c != (nd.cell & ~kListed)) {
      if (nd.cell & kListed) unlink(j);
      nd.cell = c | kListed;
      link(j);
    }
  }
  // S4 to S6 for i (at pi) and node sj of another region, at distance d < d1: true when
  // they are to merge (S7), at once within L1 or after the spring of rest length L1 has
  // brought them closer than d2.
  bool attract(Vec2& pi, std::uint32_t sj, double d, const PairConstants& c) {
    if (d <= c.rest1) return true;                        // S4
    applySpring(pi, s.node_[sj].p, d, c.rest1, c.alpha);  // S5
    moved(sj);
    return distance(pi, s.node_[sj].p) < c.d2;  // S6
  }

  // Phase 1 is over: the nodes' positions and regions (through regions_) into `water`.
  void writeBack(Particles& water) {
    for (const Node& nd : s.node_) {
      water.position[nd.index] = nd.p;
      water.region[nd.index] = s.regions_.find(nd.label);
    }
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
  // (each reads only what the one before fetched): the node of i + 16; the cells around
  // i + 8; the nodes stored in the cells around i + 4. The box of cells is the query's
  // bounding box, which holds its disc.
  void prefetch(std::uint32_t i, double reach) const {
    if (i + 16 < n) __builtin_prefetch(&s.node_[s.slot_[i + 16]]);
    auto rows = [&](std::uint32_t ahead, auto fn) {
      if (i + ahead >= n) return;
      const Vec2& p = s.node_[s.slot_[i + ahead]].p;
      const std::uint32_t xa = grid.cx(p.x() - reach), xb = grid.cx(p.x() + reach);
      for (std::uint32_t y = grid.cy(p.y() - reach); y <= grid.cy(p.y() + reach); ++y)
        fn(y * grid.w + xa, y * grid.w + xb);
    };
    rows(8, [&](std::uint32_t a, std::uint32_t b) {
      __builtin_prefetch(&s.sweepCells_[a]);
      __builtin_prefetch(&s.sweepCells_[b]);
    });
    rows(4, [&](std::uint32_t a, std::uint32_t b) {
      const Node* from = s.node_.data() + s.sweepCells_[a].first;
      const Node* to = s.node_.data() + s.sweepCells_[b].end;
      for (const char* line = reinterpret_cast<const char*>(from);
           line < reinterpret_cast<const char*>(to); line += 64)
        __builtin_prefetch(line);
    });
  }

  // During a sweep: every particle j > last not yet swept that `wanted` accepts,
  // with |q − p_j|² < reach², as index << 32 | node, sorted by index (in s.candidates_,
  // which keeps the largest size it has needed). The test is written without branches
  // (each node is stored, and kept when it passes), as most nodes of dense water are
  // tested and many pass.
  template <class Wanted>
  std::span<const std::uint64_t> gather(std::uint32_t last, const Vec2& q, double reach,
                                        Wanted wanted) {
    const double reach2 = reach * reach;
    std::vector<std::uint64_t>& cand = s.candidates_;
    std::uint32_t count = 0;
    auto room = [&](std::size_t more) {
      if (cand.size() < count + more) cand.resize(std::max(2 * cand.size(), count + more));
    };
    auto offer = [&](std::uint32_t slot) {
      const Node& no = s.node_[slot];
      const bool keep = (no.index > last) & wanted(no) & (squaredDistance(q, no.p) < reach2);
      cand[count] = std::uint64_t{no.index} << 32 | slot;
      count += keep;
    };
    grid.forCellsNear(
        q.x(), q.y(), reach, [&](std::uint32_t y, std::uint32_t xa, std::uint32_t xb) {
          for (std::uint32_t c = y * grid.w + xa; c <= y * grid.w + xb; ++c) {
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
    std::vector<std::uint64_t>* from = &cand;
    return {from->data(), count};
  }
};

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
  const double alpha = c.alpha, d1 = c.d1, d2 = c.d2, rest2 = c.rest2;
  const double reach = c.reach, slack2 = c.slack2;
  const double farD1Squared = d1 * d1 * (1.0 + kRoundingGuard);
  SweepGrid sweep(*this, water, reach);
  const std::uint32_t n = sweep.n;
  auto anyRegion = [](const Node&) { return true; };

  // Candidates: index << 32 | node, sorted by index. A particle that has left the cell it
  // is stored in can be offered twice; the second offer has index ≤ last and is skipped.
  for (std::uint32_t i = 0; i < n; ++i) {
    sweep.prefetch(i, reach);
    const std::uint32_t si = slot_[i];
    sweep.leave(si);
    Vec2& pi = node_[si].p;
    Vec2 q = pi;
    std::uint32_t last = i;  // the last j visited
    std::span<const std::uint64_t> cand = sweep.gather(last, q, reach, anyRegion);
    // i's region: it changes only through a merge of i's own (S7 below).
    std::uint32_t ri = regions_.find(node_[si].label);
    std::size_t k = 0;
    for (;;) {
      // Checked before every visit and before the sweep ends: once i has moved slack or
      // more from q, ask again at its position, for the j after the last one visited.
      if (squaredDistance(pi, q) >= slack2) {
        q = pi;
        cand = sweep.gather(last, q, reach, anyRegion);
        k = 0;
      }
      if (k == cand.size()) break;
      const std::uint32_t j = static_cast<std::uint32_t>(cand[k] >> 32);
      const std::uint32_t sj = static_cast<std::uint32_t>(cand[k]);
      ++k;
      if (j <= last) continue;
      last = j;
      Node& nj = node_[sj];
      // Nothing for either kind of pair at D ≥ d1 (d2 < d1). A squared distance beyond
      // d1²(1 + guard) has a computed D ≥ d1 too, so its square root is not taken.
      if (!(squaredDistance(pi, nj.p) < farD1Squared)) continue;
      const double d = distance(pi, nj.p);  // S1
      if (!(d < d1)) continue;
      const std::uint32_t rj = regions_.find(nj.label);
      if (ri == rj) {  // S2: same region
        if (d < d2) {  // S8, within d2
          applySpring(pi, nj.p, d, rest2, alpha);
          sweep.moved(sj);
        }
      } else if (sweep.attract(pi, sj, d, c)) {  // S3 (d < d1) to S6; S7: union by size
        ri = regions_.joinRoots(ri, rj);
      }
    }
  }

  sweep.writeBack(water);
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
  SweepGrid sweep(*this, water, reach);
  const std::uint32_t n = sweep.n;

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
          cand = sweep.gather(last, q, reach, [&](const Node& no) { return no.label != root; });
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
      } else if (d < d1) {                  // S3
        if (sweep.attract(pi, sj, d, c)) {  // S4 to S6; S7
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
  fillCells(
      grid, n, [&](std::size_t i) -> const Vec2& { return water.position[i]; },
      [&](std::size_t i) { return water.region[i]; }, entries_, cellStart_, scratch_);

  // Every pair of one region closer than d2 joins two parts. The order of joins does not
  // change the parts, so cells are walked in memory order: each cell against itself and
  // its four neighbours ahead (right, and the three below), so each pair is seen once.
  // With inks to bleed or water drying, every such pair is listed instead, for the ink
  // step (sim/ink.h), which splits the regions itself.
  const bool ink = inkStepActs(water, params);
  parts_.reset(ink ? 0 : n);
  pairList_.clear();  // BodyPairs: in the order found
  // Each cell against itself and its four neighbours ahead, calling visit(a, b) for every
  // pair of one region closer than d2 (computed exactly as the reference does it;
  // distance() is symmetric to the bit).
  auto walk = [&](auto visit) {
    auto pair = [&](const Entry& a, const Entry& b) {
      const Vec2 pa(a.x, a.y), pb(b.x, b.y);
      if (a.region != b.region || !(squaredDistance(pa, pb) < near2)) return;
      visit(a, b, pa, pb);
    };
    for (std::uint32_t y = 0; y < grid.h; ++y) {
      for (std::uint32_t x = 0; x < grid.w; ++x) {
        const std::uint32_t c = y * grid.w + x;
        const std::uint32_t begin = cellStart_[c], end = cellStart_[c + 1];
        for (std::uint32_t e = begin; e < end; ++e) {
          for (std::uint32_t f = e + 1; f < end; ++f) pair(entries_[e], entries_[f]);
        }
        auto against = [&](std::uint32_t other) {
          for (std::uint32_t e = begin; e < end; ++e) {
            for (std::uint32_t f = cellStart_[other]; f < cellStart_[other + 1]; ++f) {
              pair(entries_[e], entries_[f]);
            }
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
  };
  if (ink) {
    walk([&](const Entry& a, const Entry& b, const Vec2& pa, const Vec2& pb) {
      if (!(distance(pa, pb) < d2)) return;
      const std::uint32_t lo = std::min(a.index, b.index), hi = std::max(a.index, b.index);
      pairList_.push_back(std::uint64_t{lo} << 32 | hi);
    });
  } else {
    walk([&](const Entry& a, const Entry& b, const Vec2& pa, const Vec2& pb) {
      const std::uint32_t ra = parts_.find(a.index), rb = parts_.find(b.index);
      if (ra != rb && distance(pa, pb) < d2) parts_.joinRoots(ra, rb);
    });
  }
  if (ink) {
    inkStep(water, params, pairList_);
    return;
  }
  for (std::uint32_t i = 0; i < n; ++i) water.region[i] = parts_.find(i);
  canonicalLabels(water.region, water.region, scratch_);
  assert(isCanonical(water.region));
}

}  // namespace wp
