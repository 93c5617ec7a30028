#include "pipeline/camera_framing.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "scene/camera_projection.h"
#include "scene/hermite.h"

namespace iamatree::pipeline {
namespace {

using scene::FrameTarget;

// Samples along a tube: enough that the spheres between them cover the tube's silhouette to a
// few millimetres for the scene's branch lengths (the curve's own bend is smooth).
constexpr int kTubeSamples = 16;
constexpr int kBoneSamples = 4;
// A point-like set (one leaf, a collapsed figure) still gets a camera at a finite distance.
constexpr double kMinRadius = 0.01;

bool frames_trees(const scene::CameraFraming& f) {
    return f.target == FrameTarget::Trees || f.target == FrameTarget::All ||
           f.target == FrameTarget::Tree;
}
bool frames_performers(const scene::CameraFraming& f) {
    return f.target == FrameTarget::Performers || f.target == FrameTarget::All ||
           f.target == FrameTarget::Performer;
}
bool chosen(const scene::CameraFraming& f, FrameTarget single, std::size_t index) {
    return f.target != single || static_cast<int>(index) == f.index;
}

void add_tube(Vec3f a, Vec3f b, float ra, float rb, int samples, std::vector<FramedSphere>& out) {
    for (int i = 0; i <= samples; ++i) {
        const float s = static_cast<float>(i) / static_cast<float>(samples);
        out.push_back({Vec3(a + (b - a) * s), static_cast<double>(ra + (rb - ra) * s)});
    }
}

}  // namespace

void add_framed_spheres(const scene::FrameGeometry& g, const scene::CameraFraming& f,
                        std::vector<FramedSphere>& out) {
    if (frames_trees(f)) {
        for (std::size_t i = 0; i < g.trees.size(); ++i) {
            if (!chosen(f, FrameTarget::Tree, i)) continue;
            const scene::TreeGeometry& t = g.trees[i];
            add_tube(t.trunk.p0, t.trunk.p1, t.trunk.r0, t.trunk.r1, 1, out);
            for (const scene::BranchGeometry& b : t.branches)
                for (int k = 0; k <= kTubeSamples; ++k) {
                    const float s = static_cast<float>(k) / kTubeSamples;
                    out.push_back({Vec3(scene::hermite_point(b.p0, b.m0, b.p1, b.m1, s)),
                                   static_cast<double>(b.r0 + (b.r1 - b.r0) * s)});
                }
        }
        for (const scene::LeafGeometry& l : g.leaves)
            if (chosen(f, FrameTarget::Tree, static_cast<std::size_t>(l.tree)))
                out.push_back({Vec3(l.position), 0.5 * std::sqrt(2.0) * l.size});
    }
    if (frames_performers(f)) {
        for (std::size_t i = 0; i < g.performers.size(); ++i) {
            if (!chosen(f, FrameTarget::Performer, i)) continue;
            for (const scene::BoneGeometry& b : g.performers[i].bones)
                add_tube(b.p0, b.p1, b.radius, b.radius, kBoneSamples, out);
            for (const scene::JointGeometry& j : g.performers[i].joints)
                out.push_back({Vec3(j.centre), j.radius});
        }
    }
}

scene::Camera framing_view(const scene::Camera& camera, const scene::CameraFraming& framing) {
    if (framing.has_direction) return camera;
    const double a = scene::kDefaultFramingAzimuthDeg * kPi / 180.0;
    const double e = scene::kDefaultFramingElevationDeg * kPi / 180.0;
    scene::Camera c = camera;
    // Forward = +Y turned by a towards -X, tilted down by e; only the direction matters here.
    const Vec3 forward(-std::sin(a) * std::cos(e), std::cos(a) * std::cos(e), -std::sin(e));
    c.look_at = c.position + forward;
    return c;
}

FramingFit::FramingFit(const scene::Camera& view, int width, int height, double margin)
    : m_view(view) {
    const scene::CameraFrame frame = scene::camera_frame(view);
    m_right = frame.right;
    m_up = frame.up;
    m_forward = frame.forward;
    // NDC half-extent 1 maps to tan(fov/2); the margin takes 2·margin of it (one per side).
    const double keep = 1.0 - 2.0 * margin;
    m_ty = std::tan(glm::radians(view.fov_deg) * 0.5) * keep;
    m_tx = m_ty * static_cast<double>(width) / static_cast<double>(height);
    m_normals[0] = m_right - m_tx * m_forward;
    m_normals[1] = -m_right - m_tx * m_forward;
    m_normals[2] = m_up - m_ty * m_forward;
    m_normals[3] = -m_up - m_ty * m_forward;
    for (double& d : m_support) d = -1e300;
    m_depth_min = 1e300;
    m_depth_max = -1e300;
}

void FramingFit::add(const FramedSphere& s) {
    const double r = std::max(s.radius, kMinRadius);
    for (int k = 0; k < 4; ++k)
        m_support[k] = std::max(m_support[k],
                                glm::dot(m_normals[k], s.centre) + r * glm::length(m_normals[k]));
    const double depth = glm::dot(m_forward, s.centre);
    m_depth_min = std::min(m_depth_min, depth - r);
    m_depth_max = std::max(m_depth_max, depth + r);
    ++m_count;
}

scene::Camera FramingFit::camera() const {
    if (empty()) throw_internal_error("camera framing without anything to frame");
    // c = a·right + b·up + e·forward; each pair of side planes touching its extreme spheres.
    const double a = 0.5 * (m_support[0] - m_support[1]);
    const double ex = -0.5 * (m_support[0] + m_support[1]) / m_tx;
    const double b = 0.5 * (m_support[2] - m_support[3]);
    const double ey = -0.5 * (m_support[2] + m_support[3]) / m_ty;
    const double e = std::min(ex, ey);
    scene::Camera c = m_view;
    c.position = a * m_right + b * m_up + e * m_forward;
    const double distance = std::max(0.5 * (m_depth_min + m_depth_max) - e, kMinRadius);
    c.look_at = c.position + distance * m_forward;
    return c;
}

}  // namespace iamatree::pipeline
