// Rendering a painting into an image without a window: an offscreen framebuffer in the
// current GL context, read back, encoded as PNG. `waterpaint-cli render` and the app's
// "Export PNG" both draw with drawExport and write with writePng.
#pragma once

#include "model/document.h"
#include "render/water_renderer.h"

#include <cstdint>
#include <string>
#include <vector>

namespace wp {

// 8-bit RGBA pixels, rows from top to bottom.
struct Image {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgba;
};

// A framebuffer object with an RGBA8 colour buffer, in the current GL context.
class RenderTarget {
 public:
  RenderTarget() = default;
  ~RenderTarget();
  RenderTarget(const RenderTarget&) = delete;
  RenderTarget& operator=(const RenderTarget&) = delete;
  // False with a message when GL cannot make one that size.
  bool create(int width, int height, std::string& error);
  void bind() const;  // as the draw and read framebuffer
  // Waits for the GL, reads the pixels back (top row first) and rebinds framebuffer 0.
  void read(Image& out) const;
  int width() const { return width_; }
  int height() const { return height_; }

 private:
  unsigned framebuffer_ = 0, colour_ = 0;
  int width_ = 0, height_ = 0;
};

// The largest image side renderToImage accepts (GL implementations allow at least this).
inline constexpr int kMaxRenderSide = 8192;

// The whole canvas, fitted into width x height (fitCanvasView), with the document's sheet,
// render settings and debug view flags; the window's zoom and pan are ignored.
Document exportView(const Document& doc, int width, int height);

// Draws `view` (an exportView) into `target` with `renderer` and reads it back into `out`:
// renderToImage's drawing, and what `waterpaint-cli render` times frame by frame.
void drawExport(WaterRenderer& renderer, const RenderTarget& target, const Document& view,
                Image& out);

// Renders exportView(doc, width, height) with `renderer` (current context). On failure
// returns false with a message and leaves `out` untouched.
bool renderToImage(WaterRenderer& renderer, const Document& doc, int width, int height, Image& out,
                   std::string& error);

// PNG bytes of `image` (stb_image_write), in memory.
bool encodePng(const Image& image, std::string& png, std::string& error);

// encodePng, then writeFileAtomically: after a failure an existing file at `path` is
// untouched.
bool writePng(const Image& image, const std::string& path, std::string& error);

// renderToImage, then writePng.
bool renderToPng(WaterRenderer& renderer, const Document& doc, int width, int height,
                 const std::string& path, std::string& error);

}  // namespace wp
