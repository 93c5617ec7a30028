#include "render/path/frame_scene.h"

#include <algorithm>
#include <bit>
#include <chrono>
#include <cmath>
#include <cstring>
#include <limits>

#include "core/error.h"
#include "core/rng.h"
#include "render/path/device.h"
#include "render/path/performer_shapes.h"
#include "scene/tessellate.h"

namespace iamatree::render {
namespace {
constexpr unsigned kLeafGeometryId = 0, kBarkGeometryId = 1, kBoneGeometryId = 2,
                   kJointGeometryId = 3;

double ms_since(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

std::uint64_t float_bits(float f) {
    std::uint32_t u;
    std::memcpy(&u, &f, sizeof u);
    return u;
}

bool mask_inside(const FrameScene::LeafMask& m, float u, float v) {
    // Image row 0 is the leaf tip (v = 1), column 0 is x = -1.
    const int x = std::clamp(static_cast<int>(u * static_cast<float>(m.width)), 0, m.width - 1);
    const int y =
        std::clamp(static_cast<int>((1.0f - v) * static_cast<float>(m.height)), 0, m.height - 1);
    return m.inside[static_cast<std::size_t>(y) * static_cast<std::size_t>(m.width) +
                    static_cast<std::size_t>(x)] != 0;
}

// Embree filter: rejects hits outside the leaf outline, so the ray continues behind it.
void leaf_filter(const RTCFilterFunctionNArguments* args) {
    const auto* data = static_cast<const FrameScene::FilterData*>(args->geometryUserPtr);
    // The valid lanes as a bit mask (N <= 16), then one iteration per valid lane: in a packet's
    // call (N = 8) which lanes hit this quad is random, and a test per lane was a mispredicted
    // branch each.
    std::uint32_t lanes = 0;
    for (unsigned i = 0; i < args->N; ++i)
        lanes |= static_cast<std::uint32_t>(args->valid[i] == -1) << i;
    for (; lanes != 0; lanes &= lanes - 1) {
        const auto i = static_cast<unsigned>(std::countr_zero(lanes));
        const unsigned prim = RTCHitN_primID(args->hit, args->N, i);
        const FrameScene::LeafRecord& rec = data->leaves[prim];
        const int mask = rec.mask;
        // Embree's uv on the cropped quad -> uv on the leaf's full square.
        const FrameScene::UvRect& r = data->crops[mask + 1];
        const float u = r.u0 + RTCHitN_u(args->hit, args->N, i) * (r.u1 - r.u0);
        const float v = r.v0 + RTCHitN_v(args->hit, args->N, i) * (r.v1 - r.v0);
        bool inside = mask < 0 ? analytic_leaf_inside(2.0f * u - 1.0f, 2.0f * v - 1.0f)
                               : mask_inside(data->masks[mask], u, v);
        if (inside && rec.opacity < 1.0f) {
            // Stochastic opacity: keep the hit with probability `opacity`, decided by a hash of
            // the ray and the leaf, so the same ray always gets the same answer (any thread).
            const float o[6] = {
                RTCRayN_org_x(args->ray, args->N, i), RTCRayN_org_y(args->ray, args->N, i),
                RTCRayN_org_z(args->ray, args->N, i), RTCRayN_dir_x(args->ray, args->N, i),
                RTCRayN_dir_y(args->ray, args->N, i), RTCRayN_dir_z(args->ray, args->N, i)};
            std::uint64_t h = prim;
            for (float f : o) h = mix64(h ^ float_bits(f));
            if (static_cast<float>(h >> 40) * 0x1p-24f >= rec.opacity) inside = false;
        }
        args->valid[i] = inside ? -1 : 0;  // -1 as it was, or rejected: no random branch
    }
}

float analytic_half_width(float s) { return 3.4f * s * (1.0f - s) * (1.2f - 0.4f * s); }

// The analytic outline spans x in [-w, w], w = max half-width (0.857 at s ≈ 0.47), and all of y.
FrameScene::UvRect analytic_leaf_bounds() {
    float w = 0.0f;
    for (int i = 0; i <= 10000; ++i)
        w = std::max(w, analytic_half_width(static_cast<float>(i) / 10000.0f));
    w = std::min(1.0f, w + 1e-3f);  // margin over the sampled maximum
    return {0.5f * (1.0f - w), 0.5f * (1.0f + w), 0.0f, 1.0f};
}

}  // namespace

bool analytic_leaf_inside(float x, float y) {
    if (y < -1.0f || y > 1.0f) return false;
    return std::fabs(x) <= analytic_half_width(0.5f * (y + 1.0f));
}

FrameScene::FrameScene(const Device& device, const std::vector<image::FloatImage>& masks,
                       std::optional<RTCBuildQuality> quality)
    : m_device(device), m_quality(quality), m_leaf_quality(quality.value_or(kLeafBuildQuality)) {
    // Masks as one byte per texel (opacity >= 0.5; alpha channel if there is one): 64 KiB for
    // a 256² mask, so the filter's lookups stay in cache.
    for (const auto& img : masks) {
        LeafMask m;
        m.width = img.width;
        m.height = img.height;
        m.inside = image::opacity_bits(img);
        m.bounds = image::opacity_uv_bounds(m.inside, m.width, m.height);
        m_masks.push_back(std::move(m));
    }
    m_crops.push_back(analytic_leaf_bounds());
    for (const auto& m : m_masks) m_crops.push_back(m.bounds);
    m_filter_data.crops = m_crops.data();
    m_scene = rtcNewScene(m_device.handle());
    rtcSetSceneBuildQuality(m_scene, m_leaf_quality);  // applies to the scene-level BVHs
    m_filter_data.masks = m_masks.data();
    m_device.check("creating the Embree scene");
}

FrameScene::~FrameScene() {
    if (m_leaf_geom) rtcReleaseGeometry(m_leaf_geom);
    if (m_scene) rtcReleaseScene(m_scene);
}

FrameScene::BuildTimes FrameScene::update(const scene::FrameGeometry& geometry,
                                          const scene::Camera& camera,
                                          const PartMaterials& materials, float gh, float gs) {
    BuildTimes times;
    // Content hash of the trunks and branches (and ground): re-create the curves only when it
    // changed.
    std::uint64_t h =
        hash_words({float_bits(gh), float_bits(gs), static_cast<std::uint64_t>(materials.ground)});
    for (std::size_t i = 0; i < geometry.trees.size(); ++i) {
        const auto& tree = geometry.trees[i];
        const float* tf = &tree.trunk.p0.x;
        for (int k = 0; k < 8; ++k) h = hash_words({h, float_bits(tf[k])});
        for (const auto& b : tree.branches) {
            const float* bf = &b.p0.x;
            for (int k = 0; k < 14; ++k) h = hash_words({h, float_bits(bf[k])});
        }
        h = hash_words(
            {h, static_cast<std::uint64_t>(i < materials.bark.size() ? materials.bark[i] : 0)});
    }
    h = hash_words({h, geometry.tree_steps.size()});  // motion blur: every instant's branches
    for (const auto& step : geometry.tree_steps)
        for (const auto& tree : step)
            for (const auto& b : tree.branches) {
                const float* bf = &b.p0.x;
                for (int k = 0; k < 14; ++k) h = hash_words({h, float_bits(bf[k])});
            }
    m_ground_height = gh;
    m_ground_half = gs > 0.0f ? gs : 0.0f;
    m_ground_material = materials.ground;
    const auto t0 = std::chrono::steady_clock::now();
    if (!m_has_static || h != m_static_hash) {
        build_static(geometry, materials);
        times.static_rebuilt = true;
        m_static_hash = h;
        m_has_static = true;
    }
    build_leaves(geometry, camera, materials);
    build_performers(geometry, materials);
    const std::size_t quads = geometry.leaves.size() + m_bark.quads.size();
    rtcSetSceneBuildQuality(m_scene, m_quality                       ? *m_quality
                                     : quads <= kHighQualityMaxQuads ? RTC_BUILD_QUALITY_HIGH
                                                                     : kLeafBuildQuality);
    rtcCommitScene(m_scene);  // Embree keeps one BVH per primitive type and rebuilds both
    m_device.check("building the BVH");
    times.build_ms = ms_since(t0);
    return times;
}

void FrameScene::build_static(const scene::FrameGeometry& geometry,
                              const PartMaterials& materials) {
    if (m_bark_attached) rtcDetachGeometry(m_scene, kBarkGeometryId);
    m_bark_attached = false;
    m_bark = build_bark_mesh(geometry, materials.bark);
    if (!m_bark.quads.empty()) {
        // A quad geometry like the leaves', so both share Embree's quad BVH; motion blur: one
        // vertex buffer per shutter instant (Embree interpolates linearly between them).
        RTCGeometry g = rtcNewGeometry(m_device.handle(), RTC_GEOMETRY_TYPE_QUAD);
        const auto steps = static_cast<unsigned>(m_bark.steps());
        if (steps > 1) rtcSetGeometryTimeStepCount(g, steps);
        for (unsigned k = 0; k < steps; ++k) {
            const std::vector<Vec3f>& p = m_bark.positions[k];
            auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(
                g, RTC_BUFFER_TYPE_VERTEX, k, RTC_FORMAT_FLOAT3, 3 * sizeof(float), p.size()));
            for (std::size_t i = 0; i < p.size(); ++i) {
                v[3 * i] = p[i].x;
                v[3 * i + 1] = p[i].y;
                v[3 * i + 2] = p[i].z;
            }
        }
        auto* idx = static_cast<glm::uvec4*>(
            rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT4,
                                    sizeof(glm::uvec4), m_bark.quads.size()));
        std::copy(m_bark.quads.begin(), m_bark.quads.end(), idx);
        rtcSetGeometryBuildQuality(g, m_leaf_quality);
        rtcCommitGeometry(g);
        rtcAttachGeometryByID(m_scene, g, kBarkGeometryId);
        rtcReleaseGeometry(g);  // the scene holds it
        m_bark_attached = true;
    }
    m_device.check("creating the bark mesh");
}

