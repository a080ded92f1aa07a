// A stable counting sort into buckets: what the fast stepper's grid (its cells) and the
// renderer's field (its strips of rows) both sort by. No allocation after the first call
// when `start` and `next` are kept between calls.
#pragma once

#include <cstddef>
#include <cstdint>
#include <numeric>
#include <vector>

namespace wp {

// Items 0 .. n-1 into `buckets` buckets: bucketOf(i) is item i's bucket (called twice per
// item, so it should be cheap), place(slot, i) puts item i at `slot`, items of one bucket in
// their order. Afterwards start[b] .. start[b + 1] are bucket b's slots; `next` is scratch.
template <class BucketOf, class Place>
void countingSort(std::size_t n, std::size_t buckets, BucketOf bucketOf, Place place,
                  std::vector<std::uint32_t>& start, std::vector<std::uint32_t>& next) {
  start.assign(buckets + 1, 0);
  for (std::size_t i = 0; i < n; ++i) ++start[bucketOf(i) + 1];
  std::partial_sum(start.begin(), start.end(), start.begin());
  next.assign(start.begin(), start.end() - 1);
  for (std::size_t i = 0; i < n; ++i) place(next[bucketOf(i)]++, i);
}

}  // namespace wp
