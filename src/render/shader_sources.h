// The GLSL sources of the renderer. They are files in shaders/, embedded into the program
// by the build (so binaries and tests run from any folder); for live editing, a folder
// named by the environment variable WATERPAINT_SHADERS overrides any file it holds.
#pragma once

#include <map>
#include <string>

namespace wp {

// File name ("water.frag") -> GLSL text.
using ShaderSources = std::map<std::string, std::string>;

// The sources embedded at build time, exactly as in shaders/.
const ShaderSources& embeddedShaderSources();

// The embedded sources, each replaced by $WATERPAINT_SHADERS/NAME when that file exists.
ShaderSources loadShaderSources();

}  // namespace wp
