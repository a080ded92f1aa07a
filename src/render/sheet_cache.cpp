#include "render/internal/sheet_cache.h"

#include "render/internal/stain_layer.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <utility>
#include <vector>

namespace wp {
namespace {

// The sheet's grain: tileable value noise, a fine tooth (periods of 2 to 16 units) over a
// faint broad mottling (128 to 512), generated once and deterministic, so renders are
// identical everywhere.
std::vector<std::uint8_t> makeGrain(int size) {
  std::uint32_t state = 0x9e3779b9u;
  auto next = [&state] {
    state ^= state << 13;
    state ^= state >> 17;
    state ^= state << 5;
    return static_cast<float>(state & 0xffffffu) / float(0xffffff);
  };
  std::vector<float> sum(static_cast<std::size_t>(size * size), 0.0f);
  float total = 0;
  for (int period : {512, 256, 128, 16, 8, 4, 2}) {
    const int cells = size / period;
    std::vector<float> lattice(static_cast<std::size_t>(cells * cells));
    for (float& v : lattice) v = next();
    const float amplitude = period >= 128 ? 0.25f : std::sqrt(static_cast<float>(period)) * 0.5f;
    total += amplitude;
    for (int y = 0; y < size; ++y) {
      for (int x = 0; x < size; ++x) {
        const float fx = static_cast<float>(x) / period, fy = static_cast<float>(y) / period;
        const int x0 = static_cast<int>(fx), y0 = static_cast<int>(fy);
        float tx = fx - x0, ty = fy - y0;
        tx = tx * tx * (3 - 2 * tx);
        ty = ty * ty * (3 - 2 * ty);
        auto at = [&](int i, int j) {
          return lattice[static_cast<std::size_t>((j % cells) * cells + (i % cells))];
        };
        const float top = at(x0, y0) + (at(x0 + 1, y0) - at(x0, y0)) * tx;
        const float bottom = at(x0, y0 + 1) + (at(x0 + 1, y0 + 1) - at(x0, y0 + 1)) * tx;
        sum[static_cast<std::size_t>(y * size + x)] += amplitude * (top + (bottom - top) * ty);
      }
    }
  }
  std::vector<std::uint8_t> out(sum.size());
  for (std::size_t i = 0; i < sum.size(); ++i) {
    const float v = 0.5f + 2.2f * (sum[i] / total - 0.5f);
    out[i] = static_cast<std::uint8_t>(std::clamp(v, 0.0f, 1.0f) * 255.0f + 0.5f);
  }
  return out;
}

// One texel per canvas unit, tiling every kGrainSize units.
constexpr int kGrainSize = 1024;

// How far from a whole number of pixels a pan may be and still move the sheet drawn
// already (SheetCache::draw): the view's centre is a double, moved by pixels over the zoom, so a
// pan of whole pixels lands within about 1e-12 px of one; a millionth of a pixel is far
// below what the sheet's own float arithmetic resolves.
constexpr double kWholePixel = 1e-6;

}  // namespace

SheetCache::SheetCache() : sheet_(genRenderTarget()), spare_(genRenderTarget()) {
  const std::vector<std::uint8_t> grain = makeGrain(kGrainSize);
  glGenTextures(1, &grainTexture_);
  glBindTexture(GL_TEXTURE_2D, grainTexture_);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_R8, kGrainSize, kGrainSize, 0, GL_RED, GL_UNSIGNED_BYTE,
               grain.data());
  glGenerateMipmap(GL_TEXTURE_2D);
  setSampling(GL_LINEAR_MIPMAP_LINEAR, GL_REPEAT);
  glGenTextures(1, &underlay_.texture);
  glBindTexture(GL_TEXTURE_2D, 0);
}

SheetCache::~SheetCache() {
  deleteRenderTarget(sheet_);
  deleteRenderTarget(spare_);
  const GLuint textures[] = {grainTexture_, underlay_.texture};
  glDeleteTextures(std::size(textures), textures);
}

void SheetCache::showUnderlay(const Picture& picture) {
  glBindTexture(GL_TEXTURE_2D, underlay_.texture);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, picture.width, picture.height, 0, GL_RGBA,
               GL_UNSIGNED_BYTE, picture.pixels.data());
  glGenerateMipmap(GL_TEXTURE_2D);
  setSampling(GL_LINEAR_MIPMAP_LINEAR, GL_CLAMP_TO_EDGE);
  glBindTexture(GL_TEXTURE_2D, 0);
  underlay_.shown = true;
  underlay_.width = picture.width;
  underlay_.height = picture.height;
}

