#include "render/internal/tiles.h"

#include "render/internal/gl_shared.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <iterator>
#include <utility>

namespace wp {

Tiles::Tiles() {
  glGenVertexArrays(1, &vao_);
  glGenBuffers(1, &buffer_);
  glBindVertexArray(vao_);
  glBindBuffer(GL_ARRAY_BUFFER, buffer_);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 2 * sizeof(float), nullptr);
  glBindVertexArray(0);
  glBindBuffer(GL_ARRAY_BUFFER, 0);
}

Tiles::~Tiles() {
  glDeleteBuffers(1, &buffer_);
  glDeleteVertexArrays(1, &vao_);
}

void Tiles::build(const WaterField& field, const FrameLayout& f) {
  static_assert(kTile == 4 * kFieldDownscale, "a tile is one block of the field");
  const int tw = (f.width + kTile - 1) / kTile, th = (f.height + kTile - 1) / kTile;
  markKinds(field, f, tw, th);
  growKinds(tw, th);
  listRectangles(tw, th);
  chooseWholeFrame(tw, th);
  joinLists();
}

// What may touch each tile: water where the tile's own block is wet, its shadow alone where
// a wet block lies within the reads of the shading and of the water pass.
void Tiles::markKinds(const WaterField& field, const FrameLayout& f, int tw, int th) {
  const int margin = f.margin;
  const float shiftX = f.shiftX, shiftY = f.shiftY;
  kind_.assign(static_cast<std::size_t>(tw) * th, BlockShade::None);
  const int bw = field.width() / 4, bh = field.height() / 4;
  const std::vector<std::uint8_t>& wet = field.wetBlocks();
  auto blockOf = [](float texel, int blocks) {
    return std::clamp(static_cast<int>(std::floor(texel / 4)), 0, blocks - 1);
  };
  for (int j = 0; j < th; ++j) {
    // Texel rows bottom-up: the tile's block row, and the blocks its shadow reads.
    const int rowBottom = field.height() - margin - 4 * (j + 1);
    const int by = rowBottom / 4;
    const int sy0 = blockOf(static_cast<float>(rowBottom) - 2 + std::min(0.0f, shiftY), bh);
    const int sy1 = blockOf(static_cast<float>(rowBottom) + 6 + std::max(0.0f, shiftY), bh);
    BlockShade* row = kind_.data() + static_cast<std::size_t>(j) * tw;
    for (int i = 0; i < tw; ++i) {
      const int columnLeft = margin + 4 * i;
      const int bx = columnLeft / 4;
      if (wet[static_cast<std::size_t>(by) * bw + bx]) {
        row[i] = BlockShade::Water;
        continue;
      }
      const int sx0 = blockOf(static_cast<float>(columnLeft) - 2 + std::min(0.0f, shiftX), bw);
      const int sx1 = blockOf(static_cast<float>(columnLeft) + 6 + std::max(0.0f, shiftX), bw);
      for (int y = sy0; y <= sy1 && row[i] == BlockShade::None; ++y)
        for (int x = sx0; x <= sx1; ++x)
          if (wet[static_cast<std::size_t>(y) * bw + x]) {
            row[i] = BlockShade::ShadowOnly;
            break;
          }
    }
  }
}

// The blocks to shade: each kind grown by a field texel (in whole tiles), wet over
// shaded, for the water pass's bilinear reads. Separable: along rows, then columns.
void Tiles::growKinds(int tw, int th) {
  const int grow = 1;
  rowKind_.resize(kind_.size());
  grownKind_.resize(kind_.size());
  for (int j = 0; j < th; ++j) {
    const BlockShade* in = kind_.data() + static_cast<std::size_t>(j) * tw;
    BlockShade* row = rowKind_.data() + static_cast<std::size_t>(j) * tw;
    for (int i = 0; i < tw; ++i) {
      BlockShade k = BlockShade::None;
      for (int d = std::max(0, i - grow); d <= std::min(tw - 1, i + grow); ++d)
        k = std::max(k, in[d]);
      row[i] = k;
    }
  }
  for (int j = 0; j < th; ++j) {
    BlockShade* row = grownKind_.data() + static_cast<std::size_t>(j) * tw;
    std::fill_n(row, tw, BlockShade::None);
    for (int d = std::max(0, j - grow); d <= std::min(th - 1, j + grow); ++d) {
      const BlockShade* in = rowKind_.data() + static_cast<std::size_t>(d) * tw;
      for (int i = 0; i < tw; ++i) row[i] = std::max(row[i], in[i]);
    }
  }
}

// A run's rectangle, rows [r.j0, j1), as two triangles (x, y of each corner, in pixels,
// y down) into its list: wet, then shaded.
void Tiles::emit(const Run& r, int j1) {
  const float x0 = static_cast<float>(r.i0 * kTile), x1 = static_cast<float>(r.i1 * kTile);
  const float y0 = static_cast<float>(r.j0 * kTile), y1 = static_cast<float>(j1 * kTile);
  const float v[] = {x0, y0, x1, y0, x0, y1, x0, y1, x1, y0, x1, y1};
  std::vector<float>& list = lists_[r.kind == BlockShade::Water ? kWetTiles : kShadedTiles];
  list.insert(list.end(), std::begin(v), std::end(v));
}

