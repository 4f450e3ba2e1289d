// Internal: compiling and linking the renderer's GLSL programs (gl_program.cpp).
#pragma once

#define GL_GLEXT_PROTOTYPES 1
#include <GL/glcorearb.h>

#include "palpebra/error.hpp"

namespace palpebra::render {

// Links a program from a vertex and a fragment shader source; errors name the
// program (`name`) and carry the driver's log.
Result<GLuint> link_program(const char* vertex_source, const char* fragment_source, const char* name);

}  // namespace palpebra::render
