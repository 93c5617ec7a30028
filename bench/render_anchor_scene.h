#pragma once
// The performance anchor of docs/PERFORMANCE.md ("Path tracer"): one tree like ours (trunk,
// three Hermite branches, 5000 leaves), ground, sun + gradient sky, 640×480, 16 spp, depth 8.
// Built in code so the frame is identical for our renderer and the Embree XML export.
#include <cmath>

#include "core/rng.h"
#include "scene/frame_geometry.h"
#include "scene/material_library.h"
#include "scene/scene.h"

namespace iamatree::bench {

inline scene::Scene anchor_scene() {
    scene::Scene s;
    s.file = "<bench anchor>";
    s.camera.position = {0.0, -4.2, 1.3};
    s.camera.look_at = {0.0, 0.0, 1.15};
    s.camera.up = {0.0, 0.0, 1.0};
    s.camera.fov_deg = 40.0;
    s.sun.direction = glm::normalize(Vec3(0.5, -0.4, 0.77));
    s.sun.irradiance = {3.0, 2.9, 2.7};
    s.sky.type = scene::SkyType::Gradient;
    s.ground.size = 20.0;
    s.render.width = 640;
    s.render.height = 480;
    s.render.spp = 16;
    s.render.max_depth = 8;
    s.render.threads = 2;
    s.render.seed = 1;
    scene::MaterialLibrary lib({});  // the embedded copies of materials/*.toml
    for (const char* name : {"bark", "leaf", "ground"})
        s.materials.push_back(lib.get(name, s.file, 0));
    scene::TreeSpec tree;
    tree.name = "anchor";
    s.trees.push_back(tree);
    return s;
}

inline scene::FrameGeometry anchor_frame(int leaves = 5000) {
    scene::FrameGeometry g;
    scene::TreeGeometry t;
    t.trunk.p0 = {0.0f, 0.0f, 0.0f};
    t.trunk.p1 = {0.0f, 0.0f, 1.0f};
    t.trunk.r0 = 0.07f;
    t.trunk.r1 = 0.045f;
    Vec3f tips[3];
    for (int b = 0; b < 3; ++b) {
        const float a = 2.0943951f * static_cast<float>(b) + 0.3f;
        scene::BranchGeometry br;
        br.p0 = t.trunk.p1;
        br.m0 = {0.0f, 0.0f, 1.0f};
        br.p1 = t.trunk.p1 + Vec3f(0.55f * std::cos(a), 0.55f * std::sin(a), 0.33f);
        br.m1 = {0.0f, 0.0f, -0.4f};
        br.r0 = 0.035f;
        br.r1 = 0.012f;
        tips[b] = br.p1;
        t.branches.push_back(br);
    }
    g.trees.push_back(t);
    // Leaves born around the three tips and falling: a column of leaves under each tip.
    for (int i = 0; i < leaves; ++i) {
        Rng rng = Rng::for_key(42, RngPurpose::Test, static_cast<std::uint64_t>(i));
        scene::LeafGeometry l;
        l.id = static_cast<std::uint64_t>(i);
        const Vec3f tip = tips[i % 3];
        const float fall = rng.uniform_float();
        l.position = tip +
                     Vec3f(rng.uniform_float() - 0.5f, rng.uniform_float() - 0.5f, 0.0f) * 0.5f +
                     Vec3f(0.0f, 0.0f, 0.25f - 1.2f * fall * fall);
        l.velocity = {rng.uniform_float() - 0.5f, rng.uniform_float() - 0.5f, -0.5f - fall};
        l.size = 0.06f * (1.0f - 0.5f * fall);
        l.albedo = {0.15f + 0.3f * rng.uniform_float(), 0.3f + 0.2f * rng.uniform_float(), 0.05f};
        g.leaves.push_back(l);
    }
    return g;
}

}  // namespace iamatree::bench
