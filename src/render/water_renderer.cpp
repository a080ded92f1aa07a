#include "render/water_renderer.h"

#include "io/picture.h"
#include "render/gl.h"
#include "render/water_field.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <tuple>
#include <utility>

namespace wp {
namespace {

// The field has one texel per 2x2 pixels (fill rate is the cost on a CPU rasterizer),
// and a margin around the framebuffer's area as wide as the shadow's reach and its blur,
// so that water just off screen still casts its shadow in; in steps of 8 texels, so that
// the field is not reallocated at every frame.
constexpr int kFieldDownscale = 2;
constexpr float kFieldScale = 1.0f / kFieldDownscale;  // field texels per pixel
constexpr int kMinFieldMargin = 8, kMaxFieldMargin = 256;

// The screen is shaded in 8x8 tiles: those water may touch get the full shaders, those only
// its shadow reaches the shadow-only variants, the rest none (the sheet is copied in);
// where water is nearly everywhere, one pass over the whole frame (kSheetCopyShare). What
// may touch a tile is a BlockShade (water_field.h), as for the field's blocks under it.
constexpr int kTile = 8;
constexpr double kRectanglePixels = 200;
constexpr double kSheetCopyShare = 0.4;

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

struct ShaderVariant {
  Shader shader;
  const char* vertex;
  const char* fragment;
  const char* defines;
};
constexpr ShaderVariant kShaderVariants[] = {
    {Shader::Disc, "disc.vert", "disc.frag", ""},
    {Shader::Sheet, "fullscreen.vert", "water.frag", "#define SHEET_ONLY 1\n"},
    {Shader::SheetUnderlay, "fullscreen.vert", "water.frag",
     "#define SHEET_ONLY 1\n#define UNDERLAY 1\n"},
    {Shader::SheetStain, "fullscreen.vert", "water.frag",
     "#define SHEET_ONLY 1\n#define STAIN 1\n"},
    {Shader::SheetUnderlayStain, "fullscreen.vert", "water.frag",
     "#define SHEET_ONLY 1\n#define UNDERLAY 1\n#define STAIN 1\n"},
    {Shader::Water, "tiles.vert", "water.frag", ""},
    {Shader::WaterShadowOnly, "tiles.vert", "water.frag", "#define SHADOW_ONLY 1\n"},
    {Shader::WaterWholeFrame, "tiles.vert", "water.frag", "#define WHOLE_FRAME 1\n"},
    {Shader::Splat, "splat.vert", "splat.frag", ""},
    {Shader::FieldHeights, "fullscreen.vert", "heights.frag", ""},
    {Shader::FieldSurface, "fullscreen.vert", "field.frag", ""},
    {Shader::FieldOptics, "fullscreen.vert", "surface.frag", ""},
    {Shader::SplatInk, "splat.vert", "splat.frag", "#define INK 1\n"},
    {Shader::FieldOpticsInk, "fullscreen.vert", "surface.frag", "#define INK 1\n"},
};

// True when `table` lists every value of its enum once, in the enum's order, so that it can
// be indexed by the enum.
template <typename Row, std::size_t N>
constexpr bool listsInOrder(const Row (&table)[N], int count, auto key) {
  if (static_cast<int>(N) != count) return false;
  for (std::size_t i = 0; i < N; ++i)
    if (static_cast<std::size_t>(key(table[i])) != i) return false;
  return true;
}
static_assert(listsInOrder(kShaderVariants, kShaderCount,
                           [](const ShaderVariant& v) { return v.shader; }));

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
constexpr std::pair<Uniform, const char*> kUniformNames[] = {
    {Uniform::Center, "uCenter"},
    {Uniform::Zoom, "uZoom"},
    {Uniform::Framebuffer, "uFramebuffer"},
    {Uniform::MaxPointSize, "uMaxPointSize"},
    {Uniform::FramebufferHeight, "uFramebufferHeight"},
    {Uniform::TargetSize, "uTargetSize"},
    {Uniform::Scale, "uScale"},
    {Uniform::Offset, "uOffset"},
    {Uniform::FieldScale, "uFieldScale"},
    {Uniform::Margin, "uMargin"},
    {Uniform::FieldSize, "uFieldSize"},
    {Uniform::GrainSize, "uGrainSize"},
    {Uniform::GrainLod, "uGrainLod"},
    {Uniform::UnderlayLod, "uUnderlayLod"},
    {Uniform::UnderlayOpacity, "uUnderlayOpacity"},
    {Uniform::UnderlayOrigin, "uUnderlayOrigin"},
    {Uniform::UnderlaySize, "uUnderlaySize"},
    {Uniform::SheetColor, "uSheetColor"},
    {Uniform::Texture, "uTexture"},
    {Uniform::Bend, "uBend"},
    {Uniform::HeightSlope, "uHeightSlope"},
    {Uniform::SheetLast, "uSheetLast"},
    {Uniform::Map, "uMap"},
    {Uniform::HeightCap, "uHeightCap"},
    {Uniform::CanvasScale, "uCanvasScale"},
    {Uniform::Shift, "uShift"},
    {Uniform::ShadowDepth, "uShadowDepth"},
    {Uniform::LightFlat, "uLightFlat"},
    {Uniform::Halfway, "uHalfway"},
    {Uniform::Tint, "uTint"},
    {Uniform::TintStrength, "uTintStrength"},
    {Uniform::Specular, "uSpecular"},
    {Uniform::Sky, "uSky"},
    {Uniform::StainMap, "uStainMap"},
    {Uniform::StainSize, "uStainSize"},
    {Uniform::SurfaceSampler, "uSurface"},
    {Uniform::SheetSampler, "uSheet"},
    {Uniform::GrainSampler, "uGrain"},
    {Uniform::UnderlaySampler, "uUnderlay"},
    {Uniform::FieldSampler, "uField"},
    {Uniform::PlainSampler, "uPlain"},
    {Uniform::HeightsSampler, "uHeights"},
    {Uniform::StainSampler, "uStain"},
    {Uniform::InkSampler, "uInk"},
    {Uniform::WaterFieldSampler, "uWaterField"},
};
static_assert(listsInOrder(kUniformNames, kUniformCount,
                           [](const std::pair<Uniform, const char*>& u) { return u.first; }));

// The texture unit each sampler reads: the water pass the shaded surface at 1, the sheet
// as drawn at 2; the sheet's own pass the grain at 1 and the underlay
// at 2; the GPU backend's height pass the field at 1, its surface pass the height at 1,
// its optics pass the surface at 1; the sheet's pass the stain at 3, the optics of inked
// water the pigment field at 4 and the field at 5.
constexpr GLint kSurfaceUnit = 1, kSheetUnit = 2, kGrainUnit = 1, kUnderlayUnit = 2, kFieldUnit = 1,
                kPlainUnit = 1, kHeightsUnit = 1, kStainUnit = 3, kInkUnit = 4, kWaterFieldUnit = 5;
constexpr std::pair<Uniform, GLint> kTextureUnits[] = {
    {Uniform::SurfaceSampler, kSurfaceUnit}, {Uniform::SheetSampler, kSheetUnit},
    {Uniform::GrainSampler, kGrainUnit},     {Uniform::UnderlaySampler, kUnderlayUnit},
    {Uniform::FieldSampler, kFieldUnit},     {Uniform::PlainSampler, kPlainUnit},
    {Uniform::HeightsSampler, kHeightsUnit}, {Uniform::StainSampler, kStainUnit},
    {Uniform::InkSampler, kInkUnit},         {Uniform::WaterFieldSampler, kWaterFieldUnit},
};

struct Program {
  GLuint id = 0;  // 0: it did not compile or link
  std::array<GLint, kUniformCount> location{};
};

void set(const Program& p, Uniform u, float a) {
  glUniform1f(p.location[static_cast<int>(u)], a);
}
void set(const Program& p, Uniform u, float a, float b) {
  glUniform2f(p.location[static_cast<int>(u)], a, b);
}
void set(const Program& p, Uniform u, float a, float b, float c) {
  glUniform3f(p.location[static_cast<int>(u)], a, b, c);
}
void set(const Program& p, Uniform u, const float (&v)[3]) {
  set(p, u, v[0], v[1], v[2]);
}

// The GLSL compiler's or linker's message for a shader or program object: `getInfo` and
// `getLog` are glGetShaderiv and glGetShaderInfoLog, or their program counterparts.
template <typename GetInfo, typename GetLog>
std::string infoLog(GLuint object, GetInfo getInfo, GetLog getLog) {
  GLint length = 0;
  getInfo(object, GL_INFO_LOG_LENGTH, &length);
  std::string message(static_cast<std::size_t>(std::max(length, 1)), '\0');
  getLog(object, length, nullptr, message.data());
  return message.c_str();  // without the terminating zero
}

// Compiles `name`, with `defines` ("#define X\n" lines) inserted after its #version line.
GLuint compile(GLenum type, const std::string& name, const ShaderSources& sources,
               const std::string& defines, std::string& log) {
  const auto it = sources.find(name);
  if (it == sources.end()) {
    log += name + ": no such shader source\n";
    return 0;
  }
  std::string source = it->second;
  if (!defines.empty()) {
    const std::size_t version = source.find("#version");
    const std::size_t eol = version == std::string::npos ? 0 : source.find('\n', version);
    source.insert(eol == std::string::npos ? source.size() : eol + 1, defines);
  }
  const GLuint shader = glCreateShader(type);
  const char* text = source.c_str();
  glShaderSource(shader, 1, &text, nullptr);
  glCompileShader(shader);
  GLint ok = GL_FALSE;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (ok != GL_TRUE) {
    log += name + ": " + infoLog(shader, glGetShaderiv, glGetShaderInfoLog) + "\n";
    glDeleteShader(shader);
    return 0;
  }
  return shader;
}

// Compiles and links a program, `defines` inserted into both shaders; 0 with the GLSL
// messages appended to `log` on failure.
GLuint program(const std::string& vert, const std::string& frag, const ShaderSources& sources,
               std::string& log, const std::string& defines = "") {
  const GLuint vs = compile(GL_VERTEX_SHADER, vert, sources, defines, log);
  const GLuint fs = compile(GL_FRAGMENT_SHADER, frag, sources, defines, log);
  if (!vs || !fs) {
    if (vs) glDeleteShader(vs);
    if (fs) glDeleteShader(fs);
    return 0;
  }
  const GLuint p = glCreateProgram();
  glAttachShader(p, vs);
  glAttachShader(p, fs);
  glLinkProgram(p);
  glDeleteShader(vs);
  glDeleteShader(fs);
  GLint ok = GL_FALSE;
  glGetProgramiv(p, GL_LINK_STATUS, &ok);
  if (ok != GL_TRUE) {
    log += vert + " + " + frag + " " + defines +
           "(link): " + infoLog(p, glGetProgramiv, glGetProgramInfoLog) + "\n";
    glDeleteProgram(p);
    return 0;
  }
  return p;
}

// The sheet's grain: tileable value noise, a fine tooth (periods of 2 to 16 units) over a
// faint broad mottling (128 to 512), generated once and deterministic, so renders are
// identical everywhere.
std::vector<std::uint8_t> makeGrain(int size) {
  std::uint32_t state = 0x9e3779b9u;
  auto next = [&state] {
    state ^= state << 13;
    state ^= state >> 17;
    state ^= state << 5;
    return static_cast<float>(state & 0xffffffu) / float(0xffffff);
  };
  std::vector<float> sum(static_cast<std::size_t>(size * size), 0.0f);
  float total = 0;
  for (int period : {512, 256, 128, 16, 8, 4, 2}) {
    const int cells = size / period;
    std::vector<float> lattice(static_cast<std::size_t>(cells * cells));
    for (float& v : lattice) v = next();
    const float amplitude = period >= 128 ? 0.25f : std::sqrt(static_cast<float>(period)) * 0.5f;
    total += amplitude;
    for (int y = 0; y < size; ++y) {
      for (int x = 0; x < size; ++x) {
        const float fx = static_cast<float>(x) / period, fy = static_cast<float>(y) / period;
        const int x0 = static_cast<int>(fx), y0 = static_cast<int>(fy);
        float tx = fx - x0, ty = fy - y0;
        tx = tx * tx * (3 - 2 * tx);
        ty = ty * ty * (3 - 2 * ty);
        auto at = [&](int i, int j) {
          return lattice[static_cast<std::size_t>((j % cells) * cells + (i % cells))];
        };
        const float top = at(x0, y0) + (at(x0 + 1, y0) - at(x0, y0)) * tx;
        const float bottom = at(x0, y0 + 1) + (at(x0 + 1, y0 + 1) - at(x0, y0 + 1)) * tx;
        sum[static_cast<std::size_t>(y * size + x)] += amplitude * (top + (bottom - top) * ty);
      }
    }
  }
  std::vector<std::uint8_t> out(sum.size());
  for (std::size_t i = 0; i < sum.size(); ++i) {
    const float v = 0.5f + 2.2f * (sum[i] / total - 0.5f);
    out[i] = static_cast<std::uint8_t>(std::clamp(v, 0.0f, 1.0f) * 255.0f + 0.5f);
  }
  return out;
}

// One texel per canvas unit, tiling every kGrainSize units.
constexpr int kGrainSize = 1024;

// A colour per region for the debug view: well spread hues, stable for a region ID.
void regionColor(RegionId id, float& r, float& g, float& b) {
  std::uint32_t h = id * 2654435761u;
  h ^= h >> 15;
  const float hue = static_cast<float>(h % 360u) / 60.0f;
  const float x = 1.0f - std::abs(std::fmod(hue, 2.0f) - 1.0f);
  const float c = 0.85f, m = 0.1f;
  const int sector = static_cast<int>(hue);
  const float rgb[6][3] = {{c, x, 0}, {x, c, 0}, {0, c, x}, {0, x, c}, {x, 0, c}, {c, 0, x}};
  r = rgb[sector][0] + m;
  g = rgb[sector][1] + m;
  b = rgb[sector][2] + m;
}

// Filtering and wrapping of the bound 2D texture.
void setSampling(GLenum minFilter, GLenum wrap) {
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, static_cast<GLint>(minFilter));
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, static_cast<GLint>(wrap));
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, static_cast<GLint>(wrap));
}

