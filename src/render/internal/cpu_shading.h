// The CPU shading backend (docs/rendering.md, "Two backends"): the water's field, its
// surface and the surface's optics worked out in vectorized loops (WaterField), and the
// shading uploaded into the texture the water pass reads. Owns no GL object. Internal to
// waterpaint_render.
#pragma once

#include "model/document.h"
#include "render/internal/frame_layout.h"
#include "render/internal/gl_shared.h"
#include "render/water_field.h"

#include <vector>

namespace wp {

class Tiles;

class CpuShading {
 public:
  // Stage, on the CPU: the water's height and slope (water_field.h), and with inks the
  // pigment field.
  void buildField(const FrameLayout& f, const std::vector<FieldSplat>& splats,
                  const std::vector<InkSplat>* inks);
  // The field built last, whose wet blocks the tiles are marked from.
  const WaterField& field() const { return field_; }
  // Stage, on the CPU: the surface's optics and shadow (WaterField::shade), on the blocks
  // water or its shadow may touch (Tiles::markBlocks).
  void shade(const Document& doc, const FrameLayout& f, const Tiles& tiles);
  // Stage: the shading into the surface texture the water pass reads.
  void upload(ShadedSurface& surface, const FrameLayout& f) const;

 private:
  WaterField field_;                // the surface, and its shading
  std::vector<BlockShade> blocks_;  // the field's blocks to shade
};

}  // namespace wp
