#include "render/raster/gl_program.h"

#include "core/error.h"

namespace iamatree::render::gl {

GLuint compile_shader(const Api& gl, GLenum kind, const std::string& source, const char* name) {
    const GLuint s = gl.CreateShader(kind);
    const char* text = source.c_str();
    gl.ShaderSource(s, 1, &text, nullptr);
    gl.CompileShader(s);
    GLint ok = 0;
    gl.GetShaderiv(s, GL_COMPILE_STATUS, &ok);
    if (!ok) {
        char log[4096] = {};
        gl.GetShaderInfoLog(s, sizeof log, nullptr, log);
        gl.DeleteShader(s);
        throw_internal_error(std::string("raster shader '") + name + "' does not compile: " + log);
    }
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
    GLint ok = 0;
    gl.GetProgramiv(p, GL_LINK_STATUS, &ok);
    if (!ok) {
        char log[4096] = {};
        gl.GetProgramInfoLog(p, sizeof log, nullptr, log);
        gl.DeleteProgram(p);
        throw_internal_error(std::string("raster program '") + name + "' does not link: " + log);
    }
    return p;
}

}  // namespace iamatree::render::gl
