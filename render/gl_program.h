#pragma once
// Compiles and links a vertex and a fragment shader; 0 when either fails.
#include "gl.h"

namespace droplab {

GLuint CompileProgram(const char* vertex_source, const char* fragment_source);

}  // namespace droplab