void SheetCache::draw(const SharedGl& shared, StainLayer& stain, const Document& doc,
                      const FrameLayout& f, const SplatSizes& sizes, Shading shading) {
  const ViewSettings& view = doc.view;
  const SheetSettings& sheet = doc.sheet;
  const int width = f.width, height = f.height;
  // Where the underlay lies on the canvas: as saved with the sheet, or fitted into it.
  const PicturePlacement placed =
      sheet.underlayScale > 0
          ? PicturePlacement{sheet.underlayScale, Vec2(sheet.underlayX, sheet.underlayY)}
          : fitPicture(doc.painting.canvas, underlay_.width, underlay_.height);
  const std::string key = keyOf(doc, placed, width, height, stain);
  const bool sameSheet = drawn_.key == key;
  const bool sameCentre = view.centerX == drawn_.centerX && view.centerY == drawn_.centerY;
  pixelsDrawn_ = 0;
  // A view at rest shows the sheet as drawn whole for it, as a fresh renderer draws it: the
  // pixels a pan kept were drawn for another centre, and a few in ten thousand differ by a
  // level or two from this one's (the canvas point, interpolated in float, rounds
  // differently), so the first frame that does not move draws it whole again.
  if (sameSheet && sameCentre && !drawn_.panned) return;
  drawn_.centerX = view.centerX;
  drawn_.centerY = view.centerY;
  if (!stain.empty()) stain.draw(shared, f, sizes, shading);
  int sx = 0, sy = 0;
  if (sameSheet && !sameCentre && wholePixelPan(view, sx, sy)) {
    shiftSheet(shared, stain, doc, placed, sx, sy);
    drawn_.shiftX += sx;
    drawn_.shiftY += sy;
    drawn_.panned = true;
    return;
  }
  drawWhole(shared, stain, doc, placed, key, width, height);
}

// All that the sheet shows but the view's centre.
std::string SheetCache::keyOf(const Document& doc, const PicturePlacement& placed, int width,
                              int height, const StainLayer& stain) const {
  const ViewSettings& view = doc.view;
  const SheetSettings& sheet = doc.sheet;
  char key[320];
  std::snprintf(key, sizeof key, "%d %d %.17g %a %a %a %a %a %d %d %d %a %a %a %u", width, height,
                view.zoom, sheet.color.r, sheet.color.g, sheet.color.b, sheet.texture,
                sheet.underlayOpacity, underlay_.shown ? 1 : 0, doc.painting.canvas.width,
                doc.painting.canvas.height, placed.scale, placed.offset.x(), placed.offset.y(),
                stain.empty() ? 0u : stain.version());
  return key;
}

// The sheet drawn whole for this view, its textures (re)allocated when the frame's size
// changed.
void SheetCache::drawWhole(const SharedGl& shared, const StainLayer& stain, const Document& doc,
                           const PicturePlacement& placed, const std::string& key, int width,
                           int height) {
  if (drawn_.key.empty() || drawn_.width != width || drawn_.height != height) {
    makeRenderTexture(sheet_.texture, sheet_.framebuffer, width, height);
    makeRenderTexture(spare_.texture, spare_.framebuffer, width, height);
    drawn_.width = width;
    drawn_.height = height;
  }
  drawn_.key = key;
  drawn_.anchorX = doc.view.centerX;
  drawn_.anchorY = doc.view.centerY;
  drawn_.shiftX = drawn_.shiftY = 0;
  drawn_.panned = false;
  pixelsDrawn_ = static_cast<std::size_t>(width) * height;
  glBindFramebuffer(GL_FRAMEBUFFER, sheet_.framebuffer);
  glViewport(0, 0, width, height);
  drawSheet(shared, stain, doc, placed, width, height);
}

// When the view's centre has moved by a whole number of pixels since the sheet was last
// drawn whole, and at least half of the sheet drawn now stays on screen: true, with how far
// to move it, (sx, sy) in pixels, GL's axes (y up): pixel (x, y) takes what (x + sx, y + sy)
// holds. Reckoned from the centre it was drawn whole for, so that rounding does not add up
// over many pans.
bool SheetCache::wholePixelPan(const ViewSettings& view, int& sx, int& sy) const {
  const double px = (view.centerX - drawn_.anchorX) * view.zoom;
  const double py = -(view.centerY - drawn_.anchorY) * view.zoom;  // canvas y runs down
  const double rx = std::round(px), ry = std::round(py);
  if (!(std::abs(px - rx) <= kWholePixel && std::abs(py - ry) <= kWholePixel)) return false;
  if (std::abs(rx) > 1e9 || std::abs(ry) > 1e9) return false;
  sx = static_cast<int>(rx) - drawn_.shiftX;
  sy = static_cast<int>(ry) - drawn_.shiftY;
  const double kept = static_cast<double>(std::max(0, drawn_.width - std::abs(sx))) *
                      std::max(0, drawn_.height - std::abs(sy));
  return kept >= 0.5 * drawn_.width * drawn_.height;
}

