#pragma once
// An offscreen OpenGL 4.x core context with no window and no display: EGL on the
// EGL_MESA_platform_surfaceless platform, or OSMesa. libEGL.so.1 / libOSMesa.so.8 are opened at
// run time (dlopen), so a machine without them gets an iamatree error naming the package.
// Tested on Debian 12 (Mesa 22.3.6 llvmpipe): EGL surfaceless and OSMesa both give 4.5 core
// contexts and byte-identical pixels (docs/RENDERING.md "Raster renderer").
#include <memory>
#include <string>

#include "render/raster/gl_api.h"

namespace iamatree::render::gl {

enum class Backend { Egl, OsMesa };

// Sets the environment that makes Mesa's CPU rasterizer (llvmpipe) the only candidate, without
// overriding a value the user set: __EGL_VENDOR_LIBRARY_FILENAMES = Mesa's glvnd vendor file,
// LIBGL_ALWAYS_SOFTWARE=1, GALLIUM_DRIVER=llvmpipe. Must run before the first EGL call.
void pin_llvmpipe_environment();

class Context {
public:
    // Creates the context and makes it current on this thread. Tries core 4.6, 4.5 and 4.3
    // in turn (Mesa refuses versions it does not have). With `require_llvmpipe`, throws
    // unless GL_RENDERER contains "llvmpipe". Internal error (exit 1) for any failure.
    Context(Backend backend, bool require_llvmpipe);
    ~Context();
    Context(const Context&) = delete;
    Context& operator=(const Context&) = delete;

    void make_current();  // again on this thread (cheap when already current)
    const Api& api() const { return m_api; }
    const std::string& renderer() const { return m_renderer; }
    const std::string& version() const { return m_version; }
    const std::string& vendor() const { return m_vendor; }
    Backend backend() const { return m_backend; }

private:
    struct Native;
    std::unique_ptr<Native> m_native;
    Backend m_backend;
    Api m_api;
    std::string m_renderer, m_version, m_vendor;
};

}  // namespace iamatree::render::gl
