#include "render/raster/gl_frame.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <initializer_list>
#include <limits>
#include <string>

#include "core/error.h"
#include "render/raster/gl_program.h"
#include "render/raster/shaders.h"
#include "scene/camera_projection.h"

namespace iamatree::render::raster {
namespace {

// Colour targets. The beauty is multisampled in half floats and resolved into full floats;
// the AOVs have one sample per pixel. Full-float targets are read back by a plain copy
// (glReadPixels GL_FLOAT from a half-float target converts texel by texel: ~40 ms a frame).
constexpr GLenum kBeautyFormat = GL_RGBA16F, kReadbackFormat = GL_RGBA32F;
constexpr GLenum kDrawBuffers[2] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1};

void uniform(const gl::Api& gl, GLuint p, const char* name, const Mat4f& m) {
    gl.UniformMatrix4fv(gl.GetUniformLocation(p, name), 1, GL_FALSE, glm::value_ptr(m));
}
void uniform(const gl::Api& gl, GLuint p, const char* name, const Vec3f& v) {
    gl.Uniform3fv(gl.GetUniformLocation(p, name), 1, glm::value_ptr(v));
}
void uniform(const gl::Api& gl, GLuint p, const char* name, int i) {
    gl.Uniform1i(gl.GetUniformLocation(p, name), i);
}

void check_fbo(const gl::Api& gl, const char* what) {
    const GLenum status = gl.CheckFramebufferStatus(GL_FRAMEBUFFER);
    if (status != GL_FRAMEBUFFER_COMPLETE)
        throw_internal_error(std::string("raster framebuffer '") + what +
                             "' is incomplete (status " + std::to_string(status) +
                             "; try --gl-device llvmpipe or render.msaa = 1)");
}

// A framebuffer of `formats.size()` colour renderbuffers (+ a depth buffer if `depth`) with
// `samples` samples (0 = single-sampled storage); the renderbuffers are appended to `rb`.
GLuint make_framebuffer(const gl::Api& gl, int width, int height, int samples,
                        std::initializer_list<GLenum> formats, bool depth,
                        std::vector<unsigned>& rb, const char* what) {
    GLuint fbo = 0;
    gl.GenFramebuffers(1, &fbo);
    gl.BindFramebuffer(GL_FRAMEBUFFER, fbo);
    auto attach = [&](GLenum format, GLenum attachment) {
        GLuint b = 0;
        gl.GenRenderbuffers(1, &b);
        rb.push_back(b);
        gl.BindRenderbuffer(GL_RENDERBUFFER, b);
        gl.RenderbufferStorageMultisample(GL_RENDERBUFFER, samples, format, width, height);
        gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, attachment, GL_RENDERBUFFER, b);
    };
    GLsizei n = 0;
    for (GLenum format : formats) attach(format, kDrawBuffers[n++]);
    if (depth) attach(GL_DEPTH_COMPONENT32F, GL_DEPTH_ATTACHMENT);
    gl.DrawBuffers(n, kDrawBuffers);
    check_fbo(gl, what);
    return fbo;
}

}  // namespace