void FrameScene::build_leaves(const scene::FrameGeometry& geometry, const scene::Camera& camera,
                              const PartMaterials& materials) {
    const std::size_t n = geometry.leaves.size();
    if (n == 0) {
        if (m_leaf_attached) rtcDetachGeometry(m_scene, kLeafGeometryId);
        m_leaf_attached = false;
        return;
    }
    // Motion blur: the quads at shutter open and close, each leaf moved by its (constant)
    // velocity; Embree moves the quad linearly between the two.
    const bool moving = geometry.motion_blurred();
    ensure_leaf_geometry(moving ? 2u : 1u);
    if (n > m_leaf_capacity || (moving && m_leaf_vertices_close.size() < m_leaf_vertices.size())) {
        // grow only; the buffers are ours and shared with Embree
        m_leaf_capacity = std::max<std::size_t>(n, m_leaf_capacity * 3 / 2);
        m_leaf_vertices.assign(12 * m_leaf_capacity + 4,
                               0.0f);  // +4: Embree reads 16 bytes past the last vertex
        if (moving) m_leaf_vertices_close.assign(m_leaf_vertices.size(), 0.0f);
        m_leaf_indices.resize(4 * m_leaf_capacity);
        for (std::size_t i = 0; i < m_leaf_indices.size(); ++i)
            m_leaf_indices[i] = static_cast<unsigned>(i);
        m_leaf_records.resize(m_leaf_capacity);
    }
    const float dt_open = static_cast<float>(geometry.shutter_open_s - geometry.time_s);
    const float dt_close = static_cast<float>(geometry.shutter_close_s - geometry.time_s);
    for (std::size_t i = 0; i < n; ++i) {
        const auto& leaf = geometry.leaves[i];
        const std::size_t t = static_cast<std::size_t>(leaf.tree);
        const int mask = t < materials.leaf_mask.size() ? materials.leaf_mask[t] : -1;
        m_leaf_records[i] = {leaf.albedo, t < materials.leaf.size() ? materials.leaf[t] : 0, mask,
                             t < materials.leaf_opacity.size() ? materials.leaf_opacity[t] : 1.0f};
        const UvRect& r = m_crops[static_cast<std::size_t>(mask + 1)];
        // Facing the eye, rotated about the view axis by angle = dot(camera up, velocity) [rad]
        // (the paper's rule) — the same quad the exporters write (scene/tessellate.h) —
        // cropped to the outline's uv bounds: corner(u, v) = c0 + (c1 - c0) u + (c3 - c0) v.
        auto write_quad = [&](const scene::LeafGeometry& at, float* v) {
            const scene::LeafQuad quad = scene::leaf_quad(at, camera);
            const Vec3f c0 = quad.corners[0], eu = quad.corners[1] - c0, ev = quad.corners[3] - c0;
            const Vec3f cropped[4] = {c0 + eu * r.u0 + ev * r.v0, c0 + eu * r.u1 + ev * r.v0,
                                      c0 + eu * r.u1 + ev * r.v1, c0 + eu * r.u0 + ev * r.v1};
            for (int k = 0; k < 4; ++k) {
                v[12 * i + 3 * k] = cropped[k].x;
                v[12 * i + 3 * k + 1] = cropped[k].y;
                v[12 * i + 3 * k + 2] = cropped[k].z;
            }
        };
        if (!moving) {
            write_quad(leaf, m_leaf_vertices.data());
            continue;
        }
        scene::LeafGeometry at = leaf;
        at.position = leaf.position + leaf.velocity * dt_open;
        write_quad(at, m_leaf_vertices.data());
        at.position = leaf.position + leaf.velocity * dt_close;
        write_quad(at, m_leaf_vertices_close.data());
    }
    m_filter_data.leaves = m_leaf_records.data();
    rtcSetSharedGeometryBuffer(m_leaf_geom, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                               m_leaf_vertices.data(), 0, 3 * sizeof(float), 4 * n);
    if (moving)
        rtcSetSharedGeometryBuffer(m_leaf_geom, RTC_BUFFER_TYPE_VERTEX, 1, RTC_FORMAT_FLOAT3,
                                   m_leaf_vertices_close.data(), 0, 3 * sizeof(float), 4 * n);
    rtcSetSharedGeometryBuffer(m_leaf_geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT4,
                               m_leaf_indices.data(), 0, 4 * sizeof(unsigned), n);
    rtcCommitGeometry(m_leaf_geom);
    if (!m_leaf_attached) rtcAttachGeometryByID(m_scene, m_leaf_geom, kLeafGeometryId);
    m_leaf_attached = true;
}

