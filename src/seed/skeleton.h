// Centre lines of a drawing: thinning a binary mask to one-pixel lines (Zhang–Suen) and
// tracing those into polylines. Internal to the seed library; plain C++, no OpenCV, so that
// each stage can be tested on hand-made masks.
#pragma once

#include "sim/particles.h"

#include <array>
#include <cstdint>
#include <vector>

namespace wp::seed {

// A binary mask (0 or 1) with a frame of zeros one pixel wide, so that every pixel of the
// picture has eight neighbours and no stage needs a bounds check.
struct Mask {
  int width = 0;  // the picture's size, without the frame
  int height = 0;
  int stride = 0;  // width + 2
  std::vector<std::uint8_t> value;

  Mask() = default;
  Mask(int w, int h)
      : width(w),
        height(h),
        stride(w + 2),
        value(static_cast<std::size_t>(w + 2) * static_cast<std::size_t>(h + 2), 0) {}
  std::size_t index(int x, int y) const {
    return static_cast<std::size_t>(y + 1) * static_cast<std::size_t>(stride) +
           static_cast<std::size_t>(x + 1);
  }
  std::uint8_t& at(int x, int y) { return value[index(x, y)]; }
};

// Thins every line to its one-pixel centre line, keeping the topology (a loop stays a loop,
// a line keeps its ends, a line two pixels wide keeps its length). Zhang–Suen thinning with
// Lü–Wang's amendment (a pixel needs three neighbours to go), then pixels that only cut a corner of
// a staircase are removed, so that a line pixel has exactly two neighbours, an end one, and only a
// junction three or more. Only pixels next to background are ever examined, so the cost follows the
// amount of line, not the size of the picture.
void thinToCentreLines(Mask& mask);

// A traced centre line: pixel centres in picture coordinates (pixel (x, y) has its centre
// at (x + 0.5, y + 0.5)), about one pixel apart.
struct PixelLine {
  std::vector<Vec2> points;
  bool closed = false;  // a loop: the last point joins the first
  // Whether the first / last point is where a stroke ends freely (not at a junction).
  std::array<bool, 2> freeEnd = {false, false};
};

// Traces a thinned mask into lines. Branches that end freely at a junction and are no
// longer than thinning leaves at the corners of thick strokes are dropped: with `reach`
// (per mask pixel, as Mask::value, the drawn line's distance to the paper there), those
// that, with the ink beyond their tip, reach up to 1.5 times the reach at their junction
// plus a pixel (for a branch thinner than its junction, its own half width plus half a pixel
// instead of the junction's); without it, those up to `spurLength`. At a junction the branches that
// continue each other most straightly (deflection under 60°) are joined into one line, so that a
// drawn stroke crossing another stays one line; `spurLength` is also how far along a branch its
// direction is judged.
std::vector<PixelLine> traceCentreLines(const Mask& thinned, double spurLength,
                                        const std::vector<float>* reach = nullptr);

}  // namespace wp::seed
