#include "seed/skeleton.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstring>
#include <unordered_map>
#include <unordered_set>

namespace wp::seed {
namespace {

// The eight neighbours, clockwise from north (y grows downwards). Bit k of a neighbourhood
// code is set when neighbour k is line.
enum { kN, kNE, kE, kSE, kS, kSW, kW, kNW };

std::array<std::ptrdiff_t, 8> neighbourOffsets(int stride) {
  const std::ptrdiff_t s = stride;
  return {-s, -s + 1, 1, s + 1, s, s - 1, -1, -s - 1};
}

unsigned codeAt(const std::vector<std::uint8_t>& v, std::size_t p,
                const std::array<std::ptrdiff_t, 8>& off) {
  unsigned code = 0;
  for (int k = 0; k < 8; ++k) {
    // Bit 0 only: the thinning keeps bookkeeping in the bits above it.
    code |= (v[static_cast<std::size_t>(static_cast<std::ptrdiff_t>(p) + off[k])] & 1u) << k;
  }
  return code;
}

bool bit(unsigned code, int k) {
  return ((code >> k) & 1u) != 0;
}

// Zhang & Suen (1984): a pixel is removed when it has 2 to 6 neighbours, exactly one 0 -> 1
// transition around its neighbours, and (first sub-iteration) it lies on a south or east
// border or a north-west corner, (second) on a north or west border or a south-east corner.
// With Lü & Wang's (1986) amendment, 3 to 6 neighbours: a pixel with two is the tip of a line
// two pixels wide, which Zhang-Suen would eat away from its ends (at 15 px an em, the
// diagonal arms of a k vanished whole); kept, the line thins to one pixel and keeps its length.
struct ThinningTables {
  std::array<std::array<bool, 256>, 2> zhangSuen{};
  std::array<bool, 256> staircaseCorner{};