void FrameScene::ensure_leaf_geometry(unsigned steps) {
    if (m_leaf_geom && m_leaf_steps == steps) return;
    if (m_leaf_geom) {  // the time step count changed (a still frame after a blurred one)
        if (m_leaf_attached) rtcDetachGeometry(m_scene, kLeafGeometryId);
        m_leaf_attached = false;
        rtcReleaseGeometry(m_leaf_geom);
    }
    m_leaf_geom = rtcNewGeometry(m_device.handle(), RTC_GEOMETRY_TYPE_QUAD);
    if (steps > 1) rtcSetGeometryTimeStepCount(m_leaf_geom, steps);
    m_leaf_steps = steps;
    rtcSetGeometryBuildQuality(m_leaf_geom, m_leaf_quality);
    rtcSetGeometryIntersectFilterFunction(m_leaf_geom, &leaf_filter);
    rtcSetGeometryOccludedFilterFunction(m_leaf_geom, &leaf_filter);
    rtcSetGeometryUserData(m_leaf_geom, &m_filter_data);
}

void FrameScene::build_performers(const scene::FrameGeometry& geometry,
                                  const PartMaterials& materials) {
    if (m_bone_attached) rtcDetachGeometry(m_scene, kBoneGeometryId);
    if (m_joint_attached) rtcDetachGeometry(m_scene, kJointGeometryId);
    m_bone_attached = m_joint_attached = false;
    if (geometry.performers.empty()) return;
    PerformerShapes shapes =
        build_performer_shapes(m_device.handle(), geometry, materials.performer);
    m_bone_material = std::move(shapes.bone_material);
    m_joint_material = std::move(shapes.joint_material);
    if (shapes.bones) {
        rtcAttachGeometryByID(m_scene, shapes.bones, kBoneGeometryId);
        rtcReleaseGeometry(shapes.bones);  // the scene holds it
        m_bone_attached = true;
    }
    if (shapes.joints) {
        rtcAttachGeometryByID(m_scene, shapes.joints, kJointGeometryId);
        rtcReleaseGeometry(shapes.joints);
        m_joint_attached = true;
    }
    m_device.check("creating the performer shapes");
}

