#pragma once
// The GL side of a raster frame: shader programs, the multisampled beauty framebuffer and its
// resolve target, the single-sampled AOV framebuffer, the shadow map, vertex and instance
// buffers (all made once, reused every frame); draws one frame and reads it back into an
// image::Film. Needs its Context current on the calling thread.
#include <cstdint>
#include <vector>

#include "image/film.h"
#include "render/raster/gl_api.h"
#include "render/raster/raster_scene.h"
#include "scene/scene.h"

namespace iamatree::render::raster {

struct FrameSettings {
    int width = 0, height = 0;
    int msaa = 4;
    int shadow_map = 0;  // edge in texels; 0 = off
    bool aovs = true;    // the single-sampled N + Z and albedo pass
};

struct FrameTimes {
    double readback_ms = 0.0;
};

class GlFrame {
public:
    // Compiles the programs, allocates the framebuffers and uploads the masks; throws an
    // internal error on any GL failure (with the shader log for a compile error).
    GlFrame(const gl::Api& gl, const FrameSettings& settings, const RasterMaterials& materials);
    ~GlFrame();
    GlFrame(const GlFrame&) = delete;
    GlFrame& operator=(const GlFrame&) = delete;

    FrameTimes draw(const scene::Scene& scene, const Lights& lights, const RasterMesh& mesh,
                    const RasterLeaves& leaves, image::Film& film);

private:
    void set_lighting(unsigned program, const scene::Scene& scene, const Lights& lights,
                      const Mat4f* to_light);
    // Returns world -> [0,1]³ shadow-map coordinates, or nullptr-equivalent `false` when
    // there is nothing to shadow.
    bool draw_shadow_map(const RasterMesh& mesh, const RasterLeaves& leaves, const Lights& lights,
                         Mat4f& to_light);
    // Bark/ground mesh then leaves with the programs of one pass, lit as `lights` say.
    void draw_surfaces(const unsigned (&programs)[2], const scene::Scene& scene,
                       const Lights& lights, const Mat4f* to_light, const RasterMesh& mesh,
                       const RasterLeaves& leaves);
    void draw_leaves(unsigned program, const RasterLeaves& leaves);
    void upload(const RasterMesh& mesh, const RasterLeaves& leaves);
    // MSAA resolve, glReadPixels, and the film filled with the sky behind the surfaces.
    void read_back(const scene::Scene& scene, const Lights& lights, image::Film& film);

    const gl::Api& m_gl;
    FrameSettings m_settings;
    const RasterMaterials& m_materials;
    unsigned m_mesh_shadow = 0, m_leaf_shadow = 0;
    unsigned m_beauty_programs[2] = {0, 0}, m_aov_programs[2] = {0, 0};  // {mesh, leaf}
    // beauty: msaa samples (one when msaa = 1, then it is also the resolve target)
    unsigned m_beauty_fbo = 0, m_resolve_fbo = 0, m_aov_fbo = 0, m_shadow_fbo = 0;
    std::vector<unsigned> m_renderbuffers;
    unsigned m_shadow_tex = 0;
    std::vector<unsigned> m_mask_tex;
    unsigned m_mesh_vao = 0, m_leaf_vao = 0;
    unsigned m_mesh_vbo = 0, m_mesh_ibo = 0, m_leaf_vbo = 0;
    std::size_t m_vbo_bytes[3] = {0, 0, 0};  // capacity of the three buffers (grown, never shrunk)
    std::vector<float> m_beauty, m_normal_depth, m_albedo;  // readback scratch, RGBA32F
};

}  // namespace iamatree::render::raster