  ThinningTables() {
    for (unsigned c = 0; c < 256; ++c) {
      const int b = std::popcount(c);
      int transitions = 0;
      for (int k = 0; k < 8; ++k) transitions += !bit(c, k) && bit(c, (k + 1) % 8);
      const bool n = bit(c, kN), e = bit(c, kE), s = bit(c, kS), w = bit(c, kW);
      const bool base = b >= 3 && b <= 6 && transitions == 1;
      zhangSuen[0][c] = base && !(n && e && s) && !(e && s && w);
      zhangSuen[1][c] = base && !(n && e && w) && !(n && s && w);
      // Yokoi's connectivity number for 8-connected line: 1 exactly when removing the pixel
      // changes no topology (it is "simple"). x1..x8 = E, NE, N, NW, W, SW, S, SE.
      const std::array<bool, 9> x = {bit(c, kE),  bit(c, kNE), bit(c, kN),  bit(c, kNW), bit(c, kW),
                                     bit(c, kSW), bit(c, kS),  bit(c, kSE), bit(c, kE)};
      int yokoi = 0;
      for (int k = 0; k < 8; k += 2) yokoi += !x[k] - (!x[k] && !x[k + 1] && !x[k + 2]);
      // A simple pixel with a horizontal and a vertical neighbour only cuts the corner of a
      // staircase: without it the line is still connected, through the diagonal.
      staircaseCorner[c] = b >= 2 && yokoi == 1 && (e || w) && (n || s);
    }
  }
};

const ThinningTables& tables() {
  static const ThinningTables t;
  return t;
}

// Every line pixel, in raster order. Most of a drawing is ground: eight pixels of it are
// skipped at a time.
std::vector<std::size_t> linePixels(const Mask& m) {
  std::vector<std::size_t> out;
  for (int y = 0; y < m.height; ++y) {
    const std::size_t row = m.index(0, y);
    const std::uint8_t* v = m.value.data() + row;
    int x = 0;
    while (x < m.width) {
      std::uint64_t eight = 0;
      if (x + 8 <= m.width && (std::memcpy(&eight, v + x, 8), eight == 0)) {
        x += 8;
        continue;
      }
      if (v[x]) out.push_back(row + static_cast<std::size_t>(x));
      ++x;
    }
  }
  return out;
}

}  // namespace

void thinToCentreLines(Mask& mask) {
  if (mask.width <= 0 || mask.height <= 0) return;
  const auto off = neighbourOffsets(mask.stride);
  std::vector<std::uint8_t>& v = mask.value;
  const ThinningTables& t = tables();

  // Candidates: line pixels next to background. A pixel is examined again only while its
  // answer may change: after a neighbour was removed, or for the other sub-iteration's test.
  // So the work follows the eroding front, not the whole of every line, every pass.
  std::vector<std::size_t> candidates, next, removed, stable;
  for (const std::size_t p : linePixels(mask)) {
    if (codeAt(v, p, off) != 0xFF) candidates.push_back(p);
  }
  // Kept beside the line bit, in the mask's own bytes (one memory access, not two): bit 1
  // or 2 set = not removable by sub-iteration 0 or 1 as its neighbours stand; bit 3 =
  // queued for the next sub-iteration. Cleared again before the mask is handed on.
  std::vector<std::uint8_t>& state = v;
  constexpr std::uint8_t kLine = 1, kQueued = 8;
  auto stableBit = [](int sub) { return static_cast<std::uint8_t>(2u << sub); };
  int idle = 0;  // consecutive sub-iterations that removed nothing
  for (int sub = 0; idle < 2 && !candidates.empty(); sub ^= 1) {
    removed.clear();
    for (const std::size_t p : candidates) {
      if (!v[p]) continue;
      if (t.zhangSuen[sub][codeAt(v, p, off)]) {
        removed.push_back(p);
      } else {
        state[p] |= stableBit(sub);
      }
    }
    for (const std::size_t p : removed) v[p] = 0;  // all at once, as the method requires
    idle = removed.empty() ? idle + 1 : 0;
    next.clear();
    auto queue = [&](std::size_t p) {
      if (v[p] && !(state[p] & kQueued)) {
        state[p] |= kQueued;
        next.push_back(p);
      }
    };
    for (const std::size_t p : removed) {
      for (const std::ptrdiff_t o : off) {
        const auto q = static_cast<std::size_t>(static_cast<std::ptrdiff_t>(p) + o);
        state[q] &= kLine | kQueued;  // its neighbourhood changed: both answers are stale
        queue(q);
      }
    }
    for (const std::size_t p : candidates) {
      if (!(state[p] & stableBit(sub ^ 1)))
        queue(p);
      else if (v[p])
        stable.push_back(p);
    }
    for (const std::size_t p : next) state[p] &= static_cast<std::uint8_t>(~kQueued);
    candidates.swap(next);
  }
  // What is left of the lines: the stable pixels and the last candidates.
  std::vector<std::size_t>& border = stable;
  border.insert(border.end(), candidates.begin(), candidates.end());
  std::sort(border.begin(), border.end());
  border.erase(std::unique(border.begin(), border.end()), border.end());
  for (const std::size_t p : border) v[p] &= kLine;

  // Staircase corners, removed one at a time (each removal changes its neighbours' codes).
  for (bool changed = true; changed;) {
    changed = false;
    for (const std::size_t p : border) {
      if (v[p] && t.staircaseCorner[codeAt(v, p, off)]) {
        v[p] = 0;
        changed = true;
      }
    }
  }
}

namespace {

// A short branch whose direction out of its junction is within 30° of straight on from
// another branch's, where a longer branch leaves too, is a bar's arm (Tracer::pruneSpurs):
// cos 30°.
constexpr double kBarStraightness = 0.866;

struct Edge {
  std::vector<std::size_t> pixels;
  int node[2] = {-1, -1};  // the node at each end; -1 for none (a loop)
  bool closed = false;     // a loop without any junction
  bool alive = true;
};

double pixelLength(const std::vector<std::size_t>& px, int stride) {
  double length = 0;
  for (std::size_t i = 1; i < px.size(); ++i) {
    const std::size_t d = px[i] > px[i - 1] ? px[i] - px[i - 1] : px[i - 1] - px[i];
    length += (d == 1 || d == static_cast<std::size_t>(stride)) ? 1.0 : std::sqrt(2.0);
  }
  return length;
}

class Tracer {
 public:
  explicit Tracer(const Mask& m)
      : m_(m), off_(neighbourOffsets(m.stride)), mark_(m.value.size(), 0) {}

