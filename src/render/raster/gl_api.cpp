#include "render/raster/gl_api.h"

#include <cstdio>

#include "core/error.h"

namespace iamatree::render::gl {

Api load_api(ProcLoader get_proc) {
    Api api;
#define IAT_GL_LOAD(ret, name, params)                                                           \
    api.name = reinterpret_cast<ret(APIENTRY*) params>(get_proc("gl" #name));                    \
    if (!api.name)                                                                               \
        throw_internal_error("OpenGL entry point gl" #name                                       \
                             " is missing from the driver (expected OpenGL 4.3+ core; use Mesa " \
                             "llvmpipe: --gl-device llvmpipe)");
    IAT_GL_FUNCTIONS(IAT_GL_LOAD)
#undef IAT_GL_LOAD
    return api;
}

void check_error(const Api& gl, const std::string& what) {
    const GLenum e = gl.GetError();
    if (e == GL_NO_ERROR) return;
    char hex[16];
    std::snprintf(hex, sizeof hex, "0x%04x", static_cast<unsigned>(e));
    throw_internal_error("OpenGL error " + std::string(hex) + " in " + what);
}

}  // namespace iamatree::render::gl
