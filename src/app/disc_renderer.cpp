#include "app/disc_renderer.h"

#include "app/embedded_shaders.h"
#include "app/gl.h"

#include <algorithm>
#include <cmath>

namespace wp {
namespace {

GLuint compile(GLenum type, const char* name, std::string& error) {
  const char* text = embeddedShader(name);
  if (!text) {
    error = std::string("shader ") + name + " is not embedded";
    return 0;
  }
  GLuint s = glCreateShader(type);
  glShaderSource(s, 1, &text, nullptr);
  glCompileShader(s);
  GLint ok = 0;
  glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[2048] = {};
    glGetShaderInfoLog(s, sizeof log, nullptr, log);
    error = std::string("shaders/") + name + " does not compile: " + log;
    glDeleteShader(s);
    return 0;
  }
  return s;
}

}  // namespace

DiscRenderer::~DiscRenderer() {
  if (program_) glDeleteProgram(program_);
  if (corners_) glDeleteBuffers(1, &corners_);
  if (instances_) glDeleteBuffers(1, &instances_);
  if (vao_) glDeleteVertexArrays(1, &vao_);
}

bool DiscRenderer::init(std::string& error) {
  const GLuint vs = compile(GL_VERTEX_SHADER, "discs.vert", error);
  if (!vs) return false;
  const GLuint fs = compile(GL_FRAGMENT_SHADER, "discs.frag", error);
  if (!fs) {
    glDeleteShader(vs);
    return false;
  }
  program_ = glCreateProgram();
  glAttachShader(program_, vs);
  glAttachShader(program_, fs);
  glLinkProgram(program_);
  glDeleteShader(vs);
  glDeleteShader(fs);
  GLint ok = 0;
  glGetProgramiv(program_, GL_LINK_STATUS, &ok);
  if (!ok) {
    char log[2048] = {};
    glGetProgramInfoLog(program_, sizeof log, nullptr, log);
    error = std::string("shaders/discs.* do not link: ") + log;
    glDeleteProgram(program_);
    program_ = 0;
    return false;
  }

  glGenVertexArrays(1, &vao_);
  glBindVertexArray(vao_);
  const float corners[] = {-1, -1, 1, -1, -1, 1, 1, 1};
  glGenBuffers(1, &corners_);
  glBindBuffer(GL_ARRAY_BUFFER, corners_);
  glBufferData(GL_ARRAY_BUFFER, sizeof corners, corners, GL_STATIC_DRAW);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 0, nullptr);
  // Per particle: previous x, y, current x, y, region.
  glGenBuffers(1, &instances_);
  glBindBuffer(GL_ARRAY_BUFFER, instances_);
  const GLsizei stride = 5 * sizeof(float);
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 2, GL_FLOAT, GL_FALSE, stride, nullptr);
  glVertexAttribDivisor(1, 1);
  glEnableVertexAttribArray(2);
  glVertexAttribPointer(2, 2, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(2 * sizeof(float)));
  glVertexAttribDivisor(2, 1);
  glEnableVertexAttribArray(3);
  glVertexAttribPointer(3, 1, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(4 * sizeof(float)));
  glVertexAttribDivisor(3, 1);
  glBindVertexArray(0);
  return true;
}

void DiscRenderer::drawSheet(const Document& doc, int fbWidth, int fbHeight, double pixelsPerPoint) {
  glDisable(GL_SCISSOR_TEST);
  glClearColor(0.16f, 0.17f, 0.19f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  const ViewSettings& v = doc.view;
  const double s = v.zoom * pixelsPerPoint;
  const double x0 = fbWidth * 0.5 - v.centerX * s;
  const double y0 = fbHeight * 0.5 - v.centerY * s;  // top edge, from the top
  const double w = doc.painting.canvas.width * s, h = doc.painting.canvas.height * s;
  const int left = static_cast<int>(std::lround(x0));
  const int bottom = static_cast<int>(std::lround(fbHeight - (y0 + h)));
  glEnable(GL_SCISSOR_TEST);
  glScissor(left, bottom, std::max(0, static_cast<int>(std::lround(w))),
            std::max(0, static_cast<int>(std::lround(h))));
  const Rgb& c = doc.sheet.color;
  glClearColor(c.r, c.g, c.b, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glDisable(GL_SCISSOR_TEST);
}

void DiscRenderer::drawDiscs(const SimFrame& frame, const Document& doc, int fbWidth, int fbHeight,
                             double pixelsPerPoint, bool byRegion) {
  if (!program_ || !frame.current || frame.current->water.empty()) return;
  const Particles& cur = frame.current->water;
  // Positions blend only between two states of the same particles: after a paint or an
  // erase the indices no longer match, and the new state is drawn as it is.
  const bool sameParticles = frame.previous && frame.previous->generation == frame.current->generation &&
                             frame.previous->water.size() == cur.size();
  const Particles& prev = sameParticles ? frame.previous->water : cur;
  data_.resize(cur.size() * 5);
  for (std::size_t i = 0; i < cur.size(); ++i) {
    float* d = &data_[i * 5];
    d[0] = static_cast<float>(prev.position[i].x());
    d[1] = static_cast<float>(prev.position[i].y());
    d[2] = static_cast<float>(cur.position[i].x());
    d[3] = static_cast<float>(cur.position[i].y());
    d[4] = static_cast<float>(cur.region[i] % 4096u);
  }
  glViewport(0, 0, fbWidth, fbHeight);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glUseProgram(program_);
  const ViewSettings& v = doc.view;
  const double s = v.zoom * pixelsPerPoint;
  glUniform2f(glGetUniformLocation(program_, "center"), static_cast<float>(v.centerX),
              static_cast<float>(v.centerY));
  glUniform2f(glGetUniformLocation(program_, "scale"), static_cast<float>(2.0 * s / fbWidth),
              static_cast<float>(-2.0 * s / fbHeight));
  // A disc a little larger than rp, so a drop's particles (about L2 apart) read as one body.
  const double radius = std::max(frame.current->params.particleRadius, 0.75 * frame.current->params.secondRestDistance);
  glUniform1f(glGetUniformLocation(program_, "radius"), static_cast<float>(radius));
  glUniform1f(glGetUniformLocation(program_, "blend"), sameParticles ? static_cast<float>(frame.blend) : 1.0f);
  glUniform1i(glGetUniformLocation(program_, "byRegion"), byRegion ? 1 : 0);
  glBindVertexArray(vao_);
  glBindBuffer(GL_ARRAY_BUFFER, instances_);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(data_.size() * sizeof(float)), data_.data(),
               GL_STREAM_DRAW);
  glDrawArraysInstanced(GL_TRIANGLE_STRIP, 0, 4, static_cast<GLsizei>(cur.size()));
  glBindVertexArray(0);
  glUseProgram(0);
  glDisable(GL_BLEND);
}

}  // namespace wp