GlFrame::GlFrame(const gl::Api& gl, const FrameSettings& settings, const RasterMaterials& materials)
    : m_gl(gl), m_settings(settings), m_materials(materials) {
    GLint max_samples = 0;
    gl.GetIntegerv(GL_MAX_SAMPLES, &max_samples);
    if (settings.msaa > 1 && settings.msaa > max_samples)
        throw_input_error(SourceLoc{}, "render.msaa = " + std::to_string(settings.msaa) +
                                           " is more than this GL device allows (" +
                                           std::to_string(max_samples) + ")");
    const Surface surfaces[2] = {Surface::Mesh, Surface::Leaf};
    for (int k = 0; k < 2; ++k) {
        const std::string vs = surface_vertex_shader(surfaces[k]);
        const char* name = k == 0 ? "mesh" : "leaf";
        m_beauty_programs[k] =
            gl::link_program(gl, vs, surface_fragment_shader(surfaces[k], Pass::Beauty), name);
        m_aov_programs[k] =
            gl::link_program(gl, vs, surface_fragment_shader(surfaces[k], Pass::Aovs), name);
    }
    m_mesh_shadow = gl::link_program(gl, surface_vertex_shader(Surface::Mesh),
                                     shadow_fragment_shader(Surface::Mesh), "shadow");
    m_leaf_shadow = gl::link_program(gl, surface_vertex_shader(Surface::Leaf),
                                     shadow_fragment_shader(Surface::Leaf), "leaf shadow");

    const int w = settings.width, h = settings.height;
    if (settings.msaa > 1) {
        m_beauty_fbo = make_framebuffer(gl, w, h, settings.msaa, {kBeautyFormat}, true,
                                        m_renderbuffers, "msaa");
        m_resolve_fbo =
            make_framebuffer(gl, w, h, 0, {kReadbackFormat}, false, m_renderbuffers, "resolve");
    } else {
        m_beauty_fbo = m_resolve_fbo =
            make_framebuffer(gl, w, h, 0, {kReadbackFormat}, true, m_renderbuffers, "beauty");
    }
    if (settings.aovs)
        m_aov_fbo = make_framebuffer(gl, w, h, 0, {kReadbackFormat, kReadbackFormat}, true,
                                     m_renderbuffers, "aov");
    if (settings.shadow_map > 0) {
        gl.GenTextures(1, &m_shadow_tex);
        gl.BindTexture(GL_TEXTURE_2D, m_shadow_tex);
        gl.TexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT32F, settings.shadow_map,
                      settings.shadow_map, 0, GL_DEPTH_COMPONENT, GL_FLOAT, nullptr);
        gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
        gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
        gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
        gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
        gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_REF_TO_TEXTURE);
        gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
        gl.GenFramebuffers(1, &m_shadow_fbo);
        gl.BindFramebuffer(GL_FRAMEBUFFER, m_shadow_fbo);
        gl.FramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, m_shadow_tex,
                                0);
        gl.DrawBuffer(GL_NONE);
        gl.ReadBuffer(GL_NONE);
        check_fbo(gl, "shadow map");
    }
    for (const MaskTexture& m : materials.masks) {
        GLuint t = 0;
        gl.GenTextures(1, &t);
        gl.BindTexture(GL_TEXTURE_2D, t);
        gl.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
        gl.TexImage2D(GL_TEXTURE_2D, 0, GL_R8, m.width, m.height, 0, GL_RED, GL_UNSIGNED_BYTE,
                      m.texels.data());
        gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
        m_mask_tex.push_back(t);
    }

    gl.GenVertexArrays(1, &m_mesh_vao);
    gl.GenVertexArrays(1, &m_leaf_vao);
    gl.GenBuffers(1, &m_mesh_vbo);
    gl.GenBuffers(1, &m_mesh_ibo);
    gl.GenBuffers(1, &m_leaf_vbo);
    gl.BindVertexArray(m_mesh_vao);
    gl.BindBuffer(GL_ARRAY_BUFFER, m_mesh_vbo);
    gl.BindBuffer(GL_ELEMENT_ARRAY_BUFFER, m_mesh_ibo);
    constexpr auto kMeshStride = static_cast<GLsizei>(sizeof(MeshVertex));
    gl.VertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, kMeshStride,
                           reinterpret_cast<const void*>(offsetof(MeshVertex, position)));
    gl.VertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, kMeshStride,
                           reinterpret_cast<const void*>(offsetof(MeshVertex, normal)));
    gl.VertexAttribIPointer(2, 1, GL_INT, kMeshStride,
                            reinterpret_cast<const void*>(offsetof(MeshVertex, material)));
    for (GLuint i = 0; i < 3; ++i) gl.EnableVertexAttribArray(i);
    gl.BindVertexArray(m_leaf_vao);
    gl.BindBuffer(GL_ARRAY_BUFFER, m_leaf_vbo);
    constexpr auto kLeafStride = static_cast<GLsizei>(sizeof(LeafInstance));
    const std::size_t offsets[] = {offsetof(LeafInstance, corner0), offsetof(LeafInstance, edge_u),
                                   offsetof(LeafInstance, edge_v), offsetof(LeafInstance, albedo)};
    for (GLuint i = 0; i < 4; ++i)
        gl.VertexAttribPointer(i, 3, GL_FLOAT, GL_FALSE, kLeafStride,
                               reinterpret_cast<const void*>(offsets[i]));
    gl.VertexAttribIPointer(4, 1, GL_INT, kLeafStride,
                            reinterpret_cast<const void*>(offsetof(LeafInstance, material)));
    for (GLuint i = 0; i < 5; ++i) {
        gl.EnableVertexAttribArray(i);
        gl.VertexAttribDivisor(i, 1);
    }
    gl.BindVertexArray(0);
    gl::check_error(gl, "raster setup");
}