// (Re)allocates `texture` at width x height, RGBA8 (or GL_R32F or GL_RG32F, sampled
// nearest; or GL_RGBA32F, sampled linearly).
void allocateTexture(GLuint texture, int width, int height, GLenum format = GL_RGBA8) {
  glBindTexture(GL_TEXTURE_2D, texture);
  if (format == GL_RGBA8) {
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, width, height, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
    setSampling(GL_LINEAR, GL_CLAMP_TO_EDGE);
  } else if (format == GL_RGBA32F) {
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA32F, width, height, 0, GL_RGBA, GL_FLOAT, nullptr);
    setSampling(GL_LINEAR, GL_CLAMP_TO_EDGE);
  } else {
    glTexImage2D(GL_TEXTURE_2D, 0, static_cast<GLint>(format), width, height, 0,
                 format == GL_R32F ? GL_RED : GL_RG, GL_FLOAT, nullptr);
    setSampling(GL_NEAREST, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  }
}

// (Re)allocates `texture` at width x height and attaches it to `framebuffer`.
void makeRenderTexture(GLuint texture, GLuint framebuffer, int width, int height,
                       GLenum format = GL_RGBA8) {
  allocateTexture(texture, width, height, format);
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, texture, 0);
}

// A float as a GLSL literal that reads back as the same float (with a point: "3" would be
// an int).
std::string glslFloat(float v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.9g", static_cast<double>(v));
  std::string s = text;
  if (s.find_first_of(".e") == std::string::npos) s += ".0";
  return s;
}

// The constants the shaders share with WaterField (water_field.h), defined in every
// fragment shader from the one definition, as #defines after its #version line.
const std::string& sharedConstants() {
  static const std::string defines =
      "#define K_THRESHOLD " + glslFloat(WaterField::kThreshold) + "\n#define K_CONTACT_SLOPE " +
      glslFloat(kContactSlope) + "\n#define K_RIM_SLOPE " + glslFloat(kRimSlope) +
      "\n#define K_SHEET_GAIN_RANGE " + glslFloat(kSheetGainRange) + "\n#define K_GAIN_KNEE " +
      glslFloat(kGainKnee) + "\n#define K_GAIN_ABOVE_KNEE " + glslFloat(kGainAboveKnee) +
      "\n#define K_SPREAD_HEIGHT " + glslFloat(kSpreadHeight) + "\n#define K_POOL_TOP " +
      glslFloat(kPoolTop) + "\n#define K_MIRROR_DOWN " + glslFloat(kMirrorDown) +
      "\n#define K_MIRROR_RIM " + glslFloat(kMirrorRim) + "\n#define K_SKY_TOWARDS_LIGHT " +
      glslFloat(kSkyTowardsLight) + "\n#define K_POOL_INK_DEPTH " + glslFloat(kPoolInkDepth) +
      "\n#define K_THICKNESS_PER_CAP " + glslFloat(kThicknessPerCap) + "\n";
  return defines;
}

// The program of one variant, its uniform locations looked up and its samplers bound to
// their texture units; id 0 with the GLSL messages appended to `log` on failure.
Program makeProgram(Shader shader, const ShaderSources& sources, std::string& log) {
  const ShaderVariant& v = kShaderVariants[static_cast<int>(shader)];
  Program p;
  p.id = program(v.vertex, v.fragment, sources, log, v.defines + sharedConstants());
  p.location.fill(-1);
  if (!p.id) return p;
  for (int u = 0; u < kUniformCount; ++u)
    p.location[u] = glGetUniformLocation(p.id, kUniformNames[u].second);
  glUseProgram(p.id);
  for (const auto& [sampler, unit] : kTextureUnits)
    glUniform1i(p.location[static_cast<int>(sampler)], unit);
  glUseProgram(0);
  return p;
}

struct Disc {
  float x, y, radius, r, g, b;
};

// Towards the light, unit length; its height above the sheet at least 0.05 of its length
// (a light at the horizon would cast an endless shadow).
struct Light {
  float x, y, z;
};
Light unitLight(const RenderSettings& rs) {
  const float lz = std::max(rs.lightZ, 0.05f);
  const float norm = std::hypot(rs.lightX, rs.lightY, lz);
  return {rs.lightX / norm, rs.lightY / norm, lz / norm};
}

// How far (canvas units) the shadow falls from the water: farther for a lower light. A
// fraction of the tallest water's height: a sessile drop's shadow reaches past its rim
// by less than its top's, and water far from a drop never shows it.
constexpr float kShadowReach = 0.45f;
float shadowReach(const Light& light, float heightCap) {
  return heightCap * kShadowReach / std::max(light.z, 0.2f);
}

// The lengths that size the splats, from the method's parameters and the render settings.
SplatSizes splatSizes(const Document& doc) {
  SplatSizes s;
  s.particleRadius = static_cast<float>(doc.painting.params.particleRadius);
  s.secondActionDistance = static_cast<float>(doc.painting.params.secondActionDistance);
  s.oneDrop = doc.render.dropSize * s.particleRadius;
  return s;
}