  std::vector<PixelLine> run(double spurLength, const std::vector<float>* reach) {
    findNodes();
    traceEdges();
    pruneSpurs(spurLength, reach);
    linkAtJunctions(spurLength);
    return chain();
  }

 private:
  int count(std::size_t p) const { return std::popcount(codeAt(m_.value, p, off_)); }
  std::size_t step(std::size_t p, int k) const {
    return static_cast<std::size_t>(static_cast<std::ptrdiff_t>(p) + off_[k]);
  }
  int nodeOf(std::size_t p) const {
    if (!(mark_[p] & kNode)) return -1;
    return node_.find(p)->second;
  }
  void setNode(std::size_t p, int id) {
    node_[p] = id;
    mark_[p] |= kNode;
  }
  Vec2 centre(std::size_t p) const {
    const int stride = m_.stride;
    return {static_cast<double>(static_cast<int>(p % static_cast<std::size_t>(stride)) - 1) + 0.5,
            static_cast<double>(static_cast<int>(p / static_cast<std::size_t>(stride)) - 1) + 0.5};
  }

  // Ends (one neighbour) are nodes of their own; junction pixels (three or more) that touch
  // are one node.
  void findNodes() {
    pixels_ = linePixels(m_);
    for (const std::size_t p : pixels_) {
      const int c = count(p);
      if (c == 1) {
        setNode(p, nodes_++);
      } else if (c >= 3 && nodeOf(p) < 0) {
        const int id = nodes_++;
        std::vector<std::size_t> stack = {p};
        setNode(p, id);
        while (!stack.empty()) {
          const std::size_t q = stack.back();
          stack.pop_back();
          for (int k = 0; k < 8; ++k) {
            const std::size_t r = step(q, k);
            if (m_.value[r] && count(r) >= 3 && nodeOf(r) < 0) {
              setNode(r, id);
              stack.push_back(r);
            }
          }
        }
      }
    }
  }

  // Every line between two nodes (or from a node back to itself), then the loops that have
  // none.
  void traceEdges() {
    for (const std::size_t start : pixels_) {  // in pixel order, so that results never vary
      const int id = nodeOf(start);
      if (id < 0) continue;
      for (int k = 0; k < 8; ++k) {
        const std::size_t q = step(start, k);
        if (!m_.value[q]) continue;
        const int other = nodeOf(q);
        if (other >= 0) {
          // Two nodes side by side (an end touching a junction, a two-pixel line).
          if (other != id && start < q) edges_.push_back({{start, q}, {id, other}});
          continue;
        }
        if (mark_[q] & kVisited) continue;
        Edge e = walkFromNode(start, q, id);
        // A two- or three-pixel hop from a junction back to itself is no line.
        if (e.node[1] == id && e.pixels.size() <= 4) continue;
        edges_.push_back(std::move(e));
      }
    }
    // What is left are loops without any junction or end: circles, closed outlines.
    for (const std::size_t p : pixels_) {
      if ((mark_[p] & kVisited) || nodeOf(p) >= 0) continue;
      edges_.push_back(walkLoop(p));
    }
  }

  // The line that leaves node `id` at `start` through `first`, walked to the node it ends
  // at (or to where it stops, a dead end the thinning left).
  Edge walkFromNode(std::size_t start, std::size_t first, int id) {
    Edge e;
    e.pixels = {start, first};
    e.node[0] = id;
    mark_[first] |= kVisited;
    std::size_t prev = start, cur = first;
    for (;;) {
      // A line pixel has two neighbours: the one we came from and the next. A node next to
      // it ends the walk.
      std::size_t next = 0;
      int found = 0;  // 1: a line pixel, 2: a node
      for (int j = 0; j < 8; ++j) {
        const std::size_t r = step(cur, j);
        if (!m_.value[r] || r == prev) continue;
        if (nodeOf(r) >= 0) {
          next = r;
          found = 2;
          break;
        }
        if (!found && !(mark_[r] & kVisited)) {
          next = r;
          found = 1;
        }
      }
      if (!found) return e;
      e.pixels.push_back(next);
      if (found == 2) {
        e.node[1] = nodeOf(next);
        return e;
      }
      mark_[next] |= kVisited;
      prev = cur;
      cur = next;
    }
  }