GlFrame::~GlFrame() {
    const gl::Api& gl = m_gl;
    const unsigned programs[] = {m_beauty_programs[0], m_beauty_programs[1], m_aov_programs[0],
                                 m_aov_programs[1],    m_mesh_shadow,        m_leaf_shadow};
    for (unsigned p : programs)
        if (p) gl.DeleteProgram(p);
    const unsigned fbos[] = {m_beauty_fbo, m_resolve_fbo != m_beauty_fbo ? m_resolve_fbo : 0,
                             m_aov_fbo, m_shadow_fbo};
    for (unsigned f : fbos)
        if (f) gl.DeleteFramebuffers(1, &f);
    if (!m_renderbuffers.empty())
        gl.DeleteRenderbuffers(static_cast<GLsizei>(m_renderbuffers.size()),
                               m_renderbuffers.data());
    if (m_shadow_tex) gl.DeleteTextures(1, &m_shadow_tex);
    if (!m_mask_tex.empty())
        gl.DeleteTextures(static_cast<GLsizei>(m_mask_tex.size()), m_mask_tex.data());
    const unsigned vaos[] = {m_mesh_vao, m_leaf_vao};
    gl.DeleteVertexArrays(2, vaos);
    const unsigned buffers[] = {m_mesh_vbo, m_mesh_ibo, m_leaf_vbo};
    gl.DeleteBuffers(3, buffers);
}

void GlFrame::set_lighting(unsigned p, const scene::Scene& scene, const Lights& lights,
                           const Mat4f* to_light) {
    const gl::Api& gl = m_gl;
    const auto n = static_cast<GLsizei>(m_materials.table.size());
    std::vector<Vec3f> albedo, specular, transmission_color;
    std::vector<float> f0, shininess, transmission;
    for (const ShadingMaterial& m : m_materials.table) {
        albedo.push_back(m.albedo);
        specular.push_back(m.specular);
        transmission_color.push_back(m.transmission_color);
        f0.push_back(m.f0);
        shininess.push_back(m.shininess);
        transmission.push_back(m.transmission);
    }
    gl.Uniform3fv(gl.GetUniformLocation(p, "u_albedo"), n, glm::value_ptr(albedo[0]));
    gl.Uniform3fv(gl.GetUniformLocation(p, "u_specular"), n, glm::value_ptr(specular[0]));
    gl.Uniform3fv(gl.GetUniformLocation(p, "u_transmission_color"), n,
                  glm::value_ptr(transmission_color[0]));
    gl.Uniform1fv(gl.GetUniformLocation(p, "u_f0"), n, f0.data());
    gl.Uniform1fv(gl.GetUniformLocation(p, "u_shininess"), n, shininess.data());
    gl.Uniform1fv(gl.GetUniformLocation(p, "u_transmission"), n, transmission.data());
    uniform(gl, p, "u_camera_position", Vec3f(scene.camera.position));
    uniform(gl, p, "u_sun_direction", lights.sun_direction);
    uniform(gl, p, "u_sun_irradiance", lights.sun_irradiance);
    uniform(gl, p, "u_sky_up", lights.sky_up);
    uniform(gl, p, "u_sky_down", lights.sky_down);
    uniform(gl, p, "u_shadows", to_light ? 1 : 0);
    uniform(gl, p, "u_shadow_map", 1);
    uniform(gl, p, "u_mask", 0);
    uniform(gl, p, "u_world_to_light", to_light ? *to_light : Mat4f(1.0f));
}

