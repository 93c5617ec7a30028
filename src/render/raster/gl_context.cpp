#include "render/raster/gl_context.h"

#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <dlfcn.h>

#include <cstdlib>
#include <filesystem>
#include <vector>

#include "core/error.h"

namespace iamatree::render::gl {
namespace {

constexpr const char* kMesaVendorFile = "/usr/share/glvnd/egl_vendor.d/50_mesa.json";
constexpr const char* kInstallHint =
    "install Mesa's EGL and llvmpipe (Debian: apt-get install libegl1 libegl-mesa0 "
    "libgl1-mesa-dri; tools/install-deps.sh), or try --gl-backend osmesa";
constexpr const char* kOsMesaHint =
    "install OSMesa (Debian: apt-get install libosmesa6; tools/install-deps.sh), or use "
    "--gl-backend egl";

struct Version {
    int major, minor;
};
constexpr Version kVersions[] = {{4, 6}, {4, 5}, {4, 3}};  // the shaders are GLSL 4.30

// OSMesa's interface (GL/osmesa.h pulls in GL/gl.h, which clashes with glcorearb.h).
using OSMesaContext = struct osmesa_context*;
constexpr int kOsMesaFormat = 0x22, kOsMesaDepthBits = 0x30, kOsMesaStencilBits = 0x31,
              kOsMesaAccumBits = 0x32, kOsMesaProfile = 0x33, kOsMesaCoreProfile = 0x34,
              kOsMesaMajor = 0x36, kOsMesaMinor = 0x37;
using OsCreate = OSMesaContext (*)(const int*, OSMesaContext);
using OsMakeCurrent = GLboolean (*)(OSMesaContext, void*, GLenum, GLsizei, GLsizei);
using OsDestroy = void (*)(OSMesaContext);
using OsGetProc = void* (*)(const char*);

// The loader the GL table is filled from, for the context current on this thread.
void* (*g_egl_get_proc)(const char*) = nullptr;
OsGetProc g_osmesa_get_proc = nullptr;
void* egl_proc(const char* name) { return g_egl_get_proc ? g_egl_get_proc(name) : nullptr; }
void* osmesa_proc(const char* name) {
    return g_osmesa_get_proc ? g_osmesa_get_proc(name) : nullptr;
}

template <typename F>
F symbol(void* lib, const char* name, const char* hint) {
    void* p = dlsym(lib, name);
    if (!p) throw_internal_error(std::string("GL library lacks ") + name + "; " + hint);
    return reinterpret_cast<F>(p);
}

std::string gl_string(const Api& gl, GLenum what) {
    const GLubyte* s = gl.GetString(what);
    return s ? reinterpret_cast<const char*>(s) : "";
}

}  // namespace

void pin_llvmpipe_environment() {
    std::error_code ec;
    if (std::filesystem::exists(kMesaVendorFile, ec))
        setenv("__EGL_VENDOR_LIBRARY_FILENAMES", kMesaVendorFile, 0);
    setenv("LIBGL_ALWAYS_SOFTWARE", "1", 0);
    setenv("GALLIUM_DRIVER", "llvmpipe", 0);
}

struct Context::Native {
    void* lib = nullptr;
    // EGL
    EGLDisplay display = EGL_NO_DISPLAY;
    EGLContext context = EGL_NO_CONTEXT;
    decltype(&eglMakeCurrent) egl_make_current = nullptr;
    decltype(&eglDestroyContext) egl_destroy_context = nullptr;
    decltype(&eglGetProcAddress) egl_get_proc = nullptr;
    // OSMesa
    OSMesaContext osmesa = nullptr;
    OsMakeCurrent os_make_current = nullptr;
    OsDestroy os_destroy = nullptr;
    OsGetProc os_get_proc = nullptr;
    std::vector<unsigned char> osmesa_buffer = std::vector<unsigned char>(16 * 16 * 4);

