#include "render/water_renderer.h"

#include "render/gl.h"
#include "render/water_field.h"

#include <stb_image.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

namespace wp {
namespace {

// The field value at the water's edge. With one kernel (1 − r²/R²)³ of peak 1, the edge
// lies at r = R·√(1 − ∛T), so a drop's support radius is its visible radius / kEdgeAt.
// A low threshold keeps the kernel's support (what each splat fills) not much larger than
// the water it shows.
constexpr float kThreshold = WaterField::kThreshold;
const float kEdgeAt = std::sqrt(1.0f - std::cbrt(kThreshold));

// The field has one texel per 2x2 pixels (fill rate is the cost on a CPU rasterizer),
// and a margin around the framebuffer's area as wide as the shadow's reach and its blur,
// so that water just off screen still casts its shadow in; in steps of 8 texels, so that
// the field is not reallocated at every frame.
constexpr int kFieldDownscale = 2;
constexpr int kMinFieldMargin = 8, kMaxFieldMargin = 256;

// A body whose particles all lie within d2 of each other (a compact drop, which S8
// contracts to about L2 across) is drawn as one drop whose area grows with its count; any
// other (a pool just painted, a line of water) particle by particle, so that its outline
// follows its particles. All lie within d2 of each other when none is farther than d2/2
// from their centre; between kCompactReach and kSpreadReach (the farthest particle's
// distance from the centre, in d2) both pictures fade across, so that a drop forming
// does not jump. A lone particle is a drop of one.
constexpr float kCompactReach = 0.5f;
constexpr float kSpreadReach = 0.7f;

// A particle's splat of spread water reaches the larger of these: kParticleSupportD2·d2
// is what leaves no hole between particles d2 apart (a square lattice at d2: four
// kernels at d2/√2 sum to 0.22, over the threshold of 0.1), and kParticleSupportRp·rp
// puts a lone particle's edge at about 2 rp, a line's a particle radius or two beyond
// its outer particles.
constexpr float kParticleSupportD2 = 0.9f;
constexpr float kParticleSupportRp = 2.5f;

struct Disc {
  float x, y, radius, r, g, b;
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

// Compiles and links a program; 0 with the GLSL messages appended to `log` on failure.
GLuint program(const std::string& vert, const std::string& frag, const ShaderSources& sources,
               std::string& log, const std::string& defines = "") {
  const GLuint vs = compile(GL_VERTEX_SHADER, vert, sources, "", log);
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

// (Re)allocates `texture` at width x height and attaches it to `framebuffer`.
void makeRenderTexture(GLuint texture, GLuint framebuffer, int width, int height) {
  glBindTexture(GL_TEXTURE_2D, texture);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, width, height, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  setSampling(GL_LINEAR, GL_CLAMP_TO_EDGE);
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, texture, 0);
}

// One body of water as the renderer sees it this frame.
struct Body {
  double n = 0, sx = 0, sy = 0;
  float reach = 0;   // the largest squared distance of a particle from the centre
  float spread = 0;  // 0: drawn as one drop, 1: particle by particle
};

}  // namespace

// The screen is shaded in 8x8 tiles: those water may touch get the full shaders, those only
// its shadow reaches the shadow-only variants, the rest none (the sheet is copied in);
// where water is nearly everywhere, one pass over the whole frame (kSheetCopyShare).
constexpr int kTile = 8;
constexpr std::uint8_t kDry = 0, kShade = 1, kWet = 2;  // what may touch a tile
constexpr double kRectanglePixels = 200;
constexpr double kSheetCopyShare = 0.4;

struct WaterRenderer::Gl {
  GLuint discProgram = 0;
  GLuint surfaceProgram[2] = {0, 0}, waterProgram[2] = {0, 0};  // [shadow only]
  GLuint wholeFrameProgram = 0;                                 // water.frag's WHOLE_FRAME variant
  GLuint sheetProgram[2] = {0, 0};                              // [with an underlay]
  // The sheet, drawn only when what it shows changes (sheetKey), then copied in (or read by
  // the whole-frame pass) each frame.
  GLuint sheetTexture = 0, sheetFramebuffer = 0;
  std::string sheetKey;
  // The surface (height, slope), made on the CPU (water_field.h), and its texture, which
  // the surface pass reads texel by texel, and bilinearly for the shadow.
  WaterField field;
  GLuint heightTexture = 0;
  GLuint surfaceTexture = 0, surfaceFramebuffer = 0;  // surface.frag's
  GLuint emptyVao = 0;
  int fieldWidth = 0, fieldHeight = 0;
  GLuint grainTexture = 0, underlayTexture = 0;
  bool hasUnderlay = false;
  GLuint discVao = 0, discBuffer = 0;
  GLuint tileVao = 0, tileBuffer = 0;
  GLsizeiptr discCapacity = 0, tileCapacity = 0;  // bytes
  float maxPointSize = 64;
  // Scratch, kept between frames to avoid reallocating.
  std::vector<float> x, y;
  std::vector<std::uint32_t> slot, scratch;  // each particle's body (canonicalLabels)
  std::vector<Body> bodies;
  std::vector<RegionId> bodyRegion;
  std::vector<FieldSplat> splats;
  std::vector<Disc> discs;
  std::vector<std::uint8_t> tileKind;            // kDry, kShade or kWet per tile
  std::vector<std::uint8_t> rowKind, grownKind;  // the same grown by a field texel
  std::vector<float> tileLists[4];               // wet, shaded, wet grown, shaded grown
  std::vector<float> tileVertices;               // the four, one after the other
  struct Run {  // a run of tiles [i0, i1) of one kind on a row, its rectangle from row j0
    int i0, i1;
    std::uint8_t kind;
    int j0;
  };
  std::vector<Run> openRuns, nextRuns;
  bool wholeFrame = false;  // one rectangle over the whole framebuffer, water.frag's WHOLE_FRAME
  GLint tileFirst[4] = {};
  GLsizei tileCount[4] = {};
  int sheetWidth = 0, sheetHeight = 0;
  int underlayWidth = 1, underlayHeight = 1;  // pixels
};

WaterRenderer::WaterRenderer(const ShaderSources& sources) : gl_(std::make_unique<Gl>()) {
  Gl& g = *gl_;
  std::string log;
  g.discProgram = program("disc.vert", "disc.frag", sources, log);
  const std::string shadowOnly = "#define SHADOW_ONLY 1\n";
  g.surfaceProgram[0] = program("tiles.vert", "surface.frag", sources, log);
  g.surfaceProgram[1] = program("tiles.vert", "surface.frag", sources, log, shadowOnly);
  g.sheetProgram[0] =
      program("fullscreen.vert", "water.frag", sources, log, "#define SHEET_ONLY 1\n");
  g.sheetProgram[1] = program("fullscreen.vert", "water.frag", sources, log,
                              "#define SHEET_ONLY 1\n#define UNDERLAY 1\n");
  g.waterProgram[0] = program("tiles.vert", "water.frag", sources, log);
  g.waterProgram[1] = program("tiles.vert", "water.frag", sources, log, shadowOnly);
  g.wholeFrameProgram =
      program("tiles.vert", "water.frag", sources, log, "#define WHOLE_FRAME 1\n");
  shaderLog_ = log;
  const bool all = g.surfaceProgram[0] && g.surfaceProgram[1] && g.sheetProgram[0] &&
                   g.sheetProgram[1] && g.waterProgram[0] && g.waterProgram[1] &&
                   g.wholeFrameProgram;
  path_ = all ? RenderPath::Water : RenderPath::Discs;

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

  glGenTextures(1, &g.heightTexture);
  glGenTextures(1, &g.surfaceTexture);
  glGenFramebuffers(1, &g.surfaceFramebuffer);
  glGenTextures(1, &g.sheetTexture);
  glGenFramebuffers(1, &g.sheetFramebuffer);
  glGenTextures(1, &g.underlayTexture);
  glBindTexture(GL_TEXTURE_2D, 0);
}

WaterRenderer::~WaterRenderer() {
  Gl& g = *gl_;
  for (GLuint p : {g.surfaceProgram[0], g.surfaceProgram[1], g.discProgram, g.sheetProgram[0],
                   g.sheetProgram[1], g.waterProgram[0], g.waterProgram[1], g.wholeFrameProgram})
    if (p) glDeleteProgram(p);
  const GLuint textures[] = {g.heightTexture, g.surfaceTexture, g.sheetTexture, g.grainTexture,
                             g.underlayTexture};
  glDeleteTextures(5, textures);
  const GLuint framebuffers[] = {g.surfaceFramebuffer, g.sheetFramebuffer};
  glDeleteFramebuffers(2, framebuffers);
  const GLuint buffers[] = {g.discBuffer, g.tileBuffer};
  glDeleteBuffers(2, buffers);
  const GLuint arrays[] = {g.emptyVao, g.discVao, g.tileVao};
  glDeleteVertexArrays(3, arrays);
}

void WaterRenderer::setDocumentFolder(const std::string& folder) {
  if (folder == documentFolder_) return;
  documentFolder_ = folder;
  underlayPath_.clear();  // resolve again
  underlayError_.clear();
  gl_->hasUnderlay = false;
  gl_->sheetKey.clear();
}

void WaterRenderer::updateUnderlay(const SheetSettings& sheet) {
  Gl& g = *gl_;
  if (sheet.underlay.empty()) {
    if (g.hasUnderlay) g.sheetKey.clear();  // draw the sheet again, without it
    underlayPath_.clear();
    underlayError_.clear();
    g.hasUnderlay = false;
    return;
  }
  std::filesystem::path file(sheet.underlay);
  if (file.is_relative() && !documentFolder_.empty()) file = documentFolder_ / file;
  std::error_code missing;
  auto time = std::filesystem::last_write_time(file, missing);
  if (missing) time = std::filesystem::file_time_type::min();
  // Loaded, or failed, already, from the file as it is.
  if (sheet.underlay == underlayPath_ && time == underlayTime_) return;
  underlayPath_ = sheet.underlay;
  underlayTime_ = time;
  underlayError_.clear();
  g.hasUnderlay = false;
  g.sheetKey.clear();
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
  setSampling(GL_LINEAR_MIPMAP_LINEAR, GL_CLAMP_TO_EDGE);
  glBindTexture(GL_TEXTURE_2D, 0);
  stbi_image_free(pixels);
  g.hasUnderlay = true;
  g.underlayWidth = w;
  g.underlayHeight = h;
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

namespace {

// tiles.vert's mapping: corners (framebuffer pixels) into a target of targetWidth x
// targetHeight texels at `scale` texels per pixel plus `offset`, and into the field.
void setTileUniforms(GLuint p, int targetWidth, int targetHeight, float scale, float offset,
                     float fieldScale, float margin, int fieldWidth, int fieldHeight,
                     int framebufferHeight) {
  glUniform1f(glGetUniformLocation(p, "uFramebufferHeight"), static_cast<float>(framebufferHeight));
  glUniform2f(glGetUniformLocation(p, "uTargetSize"), static_cast<float>(targetWidth),
              static_cast<float>(targetHeight));
  glUniform1f(glGetUniformLocation(p, "uScale"), scale);
  glUniform1f(glGetUniformLocation(p, "uOffset"), offset);
  glUniform1f(glGetUniformLocation(p, "uFieldScale"), fieldScale);
  glUniform1f(glGetUniformLocation(p, "uMargin"), margin);
  glUniform2f(glGetUniformLocation(p, "uFieldSize"), static_cast<float>(fieldWidth),
              static_cast<float>(fieldHeight));
}

// Uploads `bytes` into the bound array buffer, reallocating only when it must grow.
void upload(GLsizeiptr& capacity, const void* data, GLsizeiptr bytes) {
  if (bytes > capacity) {
    capacity = std::max(bytes, capacity * 2);
    glBufferData(GL_ARRAY_BUFFER, capacity, nullptr, GL_DYNAMIC_DRAW);
  }
  glBufferSubData(GL_ARRAY_BUFFER, 0, bytes, data);
}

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

// Marks the tiles where water may show (from the field's wet blocks: one tile of 8x8
// pixels is one 4x4 block of field texels) and those where only its shadow may (the
// surface pass reads the field's height `shift` texels away, bilinearly, and the water
// pass reads the surface bilinearly: a wet block within a texel or two of the tile or of
// the tile shifted), and lists both kinds as rectangles in one vertex array.
void buildTiles(WaterRenderer::Gl& g, int width, int height, int margin, float shiftX,
                float shiftY) {
  static_assert(kTile == 4 * kFieldDownscale, "a tile is one block of the field");
  const int tw = (width + kTile - 1) / kTile, th = (height + kTile - 1) / kTile;
  g.tileKind.assign(static_cast<std::size_t>(tw) * th, kDry);
  const WaterField& field = g.field;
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
    std::uint8_t* row = g.tileKind.data() + static_cast<std::size_t>(j) * tw;
    for (int i = 0; i < tw; ++i) {
      const int columnLeft = margin + 4 * i;
      const int bx = columnLeft / 4;
      if (wet[static_cast<std::size_t>(by) * bw + bx]) {
        row[i] = kWet;
        continue;
      }
      const int sx0 = blockOf(static_cast<float>(columnLeft) - 2 + std::min(0.0f, shiftX), bw);
      const int sx1 = blockOf(static_cast<float>(columnLeft) + 6 + std::max(0.0f, shiftX), bw);
      for (int y = sy0; y <= sy1 && row[i] == kDry; ++y)
        for (int x = sx0; x <= sx1; ++x)
          if (wet[static_cast<std::size_t>(y) * bw + x]) {
            row[i] = kShade;
            break;
          }
    }
  }
  // The surface pass's tiles: each kind grown by a field texel (in whole tiles), wet over
  // shaded, for the water pass's bilinear reads. Separable: along rows, then columns.
  const int grow = 1;
  g.rowKind.resize(g.tileKind.size());
  g.grownKind.resize(g.tileKind.size());
  for (int j = 0; j < th; ++j) {
    const std::uint8_t* in = g.tileKind.data() + static_cast<std::size_t>(j) * tw;
    std::uint8_t* row = g.rowKind.data() + static_cast<std::size_t>(j) * tw;
    for (int i = 0; i < tw; ++i) {
      std::uint8_t k = kDry;
      for (int d = std::max(0, i - grow); d <= std::min(tw - 1, i + grow); ++d)
        k = std::max(k, in[d]);
      row[i] = k;
    }
  }
  for (int j = 0; j < th; ++j) {
    std::uint8_t* row = g.grownKind.data() + static_cast<std::size_t>(j) * tw;
    std::fill_n(row, tw, kDry);
    for (int d = std::max(0, j - grow); d <= std::min(th - 1, j + grow); ++d) {
      const std::uint8_t* in = g.rowKind.data() + static_cast<std::size_t>(d) * tw;
      for (int i = 0; i < tw; ++i) row[i] = std::max(row[i], in[i]);
    }
  }
  // Rectangles of tiles of one kind, each drawn as two triangles (x, y of each corner, in
  // pixels, y down): runs along each row, a run carried down while the rows below it have
  // the same run. On a CPU rasterizer each primitive costs about as much as shading a
  // hundred pixels, so few and large ones are what is cheap; Mesa's llvmpipe shades an
  // axis-aligned pair of triangles as one rectangle, without going over the diagonal twice.
  std::vector<float>(&out)[4] = g.tileLists;
  for (std::vector<float>& list : out) list.clear();
  using Run = WaterRenderer::Gl::Run;
  // The surface pass's rectangles (first == 2) reach a field texel past the frame's edges:
  // the water pass reads them bilinearly, and a texel left unshaded there darkened the
  // last pixels of water that runs off the frame.
  auto emit = [&](const Run& r, int j1, int first) {
    const float past = first == 2 ? static_cast<float>(kFieldDownscale) : 0.0f;
    const float x0 = static_cast<float>(r.i0 * kTile) - (r.i0 == 0 ? past : 0.0f);
    const float x1 = static_cast<float>(r.i1 * kTile) + (r.i1 == tw ? past : 0.0f);
    const float y0 = static_cast<float>(r.j0 * kTile) - (r.j0 == 0 ? past : 0.0f);
    const float y1 = static_cast<float>(j1 * kTile) + (j1 == th ? past : 0.0f);
    const float v[] = {x0, y0, x1, y0, x0, y1, x0, y1, x1, y0, x1, y1};
    std::vector<float>& list = out[first + (r.kind == kWet ? 0 : 1)];
    list.insert(list.end(), std::begin(v), std::end(v));
  };
  auto rectangles = [&](const std::vector<std::uint8_t>& kinds, int first) {
    std::vector<Run>& open = g.openRuns;
    std::vector<Run>& next = g.nextRuns;
    open.clear();
    for (int j = 0; j <= th; ++j) {
      next.clear();
      const std::uint8_t* row = j < th ? kinds.data() + static_cast<std::size_t>(j) * tw : nullptr;
      for (int i = 0; row && i < tw;) {
        const std::uint8_t kind = row[i];
        int end = i + 1;
        while (end < tw && row[end] == kind) ++end;
        if (kind != kDry) next.push_back({i, end, kind, j});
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
  rectangles(g.tileKind, 0);
  rectangles(g.grownKind, 2);
  // Where water or shadow is nearly everywhere (drops all over the sheet), one rectangle
  // over the whole framebuffer costs less than many: on llvmpipe a rectangle costs about
  // what shading kRectanglePixels pixels does, and a shadow-only pixel half a wet one.
  // Tiles also need the sheet copied in first, which one pass over the whole frame reads
  // itself: a copy into a window costs llvmpipe about kSheetCopyShare of such a pass (into
  // a framebuffer object of our own format, less: a plain memory copy).
  double cost = kSheetCopyShare * static_cast<double>(tw) * kTile * th * kTile;
  for (int k = 0; k < 2; ++k) {
    const std::vector<float>& v = out[k];
    for (std::size_t i = 0; i + 12 <= v.size(); i += 12)
      cost += (k == 0 ? 1.0 : 0.5) * (v[i + 2] - v[i]) * (v[i + 5] - v[i + 1]) + kRectanglePixels;
  }
  g.wholeFrame = cost > static_cast<double>(tw) * kTile * th * kTile;
  // The surface pass keeps its tiles either way: in one pass over the whole frame, the
  // texels between them are read too, and hold the surface framebuffer's clear value.
  if (g.wholeFrame) {
    out[0].clear();
    out[1].clear();
    emit(Run{0, tw, kWet, 0}, th, 0);
  }
  // One array: wet, shaded, wet grown, shaded grown.
  g.tileVertices.clear();
  for (int k = 0; k < 4; ++k) {
    g.tileFirst[k] = static_cast<GLint>(g.tileVertices.size() / 2);
    g.tileCount[k] = static_cast<GLsizei>(out[k].size() / 2);
    g.tileVertices.insert(g.tileVertices.end(), out[k].begin(), out[k].end());
  }
}

// Draws the sheet (colour, grain, underlay) for this view into the kept sheet texture,
// unless what it shows is unchanged since the last frame.
void drawSheet(WaterRenderer::Gl& g, const Document& doc, int width, int height) {
  const ViewSettings& view = doc.view;
  const SheetSettings& sheet = doc.sheet;
  // Where the underlay lies on the canvas: as saved with the sheet, or fitted into it.
  const PicturePlacement placed =
      sheet.underlayScale > 0
          ? PicturePlacement{sheet.underlayScale, Vec2(sheet.underlayX, sheet.underlayY)}
          : fitPicture(doc.painting.canvas, g.underlayWidth, g.underlayHeight);
  char key[320];
  std::snprintf(key, sizeof key, "%d %d %.17g %.17g %.17g %a %a %a %a %a %d %d %d %a %a %a", width,
                height, view.zoom, view.centerX, view.centerY, sheet.color.r, sheet.color.g,
                sheet.color.b, sheet.texture, sheet.underlayOpacity, g.hasUnderlay ? 1 : 0,
                doc.painting.canvas.width, doc.painting.canvas.height, placed.scale,
                placed.offset.x(), placed.offset.y());
  if (g.sheetKey == key) return;
  if (g.sheetKey.empty() || g.sheetWidth != width || g.sheetHeight != height) {
    makeRenderTexture(g.sheetTexture, g.sheetFramebuffer, width, height);
    g.sheetWidth = width;
    g.sheetHeight = height;
  }
  g.sheetKey = key;
  glBindFramebuffer(GL_FRAMEBUFFER, g.sheetFramebuffer);
  glViewport(0, 0, width, height);
  const GLuint p = g.sheetProgram[g.hasUnderlay ? 1 : 0];
  glUseProgram(p);
  setViewUniforms(p, view, width, height, g.maxPointSize);
  glActiveTexture(GL_TEXTURE1);
  glBindTexture(GL_TEXTURE_2D, g.grainTexture);
  glActiveTexture(GL_TEXTURE2);
  glBindTexture(GL_TEXTURE_2D, g.underlayTexture);
  glActiveTexture(GL_TEXTURE0);
  glUniform1i(glGetUniformLocation(p, "uGrain"), 1);
  glUniform1i(glGetUniformLocation(p, "uUnderlay"), 2);
  glUniform1f(glGetUniformLocation(p, "uGrainSize"), static_cast<float>(kGrainSize));
  // One grain texel per canvas unit: coarser levels when zoomed out.
  glUniform1f(glGetUniformLocation(p, "uGrainLod"),
              std::max(0.0f, -std::log2(static_cast<float>(view.zoom))));
  // One picture pixel covers scale * zoom framebuffer pixels: coarser levels below one.
  glUniform1f(glGetUniformLocation(p, "uUnderlayLod"),
              std::max(0.0f, -std::log2(static_cast<float>(placed.scale * view.zoom))));
  glUniform1f(glGetUniformLocation(p, "uUnderlayOpacity"), sheet.underlayOpacity);
  glUniform2f(glGetUniformLocation(p, "uUnderlayOrigin"), static_cast<float>(placed.offset.x()),
              static_cast<float>(placed.offset.y()));
  glUniform2f(glGetUniformLocation(p, "uUnderlaySize"),
              static_cast<float>(placed.scale * g.underlayWidth),
              static_cast<float>(placed.scale * g.underlayHeight));
  glUniform3f(glGetUniformLocation(p, "uSheetColor"), sheet.color.r, sheet.color.g, sheet.color.b);
  glUniform1f(glGetUniformLocation(p, "uTexture"), sheet.texture);
  glBindVertexArray(g.emptyVao);
  glDrawArrays(GL_TRIANGLES, 0, 3);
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

  // Bodies of water: count, centre and reach of each region, numbered in order of first
  // particle (so that the picture never depends on hashing).
  const std::size_t bodies = canonicalLabels(current.region, g.slot, g.scratch);
  g.bodies.assign(bodies, Body{});
  g.bodyRegion.resize(bodies);
  for (std::size_t i = 0; i < n; ++i) {
    Body& b = g.bodies[g.slot[i]];
    if (b.n == 0) g.bodyRegion[g.slot[i]] = current.region[i];
    b.n += 1;
    b.sx += g.x[i];
    b.sy += g.y[i];
  }
  for (std::size_t i = 0; i < n; ++i) {
    Body& b = g.bodies[g.slot[i]];
    const double dx = g.x[i] - b.sx / b.n, dy = g.y[i] - b.sy / b.n;
    b.reach = std::max(b.reach, static_cast<float>(dx * dx + dy * dy));
  }
  const Params& params = doc.painting.params;
  const float rp = static_cast<float>(params.particleRadius);
  const float oneDrop = doc.render.dropSize * rp;  // visible radius of one particle's water
  const float heightCap = 2.2f * oneDrop;
  auto dropRadius = [&](double count) { return oneDrop * static_cast<float>(std::sqrt(count)); };
  const float d2 = static_cast<float>(params.secondActionDistance);
  for (Body& b : g.bodies) {
    const float reach = std::sqrt(b.reach) / d2;
    const float c =
        std::clamp((reach - kCompactReach) / (kSpreadReach - kCompactReach), 0.0f, 1.0f);
    b.spread = b.n < 2 ? 0.0f : c * c * (3 - 2 * c);
  }

  // Splats: one per compact drop (radius ∝ √count, so that its area grows with its water),
  // one per particle of spread water, reaching far enough that particles d2 apart run into
  // one surface without a hole between them (kParticleSupport).
  const float particleSupport = std::max(kParticleSupportRp * rp, kParticleSupportD2 * d2);
  g.splats.clear();
  for (std::size_t k = 0; k < bodies; ++k) {
    const Body& b = g.bodies[k];
    if (b.spread >= 1.0f) continue;
    const float r = dropRadius(b.n);
    g.splats.push_back({static_cast<float>(b.sx / b.n), static_cast<float>(b.sy / b.n), r / kEdgeAt,
                        1.0f - b.spread, std::min(0.45f * r, heightCap)});
  }
  for (std::size_t i = 0; i < n; ++i) {
    const float spread = g.bodies[g.slot[i]].spread;
    if (spread > 0.0f) g.splats.push_back({g.x[i], g.y[i], particleSupport, spread, heightCap});
  }

  const ViewSettings& view = doc.view;
  const bool showWater = view.showWater || !view.showParticles;
  const Rgb& sheet = doc.sheet.color;

  if (path_ == RenderPath::Water) {
    const RenderSettings& rs = doc.render;
    const float zoom = static_cast<float>(view.zoom);
    const float fieldScale = 1.0f / kFieldDownscale;
    // The shadow of water at p falls at p − shift (towards the light, farther for a lower
    // light): `shift` field texels, y up as the field's rows run.
    const Light light = unitLight(rs);
    const float reach = shadowReach(light, heightCap) * zoom * fieldScale;
    const float shiftX = light.x * reach, shiftY = -light.y * reach;
    const int margin =
        std::clamp((static_cast<int>(reach) + 8 + 7) / 8 * 8, kMinFieldMargin, kMaxFieldMargin);
    const int fw = ((width + 1) / 2 + 2 * margin + 3) / 4 * 4;
    const int fh = ((height + 1) / 2 + 2 * margin + 3) / 4 * 4;

    // Pass 1, on the CPU: the water's height and slope.
    g.field.resize(fw, fh);
    FieldMapping map;
    map.scale = zoom * fieldScale;
    map.offsetX =
        (0.5f * static_cast<float>(width) - static_cast<float>(view.centerX) * zoom) * fieldScale +
        static_cast<float>(margin);
    map.offsetY =
        (0.5f * static_cast<float>(height) - static_cast<float>(view.centerY) * zoom) * fieldScale +
        static_cast<float>(margin);
    if (!showWater) g.splats.clear();  // the debug view's particles alone: an empty field
    g.field.build(g.splats, map, heightCap);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    glBindTexture(GL_TEXTURE_2D, g.heightTexture);
    if (fw != g.fieldWidth || fh != g.fieldHeight) {
      g.fieldWidth = fw;
      g.fieldHeight = fh;
      glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, fw, fh, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
      setSampling(GL_LINEAR, GL_CLAMP_TO_EDGE);
      makeRenderTexture(g.surfaceTexture, g.surfaceFramebuffer, fw, fh);
      glBindTexture(GL_TEXTURE_2D, g.heightTexture);
    }
    glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, fw, fh, GL_RGBA, GL_UNSIGNED_BYTE,
                    g.field.surface().data());

    // Pass 2: the sheet, drawn again only when what it shows changed.
    drawSheet(g, doc, width, height);

    // Pass 3: the surface's height, shadow and colour, at the field's resolution, on the
    // tiles that water may touch; the shadow alone on those only its shadow may touch.
    buildTiles(g, width, height, margin, shiftX, shiftY);
    glBindVertexArray(g.tileVao);
    glBindBuffer(GL_ARRAY_BUFFER, g.tileBuffer);
    upload(g.tileCapacity, g.tileVertices.data(),
           static_cast<GLsizeiptr>(g.tileVertices.size() * sizeof(float)));
    glBindFramebuffer(GL_FRAMEBUFFER, g.surfaceFramebuffer);
    glViewport(0, 0, fw, fh);
    if (g.wholeFrame) {  // dry, unshaded texels: no height (red 0), the sheet's full light
      glClearColor(0, 1, 1, 1);
      glClear(GL_COLOR_BUFFER_BIT);
    }
    glActiveTexture(GL_TEXTURE2);
    glBindTexture(GL_TEXTURE_2D, g.sheetTexture);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, g.heightTexture);
    // The light's directions, worked out once here rather than at every pixel.
    const float flat = std::max(std::hypot(rs.lightX, rs.lightY), 1e-5f);
    const float lightFlatX = rs.lightX / flat, lightFlatY = rs.lightY / flat;
    float halfway[3] = {light.x, light.y, light.z + 1.0f};
    const float halfwayNorm = std::hypot(halfway[0], halfway[1], halfway[2]);
    for (float& c : halfway) c /= halfwayNorm;
    for (int k : {1, 0}) {
      const GLuint p = g.surfaceProgram[k];
      if (g.tileCount[2 + k] == 0) continue;
      glUseProgram(p);
      glUniform1i(glGetUniformLocation(p, "uHeight"), 0);
      glUniform1f(glGetUniformLocation(p, "uHeightCap"), heightCap);
      glUniform2f(glGetUniformLocation(p, "uShadowShift"), shiftX / static_cast<float>(fw),
                  shiftY / static_cast<float>(fh));
      glUniform1f(glGetUniformLocation(p, "uShadow"), rs.shadow);
      glUniform2f(glGetUniformLocation(p, "uLightFlat"), lightFlatX, lightFlatY);
      glUniform3f(glGetUniformLocation(p, "uHalfway"), halfway[0], halfway[1], halfway[2]);
      glUniform1f(glGetUniformLocation(p, "uSpecular"), rs.specular);
      setTileUniforms(p, fw, fh, fieldScale, static_cast<float>(margin), fieldScale,
                      static_cast<float>(margin), fw, fh, height);
      glUniform1i(glGetUniformLocation(p, "uSheet"), 2);
      glUniform1f(glGetUniformLocation(p, "uZoom"), zoom);
      glUniform3f(glGetUniformLocation(p, "uTint"), rs.tint.r, rs.tint.g, rs.tint.b);
      glUniform1f(glGetUniformLocation(p, "uTintStrength"), rs.tintStrength);
      glUniform1f(glGetUniformLocation(p, "uRefraction"), rs.refraction);
      glDrawArrays(GL_TRIANGLES, g.tileFirst[2 + k], g.tileCount[2 + k]);
    }

    // Pass 4: water, and shadow alone, on the same tiles over the sheet, copied in first,
    // premultiplied, and the framebuffer's alpha stays as it is; or all of it in one pass
    // over the whole frame, the sheet read by the shader.
    if (!g.wholeFrame) {
      glBindFramebuffer(GL_READ_FRAMEBUFFER, g.sheetFramebuffer);
      glBindFramebuffer(GL_DRAW_FRAMEBUFFER, static_cast<GLuint>(target));
      glBlitFramebuffer(0, 0, width, height, 0, 0, width, height, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    }
    glBindFramebuffer(GL_FRAMEBUFFER, static_cast<GLuint>(target));
    glViewport(0, 0, width, height);
    glActiveTexture(GL_TEXTURE1);
    glBindTexture(GL_TEXTURE_2D, g.surfaceTexture);
    glActiveTexture(GL_TEXTURE0);
    glBindVertexArray(g.tileVao);
    if (!g.wholeFrame) {
      glEnable(GL_BLEND);
      glBlendFuncSeparate(GL_ONE, GL_ONE_MINUS_SRC_ALPHA, GL_ZERO, GL_ONE);
    }
    for (int k : {0, 1}) {
      const GLuint p = g.wholeFrame ? g.wholeFrameProgram : g.waterProgram[k];
      if (g.tileCount[k] == 0) continue;
      glUseProgram(p);
      setViewUniforms(p, view, width, height, g.maxPointSize);
      setTileUniforms(p, width, height, 1.0f, 0.0f, fieldScale, static_cast<float>(margin), fw, fh,
                      height);
      glUniform1i(glGetUniformLocation(p, "uSurface"), 1);
      glUniform1i(glGetUniformLocation(p, "uSheet"), 2);  // still bound there (pass 3)
      glUniform1f(glGetUniformLocation(p, "uHeightCap"), heightCap);
      glDrawArrays(GL_TRIANGLES, g.tileFirst[k], g.tileCount[k]);
    }
    glDisable(GL_BLEND);
    glViewport(0, 0, width, height);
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
    upload(g.discCapacity, g.discs.data(), static_cast<GLsizeiptr>(g.discs.size() * sizeof(Disc)));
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
