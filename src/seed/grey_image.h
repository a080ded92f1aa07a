// Reading pictures for seeding as 8-bit grey, through the program's one picture reader
// (io/picture.h), which checks the header against the limits before any pixel is decoded.
#pragma once

#include "model/limits.h"

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace wp {

// Row-major 8-bit grey, 0 black to 255 white; pixel (x, y) covers [x, x+1) x [y, y+1).
struct GreyImage {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> pixels;  // width * height values

  std::uint8_t at(int x, int y) const {
    return pixels[static_cast<std::size_t>(y) * static_cast<std::size_t>(width) +
                  static_cast<std::size_t>(x)];
  }
};

// Decodes a picture held in memory. Colour becomes grey (Rec. 601 luma); transparent parts
// are laid over white, so a drawing on a transparent sheet reads as a drawing on paper.
// On failure returns false with one sentence in `error` and leaves `out` untouched: not an
// image, a damaged or truncated one, 0x0, or larger than the limits (model/limits.h).
bool decodeGreyImage(std::string_view bytes, GreyImage& out, std::string& error);

// The same for a file; messages start with the file's path.
bool loadGreyImage(const std::string& path, GreyImage& out, std::string& error);

}  // namespace wp