void GlFrame::draw_leaves(unsigned p, const RasterLeaves& leaves) {
    const gl::Api& gl = m_gl;
    gl.BindVertexArray(m_leaf_vao);
    gl.ActiveTexture(GL_TEXTURE0);
    for (const LeafBatch& b : leaves.batches) {
        uniform(gl, p, "u_has_mask", b.mask >= 0 ? 1 : 0);
        // The quad cropped to the outline's uv bounds: fewer fragments only to be discarded.
        const image::UvRect r = b.mask >= 0
                                    ? m_materials.masks[static_cast<std::size_t>(b.mask)].bounds
                                    : kAnalyticLeafBounds;
        const float box[4] = {r.u0, r.v0, r.u1 - r.u0, r.v1 - r.v0};
        gl.Uniform4fv(gl.GetUniformLocation(p, "u_uv_box"), 1, box);
        if (b.mask >= 0)
            gl.BindTexture(GL_TEXTURE_2D, m_mask_tex[static_cast<std::size_t>(b.mask)]);
        gl.DrawArraysInstancedBaseInstance(GL_TRIANGLE_STRIP, 0, 4, static_cast<GLsizei>(b.count),
                                           static_cast<GLuint>(b.first));
    }
}

bool GlFrame::draw_shadow_map(const RasterMesh& mesh, const RasterLeaves& leaves,
                              const Lights& lights, Mat4f& to_light) {
    if (m_settings.shadow_map <= 0 || glm::length(lights.sun_irradiance) <= 0.0f) return false;
    const Bounds sphere = shadow_caster_bounds(mesh, leaves);
    if (sphere.empty()) return false;
    const gl::Api& gl = m_gl;
    // Orthographic view along the sun direction, fitted to the casters' bounds as the sun sees
    // them: square texels of (longest side / shadow_map), so the map's texels all fall on the
    // casters' footprint (a fit to their bounding sphere left part of the map empty).
    const Vec3f centre = 0.5f * (sphere.lo + sphere.hi);
    const float radius = std::max(0.5f * glm::length(sphere.hi - sphere.lo), 1e-3f);
    const Vec3f d = lights.sun_direction;
    const Vec3f up = std::fabs(d.z) > 0.99f ? Vec3f(0.0f, 1.0f, 0.0f) : Vec3f(0.0f, 0.0f, 1.0f);
    const Mat4f view = glm::lookAt(centre + d * (2.0f * radius), centre, up);
    const Bounds b = shadow_caster_bounds(mesh, leaves, view);
    const int n = m_settings.shadow_map;
    const float texel = std::max({b.hi.x - b.lo.x, b.hi.y - b.lo.y, 1e-3f}) / static_cast<float>(n);
    const Vec3f lo = b.lo - Vec3f(texel), hi = b.hi + Vec3f(texel);  // a texel of margin
    // The viewport: the casters' rectangle at that texel size (n texels along its long side).
    const int vw = std::min(n, static_cast<int>(std::ceil((hi.x - lo.x) / texel)));
    const int vh = std::min(n, static_cast<int>(std::ceil((hi.y - lo.y) / texel)));
    const float right = lo.x + texel * static_cast<float>(vw);
    const float top = lo.y + texel * static_cast<float>(vh);
    const float z_margin = 0.01f * (hi.z - lo.z) + texel;  // view space looks down -z
    const Mat4f proj = glm::ortho(lo.x, right, lo.y, top, -hi.z - z_margin, -lo.z + z_margin);
    const Mat4f clip = proj * view;
    // NDC [-1,1]² -> the viewport's share of the map's [0,1]² texture coordinates.
    const float sx = static_cast<float>(vw) / static_cast<float>(n);
    const float sy = static_cast<float>(vh) / static_cast<float>(n);
    to_light = glm::translate(Mat4f(1.0f), Vec3f(0.5f * sx, 0.5f * sy, 0.5f)) *
               glm::scale(Mat4f(1.0f), Vec3f(0.5f * sx, 0.5f * sy, 0.5f)) * clip;

    gl.BindFramebuffer(GL_FRAMEBUFFER, m_shadow_fbo);
    gl.Viewport(0, 0, vw, vh);
    const float one = 1.0f;
    gl.ClearBufferfv(GL_DEPTH, 0, &one);  // all of it: lookups outside the viewport are lit
    gl.Enable(GL_DEPTH_TEST);
    gl.DepthFunc(GL_LESS);
    gl.DepthMask(GL_TRUE);
    gl.Enable(GL_POLYGON_OFFSET_FILL);
    gl.PolygonOffset(2.0f, 4.0f);  // slope-scaled bias against self-shadowing acne
    gl.UseProgram(m_mesh_shadow);
    uniform(gl, m_mesh_shadow, "u_world_to_clip", clip);
    uniform(gl, m_mesh_shadow, "u_world_to_camera", Mat4f(1.0f));
    gl.BindVertexArray(m_mesh_vao);
    gl.DrawElements(GL_TRIANGLES, static_cast<GLsizei>(mesh.indices.size()), GL_UNSIGNED_INT,
                    nullptr);
    gl.UseProgram(m_leaf_shadow);
    uniform(gl, m_leaf_shadow, "u_world_to_clip", clip);
    uniform(gl, m_leaf_shadow, "u_world_to_camera", Mat4f(1.0f));
    uniform(gl, m_leaf_shadow, "u_mask", 0);
    draw_leaves(m_leaf_shadow, leaves);
    gl.Disable(GL_POLYGON_OFFSET_FILL);
    return true;
}

