// Union-find with path halving and union by weight: the regions that S7 merges in phase 1
// (weighted by their particles) and the connected parts of phase 3 (one element each).
// The project's one union-find.
#pragma once

#include <cstddef>
#include <cstdint>
#include <numeric>
#include <utility>
#include <vector>

namespace wp {

class DisjointSets {
 public:
  DisjointSets() = default;
  explicit DisjointSets(std::size_t n) { reset(n); }

  // n sets of one element each, each of the given weight; the buffers keep their capacity.
  void reset(std::size_t n, std::uint32_t weight = 1) {
    parent_.resize(n);
    std::iota(parent_.begin(), parent_.end(), std::uint32_t{0});
    weight_.assign(n, weight);
  }
  // Root x stands for `more` things more (a region: its particles), which union by weight
  // compares.
  void addWeight(std::uint32_t x, std::uint32_t more) { weight_[x] += more; }

  std::uint32_t weight(std::uint32_t root) const { return weight_[root]; }

  std::uint32_t find(std::uint32_t x) {
    while (parent_[x] != x) {
      parent_[x] = parent_[parent_[x]];
      x = parent_[x];
    }
    return x;
  }

  // The same root, the path left as it is: only reads, so threads may ask at once.
  std::uint32_t root(std::uint32_t x) const {
    while (parent_[x] != x) x = parent_[x];
    return x;
  }

  // Joins the sets of two different roots, the lighter under the heavier (on a tie, b under
  // a); returns the root of the joined set.
  std::uint32_t joinRoots(std::uint32_t a, std::uint32_t b) {
    if (weight_[a] < weight_[b]) std::swap(a, b);
    parent_[b] = a;
    weight_[a] += weight_[b];
    return a;
  }

  void unite(std::uint32_t a, std::uint32_t b) {
    a = find(a);
    b = find(b);
    if (a != b) joinRoots(a, b);
  }

  std::size_t capacityBytes() const {
    return (parent_.capacity() + weight_.capacity()) * sizeof(std::uint32_t);
  }

 private:
  std::vector<std::uint32_t> parent_;
  std::vector<std::uint32_t> weight_;
};

}  // namespace wp
