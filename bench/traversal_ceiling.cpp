// The traversal ceiling of the anchor frame (docs/PERFORMANCE.md, "Where the time goes"): the
// same Embree scene as the renderer (FrameScene: curves, cropped alpha-tested leaf quads with
// their filter, the analytic ground), the same camera rays (sampler, filter importance sampling,
// 8-ray packets of a pixel's samples), then paths with no shading at all: one sun shadow ray
// and one cosine-distributed bounce per vertex, Russian roulette with p = 1/2 from the third
// vertex, as many vertices as the renderer's max depth. What this costs per ray is what Embree
// alone costs for our rays; the renderer's CPU per ray above it is shading, sampling and film.
//   usage: traversal_ceiling [--frames N] [--primary]   (--primary: camera rays only)
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <string>

#include "core/rng.h"
#include "process_cpu.h"
#include "render/path/camera.h"
#include "render/path/device.h"
#include "render/path/fast_trig.h"
#include "render/path/filter_sampler.h"
#include "render/path/frame_scene.h"
#include "render/path/lights.h"
#include "render/path/materials.h"
#include "render/path/render.h"
#include "render/path/sampler.h"
#include "render/path/shading_math.h"
#include "render_anchor_scene.h"

namespace {
using namespace iamatree;
using namespace iamatree::render;

constexpr float kInf = std::numeric_limits<float>::infinity();

float hash_unit(std::uint64_t key, std::uint64_t i) {
    return static_cast<float>(mix64(key + i * 0x9e3779b97f4a7c15ULL) >> 40) * 0x1p-24f;
}

Vec3f cosine_direction(const Vec3f& n, float u0, float u1) {  // Malley's method
    Vec3f t, b;
    orthonormal_basis(n, t, b);
    float s, c;
    sincos_turns(u1, s, c);
    const float r = std::sqrt(u0);
    return t * (r * c) + b * (r * s) + n * std::sqrt(std::max(0.0f, 1.0f - u0));
}

Vec3f lifted(const Vec3f& p, const Vec3f& n, const Vec3f& dir) {  // as the integrator's
    const float scale =
        1e-4f * (1.0f + std::max(std::fabs(p.x), std::max(std::fabs(p.y), std::fabs(p.z))));
    return p + (glm::dot(dir, n) >= 0.0f ? n : -n) * scale;
}

// One pixel's samples; returns the rays traced.
std::uint64_t trace_pixel(const FrameScene& fs, const Camera& camera, const Sun& sun,
                          const FilterSampler& filter, const TileSettings& ts, int x, int y,
                          int max_depth, bool primary_only) {
    constexpr int kPacket = FrameScene::kPacket;
    const std::uint64_t index = static_cast<std::uint64_t>(y) * ts.width + x;
    const std::uint64_t pixel_key = Sampler::pixel_key(ts.seed, ts.frame_key, index);
    const SobolSeeds seeds(pixel_key);
    std::uint64_t rays = 0;
    Vec3f org[kPacket], dir[kPacket];
    Hit first[kPacket];
    bool found[kPacket];
    for (int k0 = 0; k0 < ts.spp; k0 += kPacket) {
        const int count = std::min(kPacket, ts.spp - k0);
        for (int j = 0; j < count; ++j) {
            Sampler sampler(pixel_key, static_cast<std::uint64_t>(k0 + j), &seeds);
            const Vec2f u = sampler.next2();
            const Vec2f lens = sampler.next2();
            const CameraRay r = camera.generate({static_cast<float>(x) + 0.5f + filter.sample(u.x),
                                                 static_cast<float>(y) + 0.5f + filter.sample(u.y)},
                                                lens);
            org[j] = r.origin;
            dir[j] = r.direction;
        }
        fs.intersect_packet(org, dir, count, first, found);
        rays += static_cast<std::uint64_t>(count);
        if (primary_only) continue;
        for (int j = 0; j < count; ++j) {
            const std::uint64_t key = mix64(pixel_key + static_cast<std::uint64_t>(k0 + j));
            Vec3f o = org[j], d = dir[j];
            Hit hit = first[j];
            bool f = found[j];
            for (int depth = 0; f; ++depth) {
                const Vec3f p = o + d * hit.t;
                const Vec3f n = glm::dot(hit.ng, d) <= 0.0f ? hit.ng : -hit.ng;
                const std::uint64_t dim = 4u * static_cast<std::uint64_t>(depth);
                const LightSample ls = sun.sample({hash_unit(key, dim), hash_unit(key, dim + 1)});
                ++rays;
                (void)fs.occluded(lifted(p, n, ls.wi), ls.wi, kInf);
                if (depth + 1 >= max_depth) break;
                if (depth >= 2 && hash_unit(key, dim + 2) >= 0.5f) break;
                // Leaves transmit: half the bounces go through (as a thin translucent sheet).
                Vec3f side = n;
                if (hit.part == HitPart::Leaf && hash_unit(key, dim + 3) < 0.5f) side = -n;
                d = cosine_direction(side, hash_unit(key, dim + 2), hash_unit(key, dim + 3));
                o = lifted(p, side, d);
                ++rays;
                f = fs.intersect(o, d, kInf, hit);
            }
        }
    }
    return rays;
}
}  // namespace