// The ground square |x|, |y| <= half in z = height, hit from either side.
bool FrameScene::ground_hit(const Vec3f& org, const Vec3f& dir, float tfar, float& t) const {
    if (m_ground_half <= 0.0f || dir.z == 0.0f) return false;
    t = (m_ground_height - org.z) / dir.z;
    if (!(t > 0.0f && t < tfar)) return false;
    const float x = org.x + t * dir.x, y = org.y + t * dir.y;
    return std::fabs(x) <= m_ground_half && std::fabs(y) <= m_ground_half;
}

// The ground is tested first: a hit fills `hit` and returns the distance that clips the Embree
// query; otherwise tfar is returned unchanged and hit.part is None.
float FrameScene::ground_first(const Vec3f& org, const Vec3f& dir, float tfar, Hit& hit) const {
    hit.part = HitPart::None;
    float t = 0.0f;
    if (!ground_hit(org, dir, tfar, t)) return tfar;
    hit.part = HitPart::Ground;
    hit.t = t;
    hit.ng = hit.ns = Vec3f(0.0f, 0.0f, 1.0f);
    hit.material = m_ground_material;
    return t;
}

// An Embree hit (geometry, primitive, distance, geometric normal) as our Hit; false for a
// degenerate normal.
bool FrameScene::embree_hit(unsigned geom_id, unsigned prim_id, float t, const Vec3f& ng, float u,
                            float v, float time, Hit& hit) const {
    hit.t = t;
    hit.ng = glm::normalize(ng);
    hit.ns = hit.ng;
    if (geom_id == kLeafGeometryId) {
        const LeafRecord& rec = m_leaf_records[prim_id];
        hit.part = HitPart::Leaf;
        hit.material = rec.material;
        hit.albedo = rec.albedo;
    } else if (geom_id == kBoneGeometryId || geom_id == kJointGeometryId) {
        hit.part = HitPart::Bark;  // a solid like the bark, with the performer's material
        hit.material = (geom_id == kBoneGeometryId ? m_bone_material : m_joint_material)[prim_id];
    } else {
        hit.part = HitPart::Bark;
        hit.material = m_bark.material[prim_id];
        const Vec3f ns = bark_normal(m_bark, prim_id, u, v, time);
        const float len = glm::length(ns);
        if (len > 0.0f && std::isfinite(len)) hit.ns = ns / len;
    }
    return std::isfinite(hit.ng.x);
}

