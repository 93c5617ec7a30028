#pragma once
// Shared by the raster tests: skip (with the reason) when this machine cannot make any GL
// context at all; every other failure of the raster renderer is a test failure.
#include <gtest/gtest.h>

#include <optional>
#include <string>

#include "core/error.h"
#include "render/raster/renderer.h"
#include "scene/scene.h"

namespace iamatree::test {

// Empty when a raster renderer can be created for `scene`; otherwise why not.
inline std::optional<std::string> gl_unavailable(const scene::Scene& scene) {
    try {
        render::RasterRenderer probe(scene, render::raster_options(scene.render));
        return std::nullopt;
    } catch (const Error& e) {
        if (e.kind() == ErrorKind::Internal) return e.message();
        throw;
    }
}

}  // namespace iamatree::test

#define IAT_REQUIRE_GL(scene)                                         \
    if (auto why = ::iamatree::test::gl_unavailable(scene))           \
    GTEST_SKIP() << "no OpenGL context can be created here (" << *why \
                 << "); install the GL packages of tools/install-deps.sh to run this test"
