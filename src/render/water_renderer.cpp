#include "render/water_renderer.h"

#include "io/picture.h"
#include "render/gl.h"
#include "render/internal/composite.h"
#include "render/internal/cpu_shading.h"
#include "render/internal/frame_layout.h"
#include "render/internal/gl_shared.h"
#include "render/internal/gpu_shading.h"
#include "render/internal/sheet_cache.h"
#include "render/internal/stain_layer.h"
#include "render/internal/tiles.h"
#include "render/water_field.h"

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <utility>

namespace wp {

// The renderer's passes, each owning its GL objects, in the order a frame runs them
// (docs/architecture.md, "The renderer's passes"), and the frame's CPU work kept between
// frames so as not to reallocate.
struct WaterRenderer::Gl {
  SharedGl shared;  // the programs, and the GL objects several passes draw with
  StainLayer stain{shared};
  SheetCache sheet;
  CpuShading cpu;
  GpuShading gpu{shared};
  Tiles tiles;
  ShadedSurface surface;  // what the backends shade, and the water pass reads
  Composite composite;
  FrameWater water;                          // positions, bodies, splats (water_field.h)
  const std::vector<FieldSplat> noSplats{};  // the debug view's particles alone: an empty field
};

const char* shadingName(Shading shading) {
  return shading == Shading::Gpu ? "gpu" : "cpu";
}

std::optional<ShadingChoice> parseShadingChoice(std::string_view text) {
  if (text == "auto") return ShadingChoice::Auto;
  if (text == "cpu") return ShadingChoice::Cpu;
  if (text == "gpu") return ShadingChoice::Gpu;
  return std::nullopt;
}

std::string badShadingChoice(std::string_view text) {
  return "--shading must be one of auto, cpu, gpu, not '" + std::string(text) + "'";
}

bool isSoftwareRasterizer(std::string_view glRenderer) {
  std::string lower(glRenderer);
  for (char& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  for (const char* name : {"llvmpipe", "softpipe", "swrast", "swiftshader"})
    if (lower.find(name) != std::string::npos) return true;
  return false;
}

Shading chooseShading(ShadingChoice choice, std::string_view glRenderer) {
  if (choice == ShadingChoice::Cpu) return Shading::Cpu;
  if (choice == ShadingChoice::Gpu) return Shading::Gpu;
  if (const char* env = std::getenv("WATERPAINT_SHADING")) {
    if (std::string_view(env) == "cpu") return Shading::Cpu;
    if (std::string_view(env) == "gpu") return Shading::Gpu;
  }
  return isSoftwareRasterizer(glRenderer) ? Shading::Cpu : Shading::Gpu;
}

WaterRenderer::WaterRenderer(const ShaderSources& sources, ShadingChoice shading)
    : gl_(std::make_unique<Gl>()) {
  if (const GLubyte* name = glGetString(GL_RENDERER))
    glRenderer_ = reinterpret_cast<const char*>(name);
  shading_ = chooseShading(shading, glRenderer_);
  std::string log;
  const SharedGl& shared = gl_->shared;
  gl_->shared.compile(sources, shading_ == Shading::Gpu, log);
  shaderLog_ = log;
  // The water needs every program but the discs'; the GPU backend its own too, and without
  // them the CPU backend draws.
  bool all = true, gpu = shading_ == Shading::Gpu;
  for (int s = 0; s < kShaderCount; ++s) {
    if (Shader(s) == Shader::Disc || shared[Shader(s)].id) continue;
    if (gpuBackendOnly(Shader(s)))
      gpu = false;
    else
      all = false;
  }
  path_ = all ? RenderPath::Water : RenderPath::Discs;
  if (shading_ == Shading::Gpu && !gpu) shading_ = Shading::Cpu;
}

// The passes own their GL objects and delete them, while the context is still current.
WaterRenderer::~WaterRenderer() = default;

void WaterRenderer::setDocumentFolder(const std::string& folder) {
  if (folder == documentFolder_) return;
  documentFolder_ = folder;
  underlayPath_.clear();  // resolve again
  underlayError_.clear();
  gl_->sheet.dropUnderlay();
  gl_->sheet.redraw();
}

void WaterRenderer::updateUnderlay(const SheetSettings& sheet) {
  SheetCache& cache = gl_->sheet;
  // Another picture to show, or to fail to: the sheet is drawn again.
  auto startOver = [&](std::string key) {
    underlayPath_ = std::move(key);
    underlayError_.clear();
    cache.dropUnderlay();
    cache.redraw();
  };
  if (sheet.picture) {
    // Carried in the painting: decoded once per picture (its hash is the key), no file read.
    std::string key = "picture " + std::to_string(sheet.picture->hash);
    if (key == underlayPath_) return;
    startOver(std::move(key));
    Picture picture;
    std::string why;
    if (!decodePicture(sheet.picture->bytes, 4, picture, why)) {
      underlayError_ = "cannot show the picture the painting carries: " + why;
      return;
    }
    cache.showUnderlay(picture);
    return;
  }
  if (sheet.underlay.empty()) {
    if (cache.hasUnderlay()) cache.redraw();  // draw the sheet again, without it
    underlayPath_.clear();
    underlayError_.clear();
    cache.dropUnderlay();
    return;
  }
  // The file's time, to see it changed, at most once a second (not at every frame), unless
  // the path itself changed.
  const auto now = std::chrono::steady_clock::now();
  if (sheet.underlay == underlayPath_ && now - underlayLooked_ < std::chrono::seconds(1)) return;
  underlayLooked_ = now;
  std::filesystem::path file(sheet.underlay);
  if (file.is_relative() && !documentFolder_.empty()) file = documentFolder_ / file;
  std::error_code missing;
  auto time = std::filesystem::last_write_time(file, missing);
  if (missing) time = std::filesystem::file_time_type::min();
  // Loaded, or failed, already, from the file as it is.
  if (sheet.underlay == underlayPath_ && time == underlayTime_) return;
  startOver(sheet.underlay);
  underlayTime_ = time;
  // The program's one picture reader: a picture beyond the limits is refused from its
  // header, before a pixel is decoded.
  Picture picture;
  std::string why;
  if (!loadPicture(file.string(), 4, picture, why)) {
    underlayError_ = "cannot show the underlay: " + why;
    return;
  }
  cache.showUnderlay(picture);
}

namespace {

// Stage: the frame's GL state, the same whatever the caller left; returns the framebuffer
// the frame is drawn into (the one bound when draw was called).
GLuint beginFrame() {
  GLint bound = 0;
  glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &bound);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_SCISSOR_TEST);
  glDisable(GL_CULL_FACE);
  glEnable(GL_PROGRAM_POINT_SIZE);
  return static_cast<GLuint>(bound);
}

void endFrame() {
  glBindVertexArray(0);
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  glUseProgram(0);
}

// Milliseconds since `start`, and `start` moved to now.
double lap(std::chrono::steady_clock::time_point& start) {
  const auto now = std::chrono::steady_clock::now();
  const double ms = std::chrono::duration<double, std::milli>(now - start).count();
  start = now;
  return ms;
}

}  // namespace

