// Raster renderer benchmark (docs/PERFORMANCE.md, "Raster renderer"): frame 300 of
// scenes/figure1.toml (five trees, ~3300 leaves) at 1280×720 on Mesa llvmpipe with
// LP_NUM_THREADS=2, render + MSAA resolve + readback into a Film, per frame (the first frame,
// which pays llvmpipe's shader compilation, is drawn before timing starts).
//   BM_RasterFrame/4/2048/1  the issue's configuration: 4× MSAA, 2048² sun shadow map, the
//                            N/Z/albedo AOV pass (the defaults, for an EXR + PNG)
//   BM_RasterFrame/4/2048/0  the same without the AOV pass (what a PNG-only render draws)
//   BM_RasterFrame/4/1024/1  a 1024² shadow map
//   BM_RasterFrame/4/0/1     4× MSAA, no shadows
//   BM_RasterFrame/1/0/1     no MSAA, no shadows
//   BM_RasterEmptyFrame/4/1  the floor anchor of the same run: the same camera, film and
//                            passes with nothing to draw (no trees, no ground): clears, resolve,
//                            sky, AOV clears and the readback of a 4× MSAA 1280×720 frame
//   BM_RasterInfraLoad/0     the load anchor: the same frame's triangles and leaf billboards
//                            (the renderer's own RasterMesh and RasterLeaves, same camera, same
//                            draw order) drawn the way infra.md §4's feasibility test drew its
//                            "~45 ms" load: one RGBA8 4× MSAA target, constant colours, the
//                            leaves' mask alpha test, no lighting, no shadows, no AOVs, geometry
//                            uploaded once; resolve by blit, RGBA8 readback, rows flipped
//   BM_RasterInfraLoad/1     the same, the geometry rebuilt and uploaded every frame (as the
//                            renderer does)
// Counters: process_cpu_ms = CPU of all threads (llvmpipe's too) per frame, the figure that is
// comparable on a busy machine; readback_ms = resolve + sky + glReadPixels + Film fill (after
// glFinish).
// Command: LP_NUM_THREADS=2 build/release/bench/bench_raster
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <cstring>
#include <glm/gtc/type_ptr.hpp>
#include <optional>
#include <vector>

#include "image/film.h"
#include "pipeline/scene_animation.h"
#include "pipeline/scene_camera.h"
#include "process_cpu.h"
#include "render/raster/gl_context.h"
#include "render/raster/gl_program.h"
#include "render/raster/raster_scene.h"
#include "render/raster/renderer.h"
#include "render/raster/shaders.h"
#include "scene/camera_projection.h"
#include "scene/scene.h"
#include "scene/tessellate.h"

namespace iamatree {
namespace {

struct Figure1 {
    scene::Scene scene;
    scene::FrameGeometry geometry;
};

const Figure1& figure1() {
    static const Figure1 f = [] {
        Figure1 out;
        out.scene = scene::load_scene(IAT_SOURCE_ROOT "/scenes/figure1.toml");
        pipeline::AnimationOptions options;
        options.fps = out.scene.render.fps;
        options.calibration_sets = out.scene.calibration_sets;
        const auto animation = pipeline::SceneAnimation::simulate(out.scene.trees, options);
        out.geometry = animation.frame_geometry(300);
        out.geometry.frame = 300;
        out.geometry.camera =
            pipeline::SceneCamera(out.scene, &animation, nullptr).at(300, out.geometry);
        return out;
    }();
    return f;
}

void run_frames(benchmark::State& state, const scene::Scene& scene,
                const scene::FrameGeometry& geometry, const render::RasterOptions& options) {
    setenv("LP_NUM_THREADS", "2", 0);  // before the first context: llvmpipe reads it once
    render::RasterRenderer renderer(scene, options);
    image::Film film;
    renderer.render(geometry, 300, film);  // warm-up: shader JIT, buffer allocation
    double readback_ms = 0.0;
    const double cpu0 = bench::process_cpu_seconds();
    for (auto _ : state) readback_ms += renderer.render(geometry, 300, film).readback_ms;
    const auto n = static_cast<double>(state.iterations());
    state.counters["readback_ms"] = readback_ms / n;
    // All threads (llvmpipe's included): the comparable figure on a busy machine.
    state.counters["process_cpu_ms"] = 1e3 * (bench::process_cpu_seconds() - cpu0) / n;
    state.counters["leaves"] = static_cast<double>(geometry.leaves.size());
}

render::RasterOptions options_of(const benchmark::State& state) {
    render::RasterOptions options;
    options.msaa = static_cast<int>(state.range(0));
    options.shadow_map = static_cast<int>(state.range(1));
    options.aovs = state.range(2) != 0;
    return options;
}

void BM_RasterFrame(benchmark::State& state) {
    const Figure1& f = figure1();
    run_frames(state, f.scene, f.geometry, options_of(state));
}
BENCHMARK(BM_RasterFrame)
    ->Args({4, 2048, 1})
    ->Args({4, 2048, 0})
    ->Args({4, 1024, 1})
    ->Args({4, 0, 1})
    ->Args({1, 0, 1})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(2.0);

void BM_RasterEmptyFrame(benchmark::State& state) {
    const Figure1& f = figure1();
    scene::Scene empty = f.scene;
    empty.ground.enabled = false;
    scene::FrameGeometry nothing;
    nothing.frame = 300;
    nothing.camera = f.geometry.camera;
    render::RasterOptions options;
    options.msaa = static_cast<int>(state.range(0));
    options.aovs = state.range(1) != 0;
    run_frames(state, empty, nothing, options);
}
BENCHMARK(BM_RasterEmptyFrame)
    ->Args({4, 1})
    ->Args({4, 0})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(2.0);

// The load anchor (see the top of the file): the renderer's own vertex shaders (the same
// vertices), minimal fragment shaders: what infra.md §4 timed.
constexpr const char* kAnchorMeshFs = R"glsl(#version 430 core
out vec4 o_colour;
void main() { o_colour = vec4(0.35, 0.3, 0.25, 1.0); }
)glsl";
constexpr const char* kAnchorLeafFs = R"glsl(#version 430 core
uniform sampler2D u_mask;
in vec2 v_uv;
flat in vec3 v_albedo;
out vec4 o_colour;
void main() {
    if (texture(u_mask, vec2(v_uv.x, 1.0 - v_uv.y)).r < 0.5) discard;
    o_colour = vec4(v_albedo, 1.0);
}
)glsl";