// Each buffer grows to the largest frame seen (plus a quarter) and is refilled in place with
// glBufferSubData: no reallocation once the animation has reached its largest frame.
void GlFrame::upload(const RasterMesh& mesh, const RasterLeaves& leaves) {
    const gl::Api& gl = m_gl;
    const struct {
        GLenum target;
        unsigned buffer;
        const void* data;
        std::size_t bytes;
    } uploads[3] = {
        {GL_ARRAY_BUFFER, m_mesh_vbo, mesh.vertices.data(),
         mesh.vertices.size() * sizeof(MeshVertex)},
        {GL_ELEMENT_ARRAY_BUFFER, m_mesh_ibo, mesh.indices.data(),
         mesh.indices.size() * sizeof(std::uint32_t)},
        {GL_ARRAY_BUFFER, m_leaf_vbo, leaves.instances.data(),
         leaves.instances.size() * sizeof(LeafInstance)},
    };
    gl.BindVertexArray(0);  // the element buffer binding belongs to the bound VAO
    for (int i = 0; i < 3; ++i) {
        const auto& u = uploads[i];
        gl.BindBuffer(u.target, u.buffer);
        if (u.bytes > m_vbo_bytes[i]) {
            m_vbo_bytes[i] = u.bytes + u.bytes / 4;
            gl.BufferData(u.target, static_cast<GLsizeiptr>(m_vbo_bytes[i]), nullptr,
                          GL_DYNAMIC_DRAW);
        }
        if (u.bytes > 0) gl.BufferSubData(u.target, 0, static_cast<GLsizeiptr>(u.bytes), u.data);
    }
}

