#include "render/internal/gpu_shading.h"

#include <tuple>

namespace wp {
namespace {

// Binds `framebuffer` and a viewport over the field.
void bindFieldTarget(GLuint framebuffer, const FrameLayout& f) {
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
  glViewport(0, 0, f.fieldWidth, f.fieldHeight);
}

}  // namespace

GpuShading::GpuShading(const SharedGl& shared)
    : field_(genRenderTarget()), plain_(genRenderTarget()), heights_(genRenderTarget()) {
  glGenTextures(1, &inkTexture_);
  glGenFramebuffers(1, &inkFramebuffer_);
  glGenBuffers(1, &splatBuffer_);
  glGenBuffers(1, &splatInkBuffer_);
  glGenVertexArrays(1, &splatVao_);
  glGenVertexArrays(1, &splatInkVao_);
  glBindVertexArray(splatVao_);
  shared.splatAttributes(splatBuffer_);
  glBindVertexArray(splatInkVao_);
  shared.splatAttributes(splatBuffer_, splatInkBuffer_);
  glBindVertexArray(0);
  glBindBuffer(GL_ARRAY_BUFFER, 0);
}

GpuShading::~GpuShading() {
  for (const RenderTarget& t : {field_, plain_, heights_}) deleteRenderTarget(t);
  glDeleteTextures(1, &inkTexture_);
  glDeleteFramebuffers(1, &inkFramebuffer_);
  const GLuint buffers[] = {splatBuffer_, splatInkBuffer_};
  glDeleteBuffers(2, buffers);
  const GLuint arrays[] = {splatVao_, splatInkVao_};
  glDeleteVertexArrays(2, arrays);
}

void GpuShading::draw(const SharedGl& shared, const Document& doc, const FrameLayout& f,
                      const std::vector<FieldSplat>& splats, const std::vector<InkSplat>* inks,
                      ShadedSurface& surface) {
  surface.resize(f.fieldWidth, f.fieldHeight);
  resize(f);
  splatPass(shared, f, splats, inks);
  heightPasses(shared, f);
  opticsPass(shared, doc, f, surface, inks != nullptr);
}

// The field's framebuffers and textures at the field's size, when that changed.
void GpuShading::resize(const FrameLayout& f) {
  if (f.fieldWidth == width_ && f.fieldHeight == height_) return;
  width_ = f.fieldWidth;
  height_ = f.fieldHeight;
  makeRenderTexture(field_.texture, field_.framebuffer, f.fieldWidth, f.fieldHeight, GL_RG32F);
  makeRenderTexture(plain_.texture, plain_.framebuffer, f.fieldWidth, f.fieldHeight, GL_R32F);
  makeRenderTexture(heights_.texture, heights_.framebuffer, f.fieldWidth, f.fieldHeight);
  // Inked water's splats draw into the field and the pigment field at once.
  allocateTexture(inkTexture_, f.fieldWidth, f.fieldHeight, GL_RGBA32F);
  glBindFramebuffer(GL_FRAMEBUFFER, inkFramebuffer_);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, field_.texture, 0);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT1, GL_TEXTURE_2D, inkTexture_, 0);
  const GLenum both[] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1};
  glDrawBuffers(2, both);
}

// The splats, and their inks, added into the field (cleared first) by blending.
void GpuShading::splatPass(const SharedGl& shared, const FrameLayout& f,
                           const std::vector<FieldSplat>& splats,
                           const std::vector<InkSplat>* inks) {
  bindFieldTarget(inks ? inkFramebuffer_ : field_.framebuffer, f);
  glClearColor(0, 0, 0, 0);
  glClear(GL_COLOR_BUFFER_BIT);
  if (splats.empty()) return;
  const Program& p = shared[inks ? Shader::SplatInk : Shader::Splat];
  glUseProgram(p.id);
  set(p, Uniform::Map, f.map.scale, f.map.offsetX, f.map.offsetY);
  set(p, Uniform::FieldSize, static_cast<float>(f.fieldWidth), static_cast<float>(f.fieldHeight));
  glBindVertexArray(inks ? splatInkVao_ : splatVao_);
  glBindBuffer(GL_ARRAY_BUFFER, splatBuffer_);
  upload(splatCapacity_, splats.data(),
         static_cast<GLsizeiptr>(splats.size() * sizeof(FieldSplat)));
  if (inks) {
    glBindBuffer(GL_ARRAY_BUFFER, splatInkBuffer_);
    upload(splatInkCapacity_, inks->data(),
           static_cast<GLsizeiptr>(inks->size() * sizeof(InkSplat)));
  }
  glEnable(GL_BLEND);
  glBlendFunc(GL_ONE, GL_ONE);
  glDrawArraysInstanced(GL_TRIANGLE_STRIP, 0, 4, static_cast<GLsizei>(splats.size()));
  glDisable(GL_BLEND);
}

// The height, then the surface from it.
void GpuShading::heightPasses(const SharedGl& shared, const FrameLayout& f) const {
  glBindVertexArray(shared.emptyVao());
  for (const auto& [shader, framebuffer, unit, input] :
       {std::tuple{Shader::FieldHeights, plain_.framebuffer, kFieldUnit, field_.texture},
        std::tuple{Shader::FieldSurface, heights_.framebuffer, kPlainUnit, plain_.texture}}) {
    bindFieldTarget(framebuffer, f);
    const Program& p = shared[shader];
    glUseProgram(p.id);
    set(p, Uniform::HeightCap, f.heightCap);
    set(p, Uniform::CanvasScale, f.map.scale);
    glActiveTexture(GL_TEXTURE0 + static_cast<GLenum>(unit));
    glBindTexture(GL_TEXTURE_2D, input);
    glDrawArrays(GL_TRIANGLES, 0, 3);
  }
}

// The optics of the surface (surface.frag), into the shaded surface.
void GpuShading::opticsPass(const SharedGl& shared, const Document& doc, const FrameLayout& f,
                            const ShadedSurface& surface, bool inked) const {
  bindFieldTarget(surface.target().framebuffer, f);
  const SurfaceLook look = surfaceLook(doc, f);
  const Program& optics = shared[inked ? Shader::FieldOpticsInk : Shader::FieldOptics];
  glUseProgram(optics.id);
  if (inked) {
    glActiveTexture(GL_TEXTURE0 + kInkUnit);
    glBindTexture(GL_TEXTURE_2D, inkTexture_);
    glActiveTexture(GL_TEXTURE0 + kWaterFieldUnit);
    glBindTexture(GL_TEXTURE_2D, field_.texture);
    set(optics, Uniform::HeightCap, f.heightCap);
  }
  set(optics, Uniform::Shift, look.shiftX, look.shiftY);
  set(optics, Uniform::ShadowDepth, look.shadow * kShadowDepth);
  set(optics, Uniform::LightFlat, look.lightFlatX, look.lightFlatY);
  set(optics, Uniform::Halfway, look.halfway);
  set(optics, Uniform::Tint, look.tint);
  set(optics, Uniform::TintStrength, look.tintStrength);
  set(optics, Uniform::Specular, look.specular);
  set(optics, Uniform::SheetColor, look.sheet);
  set(optics, Uniform::Sky, look.sky);
  glActiveTexture(GL_TEXTURE0 + kHeightsUnit);
  glBindTexture(GL_TEXTURE_2D, heights_.texture);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glActiveTexture(GL_TEXTURE0);
}

}  // namespace wp
