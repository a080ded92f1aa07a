// The composite (docs/architecture.md, "The renderer's passes"): the water pass, which
// puts the sheet and the shaded surface together into the frame, on the tiles or over the
// whole frame; the plain sheet colour instead when a shader failed; and the discs over all
// (the fallback's water, the debug view's particles). Internal to waterpaint_render.
#pragma once

#include "model/document.h"
#include "render/internal/frame_layout.h"
#include "render/internal/gl_shared.h"
#include "render/water_field.h"

#include <vector>

namespace wp {

class SheetCache;
class Tiles;

class Composite {
 public:
  Composite();
  ~Composite();
  Composite(const Composite&) = delete;
  Composite& operator=(const Composite&) = delete;

  // Stage: the water, and the shadow alone, at full resolution (water.frag) into `target`:
  // on the tiles, over the sheet copied in first, premultiplied, the framebuffer's alpha
  // left as it is; or all of it in one pass over the whole frame, the sheet read by the
  // shader. The sheet is seen through the water displaced by its tilt times its height
  // times `bend` pixels (at the full height).
  void drawWater(const SharedGl& shared, const ViewSettings& view, const FrameLayout& f,
                 const Tiles& tiles, const SheetCache& sheet, const ShadedSurface& surface,
                 GLuint target, float bend) const;
  // Stage, instead of the water's passes when a shader failed: the plain sheet colour.
  static void clearToSheet(GLuint target, const Rgb& sheet, int width, int height);
  // Stage, on the CPU: plain discs, the fallback's water (`splatsAsDiscs`: one per splat,
  // in the sheet colour tinted) and the debug view's particles (coloured by region).
  void buildDiscs(const FrameWater& water, const Document& doc, const SplatSizes& sizes,
                  bool splatsAsDiscs);
  // Stage: the discs, point sprites blended over the frame.
  void drawDiscs(const SharedGl& shared, const ViewSettings& view, int width, int height);

 private:
  struct Disc {
    float x, y, radius, r, g, b;
  };
  std::vector<Disc> discs_;
  GLuint vao_ = 0, buffer_ = 0;
  GLsizeiptr capacity_ = 0;  // bytes
};

}  // namespace wp
