#include "render/internal/gl_shared.h"

#include "render/water_field.h"

#include <algorithm>
#include <cstdio>
#include <utility>

namespace wp {
namespace {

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

constexpr std::pair<Uniform, GLint> kTextureUnits[] = {
    {Uniform::SurfaceSampler, kSurfaceUnit}, {Uniform::SheetSampler, kSheetUnit},
    {Uniform::GrainSampler, kGrainUnit},     {Uniform::UnderlaySampler, kUnderlayUnit},
    {Uniform::FieldSampler, kFieldUnit},     {Uniform::PlainSampler, kPlainUnit},
    {Uniform::HeightsSampler, kHeightsUnit}, {Uniform::StainSampler, kStainUnit},
    {Uniform::InkSampler, kInkUnit},         {Uniform::WaterFieldSampler, kWaterFieldUnit},
};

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

}  // namespace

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

void setViewUniforms(const Program& p, const ViewSettings& view, int width, int height,
                     float maxPoint) {
  set(p, Uniform::Center, static_cast<float>(view.centerX), static_cast<float>(view.centerY));
  set(p, Uniform::Zoom, static_cast<float>(view.zoom));
  set(p, Uniform::Framebuffer, static_cast<float>(width), static_cast<float>(height));
  set(p, Uniform::MaxPointSize, maxPoint);
}

void setSampling(GLenum minFilter, GLenum wrap) {
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, static_cast<GLint>(minFilter));
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, static_cast<GLint>(wrap));
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, static_cast<GLint>(wrap));
}

void allocateTexture(GLuint texture, int width, int height, GLenum format) {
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

void makeRenderTexture(GLuint texture, GLuint framebuffer, int width, int height, GLenum format) {
  allocateTexture(texture, width, height, format);
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, texture, 0);
}

void filterForLevel(float lod) {
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER,
                  lod > 0 ? GL_LINEAR_MIPMAP_LINEAR : GL_LINEAR);
}

void upload(GLsizeiptr& capacity, const void* data, GLsizeiptr bytes) {
  if (bytes > capacity) {
    capacity = std::max(bytes, capacity * 2);
    glBufferData(GL_ARRAY_BUFFER, capacity, nullptr, GL_DYNAMIC_DRAW);
  }
  glBufferSubData(GL_ARRAY_BUFFER, 0, bytes, data);
}

RenderTarget genRenderTarget() {
  RenderTarget t;
  glGenTextures(1, &t.texture);
  glGenFramebuffers(1, &t.framebuffer);
  return t;
}

void deleteRenderTarget(const RenderTarget& t) {
  glDeleteTextures(1, &t.texture);
  glDeleteFramebuffers(1, &t.framebuffer);
}

void ShadedSurface::resize(int width, int height) {
  if (width == width_ && height == height_) return;
  width_ = width;
  height_ = height;
  makeRenderTexture(target_.texture, target_.framebuffer, width, height);
}

SharedGl::SharedGl() {
  GLfloat range[2] = {1, 64};
  glGetFloatv(GL_POINT_SIZE_RANGE, range);
  maxPointSize_ = range[1];
  glGenVertexArrays(1, &emptyVao_);
  // The splats: a quad's four corners, and one instance per splat (FieldSplat's floats).
  glGenBuffers(1, &quadBuffer_);
  const float quad[] = {-1, -1, 1, -1, -1, 1, 1, 1};
  glBindBuffer(GL_ARRAY_BUFFER, quadBuffer_);
  glBufferData(GL_ARRAY_BUFFER, sizeof quad, quad, GL_STATIC_DRAW);
  glBindBuffer(GL_ARRAY_BUFFER, 0);
}

SharedGl::~SharedGl() {
  for (const Program& p : programs_)
    if (p.id) glDeleteProgram(p.id);
  glDeleteBuffers(1, &quadBuffer_);
  glDeleteVertexArrays(1, &emptyVao_);
}

void SharedGl::compile(const ShaderSources& sources, bool gpuBackend, std::string& log) {
  for (int s = 0; s < kShaderCount; ++s) {
    if (gpuBackendOnly(Shader(s)) && !gpuBackend) continue;
    programs_[s] = makeProgram(Shader(s), sources, log);
  }
}

void SharedGl::splatAttributes(GLuint splats, GLuint inks) const {
  static_assert(sizeof(FieldSplat) == 5 * sizeof(float), "a splat is five floats");
  glBindBuffer(GL_ARRAY_BUFFER, quadBuffer_);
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
  if (!inks) return;
  static_assert(sizeof(InkSplat) == 3 * sizeof(float), "an ink is three floats");
  glBindBuffer(GL_ARRAY_BUFFER, inks);
  glEnableVertexAttribArray(3);
  glVertexAttribPointer(3, 3, GL_FLOAT, GL_FALSE, sizeof(InkSplat), nullptr);
  glVertexAttribDivisor(3, 1);
}

}  // namespace wp
