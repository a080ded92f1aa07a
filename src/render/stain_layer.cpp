#include "render/internal/stain_layer.h"

#include <cstdio>

namespace wp {
namespace {

// True when the two stains hold the same dots.
bool sameStain(const Stain& a, const Stain& b) {
  if (a.position.size() != b.position.size() || a.pigment.size() != b.pigment.size()) return false;
  for (std::size_t i = 0; i < a.position.size(); ++i)
    if (a.position[i] != b.position[i]) return false;
  for (std::size_t i = 0; i < a.pigment.size(); ++i)
    if (!(a.pigment[i] == b.pigment[i]).all()) return false;
  return true;
}

}  // namespace

StainLayer::StainLayer(const SharedGl& shared) : target_(genRenderTarget()) {
  glGenBuffers(1, &dotBuffers_.splats);
  glGenBuffers(1, &dotBuffers_.inks);
  glGenVertexArrays(1, &dotBuffers_.vao);
  glBindVertexArray(dotBuffers_.vao);
  shared.splatAttributes(dotBuffers_.splats, dotBuffers_.inks);
  glBindVertexArray(0);
  glBindBuffer(GL_ARRAY_BUFFER, 0);
}

StainLayer::~StainLayer() {
  deleteRenderTarget(target_);
  const GLuint buffers[] = {dotBuffers_.splats, dotBuffers_.inks};
  glDeleteBuffers(std::size(buffers), buffers);
  glDeleteVertexArrays(1, &dotBuffers_.vao);
}

void StainLayer::note(const Stain& stain, const SplatSizes& sizes) {
  if (stain.empty() && shown_.empty()) return;
  char key[96];
  std::snprintf(key, sizeof key, "%a %a %a", sizes.particleRadius, sizes.secondActionDistance,
                sizes.oneDrop);
  if (key == key_ && sameStain(stain, shown_)) return;
  key_ = key;
  shown_ = stain;
  ++version_;
}

void StainLayer::draw(const SharedGl& shared, const FrameLayout& f, const SplatSizes& sizes,
                      Shading shading) {
  buildStainSplats(shown_, sizes, f.map.scale, dots_, inks_);
  map_ = f.map;
  resize(f, shading);
  if (shading == Shading::Gpu) {
    drawOnGpu(shared, f);
    return;
  }
  buildStainField(dots_, inks_, f.map, f.fieldWidth, f.fieldHeight, field_);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  glBindTexture(GL_TEXTURE_2D, target_.texture);
  glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, f.fieldWidth, f.fieldHeight, GL_RGBA, GL_FLOAT,
                  field_.data());
}

// The texture at the field's size, when that changed; for the GPU attached to its
// framebuffer's attachment 1 (splat.frag's INK variant writes the ink there).
void StainLayer::resize(const FrameLayout& f, Shading shading) {
  if (width_ == f.fieldWidth && height_ == f.fieldHeight) return;
  width_ = f.fieldWidth;
  height_ = f.fieldHeight;
  allocateTexture(target_.texture, f.fieldWidth, f.fieldHeight, GL_RGBA32F);
  if (shading != Shading::Gpu) return;
  glBindFramebuffer(GL_FRAMEBUFFER, target_.framebuffer);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT1, GL_TEXTURE_2D, target_.texture, 0);
  const GLenum second[] = {GL_NONE, GL_COLOR_ATTACHMENT1};  // the ink's output alone
  glDrawBuffers(2, second);
}

void StainLayer::drawOnGpu(const SharedGl& shared, const FrameLayout& f) {
  glBindFramebuffer(GL_FRAMEBUFFER, target_.framebuffer);
  glViewport(0, 0, f.fieldWidth, f.fieldHeight);
  glClearColor(0, 0, 0, 0);
  glClear(GL_COLOR_BUFFER_BIT);
  if (dots_.empty()) return;
  const Program& p = shared[Shader::SplatInk];
  glUseProgram(p.id);
  set(p, Uniform::Map, f.map.scale, f.map.offsetX, f.map.offsetY);
  set(p, Uniform::FieldSize, static_cast<float>(f.fieldWidth), static_cast<float>(f.fieldHeight));
  glBindVertexArray(dotBuffers_.vao);
  glBindBuffer(GL_ARRAY_BUFFER, dotBuffers_.splats);
  upload(dotBuffers_.splatCapacity, dots_.data(),
         static_cast<GLsizeiptr>(dots_.size() * sizeof(FieldSplat)));
  glBindBuffer(GL_ARRAY_BUFFER, dotBuffers_.inks);
  upload(dotBuffers_.inkCapacity, inks_.data(),
         static_cast<GLsizeiptr>(inks_.size() * sizeof(InkSplat)));
  glEnable(GL_BLEND);
  glBlendFunc(GL_ONE, GL_ONE);
  glDrawArraysInstanced(GL_TRIANGLE_STRIP, 0, 4, static_cast<GLsizei>(dots_.size()));
  glDisable(GL_BLEND);
}

}  // namespace wp
