// A painting: the canvas, the method's parameters and the water on it.
#pragma once

#include "sim/params.h"
#include "sim/particles.h"

#include <cstdint>

namespace wp {

struct Canvas {
  int width = 1280;
  int height = 800;
};

struct Painting {
  Canvas canvas;
  Params params;
  Particles water;
  std::uint64_t step = 0;  // steps simulated since the painting was made
};

}  // namespace wp