bool FrameScene::intersect(const Vec3f& org, const Vec3f& dir, float tfar, Hit& hit,
                           float time) const {
    tfar = ground_first(org, dir, tfar, hit);
    const bool ground = hit.part == HitPart::Ground;
    if (!any_attached()) return ground;
    RTCIntersectContext ctx;
    rtcInitIntersectContext(&ctx);
    RTCRayHit rh;
    rh.ray.org_x = org.x;
    rh.ray.org_y = org.y;
    rh.ray.org_z = org.z;
    rh.ray.dir_x = dir.x;
    rh.ray.dir_y = dir.y;
    rh.ray.dir_z = dir.z;
    rh.ray.tnear = 0.0f;
    rh.ray.tfar = tfar;
    rh.ray.time = time;
    rh.ray.mask = 0xFFFFFFFFu;
    rh.ray.id = 0;
    rh.ray.flags = 0;
    rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
    rtcIntersect1(m_scene, &ctx, &rh);
    if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return ground;
    return embree_hit(rh.hit.geomID, rh.hit.primID, rh.ray.tfar,
                      Vec3f(rh.hit.Ng_x, rh.hit.Ng_y, rh.hit.Ng_z), rh.hit.u, rh.hit.v, time, hit);
}

void FrameScene::intersect_packet(const Vec3f* org, const Vec3f* dir, int count, Hit* hits,
                                  bool* found, const float* time) const {
    alignas(32) int valid[kPacket];
    alignas(32) RTCRayHit8 rh;
    for (int i = 0; i < kPacket; ++i) {
        const bool active = i < count;
        valid[i] = active ? -1 : 0;
        const Vec3f o = active ? org[i] : Vec3f(0.0f),
                    d = active ? dir[i] : Vec3f(0.0f, 0.0f, 1.0f);
        const float tfar = ground_first(o, d, std::numeric_limits<float>::infinity(), hits[i]);
        found[i] = active && hits[i].part == HitPart::Ground;
        rh.ray.org_x[i] = o.x;
        rh.ray.org_y[i] = o.y;
        rh.ray.org_z[i] = o.z;
        rh.ray.dir_x[i] = d.x;
        rh.ray.dir_y[i] = d.y;
        rh.ray.dir_z[i] = d.z;
        rh.ray.tnear[i] = 0.0f;
        rh.ray.tfar[i] = tfar;
        rh.ray.time[i] = active && time ? time[i] : 0.0f;
        rh.ray.mask[i] = 0xFFFFFFFFu;
        rh.ray.id[i] = static_cast<unsigned>(i);
        rh.ray.flags[i] = 0;
        rh.hit.geomID[i] = RTC_INVALID_GEOMETRY_ID;
        rh.hit.instID[0][i] = RTC_INVALID_GEOMETRY_ID;
    }
    if (!any_attached()) return;
    RTCIntersectContext ctx;
    rtcInitIntersectContext(&ctx);
    ctx.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
    rtcIntersect8(valid, m_scene, &ctx, &rh);
    for (int i = 0; i < count; ++i)
        if (rh.hit.geomID[i] != RTC_INVALID_GEOMETRY_ID)
            found[i] = embree_hit(rh.hit.geomID[i], rh.hit.primID[i], rh.ray.tfar[i],
                                  Vec3f(rh.hit.Ng_x[i], rh.hit.Ng_y[i], rh.hit.Ng_z[i]),
                                  rh.hit.u[i], rh.hit.v[i], rh.ray.time[i], hits[i]);
}

bool FrameScene::occluded(const Vec3f& org, const Vec3f& dir, float tfar, float time) const {
    float t_ground = 0.0f;
    if (ground_hit(org, dir, tfar, t_ground)) return true;
    if (!any_attached()) return false;
    RTCIntersectContext ctx;
    rtcInitIntersectContext(&ctx);
    RTCRay ray;
    ray.org_x = org.x;
    ray.org_y = org.y;
    ray.org_z = org.z;
    ray.dir_x = dir.x;
    ray.dir_y = dir.y;
    ray.dir_z = dir.z;
    ray.tnear = 0.0f;
    ray.tfar = tfar;
    ray.time = time;
    ray.mask = 0xFFFFFFFFu;
    ray.id = 0;
    ray.flags = 0;
    rtcOccluded1(m_scene, &ctx, &ray);
    return ray.tfar < 0.0f;  // Embree sets tfar = -inf when occluded
}

}  // namespace iamatree::render
