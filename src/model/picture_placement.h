// A picture's place on the canvas, which seeding, the underlay's drawing and the document
// share (the simulation has no pictures).
#pragma once

#include "sim/painting.h"

#include <algorithm>

namespace wp {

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

}  // namespace wp
