// OpenGL 3.3 core for the renderer, without a loader: Mesa (through GLVND) exports every
// entry point, for GLX and EGL contexts alike, and so does every GL 3.3 driver on Linux.
#pragma once

#ifndef GL_GLEXT_PROTOTYPES
#define GL_GLEXT_PROTOTYPES 1
#endif
#include <GL/gl.h>
#include <GL/glext.h>