// Where this frame's field lies, and how far the shadow falls in it.
struct FrameLayout {
  int width = 0, height = 0;  // the framebuffer, pixels
  float zoom = 1;             // framebuffer pixels per canvas unit
  float heightCap = 1;        // the height large drops flatten to (SplatSizes)
  Light light{};
  // The shadow of water at p falls at p − shift (towards the light, farther for a lower
  // light): `shift` field texels, y up as the field's rows run.
  float shiftX = 0, shiftY = 0;
  int margin = 0;                       // field texels around the framebuffer's area
  int fieldWidth = 0, fieldHeight = 0;  // texels, multiples of 4
  FieldMapping map;                     // canvas to field texels
};

FrameLayout layOutFrame(const Document& doc, int width, int height, float heightCap) {
  const ViewSettings& view = doc.view;
  FrameLayout f;
  f.width = width;
  f.height = height;
  f.zoom = static_cast<float>(view.zoom);
  f.heightCap = heightCap;
  f.light = unitLight(doc.render);
  const float reach = shadowReach(f.light, heightCap) * f.zoom * kFieldScale;
  f.shiftX = f.light.x * reach;
  f.shiftY = -f.light.y * reach;
  f.margin =
      std::clamp((static_cast<int>(reach) + 8 + 7) / 8 * 8, kMinFieldMargin, kMaxFieldMargin);
  f.fieldWidth = ((width + 1) / 2 + 2 * f.margin + 3) / 4 * 4;
  f.fieldHeight = ((height + 1) / 2 + 2 * f.margin + 3) / 4 * 4;
  f.map.scale = f.zoom * kFieldScale;
  f.map.offsetX =
      (0.5f * static_cast<float>(width) - static_cast<float>(view.centerX) * f.zoom) * kFieldScale +
      static_cast<float>(f.margin);
  f.map.offsetY = (0.5f * static_cast<float>(height) - static_cast<float>(view.centerY) * f.zoom) *
                      kFieldScale +
                  static_cast<float>(f.margin);
  return f;
}

// The lists of tile rectangles (two triangles each, corners in pixels), one after the
// other in one vertex array: the water pass's, wet and shaded.
enum TileList { kWetTiles, kShadedTiles, kTileLists };

struct Tiles {
  std::vector<BlockShade> kind;                // what may touch each tile
  std::vector<BlockShade> rowKind, grownKind;  // the same grown by a field texel
  std::vector<float> lists[kTileLists];
  std::vector<float> vertices;  // the lists, one after the other
  GLint first[kTileLists] = {};
  GLsizei count[kTileLists] = {};
  // One rectangle over the whole framebuffer instead (in kWetTiles), water.frag's WHOLE_FRAME.
  bool wholeFrame = false;
  struct Run {  // a run of tiles [i0, i1) of one kind on a row, its rectangle from row j0
    int i0, i1;
    BlockShade kind;
    int j0;
  };
  std::vector<Run> openRuns, nextRuns;
};

}  // namespace

struct WaterRenderer::Gl {
  // The programs, one per variant, and GL's objects.
  std::array<Program, kShaderCount> programs;
  const Program& operator[](Shader s) const { return programs[static_cast<int>(s)]; }
  GLuint emptyVao = 0;
  GLuint discVao = 0, discBuffer = 0;
  GLuint tileVao = 0, tileBuffer = 0;
  GLuint grainTexture = 0, underlayTexture = 0;
  // What the water pass reads (WaterField::shaded), uploaded by the CPU backend, drawn
  // into (shadeFramebuffer) by the GPU backend.
  GLuint surfaceTexture = 0, shadeFramebuffer = 0;
  // The GPU backend's splats (one instance each, over a quad), field (RG32F) and surface.
  GLuint splatVao = 0, splatBuffer = 0, quadBuffer = 0;
  GLuint fieldTexture = 0, fieldFramebuffer = 0;      // RG32F: the field, field x height
  GLuint plainTexture = 0, plainFramebuffer = 0;      // R32F: the signed height
  GLuint heightsTexture = 0, heightsFramebuffer = 0;  // RGBA8: WaterField::surface()
  GLsizeiptr splatCapacity = 0;                       // bytes
  // Inks (docs/rendering.md, "Inks"), the GPU backend's: the splats' inks (one InkSplat an
  // instance, beside splatBuffer, in splatInkVao), the pigment field (RGBA32F: Σ ink·K, Σ K),
  // drawn into with the field (fieldInkFramebuffer: the field at 0, it at 1).
  GLuint splatInkVao = 0, splatInkBuffer = 0;
  GLsizeiptr splatInkCapacity = 0;
  GLuint inkTexture = 0, fieldInkFramebuffer = 0;
  // The stain's absorbance at the field's texels (RGBA32F; the CPU backend uploads it,
  // the GPU's draws its dots into it through stainFramebuffer's attachment 1), and the
  // GPU's dots (stainVao: stainBuffer, stainInkBuffer).
  GLuint stainTexture = 0, stainFramebuffer = 0;
  GLuint stainVao = 0, stainBuffer = 0, stainInkBuffer = 0;
  GLsizeiptr stainCapacity = 0, stainInkCapacity = 0;
  int stainWidth = 0, stainHeight = 0;
  GLuint sheetTexture = 0, sheetFramebuffer = 0;
  // Where a panned sheet is put together (sheetPass), then swapped with the sheet's.
  GLuint spareSheetTexture = 0, spareSheetFramebuffer = 0;
  float maxPointSize = 64;

  // What the GL objects hold now. The sheet is drawn only when what it shows changes
  // (sheetKey, and the view's centre), then copied in (or read by the whole-frame pass)
  // each frame.
  std::string sheetKey;  // all that the sheet shows but the view's centre
  int sheetWidth = 0, sheetHeight = 0;
  double sheetCenterX = 0, sheetCenterY = 0;  // the view's centre it shows
  double sheetAnchorX = 0, sheetAnchorY = 0;  // the centre it was last drawn whole for
  int sheetShiftX = 0, sheetShiftY = 0;       // pixels moved since (GL's axes, y up)
  bool sheetPanned = false;                   // moved since, keeping pixels drawn before
  std::size_t sheetPixelsDrawn = 0;           // by the last frame (sheetPixelsDrawn())
  int fieldWidth = 0, fieldHeight = 0;
  bool hasUnderlay = false;
  int underlayWidth = 1, underlayHeight = 1;      // pixels
  GLsizeiptr discCapacity = 0, tileCapacity = 0;  // bytes

  // The stain the sheet shows (stainPass): a copy of the painting's, to see it changed, with
  // the sizes its dots were made for; its dots and, for the CPU backend, its absorbance.
  Stain stainShown;
  std::string stainKey;
  FieldMapping stainMap;      // where the stain's texels lie (stainPass)
  unsigned stainVersion = 0;  // changes whenever what the stain shows does (the sheet's key)
  std::vector<FieldSplat> stainDots;
  std::vector<InkSplat> stainInks;
  std::vector<float> stainField;

  // The frame's CPU work, its buffers kept between frames so as not to reallocate.
  FrameWater water;  // positions, bodies, splats (water_field.h)
  WaterField field;  // the surface, and its shading
  Tiles tiles;
  std::vector<BlockShade> blocks;  // the field's blocks to shade
  std::vector<Disc> discs;
  const std::vector<FieldSplat> noSplats;  // the debug view's particles alone: an empty field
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
  Gl& g = *gl_;
  if (const GLubyte* name = glGetString(GL_RENDERER))
    glRenderer_ = reinterpret_cast<const char*>(name);
  shading_ = chooseShading(shading, glRenderer_);
  std::string log;
  for (int s = 0; s < kShaderCount; ++s) {
    if (gpuBackendOnly(Shader(s)) && shading_ != Shading::Gpu) continue;
    g.programs[s] = makeProgram(Shader(s), sources, log);
  }
  shaderLog_ = log;
  // The water needs every program but the discs'; the GPU backend its own too, and without
  // them the CPU backend draws.
  bool all = true, gpu = shading_ == Shading::Gpu;
  for (int s = 0; s < kShaderCount; ++s) {
    if (Shader(s) == Shader::Disc || g.programs[s].id) continue;
    if (gpuBackendOnly(Shader(s)))
      gpu = false;
    else
      all = false;
  }
  path_ = all ? RenderPath::Water : RenderPath::Discs;
  if (shading_ == Shading::Gpu && !gpu) shading_ = Shading::Cpu;

  GLfloat range[2] = {1, 64};
  glGetFloatv(GL_POINT_SIZE_RANGE, range);
  g.maxPointSize = range[1];

