#include "render/internal/cpu_shading.h"

#include "render/internal/tiles.h"

namespace wp {

void CpuShading::buildField(const FrameLayout& f, const std::vector<FieldSplat>& splats,
                            const std::vector<InkSplat>* inks) {
  field_.resize(f.fieldWidth, f.fieldHeight);
  field_.build(splats, f.map, f.heightCap, inks);
}

void CpuShading::shade(const Document& doc, const FrameLayout& f, const Tiles& tiles) {
  tiles.markBlocks(blocks_, f);
  field_.shade(surfaceLook(doc, f), blocks_);
}

void CpuShading::upload(ShadedSurface& surface, const FrameLayout& f) const {
  surface.resize(f.fieldWidth, f.fieldHeight);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  glBindTexture(GL_TEXTURE_2D, surface.target().texture);
  glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, f.fieldWidth, f.fieldHeight, GL_RGBA, GL_UNSIGNED_BYTE,
                  field_.shaded().data());
}

}  // namespace wp
