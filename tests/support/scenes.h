// Deterministic scenes of water, at any size, for the benchmarks and the tests: the same
// numbers on every machine (their own random numbers, no <random> distributions).
#pragma once

#include "sim/params.h"
#include "sim/particles.h"

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string_view>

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

}  // namespace wp
