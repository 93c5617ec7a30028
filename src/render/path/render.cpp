#include "render/path/render.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/partitioner.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <mutex>
#include <vector>

#include "render/path/adaptive_sampling.h"
#include "render/path/camera.h"
#include "render/path/filter_sampler.h"
#include "render/path/frame_scene.h"
#include "render/path/integrator.h"
#include "render/path/sampler.h"
#include "render/path/shadow_catcher.h"
#include "render/path/shutter.h"

namespace iamatree::render {
namespace {
bool finite3(const Vec3f& c) {
    return std::isfinite(c.r) && std::isfinite(c.g) && std::isfinite(c.b);
}

// One packet's per-sample state, made once per tile task rather than per pixel (value-initialised
// arrays cost two `rep stos` per pixel). Every entry a pixel uses it has written first (the lanes
// past count of a short packet are computed from an earlier pixel's values and never used).
struct PacketScratch {
    static constexpr int kPacket = FrameScene::kPacket;
    static_assert(kPacket % 4 == 0, "film pairs come four at a time (sobol_pairs4)");
    Sampler samplers[kPacket];
    Vec3f org[kPacket], dir[kPacket];
    float time[kPacket];
    float film_ux[kPacket], film_uy[kPacket];    // the film pair
    float offset_x[kPacket], offset_y[kPacket];  // filter offsets, pixels
    float film_x[kPacket], film_y[kPacket];
    Vec2f lens[kPacket];
    std::uint32_t reversed[kPacket];  // bit-reversed sample indices
    Hit first[kPacket];
    bool found[kPacket];
};

void render_pixel(const Integrator& integrator, const Camera& camera, const TileSettings& s,
                  const FilterSampler& filter, int x, int y, image::Film& film, TileStats& stats,
                  PacketScratch& packet) {
    const std::size_t index = film.index(x, y);
    glm::dvec3 sum(0.0);
    Vec3f albedo(0.0f), normal(0.0f);
    double depth_sum = 0.0;
    int accepted = 0, hits = 0;
    float alpha = 0.0f;  // Σ coverage: 1 per object hit, the shadow catcher's value on the ground
    // Camera rays in packets of up to 8 samples of this pixel (coherent: one Embree packet
    // traversal), then each path on its own. Packets are formed by sample index, never by thread.
    constexpr int kPacket = FrameScene::kPacket;
    const int fx = x + s.x0, fy = y + s.y0;  // in the full image (crop window)
    const std::size_t full_index =
        static_cast<std::size_t>(fy) *
            static_cast<std::size_t>(s.full_width ? s.full_width : s.width) +
        static_cast<std::size_t>(fx);
    const std::uint64_t pixel_key = Sampler::pixel_key(s.seed, s.frame_key, full_index);
    const SobolSeeds seeds(pixel_key);
    const Vec3f view_axis = camera.forward();
    // Adaptive sampling: checks at the end of the first packet that reaches min_spp, then after
    // every packet. The packets stay those of the fixed-spp loop (Embree's packet traversal
    // does not promise the same bits for a ray in another packet), so a pixel that never stops
    // early is the fixed render's bit for bit. Without a threshold the only check point is spp.
    const bool adaptive = s.noise_threshold > 0.0f;
    int next_check =
        adaptive ? std::min(s.spp, (s.min_spp + kPacket - 1) / kPacket * kPacket) : s.spp;
    PixelConvergence convergence;
    int k0 = 0;
    while (k0 < s.spp) {
        const int count = std::min(kPacket, next_check - k0);
        // The film pair (dimensions 0, 1) of the packet's samples and their filter offsets, four
        // at a time (the same bits as one by one).
        for (int j = 0; j < count; j += 4) {
            sobol_pairs4(pixel_key, seeds, 0, static_cast<std::uint64_t>(k0 + j),
                         packet.film_ux + j, packet.film_uy + j, packet.reversed + j);
            filter.sample4(packet.film_ux + j, packet.offset_x + j);
            filter.sample4(packet.film_uy + j, packet.offset_y + j);
        }
        for (int j = 0; j < count; ++j) {
            Sampler& sampler = packet.samplers[j];
            sampler =
                Sampler(pixel_key, static_cast<std::uint64_t>(k0 + j), &seeds, packet.reversed[j]);
            sampler.set_dimension(2);
            // A pinhole ignores the lens pair: not drawn (the path's dimensions are fixed by
            // set_dimension, so skipping it moves nothing).
            packet.lens[j] = camera.has_lens() ? sampler.next2() : Vec2f(0.0f);
            packet.film_x[j] = static_cast<float>(fx) + 0.5f + packet.offset_x[j];
            packet.film_y[j] = static_cast<float>(fy) + 0.5f + packet.offset_y[j];
            packet.time[j] =
                s.motion_blur ? shutter_instant(s.shutter_curve, sampler.time()) : 0.0f;
        }
        // The rays four at a time (a pinhole's in SSE2 lanes): each ends in a sqrt → divide
        // chain (normalize), which one by one after the sample's long hash chain did not
        // overlap. Lanes past count (adaptive sampling's last packet) are computed and ignored.
        for (int j = 0; j < count; j += 4)
            camera.generate4(packet.film_x + j, packet.film_y + j, packet.lens + j, packet.org + j,
                             packet.dir + j);
        integrator.scene().intersect_packet(packet.org, packet.dir, count, packet.first,
                                            packet.found, packet.time);
        for (int j = 0; j < count; ++j) {
            // trace's result initialises res in place (no copy of a just-stored struct, which
            // stalled on store forwarding).
            const bool caught = s.catcher && ShadowCatcher::takes(packet.first[j], packet.found[j]);
            PathResult res = caught ? PathResult{}
                                    : integrator.trace(packet.org[j], packet.dir[j], packet.time[j],
                                                       packet.first[j], packet.found[j],
                                                       packet.samplers[j], view_axis);
            if (caught)
                res.catcher_alpha = s.catcher->alpha(
                    CameraRay{packet.org[j], packet.dir[j], packet.time[j]}, packet.first[j],
                    packet.found[j], packet.samplers[j], res.rays);
            stats.rays += res.rays;
            if (!finite3(res.radiance)) {
                ++stats.nonfinite;
                continue;
            }
            sum += glm::dvec3(res.radiance);
            ++accepted;
            alpha += res.hit ? 1.0f : res.catcher_alpha;
            if (adaptive) convergence.add(res.radiance);
            if (res.hit) {
                ++hits;
                albedo += res.albedo;
                normal += res.normal;
                depth_sum += res.depth;
            }
        }
        k0 += count;
        if (k0 == next_check) {
            if (adaptive && convergence.converged(s.noise_threshold)) break;
            next_check = std::min(s.spp, next_check + kPacket);
        }
    }
    stats.samples += static_cast<std::uint64_t>(k0);
    if (accepted > 0) {
        const glm::dvec3 c = sum / static_cast<double>(accepted);
        film.beauty[index] =
            Vec4f(static_cast<float>(c.r), static_cast<float>(c.g), static_cast<float>(c.b),
                  std::clamp(alpha / static_cast<float>(accepted), 0.0f, 1.0f));
    }
    if (hits > 0) {
        film.albedo[index] = albedo / static_cast<float>(hits);
        const float len = glm::length(normal);
        film.normal[index] = len > 0.0f ? normal / len : Vec3f(0.0f);
        film.depth[index] = static_cast<float>(depth_sum / hits);
    }
    film.sample_count[index] = static_cast<float>(accepted);
}
}  // namespace

TileStats render_tiles(const Integrator& integrator, const Camera& camera, const TileSettings& s,
                       image::Film& film, const std::function<void(double)>& progress) {
    const int tiles_x = (s.width + kTileSize - 1) / kTileSize;
    const int tiles_y = (s.height + kTileSize - 1) / kTileSize;
    const int tiles = tiles_x * tiles_y;
    std::vector<TileStats> per_tile(static_cast<std::size_t>(tiles));
    const FilterSampler filter(s.filter);
    std::atomic<int> done{0};
    std::mutex progress_mutex;
    auto body = [&](const tbb::blocked_range<int>& range) {
        // Zeroed once per task: a short packet's unused lanes (spp not a multiple of 4) are
        // computed from whatever an earlier pixel left, never from indeterminate memory.
        PacketScratch scratch{};
        for (int t = range.begin(); t != range.end(); ++t) {
            const int x0 = (t % tiles_x) * kTileSize, y0 = (t / tiles_x) * kTileSize;
            TileStats& st = per_tile[static_cast<std::size_t>(t)];
            for (int y = y0; y < std::min(y0 + kTileSize, s.height); ++y)
                for (int x = x0; x < std::min(x0 + kTileSize, s.width); ++x)
                    render_pixel(integrator, camera, s, filter, x, y, film, st, scratch);
            const int finished = ++done;
            if (progress) {
                std::lock_guard<std::mutex> lock(progress_mutex);  // per tile, never per sample
                progress(static_cast<double>(finished) / tiles);
            }
        }
    };
    auto run = [&] {
        tbb::parallel_for(tbb::blocked_range<int>(0, tiles, 1), body, tbb::simple_partitioner());
    };
    if (s.threads > 0) {
        tbb::task_arena arena(s.threads);
        arena.execute(run);
    } else {
        run();
    }
    TileStats total;  // summed in tile order
    for (const TileStats& st : per_tile) {
        total.rays += st.rays;
        total.nonfinite += st.nonfinite;
        total.samples += st.samples;
    }
    return total;
}

}  // namespace iamatree::render
