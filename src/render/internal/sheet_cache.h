// The sheet cache (docs/architecture.md, "The renderer's passes"): the sheet (colour,
// grain, underlay, stain) drawn for the view into a texture of the frame's size, and kept:
// drawn again only when what it shows changes, and for a pan of whole pixels moved, with
// only the strips it uncovers drawn. The water pass copies it in or reads it. Internal to
// waterpaint_render.
#pragma once

#include "io/picture.h"
#include "model/document.h"
#include "model/picture_placement.h"
#include "render/internal/frame_layout.h"
#include "render/internal/gl_shared.h"
#include "render/water_renderer.h"

#include <cstddef>
#include <string>

namespace wp {

class StainLayer;

class SheetCache {
 public:
  SheetCache();
  ~SheetCache();
  SheetCache(const SheetCache&) = delete;
  SheetCache& operator=(const SheetCache&) = delete;

  // The underlay's texture from its pixels (RGBA), mipmapped; shown from the next sheet drawn.
  void showUnderlay(const Picture& picture);
  // No underlay (none is set, or it failed); the sheet is drawn again only by redraw().
  void dropUnderlay() { underlay_.shown = false; }
  bool hasUnderlay() const { return underlay_.shown; }
  // Draws the sheet whole at the next frame (what it shows changed outside its key).
  void redraw() { drawn_.key.clear(); }

  // Stage: the sheet for this view into the kept sheet texture, unless what it shows is
  // unchanged since the last frame; when only the view's centre moved, by whole pixels (as
  // while the painting is dragged), the sheet drawn already is moved and only the strips it
  // uncovers are drawn (shiftSheet): on llvmpipe at 1280x800 the sheet drawn whole costs
  // about 6 ms (the grain, read at every pixel). With a stain, its absorbance is worked out
  // for this view first (StainLayer::draw), whenever the sheet is drawn, whole or in strips.
  void draw(const SharedGl& shared, StainLayer& stain, const Document& doc, const FrameLayout& f,
            const SplatSizes& sizes, Shading shading);

  // The sheet as drawn, for the water pass.
  const RenderTarget& sheet() const { return sheet_; }
  // How many pixels of the sheet the last frame drew (WaterRenderer::sheetPixelsDrawn).
  std::size_t pixelsDrawn() const { return pixelsDrawn_; }
  void clearPixelsDrawn() { pixelsDrawn_ = 0; }

 private:
  struct Underlay {
    GLuint texture = 0;
    bool shown = false;
    int width = 1, height = 1;  // pixels
  };
  // What the sheet texture shows now: all that the sheet shows but the view's centre (key),
  // and that centre.
  struct Drawn {
    std::string key;
    int width = 0, height = 0;
    double centerX = 0, centerY = 0;  // the view's centre it shows
    double anchorX = 0, anchorY = 0;  // the centre it was last drawn whole for
    int shiftX = 0, shiftY = 0;       // pixels moved since (GL's axes, y up)
    bool panned = false;              // moved since, keeping pixels drawn before
  };
  std::string keyOf(const Document& doc, const PicturePlacement& placed, int width, int height,
                    const StainLayer& stain) const;
  bool wholePixelPan(const ViewSettings& view, int& sx, int& sy) const;
  void shiftSheet(const SharedGl& shared, const StainLayer& stain, const Document& doc,
                  const PicturePlacement& placed, int sx, int sy);
  void drawWhole(const SharedGl& shared, const StainLayer& stain, const Document& doc,
                 const PicturePlacement& placed, const std::string& key, int width, int height);
  void drawSheet(const SharedGl& shared, const StainLayer& stain, const Document& doc,
                 const PicturePlacement& placed, int width, int height) const;

  GLuint grainTexture_ = 0;
  Underlay underlay_;
  RenderTarget sheet_;
  RenderTarget spare_;  // where a panned sheet is put together, then swapped with sheet_
  Drawn drawn_;
  std::size_t pixelsDrawn_ = 0;  // by the last frame
};

}  // namespace wp