  // The loop through `p`, a pixel of no node: walked round until it comes back to `p`
  // (closed) or stops.
  Edge walkLoop(std::size_t p) {
    Edge e;
    e.pixels = {p};
    mark_[p] |= kVisited;
    std::size_t prev = p, cur = p;
    for (;;) {
      bool moved = false;
      for (int j = 0; j < 8; ++j) {
        const std::size_t r = step(cur, j);
        if (!m_.value[r] || r == prev) continue;
        if (r == p && e.pixels.size() >= 3) {
          e.closed = true;
          return e;
        }
        if (!(mark_[r] & kVisited) && nodeOf(r) < 0) {
          mark_[r] |= kVisited;
          e.pixels.push_back(r);
          prev = cur;
          cur = r;
          moved = true;
          break;
        }
      }
      if (!moved) return e;
    }
  }

  std::vector<int> degrees() const {
    std::vector<int> d(static_cast<std::size_t>(nodes_), 0);
    for (const Edge& e : edges_) {
      if (!e.alive) continue;
      for (const int n : e.node) {
        if (n >= 0) ++d[static_cast<std::size_t>(n)];
      }
    }
    return d;
  }

  // How far the ink goes on beyond a branch's free end, along the branch (the direction of
  // its last three pixels), to the first point on the paper: thinning stops a stroke's
  // centre line short of where it was drawn (a stroke two pixels wide loses its last
  // pixel), while a spur to a corner ends at the paper.
  double beyondTip(const Edge& e, bool tipAtBack, const std::vector<float>& reach,
                   double limit) const {
    const std::size_t n = e.pixels.size();
    const std::size_t k = std::min<std::size_t>(n - 1, 3);
    const Vec2 tip = centre(tipAtBack ? e.pixels[n - 1] : e.pixels[0]);
    const Vec2 d = tip - centre(tipAtBack ? e.pixels[n - 1 - k] : e.pixels[k]);
    if (d.norm() == 0) return 0;
    const Vec2 u = d.normalized();
    for (double t = 0.25; t <= limit; t += 0.25) {
      const Vec2 q = tip + t * u;
      const int x = static_cast<int>(std::floor(q.x())), y = static_cast<int>(std::floor(q.y()));
      // The frame of zeros stops the walk before it leaves the mask.
      if (reach[static_cast<std::size_t>(y + 1) * static_cast<std::size_t>(m_.stride) +
                static_cast<std::size_t>(x + 1)] <= 0)
        return t - 0.125;
    }
    return limit;
  }

