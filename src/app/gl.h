// OpenGL 3.3 core entry points. Mesa exports them directly, for GLX and EGL contexts alike,
// so no loader library is needed (shared/ENVIRONMENT.md).
#pragma once

#ifndef GL_GLEXT_PROTOTYPES
#define GL_GLEXT_PROTOTYPES 1
#endif
#include <GL/gl.h>
#include <GL/glext.h>
