// The shaders of shaders/, embedded by the build (embed_shaders.cmake).
#pragma once

namespace wp {

// The text of shaders/NAME (e.g. "discs.vert"); nullptr for an unknown name.
const char* embeddedShader(const char* name);

}  // namespace wp
