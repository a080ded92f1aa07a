// A stable counting sort into buckets: what the fast stepper's grids (their cells) and the
// renderer's field (its strips of rows) sort by, on one thread or shared between several.
// No allocation after the first call when `start` and `next` are kept between calls.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace wp {

// Lane l's share of n items split in order between `lanes` lanes: items first .. end − 1.
struct LaneItems {
  std::size_t first, end;
};
inline LaneItems itemsOfLane(std::size_t n, unsigned l, unsigned lanes) {
  return {n * l / lanes, n * (l + 1) / lanes};
}

// Items 0 .. n-1 into `buckets` buckets, shared between `lanes` lanes: forLanes(work) calls
// work(l) for every lane l < lanes, at once or one after another, and returns when all are
// done. bucketOf(i) is item i's bucket (called twice per item, so it should be cheap),
// place(slot, i) puts item i at `slot`, items of one bucket in their order: lane l counts
// and places the items n·l/lanes .. n·(l + 1)/lanes − 1, whose slots in a bucket follow
// those of the lanes before it. Afterwards start[b] .. start[b + 1] are bucket b's slots;
// `next` is scratch (lanes × buckets).
template <class ForLanes, class BucketOf, class Place>
void countingSortOnLanes(ForLanes forLanes, unsigned lanes, std::size_t n, std::size_t buckets,
                         BucketOf bucketOf, Place place, std::vector<std::uint32_t>& start,
                         std::vector<std::uint32_t>& next) {
  // next: each lane's counts (then fill points), and after them where each lane's share of
  // the buckets starts numbering its slots. Each lane clears its own counts.
  next.resize(lanes * buckets + lanes + 1);
  std::uint32_t* shareStart = next.data() + lanes * buckets;
  forLanes([&](unsigned l) {
    std::uint32_t* count = next.data() + l * buckets;
    std::fill(count, count + buckets, 0u);
    // Bounds read once: place's stores could alias what they are computed from.
    const LaneItems items = itemsOfLane(n, l, lanes);
    for (std::size_t i = items.first; i < items.end; ++i) ++count[bucketOf(i)];
  });
  start.resize(buckets + 1);
  // Numbers the slots of buckets first .. end − 1 from `slot` on, bucket after bucket and
  // lane after lane within a bucket. The lanes and buckets are copies: the stores could
  // alias what a reference to them reads.
  auto number = [&start, &next, lanes, buckets](std::size_t first, std::size_t end,
                                                std::uint32_t slot) {
    std::uint32_t* const begins = start.data();
    std::uint32_t* const counts = next.data();
    for (std::size_t b = first; b < end; ++b) {
      begins[b] = slot;
      for (unsigned l = 0; l < lanes; ++l) {
        const std::uint32_t count = counts[l * buckets + b];
        counts[l * buckets + b] = slot;
        slot += count;
      }
    }
  };
  if (lanes == 1) {
    number(0, buckets, 0);
  } else {  // each lane numbers a share of the buckets, after the items of those before
    forLanes([&](unsigned l) {
      const LaneItems share = itemsOfLane(buckets, l, lanes);
      std::uint32_t items = 0;
      for (unsigned k = 0; k < lanes; ++k) {
        const std::uint32_t* count = next.data() + k * buckets;
        for (std::size_t b = share.first; b < share.end; ++b) items += count[b];
      }
      shareStart[l + 1] = items;
    });
    shareStart[0] = 0;
    for (unsigned l = 0; l < lanes; ++l) shareStart[l + 1] += shareStart[l];
    forLanes([&](unsigned l) {
      const LaneItems share = itemsOfLane(buckets, l, lanes);
      number(share.first, share.end, shareStart[l]);
    });
  }
  start[buckets] = static_cast<std::uint32_t>(n);
  forLanes([&](unsigned l) {
    std::uint32_t* at = next.data() + l * buckets;
    const LaneItems items = itemsOfLane(n, l, lanes);
    for (std::size_t i = items.first; i < items.end; ++i) place(at[bucketOf(i)]++, i);
  });
}

// The same on this thread alone.
template <class BucketOf, class Place>
void countingSort(std::size_t n, std::size_t buckets, BucketOf bucketOf, Place place,
                  std::vector<std::uint32_t>& start, std::vector<std::uint32_t>& next) {
  countingSortOnLanes([](auto work) { work(0u); }, 1, n, buckets, bucketOf, place, start, next);
}

}  // namespace wp
