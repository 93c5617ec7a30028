#pragma once
// Compiling and linking GLSL programs, with the driver's log in the error: shared by the
// renderer's passes (gl_frame.cpp) and the raster benchmark's anchor load.
#include <string>

#include "render/raster/gl_api.h"

namespace iamatree::render::gl {

// Internal error (exit 1) naming `name` and carrying the compiler's or linker's log.
GLuint compile_shader(const Api& gl, GLenum kind, const std::string& source, const char* name);
GLuint link_program(const Api& gl, const std::string& vertex, const std::string& fragment,
                    const char* name);

}  // namespace iamatree::render::gl
