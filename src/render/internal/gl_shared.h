// The GL plumbing every pass of the renderer shares (docs/architecture.md, "The renderer's
// passes"): the shader table (one program per variant), the uniforms and texture units,
// compiling and linking, texture and buffer helpers, and the GL objects several passes
// draw with. Internal to waterpaint_render.
#pragma once

#include "model/document.h"
#include "render/gl.h"
#include "render/shader_sources.h"

#include <array>
#include <string>

namespace wp {

// Every program the renderer draws with, one per shader variant: a pair of files, and
// the #defines inserted after each shader's #version line. A CPU rasterizer runs
// every branch of a shader, so variants, not ifs, keep each pass cheap (water.frag says
// what each does). In the order they are compiled (shaderLog()).
enum class Shader {
  Disc,                // plain discs: the fallback's water, the debug view's particles
  Sheet,               // the sheet alone
  SheetUnderlay,       // the sheet with the underlay image
  SheetStain,          // the sheet with the stain (inks dried on it)
  SheetUnderlayStain,  // the sheet with the underlay and the stain
  Water,               // the water pass on tiles that water may touch, over the sheet
  WaterShadowOnly,     // the water pass on tiles that only its shadow reaches
  WaterWholeFrame,     // the water pass over the whole frame, reading the sheet itself
  // The GPU backend's own (without them, the CPU backend draws):
  Splat,           // the splats into the float field
  FieldHeights,    // the water's signed height from the field
  FieldSurface,    // the surface: the height and its slope, as bytes
  FieldOptics,     // the optics from the surface
  SplatInk,        // the splats with their inks into the field and the pigment field; the stain
  FieldOpticsInk,  // the optics of inked water
};
constexpr int kShaderCount = static_cast<int>(Shader::FieldOpticsInk) + 1;
constexpr bool gpuBackendOnly(Shader s) {
  return s == Shader::Splat || s == Shader::FieldHeights || s == Shader::FieldSurface ||
         s == Shader::FieldOptics || s == Shader::SplatInk || s == Shader::FieldOpticsInk;
}

// Every uniform of the shaders, each program's locations looked up once when it is linked
// (a program without one gets -1, which GL ignores).
enum class Uniform {
  // The view (disc.vert, water.frag).
  Center,
  Zoom,
  Framebuffer,
  MaxPointSize,
  // Where tiles lie (tiles.vert).
  FramebufferHeight,
  TargetSize,
  Scale,
  Offset,
  FieldScale,
  Margin,
  FieldSize,
  // The sheet (water.frag's SHEET_ONLY).
  GrainSize,
  GrainLod,
  UnderlayLod,
  UnderlayOpacity,
  UnderlayOrigin,
  UnderlaySize,
  SheetColor,
  Texture,
  // The water pass (water.frag).
  Bend,
  HeightSlope,
  SheetLast,
  // The GPU backend's field, surface and optics (splat.vert, field.frag, surface.frag).
  Map,
  HeightCap,
  CanvasScale,
  Shift,
  ShadowDepth,
  LightFlat,
  Halfway,
  Tint,
  TintStrength,
  Specular,
  Sky,
  // The stain on the sheet (water.frag's STAIN).
  StainMap,
  StainSize,
  // Samplers, each bound to its texture unit once (kTextureUnits).
  SurfaceSampler,
  SheetSampler,
  GrainSampler,
  UnderlaySampler,
  FieldSampler,
  PlainSampler,
  HeightsSampler,
  StainSampler,
  InkSampler,
  WaterFieldSampler,
};
constexpr int kUniformCount = static_cast<int>(Uniform::WaterFieldSampler) + 1;

// The texture unit each sampler reads: the water pass the shaded surface at 1, the sheet
// as drawn at 2; the sheet's own pass the grain at 1 and the underlay
// at 2; the GPU backend's height pass the field at 1, its surface pass the height at 1,
// its optics pass the surface at 1; the sheet's pass the stain at 3, the optics of inked
// water the pigment field at 4 and the field at 5.
constexpr GLint kSurfaceUnit = 1, kSheetUnit = 2, kGrainUnit = 1, kUnderlayUnit = 2, kFieldUnit = 1,
                kPlainUnit = 1, kHeightsUnit = 1, kStainUnit = 3, kInkUnit = 4, kWaterFieldUnit = 5;
struct Program {
  GLuint id = 0;  // 0: it did not compile or link
  std::array<GLint, kUniformCount> location{};
};

void set(const Program& p, Uniform u, float a);
void set(const Program& p, Uniform u, float a, float b);
void set(const Program& p, Uniform u, float a, float b, float c);
void set(const Program& p, Uniform u, const float (&v)[3]);

// The view's uniforms (disc.vert, water.frag): the centre, the zoom, the framebuffer's size
// and the largest point size.
void setViewUniforms(const Program& p, const ViewSettings& view, int width, int height,
                     float maxPoint);

// Filtering and wrapping of the bound 2D texture.
void setSampling(GLenum minFilter, GLenum wrap);
// (Re)allocates `texture` at width x height, RGBA8 (or GL_R32F or GL_RG32F, sampled
// nearest; or GL_RGBA32F, sampled linearly).
void allocateTexture(GLuint texture, int width, int height, GLenum format = GL_RGBA8);
// (Re)allocates `texture` at width x height and attaches it to `framebuffer`.
void makeRenderTexture(GLuint texture, GLuint framebuffer, int width, int height,
                       GLenum format = GL_RGBA8);
// The bound mipmapped texture's minifying filter for reads at level `lod`: at level 0
// (zoomed in) trilinear filtering weighs level 1 by 0, so bilinear filtering of level 0
// gives the same values from half the texels (on llvmpipe, half the sheet's cost).
void filterForLevel(float lod);
// Uploads `bytes` into the bound array buffer, reallocating only when it must grow.
void upload(GLsizeiptr& capacity, const void* data, GLsizeiptr bytes);

// A texture and the framebuffer it is attached to.
struct RenderTarget {
  GLuint texture = 0, framebuffer = 0;
};
RenderTarget genRenderTarget();
void deleteRenderTarget(const RenderTarget& t);

// What the water pass reads (WaterField::shaded()): the shaded surface, RGBA8 at the
// field's size, uploaded by the CPU backend, drawn into by the GPU backend.
class ShadedSurface {
 public:
  ShadedSurface() : target_(genRenderTarget()) {}
  ~ShadedSurface() { deleteRenderTarget(target_); }
  ShadedSurface(const ShadedSurface&) = delete;
  ShadedSurface& operator=(const ShadedSurface&) = delete;

