#include "render/water_renderer.h"

#include "render/gl.h"

#include <stb_image.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <unordered_map>

namespace wp {
namespace {

// The field value at the water's edge. With one kernel (1 − r²/R²)³ of peak 1, the edge
// lies at r = R·√(1 − ∛T), so a drop's support radius is its visible radius / kEdgeAt.
constexpr float kThreshold = 0.25f;
const float kEdgeAt = std::sqrt(1.0f - std::cbrt(kThreshold));

// The field is drawn at 1/kFieldDownscale of the framebuffer's resolution (fill rate is
// the cost on a CPU rasterizer) with a margin, so that drops just off screen still splat in.
constexpr int kFieldDownscale = 2;
constexpr int kFieldMargin = 16;

// A spread body of water (a pool just painted, a line) is drawn particle by particle; a
// compact one (after S8 has pulled it within about L2) as one drop of area ∝ count.
// Between the two, by the region's spread / its drop radius, both fade across.
constexpr float kCompactSpread = 0.35f;
constexpr float kSpreadSpread = 0.75f;

struct FieldSplat {
  float x, y, radius, weight, height;
};
struct Disc {
  float x, y, radius, r, g, b;
};

GLuint compile(GLenum type, const std::string& name, const ShaderSources& sources,
               std::string& log) {
  const auto it = sources.find(name);
  if (it == sources.end()) {
    log += name + ": no such shader source\n";
    return 0;
  }
  const GLuint shader = glCreateShader(type);
  const char* text = it->second.c_str();
  glShaderSource(shader, 1, &text, nullptr);
  glCompileShader(shader);
  GLint ok = GL_FALSE;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (ok != GL_TRUE) {
    GLint length = 0;
    glGetShaderiv(shader, GL_INFO_LOG_LENGTH, &length);
    std::string message(static_cast<std::size_t>(std::max(length, 1)), '\0');
    glGetShaderInfoLog(shader, length, nullptr, message.data());
    log += name + ": " + message.c_str() + "\n";
    glDeleteShader(shader);
    return 0;
  }
  return shader;
}

// Compiles and links a program; 0 with the GLSL messages appended to `log` on failure.
GLuint program(const std::string& vert, const std::string& frag, const ShaderSources& sources,
               std::string& log) {
  const GLuint vs = compile(GL_VERTEX_SHADER, vert, sources, log);
  const GLuint fs = compile(GL_FRAGMENT_SHADER, frag, sources, log);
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
    GLint length = 0;
    glGetProgramiv(p, GL_INFO_LOG_LENGTH, &length);
    std::string message(static_cast<std::size_t>(std::max(length, 1)), '\0');
    glGetProgramInfoLog(p, length, nullptr, message.data());
    log += vert + " + " + frag + " (link): " + message.c_str() + "\n";
    glDeleteProgram(p);
    return 0;
  }
  return p;
}

// The sheet's grain: tileable value noise of a few octaves, 256 x 256, generated once
// (deterministic, so renders are identical everywhere).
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
  for (int period : {64, 32, 16, 8, 4, 2}) {
    const int cells = size / period;
    std::vector<float> lattice(static_cast<std::size_t>(cells * cells));
    for (float& v : lattice) v = next();
    const float amplitude = std::sqrt(static_cast<float>(period));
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

// One body of water as the renderer sees it this frame.
struct Body {
  double n = 0, sx = 0, sy = 0, sxx = 0;
  float spread = 0;  // 0: drawn as one drop, 1: particle by particle
};

}  // namespace

struct WaterRenderer::Gl {
  GLuint fieldProgram = 0, waterProgram = 0, discProgram = 0;
  GLuint fieldTexture = 0, fieldFramebuffer = 0;
  int fieldWidth = 0, fieldHeight = 0;
  GLuint grainTexture = 0, underlayTexture = 0;
  bool hasUnderlay = false;
  GLuint emptyVao = 0;
  GLuint splatVao = 0, splatBuffer = 0;
  GLuint discVao = 0, discBuffer = 0;
  float maxPointSize = 64;
  // Scratch, kept between frames to avoid reallocating.
  std::vector<float> x, y;
  std::vector<std::uint32_t> slot;
  std::vector<Body> bodies;
  std::vector<RegionId> bodyRegion;
  std::vector<FieldSplat> splats;
  std::vector<Disc> discs;
};

WaterRenderer::WaterRenderer(const ShaderSources& sources) : gl_(std::make_unique<Gl>()) {
  Gl& g = *gl_;
  std::string log;
  g.discProgram = program("disc.vert", "disc.frag", sources, log);
  g.fieldProgram = program("field.vert", "field.frag", sources, log);
  g.waterProgram = program("fullscreen.vert", "water.frag", sources, log);
  shaderLog_ = log;
  path_ = (g.fieldProgram && g.waterProgram) ? RenderPath::Water : RenderPath::Discs;

  GLfloat range[2] = {1, 64};
  glGetFloatv(GL_POINT_SIZE_RANGE, range);
  g.maxPointSize = range[1];

  glGenVertexArrays(1, &g.emptyVao);

  glGenVertexArrays(1, &g.splatVao);
  glGenBuffers(1, &g.splatBuffer);
  glBindVertexArray(g.splatVao);
  glBindBuffer(GL_ARRAY_BUFFER, g.splatBuffer);
  const GLsizei splatStride = sizeof(FieldSplat);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, splatStride, nullptr);
  for (GLuint a = 1; a <= 3; ++a) {
    glEnableVertexAttribArray(a);
    glVertexAttribPointer(a, 1, GL_FLOAT, GL_FALSE, splatStride,
                          reinterpret_cast<const void*>(sizeof(float) * (a + 1)));
  }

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
  glBindVertexArray(0);
  glBindBuffer(GL_ARRAY_BUFFER, 0);

