// The tiles (docs/architecture.md, "The renderer's passes"): the frame in 8x8 tiles of
// pixels, each marked with what may touch it (water, its shadow alone, nothing) from the
// field's wet blocks, listed as few large rectangles for the water pass, in one vertex
// array of their own; and from them the field's blocks the CPU backend shades. Internal
// to waterpaint_render.
#pragma once

#include "render/gl.h"
#include "render/internal/frame_layout.h"
#include "render/water_field.h"

#include <vector>

namespace wp {

// The screen is shaded in 8x8 tiles: those water may touch get the full shaders, those only
// its shadow reaches the shadow-only variants, the rest none (the sheet is copied in);
// where water is nearly everywhere, one pass over the whole frame (kSheetCopyShare). What
// may touch a tile is a BlockShade (water_field.h), as for the field's blocks under it.
constexpr int kTile = 8;
constexpr double kRectanglePixels = 200;
constexpr double kSheetCopyShare = 0.4;

// The lists of tile rectangles (two triangles each, corners in pixels), one after the
// other in one vertex array: the water pass's, wet and shaded.
enum TileList { kWetTiles, kShadedTiles, kTileLists };

// What the water pass draws: the lists, wet then shaded, one after the other.
struct TileRects {
  std::vector<float> vertices;
  GLint first[kTileLists] = {};
  GLsizei count[kTileLists] = {};
  // One rectangle over the whole framebuffer instead (in kWetTiles), water.frag's WHOLE_FRAME.
  bool wholeFrame = false;
};

class Tiles {
 public:
  Tiles();
  ~Tiles();
  Tiles(const Tiles&) = delete;
  Tiles& operator=(const Tiles&) = delete;

  // Stage, on the CPU: marks the tiles where water may show (from the field's wet blocks: one
  // tile of 8x8 pixels is one 4x4 block of field texels) and those where only its shadow may
  // (the shading reads the field's height `shift` texels away, bilinearly, and the water
  // pass reads the shaded surface bilinearly: a wet block within a texel or two of the tile
  // or of the tile shifted), and lists both kinds as rectangles in one vertex array; and the
  // field's blocks to shade, each kind grown by a field texel.
  void build(const WaterField& field, const FrameLayout& f);
  // The GPU backend's water pass: one rectangle over the whole frame (no tiles: the GPU
  // shades every pixel for little, and the CPU's work stays the same at any size).
  void coverWholeFrame(const FrameLayout& f);
  // Stage: the tiles' rectangles into the tile buffer, for the water pass.
  void upload();
  // Stage, on the CPU: the field's blocks to shade, from the tiles grown (build): a tile
  // of 8x8 pixels is one block of 4x4 field texels, shaded as the tile is marked; the blocks
  // just past the frame's edges as the tiles at its edges, since the water pass reads the
  // texels there bilinearly (a texel left unshaded there darkened the last pixels of water
  // running off the frame).
  void markBlocks(std::vector<BlockShade>& blocks, const FrameLayout& f) const;

  const TileRects& rects() const { return rects_; }
  GLuint vao() const { return vao_; }

 private:
  struct Run {  // a run of tiles [i0, i1) of one kind on a row, its rectangle from row j0
    int i0, i1;
    BlockShade kind;
    int j0;
  };
  void markKinds(const WaterField& field, const FrameLayout& f, int tw, int th);
  void growKinds(int tw, int th);
  void emit(const Run& r, int j1);
  void listRectangles(int tw, int th);
  void chooseWholeFrame(int tw, int th);
  void joinLists();

  std::vector<BlockShade> kind_;                 // what may touch each tile
  std::vector<BlockShade> rowKind_, grownKind_;  // the same grown by a field texel
  std::vector<float> lists_[kTileLists];
  std::vector<Run> openRuns_, nextRuns_;
  TileRects rects_;
  GLuint vao_ = 0, buffer_ = 0;
  GLsizeiptr capacity_ = 0;  // bytes
};

}  // namespace wp
