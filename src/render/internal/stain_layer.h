// The stain on the sheet (docs/rendering.md, "Inks"), the sheet's own layer: a copy of the
// painting's stain, to see it changed, and its absorbance at the field's texels for the
// view, worked out whenever the sheet is drawn (SheetCache), on the CPU or drawn by the GPU
// as each backend draws the water's field. Internal to waterpaint_render.
#pragma once

#include "render/internal/frame_layout.h"
#include "render/internal/gl_shared.h"
#include "render/water_field.h"
#include "render/water_renderer.h"

#include <string>
#include <vector>

namespace wp {

class StainLayer {
 public:
  explicit StainLayer(const SharedGl& shared);
  ~StainLayer();
  StainLayer(const StainLayer&) = delete;
  StainLayer& operator=(const StainLayer&) = delete;

  // Stage, on the CPU: whether the stain the sheet shows changed (its dots, or the sizes
  // its dots are made with): then a copy of it is kept and version() changes, which the
  // sheet's key holds, so the sheet is drawn again. Nothing to do for a painting without
  // a stain.
  void note(const Stain& stain, const SplatSizes& sizes);
  // Stage, when the sheet is drawn and there is a stain: the stain's absorbance at the
  // field's texels for this view, into the stain texture: on the CPU (buildStainField,
  // uploaded) or drawn by the GPU (its dots as instanced quads, splat.frag's INK variant,
  // added by blending), as the water's field is by each backend.
  void draw(const SharedGl& shared, const FrameLayout& f, const SplatSizes& sizes, Shading shading);

  bool empty() const { return shown_.empty(); }
  unsigned version() const { return version_; }
  // What the sheet's pass reads: the texture, its size and where its texels lie.
  GLuint texture() const { return target_.texture; }
  int width() const { return width_; }
  int height() const { return height_; }
  const FieldMapping& map() const { return map_; }

 private:
  // The GPU's dots: one FieldSplat and one InkSplat an instance, over the shared quad.
  struct DotBuffers {
    GLuint vao = 0, splats = 0, inks = 0;
    GLsizeiptr splatCapacity = 0, inkCapacity = 0;  // bytes
  };
  void resize(const FrameLayout& f, Shading shading);
  void drawOnGpu(const SharedGl& shared, const FrameLayout& f);

  // The absorbance (RGBA32F) at the field's texels; the GPU draws into attachment 1.
  RenderTarget target_;
  DotBuffers dotBuffers_;
  int width_ = 0, height_ = 0;
  Stain shown_;           // a copy of the painting's
  std::string key_;       // the sizes its dots were made for
  FieldMapping map_;      // where the stain's texels lie
  unsigned version_ = 0;  // changes whenever what the stain shows does (the sheet's key)
  std::vector<FieldSplat> dots_;
  std::vector<InkSplat> inks_;
  std::vector<float> field_;  // the CPU backend's absorbance
};

}  // namespace wp