  // (Re)allocates it at width x height texels, when that changed.
  void resize(int width, int height);
  const RenderTarget& target() const { return target_; }

 private:
  RenderTarget target_;
  int width_ = 0, height_ = 0;
};

// The programs, one per variant, and the GL objects that several passes draw with: an
// empty vertex array (the full-screen triangle's), the splats' quad, and the GL's largest
// point size.
class SharedGl {
 public:
  SharedGl();
  ~SharedGl();
  SharedGl(const SharedGl&) = delete;
  SharedGl& operator=(const SharedGl&) = delete;

  // Compiles every program, the GPU backend's only when `gpuBackend`; the GLSL messages of
  // those that failed appended to `log`.
  void compile(const ShaderSources& sources, bool gpuBackend, std::string& log);
  const Program& operator[](Shader s) const { return programs_[static_cast<int>(s)]; }
  GLuint emptyVao() const { return emptyVao_; }
  float maxPointSize() const { return maxPointSize_; }
  // The bound vertex array's quad corners (0) and splats (1, 2: FieldSplat's floats, one an
  // instance) from `splats`; with `inks`, an InkSplat an instance at 3 from it (the inked
  // splats, the stain's dots).
  void splatAttributes(GLuint splats, GLuint inks = 0) const;

 private:
  std::array<Program, kShaderCount> programs_;
  GLuint emptyVao_ = 0;
  GLuint quadBuffer_ = 0;  // a quad's four corners, under each splat's instance
  float maxPointSize_ = 64;
};

}  // namespace wp
