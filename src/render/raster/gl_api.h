#pragma once
// The OpenGL entry points the raster renderer uses, as one table of function pointers filled
// from the current context's loader (eglGetProcAddress or OSMesaGetProcAddress). One table for
// both backends: the drawing code is written once, and no GL library is linked at build time
// (gl_context.cpp opens them at run time), so the binary starts on a machine without GL.
// Types and constants only come from the Khronos core-profile header (no prototypes).
#include <GL/glcorearb.h>

#include <string>

namespace iamatree::render::gl {

// X(return type, name, parameter list)
#define IAT_GL_FUNCTIONS(X)                                                                \
    X(const GLubyte*, GetString, (GLenum))                                                 \
    X(void, GetIntegerv, (GLenum, GLint*))                                                 \
    X(GLenum, GetError, (void))                                                            \
    X(void, Viewport, (GLint, GLint, GLsizei, GLsizei))                                    \
    X(void, Enable, (GLenum))                                                              \
    X(void, Disable, (GLenum))                                                             \
    X(void, DepthFunc, (GLenum))                                                           \
    X(void, DepthMask, (GLboolean))                                                        \
    X(void, PolygonOffset, (GLfloat, GLfloat))                                             \
    X(void, MinSampleShading, (GLfloat))                                                   \
    X(void, ClearBufferfv, (GLenum, GLint, const GLfloat*))                                \
    X(void, Finish, (void))                                                                \
    X(void, GenFramebuffers, (GLsizei, GLuint*))                                           \
    X(void, DeleteFramebuffers, (GLsizei, const GLuint*))                                  \
    X(void, BindFramebuffer, (GLenum, GLuint))                                             \
    X(GLenum, CheckFramebufferStatus, (GLenum))                                            \
    X(void, GenRenderbuffers, (GLsizei, GLuint*))                                          \
    X(void, DeleteRenderbuffers, (GLsizei, const GLuint*))                                 \
    X(void, BindRenderbuffer, (GLenum, GLuint))                                            \
    X(void, RenderbufferStorageMultisample, (GLenum, GLsizei, GLenum, GLsizei, GLsizei))   \
    X(void, FramebufferRenderbuffer, (GLenum, GLenum, GLenum, GLuint))                     \
    X(void, FramebufferTexture2D, (GLenum, GLenum, GLenum, GLuint, GLint))                 \
    X(void, DrawBuffers, (GLsizei, const GLenum*))                                         \
    X(void, DrawBuffer, (GLenum))                                                          \
    X(void, ReadBuffer, (GLenum))                                                          \
    X(void, BlitFramebuffer,                                                               \
      (GLint, GLint, GLint, GLint, GLint, GLint, GLint, GLint, GLbitfield, GLenum))        \
    X(void, ReadPixels, (GLint, GLint, GLsizei, GLsizei, GLenum, GLenum, void*))           \
    X(void, PixelStorei, (GLenum, GLint))                                                  \
    X(GLuint, CreateShader, (GLenum))                                                      \
    X(void, DeleteShader, (GLuint))                                                        \
    X(void, ShaderSource, (GLuint, GLsizei, const GLchar* const*, const GLint*))           \
    X(void, CompileShader, (GLuint))                                                       \
    X(void, GetShaderiv, (GLuint, GLenum, GLint*))                                         \
    X(void, GetShaderInfoLog, (GLuint, GLsizei, GLsizei*, GLchar*))                        \
    X(GLuint, CreateProgram, (void))                                                       \
    X(void, DeleteProgram, (GLuint))                                                       \
    X(void, AttachShader, (GLuint, GLuint))                                                \
    X(void, LinkProgram, (GLuint))                                                         \
    X(void, GetProgramiv, (GLuint, GLenum, GLint*))                                        \
    X(void, GetProgramInfoLog, (GLuint, GLsizei, GLsizei*, GLchar*))                       \
    X(void, UseProgram, (GLuint))                                                          \
    X(GLint, GetUniformLocation, (GLuint, const GLchar*))                                  \
    X(void, Uniform1i, (GLint, GLint))                                                     \
    X(void, Uniform1f, (GLint, GLfloat))                                                   \
    X(void, Uniform1fv, (GLint, GLsizei, const GLfloat*))                                  \
    X(void, Uniform3fv, (GLint, GLsizei, const GLfloat*))                                  \
    X(void, Uniform4fv, (GLint, GLsizei, const GLfloat*))                                  \
    X(void, UniformMatrix4fv, (GLint, GLsizei, GLboolean, const GLfloat*))                 \
    X(void, GenVertexArrays, (GLsizei, GLuint*))                                           \
    X(void, DeleteVertexArrays, (GLsizei, const GLuint*))                                  \
    X(void, BindVertexArray, (GLuint))                                                     \
    X(void, GenBuffers, (GLsizei, GLuint*))                                                \
    X(void, DeleteBuffers, (GLsizei, const GLuint*))                                       \
    X(void, BindBuffer, (GLenum, GLuint))                                                  \
    X(void, BufferData, (GLenum, GLsizeiptr, const void*, GLenum))                         \
    X(void, BufferSubData, (GLenum, GLintptr, GLsizeiptr, const void*))                    \
    X(void, VertexAttribPointer, (GLuint, GLint, GLenum, GLboolean, GLsizei, const void*)) \
    X(void, VertexAttribIPointer, (GLuint, GLint, GLenum, GLsizei, const void*))           \
    X(void, EnableVertexAttribArray, (GLuint))                                             \
    X(void, VertexAttribDivisor, (GLuint, GLuint))                                         \
    X(void, DrawElements, (GLenum, GLsizei, GLenum, const void*))                          \
    X(void, DrawArrays, (GLenum, GLint, GLsizei))                                          \
    X(void, DrawArraysInstancedBaseInstance, (GLenum, GLint, GLsizei, GLsizei, GLuint))    \
    X(void, GenTextures, (GLsizei, GLuint*))                                               \
    X(void, DeleteTextures, (GLsizei, const GLuint*))                                      \
    X(void, BindTexture, (GLenum, GLuint))                                                 \
    X(void, ActiveTexture, (GLenum))                                                       \
    X(void, TexImage2D,                                                                    \
      (GLenum, GLint, GLint, GLsizei, GLsizei, GLint, GLenum, GLenum, const void*))        \
    X(void, TexParameteri, (GLenum, GLenum, GLint))

struct Api {
#define IAT_GL_MEMBER(ret, name, params) ret(APIENTRY* name) params = nullptr;
    IAT_GL_FUNCTIONS(IAT_GL_MEMBER)
#undef IAT_GL_MEMBER
};

// Fills every entry from `get_proc` (a loader taking "glName"); throws an internal error naming
// the first entry point the driver does not provide.
using ProcLoader = void* (*)(const char* name);
Api load_api(ProcLoader get_proc);

// Throws an internal error "what: GL error 0x…" if glGetError reports one.
void check_error(const Api& gl, const std::string& what);

}  // namespace iamatree::render::gl
