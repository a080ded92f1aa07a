// The droplet renderer: draws the sheet, an optional underlay image and the water of a
// Document into the currently bound framebuffer with OpenGL 3.3 core (docs/rendering.md
// says how it works). Needs a current GL context; knows nothing of windows.
#pragma once

#include "model/document.h"
#include "render/shader_sources.h"
#include "sim/particles.h"

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace wp {

// How the renderer draws: the full shaded water, or plain discs because a shader did not
// compile or link (shaderLog() says why).
enum class RenderPath { Water, Discs };

// Where the water's field, heights and optics are worked out (docs/rendering.md, "Two
// backends"): in shaders on the GPU, or in vectorized loops on the CPU, which is what a
// software rasteriser (Mesa's llvmpipe) does fastest. Both draw the same picture.
enum class Shading { Cpu, Gpu };
// What was asked for: Auto chooses from the GL (chooseShading), the others force one.
enum class ShadingChoice { Auto, Cpu, Gpu };

// "cpu" or "gpu": what the Stats panel and the render's JSON say.
const char* shadingName(Shading shading);
// "auto", "cpu" or "gpu" (--shading's values); nullopt for anything else.
std::optional<ShadingChoice> parseShadingChoice(std::string_view text);
// What is wrong with a --shading value that parseShadingChoice refused (the app's and the
// command line's message alike).
std::string badShadingChoice(std::string_view text);
// True for the GL_RENDERER strings of software rasterisers: llvmpipe, softpipe, swrast and
// SwiftShader (any case).
bool isSoftwareRasterizer(std::string_view glRenderer);
// The backend for `choice` on the GL named `glRenderer`: Cpu or Gpu as forced; for Auto,
// $WATERPAINT_SHADING when it is "cpu" or "gpu" (how the tests run under both), else the
// CPU on a software rasteriser and the GPU on everything else.
Shading chooseShading(ShadingChoice choice, std::string_view glRenderer);

// What the last frame's own CPU work took, apart from the GL's (bench_render reads it):
// positions, bodies and splats; for the CPU backend also the field, tiles and shading;
// and the time spent in the GL calls that upload and draw, which on a real GPU only queue
// work (on llvmpipe some of them also rasterise).
struct FrameTimes {
  double stagesMs = 0;  // the renderer's own stages on the CPU
  double callsMs = 0;   // uploads and draw calls
};

class WaterRenderer {
 public:
  // Compiles the shaders (by default the ones embedded by the build, each overridable by
  // a file in $WATERPAINT_SHADERS) and creates the GL objects. Needs a current GL 3.3 core
  // context, and must be destroyed while that context is still current. Never throws for
  // a bad shader: the renderer then draws plain discs and shaderLog() holds the GLSL log.
  // `shading` picks the backend (chooseShading); when the GPU's shaders fail to build there,
  // the CPU backend draws instead, and shaderLog() says why.
  explicit WaterRenderer(const ShaderSources& sources = loadShaderSources(),
                         ShadingChoice shading = ShadingChoice::Auto);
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
  Shading shading() const { return shading_; }
  // The GL's GL_RENDERER, read when the backend was chosen (the Stats panel shows it).
  const std::string& glRenderer() const { return glRenderer_; }
  const FrameTimes& frameTimes() const { return frameTimes_; }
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
  // Why the underlay could not be shown (missing file, not an image, beyond the limits of
  // a picture); empty when it is shown or none is set. A failed underlay is skipped, never
  // fatal. The file's time is looked at once a second at most: put back, or changed by an
  // image editor, it shows as it is now within a second.
  const std::string& underlayError() const { return underlayError_; }

  struct Gl;  // the GL objects and per-frame scratch (water_renderer.cpp)

 private:
  std::unique_ptr<Gl> gl_;
  RenderPath path_ = RenderPath::Discs;
  Shading shading_ = Shading::Cpu;
  std::string glRenderer_;
  FrameTimes frameTimes_;
  std::string shaderLog_;
  std::string documentFolder_;
  std::string underlayPath_;                        // what is loaded (or failed to load) now
  std::filesystem::file_time_type underlayTime_{};  // its file's time then (none: the minimum)
  std::chrono::steady_clock::time_point underlayLooked_{};  // when its file was looked at
  std::string underlayError_;
  void updateUnderlay(const SheetSettings& sheet);
};

// The view that shows the whole canvas centred in a width x height image, as large as it
// fits: what the PNG export uses (the window's zoom and pan are not part of an export).
ViewSettings fitCanvasView(const Canvas& canvas, int width, int height);

}  // namespace wp