int main(int argc, char** argv) {
    int frames = 3;
    bool primary_only = false;
    for (int i = 1; i < argc; ++i) {
        if (std::strcmp(argv[i], "--frames") == 0 && i + 1 < argc)
            frames = std::atoi(argv[++i]);
        else if (std::strcmp(argv[i], "--primary") == 0)
            primary_only = true;
        else {
            std::fprintf(stderr, "usage: traversal_ceiling [--frames N] [--primary]\n");
            return 2;
        }
    }
    try {
        const scene::Scene s = bench::anchor_scene();
        const scene::FrameGeometry g = bench::anchor_frame();
        Device device;
        const MaterialTable materials = build_material_table(s);
        FrameScene fs(device, materials.masks);
        fs.update(g, s.camera, materials.parts, static_cast<float>(s.ground.height),
                  static_cast<float>(s.ground.size));
        const Camera camera(s.camera, s.render.width, s.render.height);
        const Sun sun(s.sun);
        TileSettings ts;
        ts.width = s.render.width;
        ts.height = s.render.height;
        ts.spp = s.render.spp;
        ts.seed = s.render.seed;
        ts.filter.kind = s.render.filter;
        ts.filter.radius = static_cast<float>(s.render.filter_radius_px);
        const FilterSampler filter(ts.filter);
        tbb::task_arena arena(s.render.threads);
        auto frame = [&] {
            std::atomic<std::uint64_t> rays{0};
            arena.execute([&] {
                tbb::parallel_for(tbb::blocked_range<int>(0, ts.height), [&](const auto& r) {
                    std::uint64_t n = 0;
                    for (int y = r.begin(); y != r.end(); ++y)
                        for (int x = 0; x < ts.width; ++x)
                            n += trace_pixel(fs, camera, sun, filter, ts, x, y, s.render.max_depth,
                                             primary_only);
                    rays += n;
                });
            });
            return rays.load();
        };
        frame();  // warm-up
        const double cpu0 = bench::process_cpu_seconds();
        std::uint64_t rays = 0;
        for (int i = 0; i < frames; ++i) rays = frame();
        const double cpu = (bench::process_cpu_seconds() - cpu0) / frames;
        std::printf("traversal ceiling (%s): %llu rays/frame, CPU %.3f s/frame, %.2f Mrays/CPU-s\n",
                    primary_only ? "camera rays only" : "camera + shadow + bounce rays",
                    static_cast<unsigned long long>(rays), cpu,
                    static_cast<double>(rays) / cpu * 1e-6);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "traversal_ceiling: error: %s\n", e.what());
        return 2;
    }
    return 0;
}