  glGenVertexArrays(1, &g.emptyVao);
  glGenVertexArrays(1, &g.discVao);
  glGenBuffers(1, &g.discBuffer);
  glBindVertexArray(g.discVao);
  glBindBuffer(GL_ARRAY_BUFFER, g.discBuffer);
  const GLsizei discStride = sizeof(Disc);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, discStride, nullptr);
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 1, GL_FLOAT, GL_FALSE, discStride,
                        reinterpret_cast<const void*>(sizeof(float) * 2));
  glEnableVertexAttribArray(2);
  glVertexAttribPointer(2, 3, GL_FLOAT, GL_FALSE, discStride,
                        reinterpret_cast<const void*>(sizeof(float) * 3));
  glGenVertexArrays(1, &g.tileVao);
  glGenBuffers(1, &g.tileBuffer);
  glBindVertexArray(g.tileVao);
  glBindBuffer(GL_ARRAY_BUFFER, g.tileBuffer);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 2 * sizeof(float), nullptr);
  glBindVertexArray(0);
  glBindBuffer(GL_ARRAY_BUFFER, 0);

  constexpr int kGrain = kGrainSize;
  const std::vector<std::uint8_t> grain = makeGrain(kGrain);
  glGenTextures(1, &g.grainTexture);
  glBindTexture(GL_TEXTURE_2D, g.grainTexture);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_R8, kGrain, kGrain, 0, GL_RED, GL_UNSIGNED_BYTE, grain.data());
  glGenerateMipmap(GL_TEXTURE_2D);
  setSampling(GL_LINEAR_MIPMAP_LINEAR, GL_REPEAT);

  glGenTextures(1, &g.surfaceTexture);
  glGenFramebuffers(1, &g.shadeFramebuffer);
  glGenTextures(1, &g.fieldTexture);
  glGenFramebuffers(1, &g.fieldFramebuffer);
  glGenTextures(1, &g.plainTexture);
  glGenFramebuffers(1, &g.plainFramebuffer);
  glGenTextures(1, &g.heightsTexture);
  glGenFramebuffers(1, &g.heightsFramebuffer);
  // The splats: a quad's four corners, and one instance per splat (FieldSplat's floats).
  glGenVertexArrays(1, &g.splatVao);
  glGenBuffers(1, &g.quadBuffer);
  glGenBuffers(1, &g.splatBuffer);
  static_assert(sizeof(FieldSplat) == 5 * sizeof(float), "a splat is five floats");
  const float quad[] = {-1, -1, 1, -1, -1, 1, 1, 1};
  glBindBuffer(GL_ARRAY_BUFFER, g.quadBuffer);
  glBufferData(GL_ARRAY_BUFFER, sizeof quad, quad, GL_STATIC_DRAW);
  // The bound vertex array's quad corners (0) and splats (1, 2: FieldSplat's floats, one an
  // instance) from `splats`.
  auto splatAttributes = [&](GLuint splats) {
    glBindBuffer(GL_ARRAY_BUFFER, g.quadBuffer);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 2 * sizeof(float), nullptr);
    glBindBuffer(GL_ARRAY_BUFFER, splats);
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 4, GL_FLOAT, GL_FALSE, sizeof(FieldSplat), nullptr);
    glVertexAttribDivisor(1, 1);
    glEnableVertexAttribArray(2);
    glVertexAttribPointer(2, 1, GL_FLOAT, GL_FALSE, sizeof(FieldSplat),
                          reinterpret_cast<const void*>(4 * sizeof(float)));
    glVertexAttribDivisor(2, 1);
  };
  glBindVertexArray(g.splatVao);
  splatAttributes(g.splatBuffer);
  // The inked splats and the stain's dots: the same, and an InkSplat an instance at 3.
  glGenBuffers(1, &g.splatInkBuffer);
  glGenBuffers(1, &g.stainBuffer);
  glGenBuffers(1, &g.stainInkBuffer);
  glGenVertexArrays(1, &g.splatInkVao);
  glGenVertexArrays(1, &g.stainVao);
  static_assert(sizeof(InkSplat) == 3 * sizeof(float), "an ink is three floats");
  for (const auto& [vao, splats, inks] :
       {std::tuple{g.splatInkVao, g.splatBuffer, g.splatInkBuffer},
        std::tuple{g.stainVao, g.stainBuffer, g.stainInkBuffer}}) {
    glBindVertexArray(vao);
    splatAttributes(splats);
    glBindBuffer(GL_ARRAY_BUFFER, inks);
    glEnableVertexAttribArray(3);
    glVertexAttribPointer(3, 3, GL_FLOAT, GL_FALSE, sizeof(InkSplat), nullptr);
    glVertexAttribDivisor(3, 1);
  }
  glGenTextures(1, &g.inkTexture);
  glGenFramebuffers(1, &g.fieldInkFramebuffer);
  glGenTextures(1, &g.stainTexture);
  glGenFramebuffers(1, &g.stainFramebuffer);
  glBindVertexArray(0);
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  glGenTextures(1, &g.sheetTexture);
  glGenFramebuffers(1, &g.sheetFramebuffer);
  glGenTextures(1, &g.spareSheetTexture);
  glGenFramebuffers(1, &g.spareSheetFramebuffer);
  glGenTextures(1, &g.underlayTexture);
  glBindTexture(GL_TEXTURE_2D, 0);
}

WaterRenderer::~WaterRenderer() {
  Gl& g = *gl_;
  for (const Program& p : g.programs)
    if (p.id) glDeleteProgram(p.id);
  const GLuint textures[] = {
      g.surfaceTexture,    g.fieldTexture, g.plainTexture,    g.heightsTexture, g.sheetTexture,
      g.spareSheetTexture, g.grainTexture, g.underlayTexture, g.inkTexture,     g.stainTexture};
  glDeleteTextures(std::size(textures), textures);
  const GLuint framebuffers[] = {
      g.sheetFramebuffer, g.spareSheetFramebuffer, g.shadeFramebuffer,    g.fieldFramebuffer,
      g.plainFramebuffer, g.heightsFramebuffer,    g.fieldInkFramebuffer, g.stainFramebuffer};
  glDeleteFramebuffers(std::size(framebuffers), framebuffers);
  const GLuint buffers[] = {g.discBuffer,     g.tileBuffer,  g.quadBuffer,    g.splatBuffer,
                            g.splatInkBuffer, g.stainBuffer, g.stainInkBuffer};
  glDeleteBuffers(std::size(buffers), buffers);
  const GLuint arrays[] = {g.emptyVao, g.discVao, g.tileVao, g.splatVao, g.splatInkVao, g.stainVao};
  glDeleteVertexArrays(std::size(arrays), arrays);
}

void WaterRenderer::setDocumentFolder(const std::string& folder) {
  if (folder == documentFolder_) return;
  documentFolder_ = folder;
  underlayPath_.clear();  // resolve again
  underlayError_.clear();
  gl_->hasUnderlay = false;
  gl_->sheetKey.clear();
}

namespace {

// The underlay's texture from its pixels (RGBA), mipmapped.
void uploadUnderlay(WaterRenderer::Gl& g, const Picture& picture) {
  glBindTexture(GL_TEXTURE_2D, g.underlayTexture);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, picture.width, picture.height, 0, GL_RGBA,
               GL_UNSIGNED_BYTE, picture.pixels.data());
  glGenerateMipmap(GL_TEXTURE_2D);
  setSampling(GL_LINEAR_MIPMAP_LINEAR, GL_CLAMP_TO_EDGE);
  glBindTexture(GL_TEXTURE_2D, 0);
  g.hasUnderlay = true;
  g.underlayWidth = picture.width;
  g.underlayHeight = picture.height;
}

}  // namespace

void WaterRenderer::updateUnderlay(const SheetSettings& sheet) {
  Gl& g = *gl_;
  // Another picture to show, or to fail to: the sheet is drawn again.
  auto startOver = [&](std::string key) {
    underlayPath_ = std::move(key);
    underlayError_.clear();
    g.hasUnderlay = false;
    g.sheetKey.clear();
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
    uploadUnderlay(g, picture);
    return;
  }
  if (sheet.underlay.empty()) {
    if (g.hasUnderlay) g.sheetKey.clear();  // draw the sheet again, without it
    underlayPath_.clear();
    underlayError_.clear();
    g.hasUnderlay = false;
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
  uploadUnderlay(g, picture);
}

namespace {

void setViewUniforms(const Program& p, const ViewSettings& view, int width, int height,
                     float maxPoint) {
  set(p, Uniform::Center, static_cast<float>(view.centerX), static_cast<float>(view.centerY));
  set(p, Uniform::Zoom, static_cast<float>(view.zoom));
  set(p, Uniform::Framebuffer, static_cast<float>(width), static_cast<float>(height));
  set(p, Uniform::MaxPointSize, maxPoint);
}

// tiles.vert's mapping: corners (framebuffer pixels) into a target of targetWidth x
// targetHeight texels at `scale` texels per pixel plus `offset`, and into the field.
void setTileUniforms(const Program& p, int targetWidth, int targetHeight, float scale, float offset,
                     const FrameLayout& f) {
  set(p, Uniform::FramebufferHeight, static_cast<float>(f.height));
  set(p, Uniform::TargetSize, static_cast<float>(targetWidth), static_cast<float>(targetHeight));
  set(p, Uniform::Scale, scale);
  set(p, Uniform::Offset, offset);
  set(p, Uniform::FieldScale, kFieldScale);
  set(p, Uniform::Margin, static_cast<float>(f.margin));
  set(p, Uniform::FieldSize, static_cast<float>(f.fieldWidth), static_cast<float>(f.fieldHeight));
}

// Uploads `bytes` into the bound array buffer, reallocating only when it must grow.
void upload(GLsizeiptr& capacity, const void* data, GLsizeiptr bytes) {
  if (bytes > capacity) {
    capacity = std::max(bytes, capacity * 2);
    glBufferData(GL_ARRAY_BUFFER, capacity, nullptr, GL_DYNAMIC_DRAW);
  }
  glBufferSubData(GL_ARRAY_BUFFER, 0, bytes, data);
}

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

// Stage, on the CPU: the water's height and slope (water_field.h), and with inks the
// pigment field.
void fieldPass(WaterRenderer::Gl& g, const FrameLayout& f, const std::vector<FieldSplat>& splats,
               const std::vector<InkSplat>* inks) {
  g.field.resize(f.fieldWidth, f.fieldHeight);
  g.field.build(splats, f.map, f.heightCap, inks);
}

// True when the two stains hold the same dots.
bool sameStain(const Stain& a, const Stain& b) {
  if (a.position.size() != b.position.size() || a.pigment.size() != b.pigment.size()) return false;
  for (std::size_t i = 0; i < a.position.size(); ++i)
    if (a.position[i] != b.position[i]) return false;
  for (std::size_t i = 0; i < a.pigment.size(); ++i)
    if (!(a.pigment[i] == b.pigment[i]).all()) return false;
  return true;
}

// Stage, on the CPU: whether the stain the sheet shows changed (its dots, or the sizes its
// dots are made with): then a copy of it is kept and the sheet is drawn again (its key
// holds stainVersion). Nothing to do for a painting without a stain.
void noteStain(WaterRenderer::Gl& g, const Stain& stain, const SplatSizes& sizes) {
  if (stain.empty() && g.stainShown.empty()) return;
  char key[96];
  std::snprintf(key, sizeof key, "%a %a %a", sizes.particleRadius, sizes.secondActionDistance,
                sizes.oneDrop);
  if (key == g.stainKey && sameStain(stain, g.stainShown)) return;
  g.stainKey = key;
  g.stainShown = stain;
  ++g.stainVersion;
}

// Stage, when the sheet is drawn and there is a stain: the stain's absorbance at the field's
// texels for this view, into the stain texture: on the CPU (buildStainField, uploaded) or
// drawn by the GPU (its dots as instanced quads, splat.frag's INK variant, added by
// blending), as the water's field is by each backend.
void stainPass(WaterRenderer::Gl& g, const FrameLayout& f, const SplatSizes& sizes,
               Shading shading) {
  buildStainSplats(g.stainShown, sizes, f.map.scale, g.stainDots, g.stainInks);
  g.stainMap = f.map;
  if (g.stainWidth != f.fieldWidth || g.stainHeight != f.fieldHeight) {
    g.stainWidth = f.fieldWidth;
    g.stainHeight = f.fieldHeight;
    allocateTexture(g.stainTexture, f.fieldWidth, f.fieldHeight, GL_RGBA32F);
    if (shading == Shading::Gpu) {
      glBindFramebuffer(GL_FRAMEBUFFER, g.stainFramebuffer);
      glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT1, GL_TEXTURE_2D, g.stainTexture,
                             0);
      const GLenum second[] = {GL_NONE, GL_COLOR_ATTACHMENT1};  // the ink's output alone
      glDrawBuffers(2, second);
    }
  }
  if (shading != Shading::Gpu) {
    buildStainField(g.stainDots, g.stainInks, f.map, f.fieldWidth, f.fieldHeight, g.stainField);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    glBindTexture(GL_TEXTURE_2D, g.stainTexture);
    glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, f.fieldWidth, f.fieldHeight, GL_RGBA, GL_FLOAT,
                    g.stainField.data());
    return;
  }
  glBindFramebuffer(GL_FRAMEBUFFER, g.stainFramebuffer);
  glViewport(0, 0, f.fieldWidth, f.fieldHeight);
  glClearColor(0, 0, 0, 0);
  glClear(GL_COLOR_BUFFER_BIT);
  if (g.stainDots.empty()) return;
  const Program& p = g[Shader::SplatInk];
  glUseProgram(p.id);
  set(p, Uniform::Map, f.map.scale, f.map.offsetX, f.map.offsetY);
  set(p, Uniform::FieldSize, static_cast<float>(f.fieldWidth), static_cast<float>(f.fieldHeight));
  glBindVertexArray(g.stainVao);
  glBindBuffer(GL_ARRAY_BUFFER, g.stainBuffer);
  upload(g.stainCapacity, g.stainDots.data(),
         static_cast<GLsizeiptr>(g.stainDots.size() * sizeof(FieldSplat)));
  glBindBuffer(GL_ARRAY_BUFFER, g.stainInkBuffer);
  upload(g.stainInkCapacity, g.stainInks.data(),
         static_cast<GLsizeiptr>(g.stainInks.size() * sizeof(InkSplat)));
  glEnable(GL_BLEND);
  glBlendFunc(GL_ONE, GL_ONE);
  glDrawArraysInstanced(GL_TRIANGLE_STRIP, 0, 4, static_cast<GLsizei>(g.stainDots.size()));
  glDisable(GL_BLEND);
}

