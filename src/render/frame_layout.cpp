#include "render/internal/frame_layout.h"

#include <algorithm>
#include <cmath>

namespace wp {

Light unitLight(const RenderSettings& rs) {
  const float lz = std::max(rs.lightZ, 0.05f);
  const float norm = std::hypot(rs.lightX, rs.lightY, lz);
  return {rs.lightX / norm, rs.lightY / norm, lz / norm};
}

float shadowReach(const Light& light, float heightCap) {
  return heightCap * kShadowReach / std::max(light.z, 0.2f);
}

SplatSizes splatSizes(const Document& doc) {
  SplatSizes s;
  s.particleRadius = static_cast<float>(doc.painting.params.particleRadius);
  s.secondActionDistance = static_cast<float>(doc.painting.params.secondActionDistance);
  s.oneDrop = doc.render.dropSize * s.particleRadius;
  return s;
}

FrameLayout layOutFrame(const Document& doc, int width, int height, float heightCap) {
  const ViewSettings& view = doc.view;
  FrameLayout f;
  f.width = width;
  f.height = height;
  f.zoom = static_cast<float>(view.zoom);
  f.heightCap = heightCap;
  f.light = unitLight(doc.render);
  const float reach = shadowReach(f.light, heightCap) * f.zoom * kFieldScale;
  f.shiftX = f.light.x * reach;
  f.shiftY = -f.light.y * reach;
  f.margin =
      std::clamp((static_cast<int>(reach) + 8 + 7) / 8 * 8, kMinFieldMargin, kMaxFieldMargin);
  f.fieldWidth = ((width + 1) / 2 + 2 * f.margin + 3) / 4 * 4;
  f.fieldHeight = ((height + 1) / 2 + 2 * f.margin + 3) / 4 * 4;
  f.map.scale = f.zoom * kFieldScale;
  f.map.offsetX =
      (0.5f * static_cast<float>(width) - static_cast<float>(view.centerX) * f.zoom) * kFieldScale +
      static_cast<float>(f.margin);
  f.map.offsetY = (0.5f * static_cast<float>(height) - static_cast<float>(view.centerY) * f.zoom) *
                      kFieldScale +
                  static_cast<float>(f.margin);
  return f;
}

SurfaceLook surfaceLook(const Document& doc, const FrameLayout& f) {
  const RenderSettings& rs = doc.render;
  SurfaceLook look;
  look.shiftX = f.shiftX;
  look.shiftY = f.shiftY;
  look.shadow = rs.shadow;
  const float flat = std::max(std::hypot(rs.lightX, rs.lightY), 1e-5f);
  look.lightFlatX = rs.lightX / flat;
  look.lightFlatY = rs.lightY / flat;
  const Light& light = f.light;
  const float halfway[3] = {light.x, light.y, light.z + 1.0f};
  const float halfwayNorm = std::hypot(halfway[0], halfway[1], halfway[2]);
  for (int i = 0; i < 3; ++i) look.halfway[i] = halfway[i] / halfwayNorm;
  look.tint[0] = rs.tint.r;
  look.tint[1] = rs.tint.g;
  look.tint[2] = rs.tint.b;
  look.tintStrength = rs.tintStrength;
  look.specular = rs.specular;
  look.sky = rs.sky;
  look.sheet[0] = doc.sheet.color.r;
  look.sheet[1] = doc.sheet.color.g;
  look.sheet[2] = doc.sheet.color.b;
  return look;
}

}  // namespace wp