  constexpr int kGrain = 256;
  const std::vector<std::uint8_t> grain = makeGrain(kGrain);
  glGenTextures(1, &g.grainTexture);
  glBindTexture(GL_TEXTURE_2D, g.grainTexture);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_R8, kGrain, kGrain, 0, GL_RED, GL_UNSIGNED_BYTE, grain.data());
  glGenerateMipmap(GL_TEXTURE_2D);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);

  glGenTextures(1, &g.fieldTexture);
  glGenFramebuffers(1, &g.fieldFramebuffer);
  glGenTextures(1, &g.underlayTexture);
  glBindTexture(GL_TEXTURE_2D, 0);
}

WaterRenderer::~WaterRenderer() {
  Gl& g = *gl_;
  for (GLuint p : {g.fieldProgram, g.waterProgram, g.discProgram})
    if (p) glDeleteProgram(p);
  const GLuint textures[] = {g.fieldTexture, g.grainTexture, g.underlayTexture};
  glDeleteTextures(3, textures);
  glDeleteFramebuffers(1, &g.fieldFramebuffer);
  const GLuint buffers[] = {g.splatBuffer, g.discBuffer};
  glDeleteBuffers(2, buffers);
  const GLuint arrays[] = {g.emptyVao, g.splatVao, g.discVao};
  glDeleteVertexArrays(3, arrays);
}

void WaterRenderer::setDocumentFolder(const std::string& folder) {
  if (folder == documentFolder_) return;
  documentFolder_ = folder;
  underlayPath_.clear();  // resolve again
  underlayError_.clear();
  gl_->hasUnderlay = false;
}

void WaterRenderer::updateUnderlay(const SheetSettings& sheet) {
  Gl& g = *gl_;
  if (sheet.underlay.empty()) {
    underlayPath_.clear();
    underlayError_.clear();
    g.hasUnderlay = false;
    return;
  }
  if (sheet.underlay == underlayPath_) return;  // loaded, or failed, already
  underlayPath_ = sheet.underlay;
  underlayError_.clear();
  g.hasUnderlay = false;
  std::filesystem::path file(sheet.underlay);
  if (file.is_relative() && !documentFolder_.empty()) file = documentFolder_ / file;
  int w = 0, h = 0, channels = 0;
  stbi_uc* pixels = stbi_load(file.string().c_str(), &w, &h, &channels, 4);
  if (!pixels) {
    const char* why = stbi_failure_reason();
    underlayError_ =
        "cannot show the underlay " + file.string() + ": " + (why ? why : "unreadable");
    return;
  }
  glBindTexture(GL_TEXTURE_2D, g.underlayTexture);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, w, h, 0, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
  glGenerateMipmap(GL_TEXTURE_2D);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glBindTexture(GL_TEXTURE_2D, 0);
  stbi_image_free(pixels);
  g.hasUnderlay = true;
}

