#include "render/shader_sources.h"

#include <cstdlib>
#include <fstream>
#include <sstream>

namespace wp {

// Written by the build (src/render/embed_shaders.cmake) from shaders/*.vert and *.frag.
extern const char* const kEmbeddedShaderNames[];
extern const char* const kEmbeddedShaderTexts[];
extern const int kEmbeddedShaderCount;

const ShaderSources& embeddedShaderSources() {
  static const ShaderSources sources = [] {
    ShaderSources s;
    for (int i = 0; i < kEmbeddedShaderCount; ++i)
      s[kEmbeddedShaderNames[i]] = kEmbeddedShaderTexts[i];
    return s;
  }();
  return sources;
}

ShaderSources loadShaderSources() {
  ShaderSources sources = embeddedShaderSources();
  const char* folder = std::getenv("WATERPAINT_SHADERS");
  if (!folder || !*folder) return sources;
  for (auto& [name, text] : sources) {
    std::ifstream in(std::string(folder) + "/" + name, std::ios::binary);
    if (!in) continue;
    std::ostringstream s;
    s << in.rdbuf();
    text = s.str();
  }
  return sources;
}

}  // namespace wp