// Rectangles of tiles of one kind, each drawn as two triangles: runs along each row, a run
// carried down while the rows below it have the same run. On a CPU rasterizer each
// primitive costs about as much as shading a few hundred pixels (kRectanglePixels), so few
// and large ones are what is cheap; Mesa's llvmpipe shades an axis-aligned pair of
// triangles as one rectangle, without going over the diagonal twice.
void Tiles::listRectangles(int tw, int th) {
  for (std::vector<float>& list : lists_) list.clear();
  std::vector<Run>& open = openRuns_;
  std::vector<Run>& next = nextRuns_;
  open.clear();
  for (int j = 0; j <= th; ++j) {
    next.clear();
    const BlockShade* row = j < th ? kind_.data() + static_cast<std::size_t>(j) * tw : nullptr;
    for (int i = 0; row && i < tw;) {
      const BlockShade kind = row[i];
      int end = i + 1;
      while (end < tw && row[end] == kind) ++end;
      if (kind != BlockShade::None) next.push_back({i, end, kind, j});
      i = end;
    }
    // Runs that match one above carry its rectangle on; the others above end here.
    std::size_t a = 0;
    for (Run& r : next) {
      while (a < open.size() && open[a].i0 < r.i0) emit(open[a++], j);
      if (a < open.size() && open[a].i0 == r.i0 && open[a].i1 == r.i1 && open[a].kind == r.kind)
        r.j0 = open[a++].j0;
    }
    while (a < open.size()) emit(open[a++], j);
    std::swap(open, next);
  }
}

// Where water or shadow is nearly everywhere (drops all over the sheet), one rectangle
// over the whole framebuffer costs less than many: on llvmpipe a rectangle costs about
// what shading kRectanglePixels pixels does, and a shadow-only pixel half a wet one.
// Tiles also need the sheet copied in first, which one pass over the whole frame reads
// itself: a copy into a window costs llvmpipe about kSheetCopyShare of such a pass (into
// a framebuffer object of our own format, less: a plain memory copy).
void Tiles::chooseWholeFrame(int tw, int th) {
  double cost = kSheetCopyShare * static_cast<double>(tw) * kTile * th * kTile;
  for (int k : {kWetTiles, kShadedTiles}) {
    const std::vector<float>& v = lists_[k];
    for (std::size_t i = 0; i + 12 <= v.size(); i += 12)
      cost += (k == kWetTiles ? 1.0 : 0.5) * (v[i + 2] - v[i]) * (v[i + 5] - v[i + 1]) +
              kRectanglePixels;
  }
  rects_.wholeFrame = cost > static_cast<double>(tw) * kTile * th * kTile;
  // The shading keeps its blocks either way: in one pass over the whole frame, the texels
  // between them are read too, and hold the light of a sheet without shadow.
  if (rects_.wholeFrame) {
    lists_[kWetTiles].clear();
    lists_[kShadedTiles].clear();
    emit(Run{0, tw, BlockShade::Water, 0}, th);
  }
}

// One array: wet, then shaded.
void Tiles::joinLists() {
  rects_.vertices.clear();
  for (int k = 0; k < kTileLists; ++k) {
    rects_.first[k] = static_cast<GLint>(rects_.vertices.size() / 2);
    rects_.count[k] = static_cast<GLsizei>(lists_[k].size() / 2);
    rects_.vertices.insert(rects_.vertices.end(), lists_[k].begin(), lists_[k].end());
  }
}

void Tiles::coverWholeFrame(const FrameLayout& f) {
  const float w = static_cast<float>(f.width), h = static_cast<float>(f.height);
  rects_.vertices.assign({0, 0, w, 0, 0, h, 0, h, w, 0, w, h});
  rects_.first[kWetTiles] = 0;
  rects_.count[kWetTiles] = 6;
  rects_.first[kShadedTiles] = 6;
  rects_.count[kShadedTiles] = 0;
  rects_.wholeFrame = true;
}

void Tiles::upload() {
  glBindVertexArray(vao_);
  glBindBuffer(GL_ARRAY_BUFFER, buffer_);
  wp::upload(capacity_, rects_.vertices.data(),
             static_cast<GLsizeiptr>(rects_.vertices.size() * sizeof(float)));
}

void Tiles::markBlocks(std::vector<BlockShade>& blocks, const FrameLayout& f) const {
  const int bw = f.fieldWidth / 4, bh = f.fieldHeight / 4;
  const int tw = (f.width + kTile - 1) / kTile, th = (f.height + kTile - 1) / kTile;
  blocks.assign(static_cast<std::size_t>(bw) * bh, BlockShade::None);
  const int left = f.margin / 4, top = (f.fieldHeight - f.margin) / 4 - 1;  // tile (0, 0)
  for (int j = -1; j <= th; ++j)
    for (int i = -1; i <= tw; ++i) {
      const int bx = left + i, by = top - j;
      if (bx < 0 || bx >= bw || by < 0 || by >= bh) continue;
      blocks[static_cast<std::size_t>(by) * bw + bx] =
          grownKind_[static_cast<std::size_t>(std::clamp(j, 0, th - 1)) * tw +
                     std::clamp(i, 0, tw - 1)];
    }
}

}  // namespace wp
