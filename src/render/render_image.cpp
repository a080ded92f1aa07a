#include "render/render_image.h"

#include "io/atomic_file.h"
#include "render/gl.h"

#include <stb_image_write.h>

#include <cstring>

namespace wp {

RenderTarget::~RenderTarget() {
  if (framebuffer_) glDeleteFramebuffers(1, &framebuffer_);
  if (colour_) glDeleteRenderbuffers(1, &colour_);
}

bool RenderTarget::create(int width, int height, std::string& error) {
  if (width < 1 || height < 1 || width > kMaxRenderSide || height > kMaxRenderSide) {
    error = "image size " + std::to_string(width) + "x" + std::to_string(height) +
            " is out of range (1 to " + std::to_string(kMaxRenderSide) + " per side)";
    return false;
  }
  GLint maxSide = 0;
  glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &maxSide);
  if (width > maxSide || height > maxSide) {
    error = "image size " + std::to_string(width) + "x" + std::to_string(height) +
            " is larger than this GL allows (" + std::to_string(maxSide) + " per side)";
    return false;
  }
  while (glGetError() != GL_NO_ERROR) {
  }
  GLuint fb = 0, rb = 0;
  glGenFramebuffers(1, &fb);
  glGenRenderbuffers(1, &rb);
  glBindRenderbuffer(GL_RENDERBUFFER, rb);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);
  glBindFramebuffer(GL_FRAMEBUFFER, fb);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, rb);
  const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
  const GLenum glError = glGetError();
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glBindRenderbuffer(GL_RENDERBUFFER, 0);
  if (status != GL_FRAMEBUFFER_COMPLETE || glError != GL_NO_ERROR) {
    glDeleteFramebuffers(1, &fb);
    glDeleteRenderbuffers(1, &rb);
    error = "cannot make a " + std::to_string(width) + "x" + std::to_string(height) +
            " framebuffer (GL status " + std::to_string(status) + ", error " +
            std::to_string(glError) + ")";
    return false;
  }
  if (framebuffer_) glDeleteFramebuffers(1, &framebuffer_);
  if (colour_) glDeleteRenderbuffers(1, &colour_);
  framebuffer_ = fb;
  colour_ = rb;
  width_ = width;
  height_ = height;
  return true;
}

void RenderTarget::bind() const {
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
}

void RenderTarget::read(Image& out) const {
  Image image;
  image.width = width_;
  image.height = height_;
  const std::size_t row = static_cast<std::size_t>(width_) * 4;
  std::vector<std::uint8_t> bottomUp(row * static_cast<std::size_t>(height_));
  glBindFramebuffer(GL_READ_FRAMEBUFFER, framebuffer_);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, bottomUp.data());
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  // GL's rows start at the bottom; an image's at the top.
  image.rgba.resize(bottomUp.size());
  for (int y = 0; y < height_; ++y) {
    std::memcpy(image.rgba.data() + static_cast<std::size_t>(y) * row,
                bottomUp.data() + static_cast<std::size_t>(height_ - 1 - y) * row, row);
  }
  out = std::move(image);
}

Document exportView(const Document& doc, int width, int height) {
  Document d = doc;
  ViewSettings v = fitCanvasView(doc.painting.canvas, width, height);
  v.showParticles = doc.view.showParticles;
  v.showWater = doc.view.showWater;
  d.view = v;
  return d;
}

void drawExport(WaterRenderer& renderer, const RenderTarget& target, const Document& view,
                Image& out) {
  target.bind();
  renderer.draw(view.painting.water, view.painting.water, 1.0f, view, target.width(),
                target.height());
  target.read(out);
}

bool renderToImage(WaterRenderer& renderer, const Document& doc, int width, int height, Image& out,
                   std::string& error) {
  RenderTarget target;
  if (!target.create(width, height, error)) return false;
  drawExport(renderer, target, exportView(doc, width, height), out);
  return true;
}

bool encodePng(const Image& image, std::string& png, std::string& error) {
  std::string bytes;
  auto append = [](void* context, void* data, int size) {
    static_cast<std::string*>(context)->append(static_cast<const char*>(data),
                                               static_cast<std::size_t>(size));
  };
  if (image.width < 1 || image.height < 1 ||
      image.rgba.size() != static_cast<std::size_t>(image.width) * image.height * 4 ||
      !stbi_write_png_to_func(append, &bytes, image.width, image.height, 4, image.rgba.data(),
                              image.width * 4)) {
    error = "cannot encode a " + std::to_string(image.width) + "x" + std::to_string(image.height) +
            " PNG";
    return false;
  }
  png = std::move(bytes);
  return true;
}

bool writePng(const Image& image, const std::string& path, std::string& error) {
  std::string png;
  return encodePng(image, png, error) && writeFileAtomically(path, png, error);
}

bool renderToPng(WaterRenderer& renderer, const Document& doc, int width, int height,
                 const std::string& path, std::string& error) {
  Image image;
  return renderToImage(renderer, doc, width, height, image, error) && writePng(image, path, error);
}

}  // namespace wp