  // A branch that ends freely at a junction is a thinning spur when it reaches no farther
  // than the line's own reach there: thinning a thick stroke leaves spurs from its centre
  // line to its corners, about √2 times the stroke's half width long, while a real branch
  // (the stem of a small d, the leg of a k) reaches beyond. With `reach` (each pixel's
  // distance to the paper), a spur is, with the ink beyond its tip, at most 1.5 times the
  // reach at its junction plus a pixel; where the branch is thinner than its junction (a
  // thin bar leaving a blot, the middle bar of a small 3), its own half width (the largest
  // reach along it, the junction pixel left out) plus half a pixel stands for the junction's,
  // since a spur is as thick as the stroke it leaves at first. Without `reach`, a spur is at
  // most spurLength long.
  // A short branch that goes on straight from one other branch across its junction (within
  // 30°, kBarStraightness), where a longer branch leaves the junction too, is never a spur:
  // the two arms of a bar through a stroke, such as the crossbar of a bold t, are hardly
  // longer than the stem is wide. A spur leaves the line it is a corner of at 45° or more (a
  // square end's two spurs, the one into an outer corner), or goes on straight from two
  // branches at once: the spur into the tip where two strokes meet at a sharp angle (the
  // middle of a w) halves that angle. A blot thinned to an X has no longer branch: its four
  // short ones are spurs.
  void pruneSpurs(double spurLength, const std::vector<float>* reach) {
    const std::vector<int> d = degrees();
    // Which branches are short enough to be spurs, by their length alone.
    std::vector<bool> isShort(edges_.size(), false);
    std::vector<int> junctionSide(edges_.size(), -1);  // the end at the junction
    for (std::size_t i = 0; i < edges_.size(); ++i) {
      const Edge& e = edges_[i];
      if (e.node[0] < 0 || e.node[1] < 0 || e.pixels.empty()) continue;
      const int d0 = d[static_cast<std::size_t>(e.node[0])],
                d1 = d[static_cast<std::size_t>(e.node[1])];
      if (!((d0 == 1 && d1 >= 3) || (d1 == 1 && d0 >= 3))) continue;
      junctionSide[i] = d0 >= 3 ? 0 : 1;
      double length = pixelLength(e.pixels, m_.stride), longest = spurLength;
      if (reach) {
        const double atJunction = (*reach)[d0 >= 3 ? e.pixels.front() : e.pixels.back()];
        // The branch's own half width: the largest reach along it, its junction pixel left
        // out.
        double own = 0;
        for (std::size_t q = 0; q + 1 < e.pixels.size(); ++q)
          own = std::max<double>(own, (*reach)[e.pixels[d0 >= 3 ? q + 1 : q]]);
        longest = 1.5 * std::min(atJunction, own + 0.5) + 1.0;
        const double beyond = beyondTip(e, d0 >= 3, *reach, longest);
        length += beyond;
      }
      isShort[i] = length <= longest;
    }
    const std::vector<std::vector<End>> at = endsAtNodes();
    // A bar's arm: at a junction that a longer branch also leaves (the stem the bar
    // crosses), it goes on straight from exactly one other branch.
    auto barArm = [&](std::size_t i) {
      const int side = junctionSide[i];
      const auto& ends = at[static_cast<std::size_t>(edges_[i].node[side])];
      const Vec2 out = direction(edges_[i], side, spurLength);
      int straight = 0;
      bool stem = false;
      for (const End& other : ends) {
        if (other.edge == i) continue;
        stem = stem || !isShort[other.edge];
        straight +=
            out.dot(direction(edges_[other.edge], other.side, spurLength)) < -kBarStraightness;
      }
      return stem && straight == 1;
    };
    for (std::size_t i = 0; i < edges_.size(); ++i)
      if (isShort[i] && !barArm(i)) edges_[i].alive = false;
  }

  // Where a branch leaves its node, looking a few pixels along it (the first pixels next
  // to a junction bend towards the other branches).
  Vec2 direction(const Edge& e, int side, double reach) const {
    const std::size_t n = e.pixels.size();
    const std::size_t k = std::min(n - 1, static_cast<std::size_t>(std::max(3.0, reach)));
    const std::size_t from = side == 0 ? 0 : n - 1, to = side == 0 ? k : n - 1 - k;
    const Vec2 d = centre(e.pixels[to]) - centre(e.pixels[from]);
    return d.norm() > 0 ? Vec2(d.normalized()) : Vec2(0, 0);
  }

  // The ends of the living edges at each node, in edge order.
  struct End {
    std::size_t edge;
    int side;
  };
  std::vector<std::vector<End>> endsAtNodes() const {
    std::vector<std::vector<End>> at(static_cast<std::size_t>(nodes_));
    for (std::size_t i = 0; i < edges_.size(); ++i) {
      if (!edges_[i].alive) continue;
      for (int s = 0; s < 2; ++s) {
        if (edges_[i].node[s] >= 0)
          at[static_cast<std::size_t>(edges_[i].node[s])].push_back({i, s});
      }
    }
    return at;
  }

  void linkAtJunctions(double reach) {
    const std::vector<std::vector<End>> at = endsAtNodes();
    link_.assign(edges_.size(), {{{-1, -1}, {-1, -1}}});
    for (const std::vector<End>& ends : at) {
      if (ends.size() < 2) continue;
      struct Pair {
        double cosine;
        std::size_t a, b;
      };
      std::vector<Pair> pairs;
      for (std::size_t a = 0; a < ends.size(); ++a) {
        for (std::size_t b = a + 1; b < ends.size(); ++b) {
          const Vec2 da = direction(edges_[ends[a].edge], ends[a].side, reach);
          const Vec2 db = direction(edges_[ends[b].edge], ends[b].side, reach);
          pairs.push_back({da.dot(db), a, b});
        }
      }
      std::sort(pairs.begin(), pairs.end(), [](const Pair& x, const Pair& y) {
        return x.cosine < y.cosine ||
               (x.cosine == y.cosine && (x.a < y.a || (x.a == y.a && x.b < y.b)));
      });
      std::vector<bool> taken(ends.size(), false);
      for (const Pair& p : pairs) {
        // Straight on (cos < -0.5: deflection under 60°), or the only way on at a bend.
        if (taken[p.a] || taken[p.b] || (p.cosine >= -0.5 && ends.size() != 2)) continue;
        taken[p.a] = taken[p.b] = true;
        const End& x = ends[p.a];
        const End& y = ends[p.b];
        link_[x.edge][static_cast<std::size_t>(x.side)] = {static_cast<int>(y.edge), y.side};
        link_[y.edge][static_cast<std::size_t>(y.side)] = {static_cast<int>(x.edge), x.side};
      }
    }
  }

