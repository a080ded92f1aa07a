#include "render/internal/composite.h"

#include "render/internal/sheet_cache.h"
#include "render/internal/tiles.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <utility>

namespace wp {
namespace {

// A colour per region for the debug view: well spread hues, stable for a region ID.
void regionColor(RegionId id, float& r, float& g, float& b) {
  std::uint32_t h = id * 2654435761u;
  h ^= h >> 15;
  const float hue = static_cast<float>(h % 360u) / 60.0f;
  const float x = 1.0f - std::abs(std::fmod(hue, 2.0f) - 1.0f);
  const float c = 0.85f, m = 0.1f;
  const int sector = static_cast<int>(hue);
  const float rgb[6][3] = {{c, x, 0}, {x, c, 0}, {0, c, x}, {0, x, c}, {x, 0, c}, {c, 0, x}};
  r = rgb[sector][0] + m;
  g = rgb[sector][1] + m;
  b = rgb[sector][2] + m;
}

// tiles.vert's mapping: corners (framebuffer pixels) into a target of targetWidth x
// targetHeight texels at `scale` texels per pixel plus `offset`, and into the field.
void setTileUniforms(const Program& p, int targetWidth, int targetHeight, float scale, float offset,
                     const FrameLayout& f) {
  set(p, Uniform::FramebufferHeight, static_cast<float>(f.height));
  set(p, Uniform::TargetSize, static_cast<float>(targetWidth), static_cast<float>(targetHeight));
  set(p, Uniform::Scale, scale);
  set(p, Uniform::Offset, offset);
  set(p, Uniform::FieldScale, kFieldScale);
  set(p, Uniform::Margin, static_cast<float>(f.margin));
  set(p, Uniform::FieldSize, static_cast<float>(f.fieldWidth), static_cast<float>(f.fieldHeight));
}

}  // namespace

Composite::Composite() {
  glGenVertexArrays(1, &vao_);
  glGenBuffers(1, &buffer_);
  glBindVertexArray(vao_);
  glBindBuffer(GL_ARRAY_BUFFER, buffer_);
  const GLsizei stride = sizeof(Disc);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, stride, nullptr);
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 1, GL_FLOAT, GL_FALSE, stride,
                        reinterpret_cast<const void*>(sizeof(float) * 2));
  glEnableVertexAttribArray(2);
  glVertexAttribPointer(2, 3, GL_FLOAT, GL_FALSE, stride,
                        reinterpret_cast<const void*>(sizeof(float) * 3));
  glBindVertexArray(0);
  glBindBuffer(GL_ARRAY_BUFFER, 0);
}

Composite::~Composite() {
  glDeleteBuffers(1, &buffer_);
  glDeleteVertexArrays(1, &vao_);
}

void Composite::drawWater(const SharedGl& shared, const ViewSettings& view, const FrameLayout& f,
                          const Tiles& tiles, const SheetCache& sheet, const ShadedSurface& surface,
                          GLuint target, float bend) const {
  const TileRects& t = tiles.rects();
  const int width = f.width, height = f.height;
  if (!t.wholeFrame) {
    glBindFramebuffer(GL_READ_FRAMEBUFFER, sheet.sheet().framebuffer);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, target);
    glBlitFramebuffer(0, 0, width, height, 0, 0, width, height, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  }
  glBindFramebuffer(GL_FRAMEBUFFER, target);
  glViewport(0, 0, width, height);
  for (const auto& [unit, texture] : {std::pair{kSurfaceUnit, surface.target().texture},
                                      std::pair{kSheetUnit, sheet.sheet().texture}}) {
    glActiveTexture(GL_TEXTURE0 + static_cast<GLenum>(unit));
    glBindTexture(GL_TEXTURE_2D, texture);
  }
  glActiveTexture(GL_TEXTURE0);
  glBindVertexArray(tiles.vao());
  if (!t.wholeFrame) {
    glEnable(GL_BLEND);
    glBlendFuncSeparate(GL_ONE, GL_ONE_MINUS_SRC_ALPHA, GL_ZERO, GL_ONE);
  }
  const Shader wet = t.wholeFrame ? Shader::WaterWholeFrame : Shader::Water;
  for (const auto& [list, shader] :
       {std::pair{kWetTiles, wet}, std::pair{kShadedTiles, Shader::WaterShadowOnly}}) {
    if (t.count[list] == 0) continue;
    const Program& p = shared[shader];
    glUseProgram(p.id);
    setViewUniforms(p, view, width, height, shared.maxPointSize());
    setTileUniforms(p, width, height, 1.0f, 0.0f, f);
    set(p, Uniform::Bend, bend);
    // The encoded height (0.5 + 0.5 h / cap) into the slope over a pixel of 1 / zoom units.
    set(p, Uniform::HeightSlope, 2.0f * f.heightCap * f.zoom);
    // The sheet's last texel (it is the frame's size): a uniform, since llvmpipe pays a
    // fifth of the pass for textureSize at every pixel.
    set(p, Uniform::SheetLast, static_cast<float>(width - 1), static_cast<float>(height - 1));
    // Towards the light along the sheet in the framebuffer's axes (y up), for the contact line.
    const float flat = std::max(std::hypot(f.light.x, f.light.y), 1e-5f);
    set(p, Uniform::LightFlat, f.light.x / flat, -f.light.y / flat);
    glDrawArrays(GL_TRIANGLES, t.first[list], t.count[list]);
  }
  glDisable(GL_BLEND);
  glViewport(0, 0, width, height);
}

void Composite::clearToSheet(GLuint target, const Rgb& sheet, int width, int height) {
  glBindFramebuffer(GL_FRAMEBUFFER, target);
  glViewport(0, 0, width, height);
  glClearColor(sheet.r, sheet.g, sheet.b, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
}

void Composite::buildDiscs(const FrameWater& water, const Document& doc, const SplatSizes& sizes,
                           bool splatsAsDiscs) {
  discs_.clear();
  if (splatsAsDiscs) {
    const Rgb& sheet = doc.sheet.color;
    const Rgb& tint = doc.render.tint;
    const float k = std::max(doc.render.tintStrength, 0.35f);
    const float r = sheet.r + (tint.r * 0.7f - sheet.r) * k;
    const float gr = sheet.g + (tint.g * 0.7f - sheet.g) * k;
    const float b = sheet.b + (tint.b * 0.7f - sheet.b) * k;
    for (const FieldSplat& s : water.splats)
      discs_.push_back({s.x, s.y, s.radius * kEdgeAt * (s.weight >= 1.0f ? 1.0f : 0.8f), r, gr, b});
  }
  if (doc.view.showParticles) {
    for (std::size_t i = 0; i < water.x.size(); ++i) {
      Disc d{water.x[i], water.y[i], sizes.particleRadius, 0, 0, 0};
      regionColor(water.bodies[water.bodyOf[i]].region, d.r, d.g, d.b);
      discs_.push_back(d);
    }
  }
}

void Composite::drawDiscs(const SharedGl& shared, const ViewSettings& view, int width, int height) {
  const Program& p = shared[Shader::Disc];
  if (discs_.empty() || !p.id) return;
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glUseProgram(p.id);
  setViewUniforms(p, view, width, height, shared.maxPointSize());
  glBindVertexArray(vao_);
  glBindBuffer(GL_ARRAY_BUFFER, buffer_);
  upload(capacity_, discs_.data(), static_cast<GLsizeiptr>(discs_.size() * sizeof(Disc)));
  glDrawArrays(GL_POINTS, 0, static_cast<GLsizei>(discs_.size()));
  glDisable(GL_BLEND);
}

}  // namespace wp