void GlFrame::draw_surfaces(const unsigned (&programs)[2], const scene::Scene& scene,
                            const Lights& lights, const Mat4f* to_light, const RasterMesh& mesh,
                            const RasterLeaves& leaves) {
    const gl::Api& gl = m_gl;
    const int w = m_settings.width, h = m_settings.height;
    const Mat4f to_ndc = scene::world_to_ndc(scene.camera, w, h);
    const Mat4f to_camera = scene::world_to_camera(scene.camera);
    gl.Enable(GL_DEPTH_TEST);
    gl.DepthFunc(GL_LESS);
    gl.DepthMask(GL_TRUE);
    // Front to back, for llvmpipe's early depth test: the leaves (nearest first), the bark
    // they hide, then the ground everything stands on.
    const auto bark = static_cast<GLsizei>(mesh.bark_index_count);
    const auto ground = static_cast<GLsizei>(mesh.indices.size() - mesh.bark_index_count);
    for (int k : {1, 0}) {
        const unsigned p = programs[k];
        gl.UseProgram(p);
        set_lighting(p, scene, lights, to_light);
        uniform(gl, p, "u_world_to_clip", to_ndc);
        uniform(gl, p, "u_world_to_camera", to_camera);
        if (k == 1) {
            draw_leaves(p, leaves);
            continue;
        }
        gl.BindVertexArray(m_mesh_vao);
        if (bark > 0) gl.DrawElements(GL_TRIANGLES, bark, GL_UNSIGNED_INT, nullptr);
        if (ground > 0)
            gl.DrawElements(
                GL_TRIANGLES, ground, GL_UNSIGNED_INT,
                reinterpret_cast<const void*>(mesh.bark_index_count * sizeof(std::uint32_t)));
    }
}

FrameTimes GlFrame::draw(const scene::Scene& scene, const Lights& lights, const RasterMesh& mesh,
                         const RasterLeaves& leaves, image::Film& film) {
    const gl::Api& gl = m_gl;
    upload(mesh, leaves);

    gl.ActiveTexture(GL_TEXTURE1);  // never sample the shadow map while drawing into it
    gl.BindTexture(GL_TEXTURE_2D, 0);
    Mat4f to_light(1.0f);
    const bool shadows = draw_shadow_map(mesh, leaves, lights, to_light);
    const Mat4f* light = shadows ? &to_light : nullptr;
    gl.ActiveTexture(GL_TEXTURE1);
    gl.BindTexture(GL_TEXTURE_2D, shadows ? m_shadow_tex : 0);
    gl.Viewport(0, 0, m_settings.width, m_settings.height);
    const float one = 1.0f;
    const float zero[4] = {0.0f, 0.0f, 0.0f, 0.0f};

    // Beauty, multisampled: the surfaces (A = 1) over transparent black; the sky is added
    // behind them in the readback.
    gl.BindFramebuffer(GL_FRAMEBUFFER, m_beauty_fbo);
    gl.DepthMask(GL_TRUE);
    gl.ClearBufferfv(GL_COLOR, 0, zero);
    gl.ClearBufferfv(GL_DEPTH, 0, &one);
    draw_surfaces(m_beauty_programs, scene, lights, light, mesh, leaves);

    // AOVs, one sample at each pixel centre (0 where nothing is hit).
    if (m_settings.aovs) {
        gl.BindFramebuffer(GL_FRAMEBUFFER, m_aov_fbo);
        gl.DepthMask(GL_TRUE);
        gl.ClearBufferfv(GL_COLOR, 0, zero);
        gl.ClearBufferfv(GL_COLOR, 1, zero);
        gl.ClearBufferfv(GL_DEPTH, 0, &one);
        draw_surfaces(m_aov_programs, scene, lights, light, mesh, leaves);
    }
    gl.BindVertexArray(0);
    gl::check_error(gl, "raster draw");

    gl.Finish();  // the draw calls above are queued: wait for them, so readback_ms is the copy
    const auto t0 = std::chrono::steady_clock::now();
    read_back(scene, lights, film);
    FrameTimes times;
    times.readback_ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    return times;
}

