// Deterministic scenes of water, at any size, for the benchmarks and the tests: the same
// numbers on every machine (their own random numbers, no <random> distributions).
#pragma once

#include "sim/brush.h"
#include "sim/params.h"
#include "sim/particles.h"

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

namespace wp {

enum class SceneKind {
  Scattered,  // drops laid at random, each its own region, mean spacing d2 (6 at defaults)
  Contour,    // closed outlines (circles, rectangles), spacing between d2 and d1
  Pool,       // a flooded rectangle: a jittered lattice L2 apart (3 at defaults), one body
              // within a step
};

const char* sceneName(SceneKind kind);
std::optional<SceneKind> parseSceneKind(std::string_view name);

// `n` particles, each in a region of its own (new water always is), in creation order:
// scattered at random; along each outline in turn; row by row for the pool.
Particles makeScene(SceneKind kind, std::size_t n, std::uint64_t seed = 1,
                    const Params& params = {});

// One step of a painting being laid: its brush samples, and a dropper's drop put down
// before it (empty: none).
struct LaidStep {
  std::vector<BrushSample> brushes;
  std::vector<Vec2> drop;
};

// A painting laid stroke by stroke on a `width` × `height` card, as an artist lays one:
// each step the `strokes` under way lay a paint sample a little further on (every other
// stroke mirrored about the card's middle, each of one ink or clear), and now and then one
// is a push, a needle's pull or an erase instead; every 25th step a drop of 20 to 80
// particles is set down. Merges are frequent, all over the card.
std::vector<LaidStep> laidPainting(double width, double height, int steps, std::uint64_t seed,
                                   int strokes = 3);

}  // namespace wp