// The bound mipmapped texture's minifying filter for reads at level `lod`: at level 0
// (zoomed in) trilinear filtering weighs level 1 by 0, so bilinear filtering of level 0
// gives the same values from half the texels (on llvmpipe, half the sheet's cost).
void filterForLevel(float lod) {
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER,
                  lod > 0 ? GL_LINEAR_MIPMAP_LINEAR : GL_LINEAR);
}

// The sheet (colour, grain, underlay) for this view, drawn into the bound framebuffer
// (viewport 0, 0, width, height; where the scissor lets it, when that is on).
void drawSheet(const WaterRenderer::Gl& g, const Document& doc, const PicturePlacement& placed,
               int width, int height) {
  const ViewSettings& view = doc.view;
  const SheetSettings& sheet = doc.sheet;
  const bool stained = !g.stainShown.empty();
  const Program& p =
      g[g.hasUnderlay ? (stained ? Shader::SheetUnderlayStain : Shader::SheetUnderlay)
                      : (stained ? Shader::SheetStain : Shader::Sheet)];
  glUseProgram(p.id);
  setViewUniforms(p, view, width, height, g.maxPointSize);
  if (stained) {
    set(p, Uniform::StainMap, g.stainMap.scale, g.stainMap.offsetX, g.stainMap.offsetY);
    set(p, Uniform::StainSize, static_cast<float>(g.stainWidth), static_cast<float>(g.stainHeight));
    glActiveTexture(GL_TEXTURE0 + kStainUnit);
    glBindTexture(GL_TEXTURE_2D, g.stainTexture);
  }
  // One grain texel per canvas unit: coarser levels when zoomed out. One picture pixel
  // covers scale * zoom framebuffer pixels: coarser levels below one.
  const float grainLod = std::max(0.0f, -std::log2(static_cast<float>(view.zoom)));
  const float underlayLod =
      std::max(0.0f, -std::log2(static_cast<float>(placed.scale * view.zoom)));
  glActiveTexture(GL_TEXTURE0 + kGrainUnit);
  glBindTexture(GL_TEXTURE_2D, g.grainTexture);
  filterForLevel(grainLod);
  glActiveTexture(GL_TEXTURE0 + kUnderlayUnit);
  glBindTexture(GL_TEXTURE_2D, g.underlayTexture);
  if (g.hasUnderlay) filterForLevel(underlayLod);
  glActiveTexture(GL_TEXTURE0);
  set(p, Uniform::GrainSize, static_cast<float>(kGrainSize));
  set(p, Uniform::GrainLod, grainLod);
  set(p, Uniform::UnderlayLod, underlayLod);
  set(p, Uniform::UnderlayOpacity, sheet.underlayOpacity);
  set(p, Uniform::UnderlayOrigin, static_cast<float>(placed.offset.x()),
      static_cast<float>(placed.offset.y()));
  set(p, Uniform::UnderlaySize, static_cast<float>(placed.scale * g.underlayWidth),
      static_cast<float>(placed.scale * g.underlayHeight));
  set(p, Uniform::SheetColor, sheet.color.r, sheet.color.g, sheet.color.b);
  set(p, Uniform::Texture, sheet.texture);
  glBindVertexArray(g.emptyVao);
  glDrawArrays(GL_TRIANGLES, 0, 3);
}

// How far from a whole number of pixels a pan may be and still move the sheet drawn
// already (sheetPass): the view's centre is a double, moved by pixels over the zoom, so a
// pan of whole pixels lands within about 1e-12 px of one; a millionth of a pixel is far
// below what the sheet's own float arithmetic resolves.
constexpr double kWholePixel = 1e-6;

// When the view's centre has moved by a whole number of pixels since the sheet was last
// drawn whole, and at least half of the sheet drawn now stays on screen: true, with how far
// to move it, (sx, sy) in pixels, GL's axes (y up): pixel (x, y) takes what (x + sx, y + sy)
// holds. Reckoned from the centre it was drawn whole for, so that rounding does not add up
// over many pans.
bool wholePixelPan(const WaterRenderer::Gl& g, const ViewSettings& view, int& sx, int& sy) {
  const double px = (view.centerX - g.sheetAnchorX) * view.zoom;
  const double py = -(view.centerY - g.sheetAnchorY) * view.zoom;  // canvas y runs down
  const double rx = std::round(px), ry = std::round(py);
  if (!(std::abs(px - rx) <= kWholePixel && std::abs(py - ry) <= kWholePixel)) return false;
  if (std::abs(rx) > 1e9 || std::abs(ry) > 1e9) return false;
  sx = static_cast<int>(rx) - g.sheetShiftX;
  sy = static_cast<int>(ry) - g.sheetShiftY;
  const double kept = static_cast<double>(std::max(0, g.sheetWidth - std::abs(sx))) *
                      std::max(0, g.sheetHeight - std::abs(sy));
  return kept >= 0.5 * g.sheetWidth * g.sheetHeight;
}

// The sheet drawn already, moved by (sx, sy) (wholePixelPan): copied from its texture into
// the spare one, which becomes the sheet's (a copy within one texture is undefined where
// the two parts overlap); then the strips it does not cover drawn, as a whole sheet's
// pixels are (the same triangle, the same uniforms, through the scissor).
void shiftSheet(WaterRenderer::Gl& g, const Document& doc, const PicturePlacement& placed, int sx,
                int sy) {
  const int width = g.sheetWidth, height = g.sheetHeight;
  const int x0 = std::max(0, -sx), x1 = std::min(width, width - sx);
  const int y0 = std::max(0, -sy), y1 = std::min(height, height - sy);
  std::swap(g.sheetTexture, g.spareSheetTexture);
  std::swap(g.sheetFramebuffer, g.spareSheetFramebuffer);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, g.spareSheetFramebuffer);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, g.sheetFramebuffer);
  glBlitFramebuffer(x0 + sx, y0 + sy, x1 + sx, y1 + sy, x0, y0, x1, y1, GL_COLOR_BUFFER_BIT,
                    GL_NEAREST);
  // The columns uncovered, whole; then the rows uncovered, between them.
  struct Strip {
    int x, y, w, h;
  };
  Strip strips[2];
  int count = 0;
  if (sx != 0) strips[count++] = {sx > 0 ? x1 : 0, 0, sx > 0 ? width - x1 : x0, height};
  if (sy != 0) strips[count++] = {x0, sy > 0 ? y1 : 0, x1 - x0, sy > 0 ? height - y1 : y0};
  glBindFramebuffer(GL_FRAMEBUFFER, g.sheetFramebuffer);
  glViewport(0, 0, width, height);
  glEnable(GL_SCISSOR_TEST);
  for (int i = 0; i < count; ++i) {
    const Strip& s = strips[i];
    glScissor(s.x, s.y, s.w, s.h);
    g.sheetPixelsDrawn += static_cast<std::size_t>(s.w) * s.h;
    drawSheet(g, doc, placed, width, height);
  }
  glDisable(GL_SCISSOR_TEST);
}