    ~Native() {
        if (context != EGL_NO_CONTEXT) {
            egl_make_current(display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
            egl_destroy_context(display, context);
        }
        // The display is not terminated: EGL hands every caller the same display for the
        // platform, so eglTerminate would pull it from under another live Context; and Mesa
        // would unload its driver, leaving its cached allocations to look leaked (LeakSanitizer).
        if (osmesa) os_destroy(osmesa);
        // The library stays loaded: Mesa keeps threads and atexit handlers that outlive us.
    }

    void create_egl() {
        lib = dlopen("libEGL.so.1", RTLD_NOW | RTLD_LOCAL);
        if (!lib) throw_internal_error(std::string("cannot load libEGL.so.1; ") + kInstallHint);
        auto query = symbol<decltype(&eglQueryString)>(lib, "eglQueryString", kInstallHint);
        egl_get_proc = symbol<decltype(&eglGetProcAddress)>(lib, "eglGetProcAddress", kInstallHint);
        auto initialize = symbol<decltype(&eglInitialize)>(lib, "eglInitialize", kInstallHint);
        auto choose = symbol<decltype(&eglChooseConfig)>(lib, "eglChooseConfig", kInstallHint);
        auto bind_api = symbol<decltype(&eglBindAPI)>(lib, "eglBindAPI", kInstallHint);
        auto create = symbol<decltype(&eglCreateContext)>(lib, "eglCreateContext", kInstallHint);
        egl_make_current = symbol<decltype(&eglMakeCurrent)>(lib, "eglMakeCurrent", kInstallHint);
        egl_destroy_context =
            symbol<decltype(&eglDestroyContext)>(lib, "eglDestroyContext", kInstallHint);

        const char* client = query(EGL_NO_DISPLAY, EGL_EXTENSIONS);
        if (!client ||
            std::string(client).find("EGL_MESA_platform_surfaceless") == std::string::npos)
            throw_internal_error(
                "EGL has no EGL_MESA_platform_surfaceless platform (no Mesa EGL vendor found"
                " by glvnd; check __EGL_VENDOR_LIBRARY_FILENAMES); " +
                std::string(kInstallHint));
        auto get_display = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
            egl_get_proc("eglGetPlatformDisplayEXT"));
        if (!get_display)
            throw_internal_error(std::string("EGL lacks eglGetPlatformDisplayEXT; ") +
                                 kInstallHint);
        display = get_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
        EGLint major = 0, minor = 0;
        if (display == EGL_NO_DISPLAY || !initialize(display, &major, &minor)) {
            display = EGL_NO_DISPLAY;
            throw_internal_error(std::string("cannot initialise the EGL surfaceless display; ") +
                                 kInstallHint);
        }
        const EGLint config_attribs[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE,
                                         EGL_OPENGL_BIT, EGL_NONE};
        EGLConfig config = nullptr;
        EGLint count = 0;
        if (!choose(display, config_attribs, &config, 1, &count) || count < 1)
            throw_internal_error(std::string("EGL offers no OpenGL config; ") + kInstallHint);
        if (!bind_api(EGL_OPENGL_API))
            throw_internal_error(std::string("EGL cannot bind the OpenGL API; ") + kInstallHint);
        for (const Version v : kVersions) {
            const EGLint attribs[] = {EGL_CONTEXT_MAJOR_VERSION,
                                      v.major,
                                      EGL_CONTEXT_MINOR_VERSION,
                                      v.minor,
                                      EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                      EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                      EGL_NONE};
            context = create(display, config, EGL_NO_CONTEXT, attribs);
            if (context != EGL_NO_CONTEXT) break;
        }
        if (context == EGL_NO_CONTEXT)
            throw_internal_error(std::string("EGL cannot create an OpenGL 4.3+ core context; ") +
                                 kInstallHint);
        make_current();
    }

    void create_osmesa() {
        lib = dlopen("libOSMesa.so.8", RTLD_NOW | RTLD_LOCAL);
        if (!lib) throw_internal_error(std::string("cannot load libOSMesa.so.8; ") + kOsMesaHint);
        auto create = symbol<OsCreate>(lib, "OSMesaCreateContextAttribs", kOsMesaHint);
        os_make_current = symbol<OsMakeCurrent>(lib, "OSMesaMakeCurrent", kOsMesaHint);
        os_destroy = symbol<OsDestroy>(lib, "OSMesaDestroyContext", kOsMesaHint);
        os_get_proc = symbol<OsGetProc>(lib, "OSMesaGetProcAddress", kOsMesaHint);
        for (const Version v : kVersions) {
            const int attribs[] = {kOsMesaFormat,
                                   GL_RGBA,
                                   kOsMesaDepthBits,
                                   0,
                                   kOsMesaStencilBits,
                                   0,
                                   kOsMesaAccumBits,
                                   0,
                                   kOsMesaProfile,
                                   kOsMesaCoreProfile,
                                   kOsMesaMajor,
                                   v.major,
                                   kOsMesaMinor,
                                   v.minor,
                                   0};
            osmesa = create(attribs, nullptr);
            if (osmesa) break;
        }
        if (!osmesa)
            throw_internal_error(std::string("OSMesa cannot create an OpenGL 4.3+ core context; ") +
                                 kOsMesaHint);
        make_current();
    }

    void make_current() {
        if (osmesa) {
            // Drawing goes to our framebuffer objects; the context only needs some buffer.
            if (!os_make_current(osmesa, osmesa_buffer.data(), GL_UNSIGNED_BYTE, 16, 16))
                throw_internal_error("OSMesaMakeCurrent failed");
            g_osmesa_get_proc = os_get_proc;
            g_egl_get_proc = nullptr;
        } else {
            if (!egl_make_current(display, EGL_NO_SURFACE, EGL_NO_SURFACE, context))
                throw_internal_error(std::string("eglMakeCurrent failed; ") + kInstallHint);
            g_egl_get_proc = reinterpret_cast<void* (*)(const char*)>(egl_get_proc);
            g_osmesa_get_proc = nullptr;
        }
    }
};

Context::Context(Backend backend, bool require_llvmpipe)
    : m_native(std::make_unique<Native>()), m_backend(backend) {
    if (backend == Backend::Egl)
        m_native->create_egl();
    else
        m_native->create_osmesa();
    m_api = load_api(backend == Backend::Egl ? &egl_proc : &osmesa_proc);
    m_renderer = gl_string(m_api, GL_RENDERER);
    m_version = gl_string(m_api, GL_VERSION);
    m_vendor = gl_string(m_api, GL_VENDOR);
    if (m_renderer.empty())
        throw_internal_error("the OpenGL context reports no GL_RENDERER; " +
                             std::string(backend == Backend::Egl ? kInstallHint : kOsMesaHint));
    if (require_llvmpipe && m_renderer.find("llvmpipe") == std::string::npos)
        throw_internal_error(
            "GL_RENDERER is '" + m_renderer +
            "', not Mesa llvmpipe: raster frames would not be reproducible. Fix: let iamatree "
            "pin llvmpipe (unset __EGL_VENDOR_LIBRARY_FILENAMES, LIBGL_ALWAYS_SOFTWARE and "
            "GALLIUM_DRIVER, or set them to " +
            std::string(kMesaVendorFile) +
            ", 1, llvmpipe), use --gl-backend osmesa, or accept this device with --gl-device any");
}

Context::~Context() = default;

void Context::make_current() { m_native->make_current(); }

}  // namespace iamatree::render::gl