// A frame, stage by stage: on the CPU the positions, bodies and splats (water_field.h);
// then for the water, on the CPU backend the field (CPU), the sheet, the tiles (CPU), the
// surface's shading (CPU) and its upload, and the water pass; on the GPU backend the
// sheet, the splats, the surface and its optics drawn by shaders, and the water pass over
// the whole frame. The discs last.
void WaterRenderer::draw(const Particles& previous, const Particles& current, float blend,
                         const Document& doc, int width, int height) {
  if (width <= 0 || height <= 0) return;
  Gl& g = *gl_;
  frameTimes_ = {};
  auto clock = std::chrono::steady_clock::now();
  g.sheet.clearPixelsDrawn();  // the fallback (discs) draws no sheet of its own
  updateUnderlay(doc.sheet);
  const GLuint target = beginFrame();

  SplatSizes sizes = splatSizes(doc);
  sizes.smallestDrop = kSmallestDropPixels / std::max(static_cast<float>(doc.view.zoom), 1e-6f);
  framePositions(previous, current, blend, g.water);
  buildBodies(current.region, sizes, g.water);
  buildSplats(sizes, g.water);
  const ViewSettings& view = doc.view;
  const bool showWater = view.showWater || !view.showParticles;
  // Inks (docs/rendering.md, "Inks"): none of their work for clear water and a clean sheet.
  const bool inked = showWater && anyPigment(current);
  buildSplatInks(current.pigment, inked, g.water);
  const std::vector<InkSplat>* inks = inked ? &g.water.inks : nullptr;
  g.stain.note(current.stain, sizes);
  frameTimes_.stagesMs += lap(clock);

  const std::vector<FieldSplat>& splats = showWater ? g.water.splats : g.noSplats;
  if (path_ == RenderPath::Water) {
    const FrameLayout frame = layOutFrame(doc, width, height, sizes.heightCap());
    const float bend = frame.heightCap * doc.render.refraction * 1.4f * frame.zoom;
    if (shading_ == Shading::Gpu) {
      g.sheet.draw(g.shared, g.stain, doc, frame, sizes, shading_);
      g.gpu.draw(g.shared, doc, frame, splats, inks, g.surface);
      g.tiles.coverWholeFrame(frame);
      g.tiles.upload();
      g.composite.drawWater(g.shared, view, frame, g.tiles, g.sheet, g.surface, target, bend);
      frameTimes_.callsMs += lap(clock);
    } else {
      g.cpu.buildField(frame, splats, inks);
      frameTimes_.stagesMs += lap(clock);
      g.sheet.draw(g.shared, g.stain, doc, frame, sizes, shading_);
      frameTimes_.callsMs += lap(clock);
      g.tiles.build(g.cpu.field(), frame);
      g.cpu.shade(doc, frame, g.tiles);
      frameTimes_.stagesMs += lap(clock);
      g.cpu.upload(g.surface, frame);
      g.tiles.upload();
      g.composite.drawWater(g.shared, view, frame, g.tiles, g.sheet, g.surface, target, bend);
      frameTimes_.callsMs += lap(clock);
    }
  } else {
    Composite::clearToSheet(target, doc.sheet.color, width, height);
  }

  g.composite.buildDiscs(g.water, doc, sizes, path_ == RenderPath::Discs && showWater);
  frameTimes_.stagesMs += lap(clock);
  g.composite.drawDiscs(g.shared, view, width, height);
  endFrame();
  frameTimes_.callsMs += lap(clock);
}

std::size_t WaterRenderer::sheetPixelsDrawn() const {
  return gl_->sheet.pixelsDrawn();
}

ViewSettings fitCanvasView(const Canvas& canvas, int width, int height) {
  ViewSettings v;
  v.zoom = fittingZoom(canvas, width, height);
  v.centerX = canvas.width / 2.0;
  v.centerY = canvas.height / 2.0;
  return v;
}

}  // namespace wp