// The sheet drawn already, moved by (sx, sy) (wholePixelPan): copied from its texture into
// the spare one, which becomes the sheet's (a copy within one texture is undefined where
// the two parts overlap); then the strips it does not cover drawn, as a whole sheet's
// pixels are (the same triangle, the same uniforms, through the scissor).
void SheetCache::shiftSheet(const SharedGl& shared, const StainLayer& stain, const Document& doc,
                            const PicturePlacement& placed, int sx, int sy) {
  const int width = drawn_.width, height = drawn_.height;
  const int x0 = std::max(0, -sx), x1 = std::min(width, width - sx);
  const int y0 = std::max(0, -sy), y1 = std::min(height, height - sy);
  std::swap(sheet_, spare_);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, spare_.framebuffer);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, sheet_.framebuffer);
  glBlitFramebuffer(x0 + sx, y0 + sy, x1 + sx, y1 + sy, x0, y0, x1, y1, GL_COLOR_BUFFER_BIT,
                    GL_NEAREST);
  // The columns uncovered, whole; then the rows uncovered, between them.
  struct Strip {
    int x, y, w, h;
  };
  Strip strips[2];
  int count = 0;
  if (sx != 0) strips[count++] = {sx > 0 ? x1 : 0, 0, sx > 0 ? width - x1 : x0, height};
  if (sy != 0) strips[count++] = {x0, sy > 0 ? y1 : 0, x1 - x0, sy > 0 ? height - y1 : y0};
  glBindFramebuffer(GL_FRAMEBUFFER, sheet_.framebuffer);
  glViewport(0, 0, width, height);
  glEnable(GL_SCISSOR_TEST);
  for (int i = 0; i < count; ++i) {
    const Strip& s = strips[i];
    glScissor(s.x, s.y, s.w, s.h);
    pixelsDrawn_ += static_cast<std::size_t>(s.w) * s.h;
    drawSheet(shared, stain, doc, placed, width, height);
  }
  glDisable(GL_SCISSOR_TEST);
}

// The sheet (colour, grain, underlay) for this view, drawn into the bound framebuffer
// (viewport 0, 0, width, height; where the scissor lets it, when that is on).
void SheetCache::drawSheet(const SharedGl& shared, const StainLayer& stain, const Document& doc,
                           const PicturePlacement& placed, int width, int height) const {
  const ViewSettings& view = doc.view;
  const SheetSettings& sheet = doc.sheet;
  const bool stained = !stain.empty();
  const Program& p =
      shared[underlay_.shown ? (stained ? Shader::SheetUnderlayStain : Shader::SheetUnderlay)
                             : (stained ? Shader::SheetStain : Shader::Sheet)];
  glUseProgram(p.id);
  setViewUniforms(p, view, width, height, shared.maxPointSize());
  if (stained) {
    const FieldMapping& map = stain.map();
    set(p, Uniform::StainMap, map.scale, map.offsetX, map.offsetY);
    set(p, Uniform::StainSize, static_cast<float>(stain.width()),
        static_cast<float>(stain.height()));
    glActiveTexture(GL_TEXTURE0 + kStainUnit);
    glBindTexture(GL_TEXTURE_2D, stain.texture());
  }
  // One grain texel per canvas unit: coarser levels when zoomed out. One picture pixel
  // covers scale * zoom framebuffer pixels: coarser levels below one.
  const float grainLod = std::max(0.0f, -std::log2(static_cast<float>(view.zoom)));
  const float underlayLod =
      std::max(0.0f, -std::log2(static_cast<float>(placed.scale * view.zoom)));
  glActiveTexture(GL_TEXTURE0 + kGrainUnit);
  glBindTexture(GL_TEXTURE_2D, grainTexture_);
  filterForLevel(grainLod);
  glActiveTexture(GL_TEXTURE0 + kUnderlayUnit);
  glBindTexture(GL_TEXTURE_2D, underlay_.texture);
  if (underlay_.shown) filterForLevel(underlayLod);
  glActiveTexture(GL_TEXTURE0);
  set(p, Uniform::GrainSize, static_cast<float>(kGrainSize));
  set(p, Uniform::GrainLod, grainLod);
  set(p, Uniform::UnderlayLod, underlayLod);
  set(p, Uniform::UnderlayOpacity, sheet.underlayOpacity);
  set(p, Uniform::UnderlayOrigin, static_cast<float>(placed.offset.x()),
      static_cast<float>(placed.offset.y()));
  set(p, Uniform::UnderlaySize, static_cast<float>(placed.scale * underlay_.width),
      static_cast<float>(placed.scale * underlay_.height));
  set(p, Uniform::SheetColor, sheet.color.r, sheet.color.g, sheet.color.b);
  set(p, Uniform::Texture, sheet.texture);
  glBindVertexArray(shared.emptyVao());
  glDrawArrays(GL_TRIANGLES, 0, 3);
}

}  // namespace wp