void BM_RasterInfraLoad(benchmark::State& state) {
    const Figure1& f = figure1();
    const bool rebuild = state.range(0) != 0;
    setenv("LP_NUM_THREADS", "2", 0);
    render::gl::pin_llvmpipe_environment();
    render::gl::Context context(render::gl::Backend::Egl, true);
    const render::gl::Api& gl = context.api();
    scene::Scene s = f.scene;
    if (f.geometry.camera) s.camera = *f.geometry.camera;
    const int w = s.render.width, h = s.render.height;
    const auto materials = render::raster::raster_materials(s);
    auto mesh = render::raster::raster_mesh(s, f.geometry, materials);
    auto leaves = render::raster::raster_leaves(s, f.geometry, materials);

    const GLuint mesh_program = render::gl::link_program(
        gl, render::raster::surface_vertex_shader(render::raster::Surface::Mesh), kAnchorMeshFs,
        "anchor mesh");
    const GLuint leaf_program = render::gl::link_program(
        gl, render::raster::surface_vertex_shader(render::raster::Surface::Leaf), kAnchorLeafFs,
        "anchor leaf");
    GLuint fbo[2], rb[3], vao[2], vbo[3], mask = 0;
    gl.GenFramebuffers(2, fbo);
    gl.GenRenderbuffers(3, rb);
    const GLenum formats[3] = {GL_RGBA8, GL_DEPTH_COMPONENT32F, GL_RGBA8};
    const GLenum attachments[3] = {GL_COLOR_ATTACHMENT0, GL_DEPTH_ATTACHMENT, GL_COLOR_ATTACHMENT0};
    for (int i = 0; i < 3; ++i) {
        gl.BindFramebuffer(GL_FRAMEBUFFER, fbo[i / 2]);
        gl.BindRenderbuffer(GL_RENDERBUFFER, rb[i]);
        gl.RenderbufferStorageMultisample(GL_RENDERBUFFER, i < 2 ? 4 : 0, formats[i], w, h);
        gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, attachments[i], GL_RENDERBUFFER, rb[i]);
    }
    if (materials.masks.size() != 1) {
        state.SkipWithError("the anchor expects figure1's one leaf mask");
        return;
    }
    const auto& m = materials.masks.front();
    gl.GenTextures(1, &mask);
    gl.BindTexture(GL_TEXTURE_2D, mask);
    gl.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
    std::vector<std::uint8_t> texels(m.texels.size());
    for (std::size_t i = 0; i < texels.size(); ++i) texels[i] = m.texels[i] ? 255 : 0;
    gl.TexImage2D(GL_TEXTURE_2D, 0, GL_R8, m.width, m.height, 0, GL_RED, GL_UNSIGNED_BYTE,
                  texels.data());
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    gl.GenVertexArrays(2, vao);
    gl.GenBuffers(3, vbo);
    auto upload = [&] {
        gl.BindVertexArray(vao[0]);
        gl.BindBuffer(GL_ARRAY_BUFFER, vbo[0]);
        gl.BufferData(GL_ARRAY_BUFFER,
                      static_cast<GLsizeiptr>(mesh.vertices.size() * sizeof(mesh.vertices[0])),
                      mesh.vertices.data(), GL_DYNAMIC_DRAW);
        gl.BindBuffer(GL_ELEMENT_ARRAY_BUFFER, vbo[1]);
        gl.BufferData(GL_ELEMENT_ARRAY_BUFFER,
                      static_cast<GLsizeiptr>(mesh.indices.size() * sizeof(std::uint32_t)),
                      mesh.indices.data(), GL_DYNAMIC_DRAW);
        gl.VertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(mesh.vertices[0]), nullptr);
        gl.EnableVertexAttribArray(0);
        gl.BindVertexArray(vao[1]);
        gl.BindBuffer(GL_ARRAY_BUFFER, vbo[2]);
        using Instance = render::raster::LeafInstance;
        gl.BufferData(GL_ARRAY_BUFFER,
                      static_cast<GLsizeiptr>(leaves.instances.size() * sizeof(Instance)),
                      leaves.instances.data(), GL_DYNAMIC_DRAW);
        const std::size_t offsets[4] = {offsetof(Instance, corner0), offsetof(Instance, edge_u),
                                        offsetof(Instance, edge_v), offsetof(Instance, albedo)};
        for (GLuint i = 0; i < 4; ++i) {
            gl.VertexAttribPointer(i, 3, GL_FLOAT, GL_FALSE, sizeof(Instance),
                                   reinterpret_cast<const void*>(offsets[i]));
            gl.EnableVertexAttribArray(i);
            gl.VertexAttribDivisor(i, 1);
        }
    };
    upload();
    const Mat4f to_clip = scene::world_to_ndc(s.camera, w, h);
    const float box[4] = {m.bounds.u0, m.bounds.v0, m.bounds.u1 - m.bounds.u0,
                          m.bounds.v1 - m.bounds.v0};
    std::vector<std::uint8_t> pixels(static_cast<std::size_t>(w) * h * 4), image(pixels.size());
    auto frame = [&] {
        if (rebuild) {
            mesh = render::raster::raster_mesh(s, f.geometry, materials);
            leaves = render::raster::raster_leaves(s, f.geometry, materials);
            upload();
        }
        gl.BindFramebuffer(GL_FRAMEBUFFER, fbo[0]);
        gl.Viewport(0, 0, w, h);
        gl.Enable(GL_DEPTH_TEST);
        gl.DepthFunc(GL_LESS);
        const float sky[4] = {0.5f, 0.6f, 0.8f, 1.0f}, one = 1.0f;
        gl.ClearBufferfv(GL_COLOR, 0, sky);
        gl.ClearBufferfv(GL_DEPTH, 0, &one);
        gl.UseProgram(leaf_program);  // front to back, as the renderer draws
        gl.UniformMatrix4fv(gl.GetUniformLocation(leaf_program, "u_world_to_clip"), 1, GL_FALSE,
                            glm::value_ptr(to_clip));
        gl.Uniform4fv(gl.GetUniformLocation(leaf_program, "u_uv_box"), 1, box);
        gl.Uniform1i(gl.GetUniformLocation(leaf_program, "u_mask"), 0);
        gl.ActiveTexture(GL_TEXTURE0);
        gl.BindTexture(GL_TEXTURE_2D, mask);
        gl.BindVertexArray(vao[1]);
        gl.DrawArraysInstancedBaseInstance(GL_TRIANGLE_STRIP, 0, 4,
                                           static_cast<GLsizei>(leaves.instances.size()), 0);
        gl.UseProgram(mesh_program);
        gl.UniformMatrix4fv(gl.GetUniformLocation(mesh_program, "u_world_to_clip"), 1, GL_FALSE,
                            glm::value_ptr(to_clip));
        gl.BindVertexArray(vao[0]);
        gl.DrawElements(GL_TRIANGLES, static_cast<GLsizei>(mesh.indices.size()), GL_UNSIGNED_INT,
                        nullptr);
        gl.BindFramebuffer(GL_READ_FRAMEBUFFER, fbo[0]);
        gl.BindFramebuffer(GL_DRAW_FRAMEBUFFER, fbo[1]);
        gl.BlitFramebuffer(0, 0, w, h, 0, 0, w, h, GL_COLOR_BUFFER_BIT, GL_NEAREST);
        gl.BindFramebuffer(GL_READ_FRAMEBUFFER, fbo[1]);
        gl.PixelStorei(GL_PACK_ALIGNMENT, 1);
        gl.ReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, pixels.data());
        const std::size_t row = static_cast<std::size_t>(w) * 4;
        for (int y = 0; y < h; ++y)
            std::memcpy(&image[static_cast<std::size_t>(y) * row],
                        &pixels[static_cast<std::size_t>(h - 1 - y) * row], row);
    };
    frame();  // warm-up: shader JIT
    render::gl::check_error(gl, "raster load anchor");
    const double cpu0 = bench::process_cpu_seconds();
    for (auto _ : state) frame();
    state.counters["process_cpu_ms"] =
        1e3 * (bench::process_cpu_seconds() - cpu0) / static_cast<double>(state.iterations());
    state.counters["leaves"] = static_cast<double>(leaves.instances.size());
    gl.DeleteProgram(mesh_program);
    gl.DeleteProgram(leaf_program);
    gl.DeleteFramebuffers(2, fbo);
    gl.DeleteRenderbuffers(3, rb);
    gl.DeleteTextures(1, &mask);
    gl.DeleteVertexArrays(2, vao);
    gl.DeleteBuffers(3, vbo);
}
BENCHMARK(BM_RasterInfraLoad)
    ->Arg(0)
    ->Arg(1)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(2.0);

}  // namespace
}  // namespace iamatree
