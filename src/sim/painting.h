// A painting: the canvas, the method's parameters and the water on it.
#pragma once

#include "sim/params.h"
#include "sim/particles.h"

#include <algorithm>
#include <cstdint>

namespace wp {

struct Canvas {
  int width = 1280;
  int height = 800;
};

// Where a picture (a contour image, an underlay) lies on the canvas: canvas units per
// picture pixel, and the canvas position of the picture's top-left corner.
struct PicturePlacement {
  double scale = 1.0;
  Vec2 offset = Vec2(0, 0);
};

// The whole picture fitted into the canvas, keeping its aspect ratio, centred.
inline PicturePlacement fitPicture(const Canvas& canvas, int width, int height) {
  PicturePlacement p;
  p.scale = std::min(static_cast<double>(canvas.width) / width,
                     static_cast<double>(canvas.height) / height);
  p.offset = Vec2((canvas.width - p.scale * width) / 2, (canvas.height - p.scale * height) / 2);
  return p;
}

struct Painting {
  Canvas canvas;
  Params params;
  Particles water;
  std::uint64_t step = 0;  // steps simulated since the painting was made
};

}  // namespace wp