namespace {

void setViewUniforms(GLuint p, const ViewSettings& view, int width, int height, float maxPoint) {
  glUniform2f(glGetUniformLocation(p, "uCenter"), static_cast<float>(view.centerX),
              static_cast<float>(view.centerY));
  glUniform1f(glGetUniformLocation(p, "uZoom"), static_cast<float>(view.zoom));
  glUniform2f(glGetUniformLocation(p, "uFramebuffer"), static_cast<float>(width),
              static_cast<float>(height));
  glUniform1f(glGetUniformLocation(p, "uMaxPointSize"), maxPoint);
}

}  // namespace

void WaterRenderer::draw(const Particles& previous, const Particles& current, float blend,
                         const Document& doc, int width, int height) {
  if (width <= 0 || height <= 0) return;
  Gl& g = *gl_;
  updateUnderlay(doc.sheet);

  GLint target = 0;
  glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &target);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_SCISSOR_TEST);
  glDisable(GL_CULL_FACE);
  glEnable(GL_PROGRAM_POINT_SIZE);

  // Positions of this frame: interpolated by index between the last two steps.
  const std::size_t n = current.size();
  const bool interpolate = previous.size() == n && blend < 1.0f;
  const float t = std::clamp(blend, 0.0f, 1.0f);
  g.x.resize(n);
  g.y.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    Vec2 p = current.position[i];
    if (interpolate) p = previous.position[i] + (p - previous.position[i]) * t;
    g.x[i] = static_cast<float>(p.x());
    g.y[i] = static_cast<float>(p.y());
  }

  // Bodies of water: count, centre and spread of each region, in order of first particle
  // (so that the draw order, and with it the picture, never depends on hashing).
  g.slot.resize(n);
  g.bodies.clear();
  g.bodyRegion.clear();
  {
    std::unordered_map<RegionId, std::uint32_t> index;
    index.reserve(n);
    for (std::size_t i = 0; i < n; ++i) {
      const auto [it, fresh] =
          index.try_emplace(current.region[i], static_cast<std::uint32_t>(g.bodies.size()));
      if (fresh) {
        g.bodies.emplace_back();
        g.bodyRegion.push_back(current.region[i]);
      }
      g.slot[i] = it->second;
    }
  }
  for (std::size_t i = 0; i < n; ++i) {
    Body& b = g.bodies[g.slot[i]];
    b.n += 1;
    b.sx += g.x[i];
    b.sy += g.y[i];
  }
  for (std::size_t i = 0; i < n; ++i) {
    const Body& b = g.bodies[g.slot[i]];
    const double dx = g.x[i] - b.sx / b.n, dy = g.y[i] - b.sy / b.n;
    g.bodies[g.slot[i]].sxx += dx * dx + dy * dy;
  }
  const float rp = static_cast<float>(doc.painting.params.particleRadius);
  const float oneDrop = doc.render.dropSize * rp;  // visible radius of one particle's water
  const float heightCap = 2.2f * oneDrop;
  auto dropRadius = [&](double count) { return oneDrop * static_cast<float>(std::sqrt(count)); };
  for (Body& b : g.bodies) {
    const float sigma = static_cast<float>(std::sqrt(b.sxx / b.n));
    const float s = (sigma / dropRadius(b.n) - kCompactSpread) / (kSpreadSpread - kCompactSpread);
    const float c = std::clamp(s, 0.0f, 1.0f);
    b.spread = c * c * (3 - 2 * c);
  }

  // Splats: one per compact drop (radius ∝ √count), one per particle of spread water.
  g.splats.clear();
  for (const Body& b : g.bodies) {
    if (b.spread >= 1.0f) continue;
    const float r = dropRadius(b.n);
    g.splats.push_back({static_cast<float>(b.sx / b.n), static_cast<float>(b.sy / b.n), r / kEdgeAt,
                        1.0f - b.spread, 0.45f * r});
  }
  // A particle of spread water reaches further than one lone particle's drop, so that
  // neighbours about 2 rp apart join into one surface.
  const float particleSupport = std::max(2.2f * rp, oneDrop / kEdgeAt);
  for (std::size_t i = 0; i < n; ++i) {
    const Body& b = g.bodies[g.slot[i]];
    if (b.spread <= 0.0f) continue;
    g.splats.push_back({g.x[i], g.y[i], particleSupport, b.spread, heightCap});
  }

  const ViewSettings& view = doc.view;
  const bool showWater = view.showWater || !view.showParticles;
  const Rgb& sheet = doc.sheet.color;

  if (path_ == RenderPath::Water) {
    // Pass 1: the water field.
    const int fw = (width + kFieldDownscale - 1) / kFieldDownscale + 2 * kFieldMargin;
    const int fh = (height + kFieldDownscale - 1) / kFieldDownscale + 2 * kFieldMargin;
    if (fw != g.fieldWidth || fh != g.fieldHeight) {
      g.fieldWidth = fw;
      g.fieldHeight = fh;
      glBindTexture(GL_TEXTURE_2D, g.fieldTexture);
      glTexImage2D(GL_TEXTURE_2D, 0, GL_RG16F, fw, fh, 0, GL_RG, GL_HALF_FLOAT, nullptr);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
      glGenerateMipmap(GL_TEXTURE_2D);
      glBindFramebuffer(GL_FRAMEBUFFER, g.fieldFramebuffer);
      glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, g.fieldTexture,
                             0);
    }
    glBindFramebuffer(GL_FRAMEBUFFER, g.fieldFramebuffer);
    glViewport(0, 0, fw, fh);
    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT);
    const float fieldScale = 1.0f / kFieldDownscale;
    if (showWater && !g.splats.empty()) {
      glEnable(GL_BLEND);
      glBlendFunc(GL_ONE, GL_ONE);
      glBlendEquation(GL_FUNC_ADD);
      glUseProgram(g.fieldProgram);
      setViewUniforms(g.fieldProgram, view, width, height, g.maxPointSize);
      glUniform1f(glGetUniformLocation(g.fieldProgram, "uFieldScale"), fieldScale);
      glUniform1f(glGetUniformLocation(g.fieldProgram, "uMargin"), kFieldMargin);
      glUniform2f(glGetUniformLocation(g.fieldProgram, "uFieldSize"), static_cast<float>(fw),
                  static_cast<float>(fh));
      glBindVertexArray(g.splatVao);
      glBindBuffer(GL_ARRAY_BUFFER, g.splatBuffer);
      glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(g.splats.size() * sizeof(FieldSplat)),
                   g.splats.data(), GL_STREAM_DRAW);
      glDrawArrays(GL_POINTS, 0, static_cast<GLsizei>(g.splats.size()));
      glDisable(GL_BLEND);
    }
    // The blurred levels feed the soft contact shadow.
    glBindTexture(GL_TEXTURE_2D, g.fieldTexture);
    glGenerateMipmap(GL_TEXTURE_2D);

    // Pass 2: sheet and water, full screen.
    glBindFramebuffer(GL_FRAMEBUFFER, static_cast<GLuint>(target));
    glViewport(0, 0, width, height);
    const GLuint p = g.waterProgram;
    glUseProgram(p);
    setViewUniforms(p, view, width, height, g.maxPointSize);
    glUniform1f(glGetUniformLocation(p, "uFieldScale"), fieldScale);
    glUniform1f(glGetUniformLocation(p, "uMargin"), kFieldMargin);
    glUniform2f(glGetUniformLocation(p, "uFieldSize"), static_cast<float>(fw),
                static_cast<float>(fh));
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, g.fieldTexture);
    glUniform1i(glGetUniformLocation(p, "uField"), 0);
    glActiveTexture(GL_TEXTURE1);
    glBindTexture(GL_TEXTURE_2D, g.grainTexture);
    glUniform1i(glGetUniformLocation(p, "uGrain"), 1);
    glActiveTexture(GL_TEXTURE2);
    glBindTexture(GL_TEXTURE_2D, g.underlayTexture);
    glUniform1i(glGetUniformLocation(p, "uUnderlay"), 2);
    glActiveTexture(GL_TEXTURE0);
    glUniform1i(glGetUniformLocation(p, "uHasUnderlay"), g.hasUnderlay ? 1 : 0);
    glUniform1f(glGetUniformLocation(p, "uUnderlayOpacity"), doc.sheet.underlayOpacity);
    glUniform2f(glGetUniformLocation(p, "uCanvasSize"),
                static_cast<float>(doc.painting.canvas.width),
                static_cast<float>(doc.painting.canvas.height));
    glUniform3f(glGetUniformLocation(p, "uSheetColor"), sheet.r, sheet.g, sheet.b);
    glUniform1f(glGetUniformLocation(p, "uTexture"), doc.sheet.texture);
    glUniform1f(glGetUniformLocation(p, "uThreshold"), kThreshold);
    glUniform1f(glGetUniformLocation(p, "uHeightCap"), heightCap);
    const RenderSettings& rs = doc.render;
    glUniform3f(glGetUniformLocation(p, "uLight"), rs.lightX, rs.lightY,
                std::max(rs.lightZ, 0.05f));
    glUniform3f(glGetUniformLocation(p, "uTint"), rs.tint.r, rs.tint.g, rs.tint.b);
    glUniform1f(glGetUniformLocation(p, "uTintStrength"), rs.tintStrength);
    glUniform1f(glGetUniformLocation(p, "uRefraction"), rs.refraction);
    glUniform1f(glGetUniformLocation(p, "uSpecular"), rs.specular);
    glUniform1f(glGetUniformLocation(p, "uShadow"), rs.shadow);
    glUniform1i(glGetUniformLocation(p, "uShowWater"), showWater ? 1 : 0);
    glBindVertexArray(g.emptyVao);
    glDrawArrays(GL_TRIANGLES, 0, 3);
  } else {
    glBindFramebuffer(GL_FRAMEBUFFER, static_cast<GLuint>(target));
    glViewport(0, 0, width, height);
    glClearColor(sheet.r, sheet.g, sheet.b, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
  }

  // Plain discs: the fallback's water, and the debug view's particles.
  g.discs.clear();
  if (path_ == RenderPath::Discs && showWater) {
    const Rgb& tint = doc.render.tint;
    const float k = std::max(doc.render.tintStrength, 0.35f);
    const float r = sheet.r + (tint.r * 0.7f - sheet.r) * k;
    const float gr = sheet.g + (tint.g * 0.7f - sheet.g) * k;
    const float b = sheet.b + (tint.b * 0.7f - sheet.b) * k;
    for (const FieldSplat& s : g.splats)
      g.discs.push_back(
          {s.x, s.y, s.radius * kEdgeAt * (s.weight >= 1.0f ? 1.0f : 0.8f), r, gr, b});
  }
  if (view.showParticles) {
    for (std::size_t i = 0; i < n; ++i) {
      Disc d{g.x[i], g.y[i], rp, 0, 0, 0};
      regionColor(g.bodyRegion[g.slot[i]], d.r, d.g, d.b);
      g.discs.push_back(d);
    }
  }
  if (!g.discs.empty() && g.discProgram) {
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glUseProgram(g.discProgram);
    setViewUniforms(g.discProgram, view, width, height, g.maxPointSize);
    glBindVertexArray(g.discVao);
    glBindBuffer(GL_ARRAY_BUFFER, g.discBuffer);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(g.discs.size() * sizeof(Disc)),
                 g.discs.data(), GL_STREAM_DRAW);
    glDrawArrays(GL_POINTS, 0, static_cast<GLsizei>(g.discs.size()));
    glDisable(GL_BLEND);
  }

  glBindVertexArray(0);
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  glUseProgram(0);
}

ViewSettings fitCanvasView(const Canvas& canvas, int width, int height) {
  ViewSettings v;
  v.zoom = std::min(static_cast<double>(width) / canvas.width,
                    static_cast<double>(height) / canvas.height);
  v.centerX = canvas.width / 2.0;
  v.centerY = canvas.height / 2.0;
  return v;
}

}  // namespace wp
