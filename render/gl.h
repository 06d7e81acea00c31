#pragma once
// OpenGL entry points come straight from libOSMesa, which exports all of them; no loader.
#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>
