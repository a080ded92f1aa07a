// The droplet renderer: draws the sheet, an optional underlay image and the water of a
// Document into the currently bound framebuffer with OpenGL 3.3 core (README.md,
// "Rendering", says how it works). Needs a current GL context; knows nothing of windows.
#pragma once

#include "model/document.h"
#include "render/shader_sources.h"
#include "sim/particles.h"

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace wp {

// How the renderer draws: the full shaded water, or plain discs because a shader did not
// compile or link (shaderLog() says why).
enum class RenderPath { Water, Discs };

class WaterRenderer {
 public:
  // Compiles the shaders (by default the ones embedded by the build, each overridable by
  // a file in $WATERPAINT_SHADERS) and creates the GL objects. Needs a current GL 3.3 core
  // context, and must be destroyed while that context is still current. Never throws for
  // a bad shader: the renderer then draws plain discs and shaderLog() holds the GLSL log.
  explicit WaterRenderer(const ShaderSources& sources = loadShaderSources());
  ~WaterRenderer();
  WaterRenderer(const WaterRenderer&) = delete;
  WaterRenderer& operator=(const WaterRenderer&) = delete;

  // Draws into the bound framebuffer (viewport 0,0,width,height): the sheet, the underlay,
  // the water, and, with doc.view.showParticles, the particles coloured by region.
  // Positions are interpolated by index between `previous` and `current` by `blend`
  // (0: previous, 1: current) when both hold as many particles; otherwise `current` is
  // drawn. Regions always come from `current`. The view is doc.view: zoom = framebuffer
  // pixels per canvas unit, center = canvas point at the framebuffer's centre; canvas y
  // points down (row 0 of an image is the top).
  void draw(const Particles& previous, const Particles& current, float blend, const Document& doc,
            int framebufferWidth, int framebufferHeight);

  RenderPath path() const { return path_; }
  // How many pixels of the sheet the last frame drew: none when it kept the sheet, the
  // whole frame's when it drew it whole, the strips' when it moved it for a pan of whole
  // pixels (a frame panned is within two levels of one drawn afresh, and the first frame
  // at rest the same picture; tests check both).
  std::size_t sheetPixelsDrawn() const;
  // The GLSL compiler's and linker's messages for the shaders that failed; empty when all
  // compiled.
  const std::string& shaderLog() const { return shaderLog_; }

  // Relative underlay paths (doc.sheet.underlay) are resolved against this folder, which
  // should be the painting file's folder; empty (the default): the current directory.
  void setDocumentFolder(const std::string& folder);
  // Why the underlay could not be shown (missing file, not an image); empty when it is
  // shown or none is set. A failed underlay is skipped, never fatal. The file is looked at
  // each frame: put back, or changed by an image editor, it shows as it is now.
  const std::string& underlayError() const { return underlayError_; }

  struct Gl;  // the GL objects and per-frame scratch (water_renderer.cpp)

 private:
  std::unique_ptr<Gl> gl_;
  RenderPath path_ = RenderPath::Discs;
  std::string shaderLog_;
  std::string documentFolder_;
  std::string underlayPath_;                        // what is loaded (or failed to load) now
  std::filesystem::file_time_type underlayTime_{};  // its file's time then (none: the minimum)
  std::string underlayError_;
  void updateUnderlay(const SheetSettings& sheet);
};

// The view that shows the whole canvas centred in a width x height image, as large as it
// fits: what the PNG export uses (the window's zoom and pan are not part of an export).
ViewSettings fitCanvasView(const Canvas& canvas, int width, int height);

}  // namespace wp