// Stage: the sheet for this view into the kept sheet texture, unless what it shows is
// unchanged since the last frame; when only the view's centre moved, by whole pixels (as
// while the painting is dragged), the sheet drawn already is moved and only the strips it
// uncovers are drawn (shiftSheet): on llvmpipe at 1280x800 the sheet drawn whole costs
// about 6 ms (the grain, read at every pixel). With a stain, its absorbance is worked out
// for this view first (stainPass), whenever the sheet is drawn, whole or in strips.
void sheetPass(WaterRenderer::Gl& g, const Document& doc, int width, int height,
               const FrameLayout& f, const SplatSizes& sizes, Shading shading) {
  const ViewSettings& view = doc.view;
  const SheetSettings& sheet = doc.sheet;
  // Where the underlay lies on the canvas: as saved with the sheet, or fitted into it.
  const PicturePlacement placed =
      sheet.underlayScale > 0
          ? PicturePlacement{sheet.underlayScale, Vec2(sheet.underlayX, sheet.underlayY)}
          : fitPicture(doc.painting.canvas, g.underlayWidth, g.underlayHeight);
  char key[320];
  std::snprintf(key, sizeof key, "%d %d %.17g %a %a %a %a %a %d %d %d %a %a %a %u", width, height,
                view.zoom, sheet.color.r, sheet.color.g, sheet.color.b, sheet.texture,
                sheet.underlayOpacity, g.hasUnderlay ? 1 : 0, doc.painting.canvas.width,
                doc.painting.canvas.height, placed.scale, placed.offset.x(), placed.offset.y(),
                g.stainShown.empty() ? 0u : g.stainVersion);
  const bool sameSheet = g.sheetKey == key;
  const bool sameCentre = view.centerX == g.sheetCenterX && view.centerY == g.sheetCenterY;
  g.sheetPixelsDrawn = 0;
  // A view at rest shows the sheet as drawn whole for it, as a fresh renderer draws it: the
  // pixels a pan kept were drawn for another centre, and a few in ten thousand differ by a
  // level or two from this one's (the canvas point, interpolated in float, rounds
  // differently), so the first frame that does not move draws it whole again.
  if (sameSheet && sameCentre && !g.sheetPanned) return;
  g.sheetCenterX = view.centerX;
  g.sheetCenterY = view.centerY;
  if (!g.stainShown.empty()) stainPass(g, f, sizes, shading);
  int sx = 0, sy = 0;
  if (sameSheet && !sameCentre && wholePixelPan(g, view, sx, sy)) {
    shiftSheet(g, doc, placed, sx, sy);
    g.sheetShiftX += sx;
    g.sheetShiftY += sy;
    g.sheetPanned = true;
    return;
  }
  if (g.sheetKey.empty() || g.sheetWidth != width || g.sheetHeight != height) {
    makeRenderTexture(g.sheetTexture, g.sheetFramebuffer, width, height);
    makeRenderTexture(g.spareSheetTexture, g.spareSheetFramebuffer, width, height);
    g.sheetWidth = width;
    g.sheetHeight = height;
  }
  g.sheetKey = key;
  g.sheetAnchorX = view.centerX;
  g.sheetAnchorY = view.centerY;
  g.sheetShiftX = g.sheetShiftY = 0;
  g.sheetPanned = false;
  g.sheetPixelsDrawn = static_cast<std::size_t>(width) * height;
  glBindFramebuffer(GL_FRAMEBUFFER, g.sheetFramebuffer);
  glViewport(0, 0, width, height);
  drawSheet(g, doc, placed, width, height);
}

// Stage, on the CPU: marks the tiles where water may show (from the field's wet blocks: one
// tile of 8x8 pixels is one 4x4 block of field texels) and those where only its shadow may
// (the shading reads the field's height `shift` texels away, bilinearly, and the water
// pass reads the shaded surface bilinearly: a wet block within a texel or two of the tile
// or of the tile shifted), and lists both kinds as rectangles in one vertex array; and the
// field's blocks to shade, each kind grown by a field texel.
void buildTiles(Tiles& t, const WaterField& field, const FrameLayout& f) {
  static_assert(kTile == 4 * kFieldDownscale, "a tile is one block of the field");
  const int tw = (f.width + kTile - 1) / kTile, th = (f.height + kTile - 1) / kTile;
  const int margin = f.margin;
  const float shiftX = f.shiftX, shiftY = f.shiftY;
  t.kind.assign(static_cast<std::size_t>(tw) * th, BlockShade::None);
  const int bw = field.width() / 4, bh = field.height() / 4;
  const std::vector<std::uint8_t>& wet = field.wetBlocks();
  auto blockOf = [](float texel, int blocks) {
    return std::clamp(static_cast<int>(std::floor(texel / 4)), 0, blocks - 1);
  };
  for (int j = 0; j < th; ++j) {
    // Texel rows bottom-up: the tile's block row, and the blocks its shadow reads.
    const int rowBottom = field.height() - margin - 4 * (j + 1);
    const int by = rowBottom / 4;
    const int sy0 = blockOf(static_cast<float>(rowBottom) - 2 + std::min(0.0f, shiftY), bh);
    const int sy1 = blockOf(static_cast<float>(rowBottom) + 6 + std::max(0.0f, shiftY), bh);
    BlockShade* row = t.kind.data() + static_cast<std::size_t>(j) * tw;
    for (int i = 0; i < tw; ++i) {
      const int columnLeft = margin + 4 * i;
      const int bx = columnLeft / 4;
      if (wet[static_cast<std::size_t>(by) * bw + bx]) {
        row[i] = BlockShade::Water;
        continue;
      }
      const int sx0 = blockOf(static_cast<float>(columnLeft) - 2 + std::min(0.0f, shiftX), bw);
      const int sx1 = blockOf(static_cast<float>(columnLeft) + 6 + std::max(0.0f, shiftX), bw);
      for (int y = sy0; y <= sy1 && row[i] == BlockShade::None; ++y)
        for (int x = sx0; x <= sx1; ++x)
          if (wet[static_cast<std::size_t>(y) * bw + x]) {
            row[i] = BlockShade::ShadowOnly;
            break;
          }
    }
  }
  // The blocks to shade: each kind grown by a field texel (in whole tiles), wet over
  // shaded, for the water pass's bilinear reads. Separable: along rows, then columns.
  const int grow = 1;
  t.rowKind.resize(t.kind.size());
  t.grownKind.resize(t.kind.size());
  for (int j = 0; j < th; ++j) {
    const BlockShade* in = t.kind.data() + static_cast<std::size_t>(j) * tw;
    BlockShade* row = t.rowKind.data() + static_cast<std::size_t>(j) * tw;
    for (int i = 0; i < tw; ++i) {
      BlockShade k = BlockShade::None;
      for (int d = std::max(0, i - grow); d <= std::min(tw - 1, i + grow); ++d)
        k = std::max(k, in[d]);
      row[i] = k;
    }
  }
  for (int j = 0; j < th; ++j) {
    BlockShade* row = t.grownKind.data() + static_cast<std::size_t>(j) * tw;
    std::fill_n(row, tw, BlockShade::None);
    for (int d = std::max(0, j - grow); d <= std::min(th - 1, j + grow); ++d) {
      const BlockShade* in = t.rowKind.data() + static_cast<std::size_t>(d) * tw;
      for (int i = 0; i < tw; ++i) row[i] = std::max(row[i], in[i]);
    }
  }
  // Rectangles of tiles of one kind, each drawn as two triangles (x, y of each corner, in
  // pixels, y down): runs along each row, a run carried down while the rows below it have
  // the same run. On a CPU rasterizer each primitive costs about as much as shading a
  // few hundred pixels (kRectanglePixels), so few and large ones are what is cheap; Mesa's llvmpipe
  // shades an axis-aligned pair of triangles as one rectangle, without going over the diagonal
  // twice.
  std::vector<float>(&out)[kTileLists] = t.lists;
  for (std::vector<float>& list : out) list.clear();
  using Run = Tiles::Run;
  auto emit = [&](const Run& r, int j1, int first) {
    const float x0 = static_cast<float>(r.i0 * kTile), x1 = static_cast<float>(r.i1 * kTile);
    const float y0 = static_cast<float>(r.j0 * kTile), y1 = static_cast<float>(j1 * kTile);
    const float v[] = {x0, y0, x1, y0, x0, y1, x0, y1, x1, y0, x1, y1};
    // Wet, then shaded.
    std::vector<float>& list = out[first + (r.kind == BlockShade::Water ? 0 : 1)];
    list.insert(list.end(), std::begin(v), std::end(v));
  };
  auto rectangles = [&](const std::vector<BlockShade>& kinds, int first) {
    std::vector<Run>& open = t.openRuns;
    std::vector<Run>& next = t.nextRuns;
    open.clear();
    for (int j = 0; j <= th; ++j) {
      next.clear();
      const BlockShade* row = j < th ? kinds.data() + static_cast<std::size_t>(j) * tw : nullptr;
      for (int i = 0; row && i < tw;) {
        const BlockShade kind = row[i];
        int end = i + 1;
        while (end < tw && row[end] == kind) ++end;
        if (kind != BlockShade::None) next.push_back({i, end, kind, j});
        i = end;
      }
      // Runs that match one above carry its rectangle on; the others above end here.
      std::size_t a = 0;
      for (Run& r : next) {
        while (a < open.size() && open[a].i0 < r.i0) emit(open[a++], j, first);
        if (a < open.size() && open[a].i0 == r.i0 && open[a].i1 == r.i1 && open[a].kind == r.kind)
          r.j0 = open[a++].j0;
      }
      while (a < open.size()) emit(open[a++], j, first);
      std::swap(open, next);
    }
  };
  rectangles(t.kind, kWetTiles);
  // Where water or shadow is nearly everywhere (drops all over the sheet), one rectangle
  // over the whole framebuffer costs less than many: on llvmpipe a rectangle costs about
  // what shading kRectanglePixels pixels does, and a shadow-only pixel half a wet one.
  // Tiles also need the sheet copied in first, which one pass over the whole frame reads
  // itself: a copy into a window costs llvmpipe about kSheetCopyShare of such a pass (into
  // a framebuffer object of our own format, less: a plain memory copy).
  double cost = kSheetCopyShare * static_cast<double>(tw) * kTile * th * kTile;
  for (int k : {kWetTiles, kShadedTiles}) {
    const std::vector<float>& v = out[k];
    for (std::size_t i = 0; i + 12 <= v.size(); i += 12)
      cost += (k == kWetTiles ? 1.0 : 0.5) * (v[i + 2] - v[i]) * (v[i + 5] - v[i + 1]) +
              kRectanglePixels;
  }
  t.wholeFrame = cost > static_cast<double>(tw) * kTile * th * kTile;
  // The shading keeps its blocks either way: in one pass over the whole frame, the texels
  // between them are read too, and hold the light of a sheet without shadow.
  if (t.wholeFrame) {
    out[kWetTiles].clear();
    out[kShadedTiles].clear();
    emit(Run{0, tw, BlockShade::Water, 0}, th, kWetTiles);
  }
  // One array: wet, then shaded.
  t.vertices.clear();
  for (int k = 0; k < kTileLists; ++k) {
    t.first[k] = static_cast<GLint>(t.vertices.size() / 2);
    t.count[k] = static_cast<GLsizei>(out[k].size() / 2);
    t.vertices.insert(t.vertices.end(), out[k].begin(), out[k].end());
  }
}

