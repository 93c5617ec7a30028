# The raster renderer: sees only scene/ (FrameGeometry + description), like render/path.
# No GL library is linked: gl_context.cpp opens libEGL.so.1 / libOSMesa.so.8 at run time, so
# the binary starts (and reports a clear error) on a machine without them. The EGL and OSMesa
# packages are needed at build time for their headers only (pkg-config egl, osmesa).
find_package(PkgConfig REQUIRED)
pkg_check_modules(EGL REQUIRED IMPORTED_TARGET egl)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
iat_add_module(render_raster
  SOURCES gl_api.cpp gl_context.cpp gl_program.cpp shaders.cpp raster_scene.cpp gl_frame.cpp renderer.cpp
  DEPS iamatree::scene iamatree::image iamatree::color iamatree::core
  PRIVATE_DEPS ${CMAKE_DL_LIBS})
target_include_directories(iat_render_raster PRIVATE ${EGL_INCLUDE_DIRS} ${OSMESA_INCLUDE_DIRS})
