#pragma once
// Small scenes built in code for the renderer tests (no scene files, no simulation).
#include <cmath>

#include "image/film.h"
#include "scene/frame_geometry.h"
#include "scene/scene.h"

namespace iamatree::test {

// A camera looking at the origin from -Y, no sun, black sky, no ground, one diffuse material.
inline scene::Scene base_scene(int w = 40, int h = 30, int spp = 16) {
    scene::Scene s;
    s.file = "<test>";
    s.camera.position = {0.0, -4.0, 1.0};
    s.camera.look_at = {0.0, 0.0, 1.0};
    s.camera.up = {0.0, 0.0, 1.0};
    s.camera.fov_deg = 40.0;
    s.sun.enabled = false;
    s.sky.type = scene::SkyType::Constant;
    s.sky.constant = {0.0, 0.0, 0.0};
    s.ground.enabled = false;
    s.render.width = w;
    s.render.height = h;
    s.render.spp = spp;
    s.render.max_depth = 8;
    s.render.filter = image::FilterKind::Box;
    s.render.filter_radius_px = 0.5;
    s.render.seed = 7;
    s.render.threads = 0;
    return s;
}

inline scene::Material material(const std::string& name, Vec3 color) {
    scene::Material m;
    m.name = name;
    m.base_color = color;
    return m;
}

// One tree: trunk 0 -> 1.2 m, three Hermite branches, `leaves` leaves around the crown.
inline scene::FrameGeometry small_tree(int leaves) {
    scene::FrameGeometry g;
    scene::TreeGeometry t;
    t.trunk.p0 = {0.0f, 0.0f, 0.0f};
    t.trunk.p1 = {0.0f, 0.0f, 1.2f};
    t.trunk.r0 = 0.08f;
    t.trunk.r1 = 0.05f;
    for (int b = 0; b < 3; ++b) {
        const float a = 2.1f * static_cast<float>(b);
        scene::BranchGeometry br;
        br.p0 = t.trunk.p1;
        br.m0 = {0.0f, 0.0f, 0.6f};
        br.p1 = t.trunk.p1 + Vec3f(0.6f * std::cos(a), 0.6f * std::sin(a), 0.3f);
        br.m1 = {0.5f * std::cos(a), 0.5f * std::sin(a), -0.2f};
        br.r0 = 0.04f;
        br.r1 = 0.012f;
        t.branches.push_back(br);
    }
    g.trees.push_back(t);
    for (int i = 0; i < leaves; ++i) {
        scene::LeafGeometry l;
        l.id = static_cast<std::uint64_t>(i);
        const float fi = static_cast<float>(i);
        // Deterministic spiral cloud around the crown.
        const float r = 0.15f + 0.55f * std::fmod(fi * 0.618034f, 1.0f);
        const float phi = fi * 2.39996f;
        l.position = {r * std::cos(phi), r * std::sin(phi),
                      1.1f + 0.6f * std::fmod(fi * 0.414214f, 1.0f)};
        l.velocity = {0.1f * std::sin(fi), 0.0f, -0.3f};
        l.size = 0.08f;
        l.albedo = {0.2f + 0.5f * std::fmod(fi * 0.3f, 1.0f), 0.5f, 0.1f};
        g.leaves.push_back(l);
    }
    return g;
}

inline double mean_channel(const image::Film& f, int c) {
    double s = 0.0;
    for (const auto& p : f.beauty) s += p[c];
    return s / static_cast<double>(f.beauty.size());
}

}  // namespace iamatree::test