// Stage: the tiles' rectangles into the tile buffer, for the surface and water passes.
void uploadTiles(WaterRenderer::Gl& g) {
  glBindVertexArray(g.tileVao);
  glBindBuffer(GL_ARRAY_BUFFER, g.tileBuffer);
  upload(g.tileCapacity, g.tiles.vertices.data(),
         static_cast<GLsizeiptr>(g.tiles.vertices.size() * sizeof(float)));
}

// Stage, on the CPU: the field's blocks to shade, from the tiles grown (buildTiles): a tile
// of 8x8 pixels is one block of 4x4 field texels, shaded as the tile is marked; the blocks
// just past the frame's edges as the tiles at its edges, since the water pass reads the
// texels there bilinearly (a texel left unshaded there darkened the last pixels of water
// running off the frame).
void markBlocks(std::vector<BlockShade>& blocks, const Tiles& t, const FrameLayout& f) {
  const int bw = f.fieldWidth / 4, bh = f.fieldHeight / 4;
  const int tw = (f.width + kTile - 1) / kTile, th = (f.height + kTile - 1) / kTile;
  blocks.assign(static_cast<std::size_t>(bw) * bh, BlockShade::None);
  const int left = f.margin / 4, top = (f.fieldHeight - f.margin) / 4 - 1;  // tile (0, 0)
  for (int j = -1; j <= th; ++j)
    for (int i = -1; i <= tw; ++i) {
      const int bx = left + i, by = top - j;
      if (bx < 0 || bx >= bw || by < 0 || by >= bh) continue;
      blocks[static_cast<std::size_t>(by) * bw + bx] =
          t.grownKind[static_cast<std::size_t>(std::clamp(j, 0, th - 1)) * tw +
                      std::clamp(i, 0, tw - 1)];
    }
}

// The light and the looks of the water worked out once a frame, for either backend's
// optics (WaterField::shade, surface.frag).
SurfaceLook surfaceLook(const Document& doc, const FrameLayout& f) {
  const RenderSettings& rs = doc.render;
  SurfaceLook look;
  look.shiftX = f.shiftX;
  look.shiftY = f.shiftY;
  look.shadow = rs.shadow;
  const float flat = std::max(std::hypot(rs.lightX, rs.lightY), 1e-5f);
  look.lightFlatX = rs.lightX / flat;
  look.lightFlatY = rs.lightY / flat;
  const Light& light = f.light;
  const float halfway[3] = {light.x, light.y, light.z + 1.0f};
  const float halfwayNorm = std::hypot(halfway[0], halfway[1], halfway[2]);
  for (int i = 0; i < 3; ++i) look.halfway[i] = halfway[i] / halfwayNorm;
  look.tint[0] = rs.tint.r;
  look.tint[1] = rs.tint.g;
  look.tint[2] = rs.tint.b;
  look.tintStrength = rs.tintStrength;
  look.specular = rs.specular;
  look.sky = rs.sky;
  look.sheet[0] = doc.sheet.color.r;
  look.sheet[1] = doc.sheet.color.g;
  look.sheet[2] = doc.sheet.color.b;
  return look;
}

// The shaded surface's texture at the field's size, and for the GPU backend its
// framebuffers and textures of the field, the height and the surface.
void sizeShadeTextures(WaterRenderer::Gl& g, const FrameLayout& f, Shading shading) {
  if (f.fieldWidth == g.fieldWidth && f.fieldHeight == g.fieldHeight) return;
  g.fieldWidth = f.fieldWidth;
  g.fieldHeight = f.fieldHeight;
  makeRenderTexture(g.surfaceTexture, g.shadeFramebuffer, f.fieldWidth, f.fieldHeight);
  if (shading != Shading::Gpu) return;
  makeRenderTexture(g.fieldTexture, g.fieldFramebuffer, f.fieldWidth, f.fieldHeight, GL_RG32F);
  makeRenderTexture(g.plainTexture, g.plainFramebuffer, f.fieldWidth, f.fieldHeight, GL_R32F);
  makeRenderTexture(g.heightsTexture, g.heightsFramebuffer, f.fieldWidth, f.fieldHeight);
  // Inked water's splats draw into the field and the pigment field at once.
  allocateTexture(g.inkTexture, f.fieldWidth, f.fieldHeight, GL_RGBA32F);
  glBindFramebuffer(GL_FRAMEBUFFER, g.fieldInkFramebuffer);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, g.fieldTexture, 0);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT1, GL_TEXTURE_2D, g.inkTexture, 0);
  const GLenum both[] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1};
  glDrawBuffers(2, both);
}

// Stage, on the CPU: the surface's optics and shadow (WaterField::shade), on the blocks
// water or its shadow may touch.
void shadePass(WaterRenderer::Gl& g, const Document& doc, const FrameLayout& f) {
  markBlocks(g.blocks, g.tiles, f);
  g.field.shade(surfaceLook(doc, f), g.blocks);
}

// Stage: the CPU backend's shading into the surface texture the water pass reads.
void uploadShading(WaterRenderer::Gl& g, const FrameLayout& f) {
  sizeShadeTextures(g, f, Shading::Cpu);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  glBindTexture(GL_TEXTURE_2D, g.surfaceTexture);
  glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, f.fieldWidth, f.fieldHeight, GL_RGBA, GL_UNSIGNED_BYTE,
                  g.field.shaded().data());
}

// Binds `framebuffer` and a viewport over the field.
void bindFieldTarget(GLuint framebuffer, const FrameLayout& f) {
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
  glViewport(0, 0, f.fieldWidth, f.fieldHeight);
}

