#include "render/raster/gl_program.h"

#include "core/error.h"

namespace iamatree::render::gl {
namespace {

// Shaders and programs report their status, log and deletion through entry points of the same
// signatures (glGetShaderiv / glGetProgramiv, ...): one check for both.
using GetivFn = void(APIENTRY*)(GLuint, GLenum, GLint*);
using GetLogFn = void(APIENTRY*)(GLuint, GLsizei, GLsizei*, GLchar*);
using DeleteFn = void(APIENTRY*)(GLuint);

void require_status(GLuint object, GLenum status, GetivFn getiv, GetLogFn get_log, DeleteFn destroy,
                    const std::string& failure) {
    GLint ok = 0;
    getiv(object, status, &ok);
    if (ok) return;
    char log[4096] = {};
    get_log(object, sizeof log, nullptr, log);
    destroy(object);
    throw_internal_error(failure + ": " + log);
}

}  // namespace

GLuint compile_shader(const Api& gl, GLenum kind, const std::string& source, const char* name) {
    const GLuint s = gl.CreateShader(kind);
    const char* text = source.c_str();
    gl.ShaderSource(s, 1, &text, nullptr);
    gl.CompileShader(s);
    require_status(s, GL_COMPILE_STATUS, gl.GetShaderiv, gl.GetShaderInfoLog, gl.DeleteShader,
                   std::string("raster shader '") + name + "' does not compile");
    return s;
}

GLuint link_program(const Api& gl, const std::string& vs, const std::string& fs, const char* name) {
    const GLuint v = compile_shader(gl, GL_VERTEX_SHADER, vs, name);
    const GLuint f = compile_shader(gl, GL_FRAGMENT_SHADER, fs, name);
    const GLuint p = gl.CreateProgram();
    gl.AttachShader(p, v);
    gl.AttachShader(p, f);
    gl.LinkProgram(p);
    gl.DeleteShader(v);
    gl.DeleteShader(f);
    require_status(p, GL_LINK_STATUS, gl.GetProgramiv, gl.GetProgramInfoLog, gl.DeleteProgram,
                   std::string("raster program '") + name + "' does not link");
    return p;
}

}  // namespace iamatree::render::gl