void GlFrame::read_back(const scene::Scene& scene, const Lights& lights, image::Film& film) {
    const gl::Api& gl = m_gl;
    const int w = m_settings.width, h = m_settings.height;
    if (m_resolve_fbo != m_beauty_fbo) {  // resolve: the average of each pixel's samples
        gl.BindFramebuffer(GL_READ_FRAMEBUFFER, m_beauty_fbo);
        gl.BindFramebuffer(GL_DRAW_FRAMEBUFFER, m_resolve_fbo);
        gl.BlitFramebuffer(0, 0, w, h, 0, 0, w, h, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    }

    gl.PixelStorei(GL_PACK_ALIGNMENT, 1);
    const std::size_t n = static_cast<std::size_t>(w) * static_cast<std::size_t>(h);
    auto read = [&](GLuint fbo, GLenum attachment, std::vector<float>& out) {
        out.resize(n * 4);
        gl.BindFramebuffer(GL_READ_FRAMEBUFFER, fbo);
        gl.ReadBuffer(attachment);
        gl.ReadPixels(0, 0, w, h, GL_RGBA, GL_FLOAT, out.data());
    };
    read(m_resolve_fbo, GL_COLOR_ATTACHMENT0, m_beauty);
    if (m_settings.aovs) {
        read(m_aov_fbo, GL_COLOR_ATTACHMENT0, m_normal_depth);
        read(m_aov_fbo, GL_COLOR_ATTACHMENT1, m_albedo);
    }
    gl::check_error(gl, "raster readback");

    // Every channel of every pixel is written below, so a film of the right size is not cleared.
    if (film.width != w || film.height != h || film.pixel_count() != n) film.reset(w, h);
    const float inf = std::numeric_limits<float>::infinity();
    const float samples = static_cast<float>(std::max(1, m_settings.msaa));
    // The sky behind the surfaces: colour += (1 - coverage) · sky(pixel centre's direction),
    // what the sky drawn into every uncovered sample (shaded once, at the pixel centre) gave,
    // without a pass over the samples; most pixels are covered and skip it.
    const scene::CameraFrame cam = scene::camera_frame(scene.camera);
    const double tan_half = std::tan(glm::radians(scene.camera.fov_deg) * 0.5);
    const Vec3f forward(cam.forward), right(cam.right * (tan_half * w / h)), up(cam.up * tan_half);
    for (int y = 0; y < h; ++y) {
        const std::size_t src_row =
            static_cast<std::size_t>(h - 1 - y) * static_cast<std::size_t>(w);
        const float ndc_y = 1.0f - 2.0f * (static_cast<float>(y) + 0.5f) / static_cast<float>(h);
        for (int x = 0; x < w; ++x) {
            const std::size_t s = (src_row + static_cast<std::size_t>(x)) * 4;
            const std::size_t d = film.index(x, y);
            const float coverage = m_beauty[s + 3];
            Vec3f c(m_beauty[s], m_beauty[s + 1], m_beauty[s + 2]);
            if (coverage < 1.0f) {
                const float ndc_x =
                    2.0f * (static_cast<float>(x) + 0.5f) / static_cast<float>(w) - 1.0f;
                c += (1.0f - coverage) *
                     sky_radiance(lights, glm::normalize(forward + ndc_x * right + ndc_y * up));
            }
            film.beauty[d] = Vec4f(c, coverage);
            film.sample_count[d] = samples;
            // AOVs only where the pixel centre hit a surface and some sample is covered, so
            // the sky (coverage 0) has Z = +inf and no normal, as in the path tracer.
            if (!m_settings.aovs || coverage <= 0.0f || m_albedo[s + 3] <= 0.0f) {
                film.depth[d] = inf;
                film.normal[d] = Vec3f(0.0f);
                film.albedo[d] = Vec3f(0.0f);
                continue;
            }
            film.depth[d] = m_normal_depth[s + 3];
            film.normal[d] = Vec3f(m_normal_depth[s], m_normal_depth[s + 1], m_normal_depth[s + 2]);
            film.albedo[d] = Vec3f(m_albedo[s], m_albedo[s + 1], m_albedo[s + 2]);
        }
    }
}

}  // namespace iamatree::render::raster