// Stage, GPU backend: the splats uploaded and added into the float field, one instanced
// quad each (splat.vert, splat.frag); then the water's height from it (heights.frag) and
// the surface's bytes, the height and its slope (field.frag); then the optics (surface.frag),
// into the texture the water pass reads. With inks (one per splat), the splats' inks too,
// into the pigment field beside the field, and the optics of inked water.
void gpuShadingPass(WaterRenderer::Gl& g, const Document& doc, const FrameLayout& f,
                    const std::vector<FieldSplat>& splats, const std::vector<InkSplat>* inks) {
  sizeShadeTextures(g, f, Shading::Gpu);
  bindFieldTarget(inks ? g.fieldInkFramebuffer : g.fieldFramebuffer, f);
  glClearColor(0, 0, 0, 0);
  glClear(GL_COLOR_BUFFER_BIT);
  if (!splats.empty()) {
    const Program& p = g[inks ? Shader::SplatInk : Shader::Splat];
    glUseProgram(p.id);
    set(p, Uniform::Map, f.map.scale, f.map.offsetX, f.map.offsetY);
    set(p, Uniform::FieldSize, static_cast<float>(f.fieldWidth), static_cast<float>(f.fieldHeight));
    glBindVertexArray(inks ? g.splatInkVao : g.splatVao);
    glBindBuffer(GL_ARRAY_BUFFER, g.splatBuffer);
    upload(g.splatCapacity, splats.data(),
           static_cast<GLsizeiptr>(splats.size() * sizeof(FieldSplat)));
    if (inks) {
      glBindBuffer(GL_ARRAY_BUFFER, g.splatInkBuffer);
      upload(g.splatInkCapacity, inks->data(),
             static_cast<GLsizeiptr>(inks->size() * sizeof(InkSplat)));
    }
    glEnable(GL_BLEND);
    glBlendFunc(GL_ONE, GL_ONE);
    glDrawArraysInstanced(GL_TRIANGLE_STRIP, 0, 4, static_cast<GLsizei>(splats.size()));
    glDisable(GL_BLEND);
  }
  glBindVertexArray(g.emptyVao);
  // The height, then the surface from it.
  for (const auto& [shader, framebuffer, unit, input] :
       {std::tuple{Shader::FieldHeights, g.plainFramebuffer, kFieldUnit, g.fieldTexture},
        std::tuple{Shader::FieldSurface, g.heightsFramebuffer, kPlainUnit, g.plainTexture}}) {
    bindFieldTarget(framebuffer, f);
    const Program& p = g[shader];
    glUseProgram(p.id);
    set(p, Uniform::HeightCap, f.heightCap);
    set(p, Uniform::CanvasScale, f.map.scale);
    glActiveTexture(GL_TEXTURE0 + static_cast<GLenum>(unit));
    glBindTexture(GL_TEXTURE_2D, input);
    glDrawArrays(GL_TRIANGLES, 0, 3);
  }

  bindFieldTarget(g.shadeFramebuffer, f);
  const SurfaceLook look = surfaceLook(doc, f);
  const Program& optics = g[inks ? Shader::FieldOpticsInk : Shader::FieldOptics];
  glUseProgram(optics.id);
  if (inks) {
    glActiveTexture(GL_TEXTURE0 + kInkUnit);
    glBindTexture(GL_TEXTURE_2D, g.inkTexture);
    glActiveTexture(GL_TEXTURE0 + kWaterFieldUnit);
    glBindTexture(GL_TEXTURE_2D, g.fieldTexture);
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
  glBindTexture(GL_TEXTURE_2D, g.heightsTexture);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glActiveTexture(GL_TEXTURE0);
}

// The GPU backend's water pass: one rectangle over the whole frame (no tiles: the GPU
// shades every pixel for little, and the CPU's work stays the same at any size).
void wholeFrameTiles(Tiles& t, const FrameLayout& f) {
  const float w = static_cast<float>(f.width), h = static_cast<float>(f.height);
  t.vertices.assign({0, 0, w, 0, 0, h, 0, h, w, 0, w, h});
  t.first[kWetTiles] = 0;
  t.count[kWetTiles] = 6;
  t.first[kShadedTiles] = 6;
  t.count[kShadedTiles] = 0;
  t.wholeFrame = true;
}

// Stage: the water, and the shadow alone, at full resolution (water.frag) into `target`:
// on the tiles, over the sheet copied in first, premultiplied, the framebuffer's alpha
// left as it is; or all of it in one pass over the whole frame, the sheet read by the
// shader. The sheet is seen through the water displaced by its tilt times its height
// times `bend` pixels (at the full height).
void waterPass(WaterRenderer::Gl& g, const ViewSettings& view, const FrameLayout& f, GLuint target,
               float bend) {
  const Tiles& t = g.tiles;
  const int width = f.width, height = f.height;
  if (!t.wholeFrame) {
    glBindFramebuffer(GL_READ_FRAMEBUFFER, g.sheetFramebuffer);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, target);
    glBlitFramebuffer(0, 0, width, height, 0, 0, width, height, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  }
  glBindFramebuffer(GL_FRAMEBUFFER, target);
  glViewport(0, 0, width, height);
  for (const auto& [unit, texture] :
       {std::pair{kSurfaceUnit, g.surfaceTexture}, std::pair{kSheetUnit, g.sheetTexture}}) {
    glActiveTexture(GL_TEXTURE0 + static_cast<GLenum>(unit));
    glBindTexture(GL_TEXTURE_2D, texture);
  }
  glActiveTexture(GL_TEXTURE0);
  glBindVertexArray(g.tileVao);
  if (!t.wholeFrame) {
    glEnable(GL_BLEND);
    glBlendFuncSeparate(GL_ONE, GL_ONE_MINUS_SRC_ALPHA, GL_ZERO, GL_ONE);
  }
  const Shader wet = t.wholeFrame ? Shader::WaterWholeFrame : Shader::Water;
  for (const auto& [list, shader] :
       {std::pair{kWetTiles, wet}, std::pair{kShadedTiles, Shader::WaterShadowOnly}}) {
    if (t.count[list] == 0) continue;
    const Program& p = g[shader];
    glUseProgram(p.id);
    setViewUniforms(p, view, width, height, g.maxPointSize);
    setTileUniforms(p, width, height, 1.0f, 0.0f, f);
    set(p, Uniform::Bend, bend);
    // The encoded height (0.5 + 0.5 h / cap) into the slope over a pixel of 1 / zoom units.
    set(p, Uniform::HeightSlope, 2.0f * f.heightCap * f.zoom);
    // The sheet's last texel (it is the frame's size): a uniform, since llvmpipe pays a
    // fifth of the pass for textureSize at every pixel.
    set(p, Uniform::SheetLast, static_cast<float>(width - 1), static_cast<float>(height - 1));
    // Towards the light along the sheet in the framebuffer's axes (y up), for the contact line.
    const float flat = std::max(std::hypot(f.light.x, f.light.y), 1e-5f);
    set(p, Uniform::LightFlat, f.light.x / flat, -f.light.y / flat);
    glDrawArrays(GL_TRIANGLES, t.first[list], t.count[list]);
  }
  glDisable(GL_BLEND);
  glViewport(0, 0, width, height);
}

// Stage, instead of the water's passes when a shader failed: the plain sheet colour.
void clearToSheet(GLuint target, const Rgb& sheet, int width, int height) {
  glBindFramebuffer(GL_FRAMEBUFFER, target);
  glViewport(0, 0, width, height);
  glClearColor(sheet.r, sheet.g, sheet.b, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
}

// Stage, on the CPU: plain discs, the fallback's water (`splatsAsDiscs`: one per splat,
// in the sheet colour tinted) and the debug view's particles (coloured by region).
void buildDiscs(std::vector<Disc>& discs, const FrameWater& water, const Document& doc,
                const SplatSizes& sizes, bool splatsAsDiscs) {
  discs.clear();
  if (splatsAsDiscs) {
    const Rgb& sheet = doc.sheet.color;
    const Rgb& tint = doc.render.tint;
    const float k = std::max(doc.render.tintStrength, 0.35f);
    const float r = sheet.r + (tint.r * 0.7f - sheet.r) * k;
    const float gr = sheet.g + (tint.g * 0.7f - sheet.g) * k;
    const float b = sheet.b + (tint.b * 0.7f - sheet.b) * k;
    for (const FieldSplat& s : water.splats)
      discs.push_back({s.x, s.y, s.radius * kEdgeAt * (s.weight >= 1.0f ? 1.0f : 0.8f), r, gr, b});
  }
  if (doc.view.showParticles) {
    for (std::size_t i = 0; i < water.x.size(); ++i) {
      Disc d{water.x[i], water.y[i], sizes.particleRadius, 0, 0, 0};
      regionColor(water.bodies[water.bodyOf[i]].region, d.r, d.g, d.b);
      discs.push_back(d);
    }
  }
}

// Stage: the discs, point sprites blended over the frame.
void discPass(WaterRenderer::Gl& g, const ViewSettings& view, int width, int height) {
  const Program& p = g[Shader::Disc];
  if (g.discs.empty() || !p.id) return;
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glUseProgram(p.id);
  setViewUniforms(p, view, width, height, g.maxPointSize);
  glBindVertexArray(g.discVao);
  glBindBuffer(GL_ARRAY_BUFFER, g.discBuffer);
  upload(g.discCapacity, g.discs.data(), static_cast<GLsizeiptr>(g.discs.size() * sizeof(Disc)));
  glDrawArrays(GL_POINTS, 0, static_cast<GLsizei>(g.discs.size()));
  glDisable(GL_BLEND);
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
  g.sheetPixelsDrawn = 0;  // the fallback (discs) draws no sheet of its own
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
  noteStain(g, current.stain, sizes);
  frameTimes_.stagesMs += lap(clock);

  const std::vector<FieldSplat>& splats = showWater ? g.water.splats : g.noSplats;
  if (path_ == RenderPath::Water) {
    const FrameLayout frame = layOutFrame(doc, width, height, sizes.heightCap());
    const float bend = frame.heightCap * doc.render.refraction * 1.4f * frame.zoom;
    if (shading_ == Shading::Gpu) {
      sheetPass(g, doc, width, height, frame, sizes, shading_);
      gpuShadingPass(g, doc, frame, splats, inks);
      wholeFrameTiles(g.tiles, frame);
      uploadTiles(g);
      waterPass(g, view, frame, target, bend);
      frameTimes_.callsMs += lap(clock);
    } else {
      fieldPass(g, frame, splats, inks);
      frameTimes_.stagesMs += lap(clock);
      sheetPass(g, doc, width, height, frame, sizes, shading_);
      frameTimes_.callsMs += lap(clock);
      buildTiles(g.tiles, g.field, frame);
      shadePass(g, doc, frame);
      frameTimes_.stagesMs += lap(clock);
      uploadShading(g, frame);
      uploadTiles(g);
      waterPass(g, view, frame, target, bend);
      frameTimes_.callsMs += lap(clock);
    }
  } else {
    clearToSheet(target, doc.sheet.color, width, height);
  }

  buildDiscs(g.discs, g.water, doc, sizes, path_ == RenderPath::Discs && showWater);
  frameTimes_.stagesMs += lap(clock);
  discPass(g, view, width, height);
  endFrame();
  frameTimes_.callsMs += lap(clock);
}

std::size_t WaterRenderer::sheetPixelsDrawn() const {
  return gl_->sheetPixelsDrawn;
}

ViewSettings fitCanvasView(const Canvas& canvas, int width, int height) {
  ViewSettings v;
  v.zoom = fittingZoom(canvas, width, height);
  v.centerX = canvas.width / 2.0;
  v.centerY = canvas.height / 2.0;
  return v;
}

}  // namespace wp