  void append(PixelLine& line, const Edge& e, int fromSide) {
    auto add = [&](std::size_t p) {
      const Vec2 c = centre(p);
      if (line.points.empty() || line.points.back() != c) line.points.push_back(c);
    };
    if (fromSide == 0) {
      for (const std::size_t p : e.pixels) add(p);
    } else {
      for (auto it = e.pixels.rbegin(); it != e.pixels.rend(); ++it) add(*it);
    }
  }

  // Joins linked edges into lines. A line passes each junction at most once; where it would
  // come back (a figure eight), it ends and the rest becomes a line of its own.
  std::vector<PixelLine> chain() {
    std::vector<PixelLine> lines;
    std::vector<bool> used(edges_.size(), false);
    const std::vector<int> degree = degrees();
    auto freeAt = [&](const Edge& e, int side) {
      return e.node[side] >= 0 && degree[static_cast<std::size_t>(e.node[side])] == 1;
    };
    auto walk = [&](std::size_t first, int side) {
      PixelLine line;
      line.freeEnd[0] = freeAt(edges_[first], side);
      std::unordered_set<int> passed;
      std::size_t e = first;
      int s = side;
      for (;;) {
        used[e] = true;
        append(line, edges_[e], s);
        const int exit = 1 - s;
        const auto [ne, ns] = link_[e][static_cast<std::size_t>(exit)];
        line.freeEnd[1] = freeAt(edges_[e], exit);
        if (ne < 0) break;
        if (static_cast<std::size_t>(ne) == first && ns == side) {
          line.closed = true;
          if (line.points.size() > 1 && line.points.front() == line.points.back())
            line.points.pop_back();
          break;
        }
        const int node = edges_[e].node[exit];
        if (used[static_cast<std::size_t>(ne)] || passed.count(node)) break;
        passed.insert(node);
        e = static_cast<std::size_t>(ne);
        s = ns;
      }
      lines.push_back(std::move(line));
    };
    for (std::size_t i = 0; i < edges_.size(); ++i) {
      const Edge& e = edges_[i];
      if (!e.alive || used[i]) continue;
      if (e.closed || (e.node[0] < 0 && e.node[1] < 0)) {
        used[i] = true;
        PixelLine line;
        append(line, e, 0);
        line.closed = e.closed;
        lines.push_back(std::move(line));
        continue;
      }
      for (int s = 0; s < 2; ++s) {
        if (!used[i] && link_[i][static_cast<std::size_t>(s)].first < 0) walk(i, s);
      }
    }
    // Whatever is left is linked at both ends all the way round: loops through junctions.
    for (std::size_t i = 0; i < edges_.size(); ++i) {
      if (edges_[i].alive && !used[i]) walk(i, 0);
    }
    return lines;
  }

  const Mask& m_;
  std::array<std::ptrdiff_t, 8> off_;
  std::vector<std::size_t> pixels_;
  std::unordered_map<std::size_t, int> node_;
  // Per pixel: kNode when node_ holds it (no hash lookup for every pixel), kVisited once
  // an edge has passed it.
  static constexpr std::uint8_t kNode = 1, kVisited = 2;
  std::vector<std::uint8_t> mark_;
  int nodes_ = 0;
  std::vector<Edge> edges_;
  std::vector<std::array<std::pair<int, int>, 2>> link_;
};

}  // namespace

std::vector<PixelLine> traceCentreLines(const Mask& thinned, double spurLength,
                                        const std::vector<float>* reach) {
  if (thinned.width <= 0 || thinned.height <= 0) return {};
  return Tracer(thinned).run(spurLength, reach);
}

}  // namespace wp::seed
