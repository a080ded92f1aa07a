// The GPU shading backend (docs/rendering.md, "Two backends"): the splats added into a float
// field, the water's height and surface worked out from it, and the optics, each a pass of
// shaders over the field, drawn into the texture the water pass reads. Internal to
// waterpaint_render.
#pragma once

#include "model/document.h"
#include "render/internal/frame_layout.h"
#include "render/internal/gl_shared.h"
#include "render/water_field.h"

#include <vector>

namespace wp {

class GpuShading {
 public:
  explicit GpuShading(const SharedGl& shared);
  ~GpuShading();
  GpuShading(const GpuShading&) = delete;
  GpuShading& operator=(const GpuShading&) = delete;

  // Stage, GPU backend: the splats uploaded and added into the float field, one instanced
  // quad each (splat.vert, splat.frag); then the water's height from it (heights.frag) and
  // the surface's bytes, the height and its slope (field.frag); then the optics
  // (surface.frag), into `surface`, which the water pass reads. With inks (one per splat),
  // the splats' inks too, into the pigment field beside the field, and the optics of inked
  // water.
  void draw(const SharedGl& shared, const Document& doc, const FrameLayout& f,
            const std::vector<FieldSplat>& splats, const std::vector<InkSplat>* inks,
            ShadedSurface& surface);

 private:
  void resize(const FrameLayout& f);
  void splatPass(const SharedGl& shared, const FrameLayout& f,
                 const std::vector<FieldSplat>& splats, const std::vector<InkSplat>* inks);
  void heightPasses(const SharedGl& shared, const FrameLayout& f) const;
  void opticsPass(const SharedGl& shared, const Document& doc, const FrameLayout& f,
                  const ShadedSurface& surface, bool inked) const;

  RenderTarget field_;    // RG32F: the field, field x height
  RenderTarget plain_;    // R32F: the signed height
  RenderTarget heights_;  // RGBA8: WaterField::surface()
  // Inks (docs/rendering.md, "Inks"): the pigment field (RGBA32F: Σ ink·K, Σ K), drawn into
  // with the field (inkFramebuffer_: the field at 0, it at 1).
  GLuint inkTexture_ = 0, inkFramebuffer_ = 0;
  // The splats (one instance each, over the shared quad), and their inks (one InkSplat an
  // instance, beside splatBuffer_, in splatInkVao_).
  GLuint splatVao_ = 0, splatBuffer_ = 0, splatInkVao_ = 0, splatInkBuffer_ = 0;
  GLsizeiptr splatCapacity_ = 0, splatInkCapacity_ = 0;  // bytes
  int width_ = 0, height_ = 0;                           // the field's, texels
};

}  // namespace wp
