#include "scene/tessellate.h"

#include <cmath>
#include <vector>

#include "scene/hermite.h"

namespace iamatree::scene {
namespace {

// Any unit vector orthogonal to unit `t`.
Vec3f any_orthogonal(const Vec3f& t) {
    const Vec3f a = std::fabs(t.x) < 0.9f ? Vec3f(1, 0, 0) : Vec3f(0, 1, 0);
    return glm::normalize(glm::cross(t, a));
}

// Rings given by centres, unit tangents, radii and a first normal; appends a tube.
void tube(const std::vector<Vec3f>& centres, const std::vector<Vec3f>& tangents,
          const std::vector<float>& radii, const TessellationOptions& o, Mesh& mesh) {
    const int sides = std::max(3, o.sides);
    const int rings = static_cast<int>(centres.size());
    const auto base = static_cast<std::uint32_t>(mesh.positions.size());
    Vec3f n = any_orthogonal(tangents[0]);
    std::vector<float> cos_phi(static_cast<std::size_t>(sides)), sin_phi(cos_phi.size());
    for (int s = 0; s < sides; ++s) {  // the same angles on every ring
        const float phi = static_cast<float>(2.0 * kPi * s / sides);
        cos_phi[static_cast<std::size_t>(s)] = std::cos(phi);
        sin_phi[static_cast<std::size_t>(s)] = std::sin(phi);
    }
    for (int r = 0; r < rings; ++r) {
        const Vec3f t = tangents[r];
        // Rotation-minimising frame (projection method): n <- normalize(n - (n·t) t).
        Vec3f m = n - glm::dot(n, t) * t;
        n = glm::length(m) > 1e-6f ? glm::normalize(m) : any_orthogonal(t);
        const Vec3f b = glm::cross(t, n);
        for (int s = 0; s < sides; ++s) {
            const Vec3f dir =
                cos_phi[static_cast<std::size_t>(s)] * n + sin_phi[static_cast<std::size_t>(s)] * b;
            mesh.positions.push_back(centres[r] + radii[r] * dir);
            mesh.normals.push_back(dir);
        }
    }
    auto idx = [&](int r, int s) {
        return base + static_cast<std::uint32_t>(r * sides + (s % sides));
    };
    for (int r = 0; r + 1 < rings; ++r)
        for (int s = 0; s < sides; ++s) {
            // (t, n, b) is right-handed, so increasing s turns counter-clockwise about t and
            // (r,s) -> (r,s+1) -> (r+1,s+1) faces outwards.
            if (o.quads) {
                mesh.quads.emplace_back(idx(r, s), idx(r, s + 1), idx(r + 1, s + 1), idx(r + 1, s));
                continue;
            }
            mesh.triangles.emplace_back(idx(r, s), idx(r, s + 1), idx(r + 1, s + 1));
            mesh.triangles.emplace_back(idx(r, s), idx(r + 1, s + 1), idx(r + 1, s));
        }
    if (!o.caps) return;
    // Quads: each cap's ring again, with the cap's normal (first/last ring at base_ring).
    auto cap_ring = [&](int r, const Vec3f& normal) {
        const auto first = static_cast<std::uint32_t>(mesh.positions.size());
        for (int s = 0; s < sides; ++s) {
            mesh.positions.push_back(mesh.positions[idx(r, s)]);
            mesh.normals.push_back(normal);
        }
        return first;
    };
    const std::uint32_t ring0 = o.quads ? cap_ring(0, -tangents.front()) : idx(0, 0);
    const std::uint32_t ring1 = o.quads ? cap_ring(rings - 1, tangents.back()) : idx(rings - 1, 0);
    auto cap = [&](std::uint32_t ring, int s) {
        return ring + static_cast<std::uint32_t>(s % sides);
    };
    const auto c0 = static_cast<std::uint32_t>(mesh.positions.size());
    mesh.positions.push_back(centres.front());
    mesh.normals.push_back(-tangents.front());
    const auto c1 = c0 + 1;
    mesh.positions.push_back(centres.back());
    mesh.normals.push_back(tangents.back());
    for (int s = 0; s < sides; ++s) {
        const glm::uvec3 a(c0, cap(ring0, s + 1), cap(ring0, s));
        const glm::uvec3 b(c1, cap(ring1, s), cap(ring1, s + 1));
        if (o.quads) {
            mesh.quads.emplace_back(a.x, a.y, a.z, a.z);
            mesh.quads.emplace_back(b.x, b.y, b.z, b.z);
        } else {
            mesh.triangles.push_back(a);
            mesh.triangles.push_back(b);
        }
    }
}

Vec3f safe_normalize(const Vec3f& v, const Vec3f& fallback) {
    const float l = glm::length(v);
    return l > 1e-8f ? v / l : fallback;
}

}  // namespace

void tessellate_trunk(const TrunkGeometry& trunk, const TessellationOptions& o, Mesh& mesh) {
    const Vec3f axis = safe_normalize(trunk.p1 - trunk.p0, Vec3f(0, 0, 1));
    tube({trunk.p0, trunk.p1}, {axis, axis}, {trunk.r0, trunk.r1}, o, mesh);
}

void tessellate_branch(const BranchGeometry& br, const TessellationOptions& o, Mesh& mesh) {
    const int segments = std::max(1, o.segments_per_branch);
    const Vec3f chord = safe_normalize(br.p1 - br.p0, Vec3f(0, 0, 1));
    std::vector<Vec3f> centres, tangents;
    std::vector<float> radii;
    for (int i = 0; i <= segments; ++i) {
        const float t = static_cast<float>(i) / segments;
        centres.push_back(hermite_point(br.p0, br.m0, br.p1, br.m1, t));
        tangents.push_back(safe_normalize(hermite_tangent(br.p0, br.m0, br.p1, br.m1, t), chord));
        radii.push_back(br.r0 + (br.r1 - br.r0) * t);  // r(t) = r0 + (r1 - r0) t
    }
    tube(centres, tangents, radii, o, mesh);
}

LeafQuad leaf_quad(const LeafGeometry& leaf, const Camera& camera) {
    const Vec3f eye(camera.position);
    Vec3f w = safe_normalize(leaf.position - eye,
                             Vec3f(glm::normalize(camera.look_at - camera.position)));
    Vec3f up = Vec3f(camera.up);
    Vec3f right = glm::cross(w, up);
    right = safe_normalize(right, any_orthogonal(w));
    up = glm::cross(right, w);
    // The paper's rule: rotate about the view axis by angle = dot(view up, velocity).
    const float angle = glm::dot(Vec3f(camera.up), leaf.velocity);
    const float c = std::cos(angle), s = std::sin(angle);
    const Vec3f r = c * right + s * up;
    const Vec3f u = -s * right + c * up;
    const float h = 0.5f * leaf.size;
    LeafQuad q;
    q.corners[0] = leaf.position - h * r - h * u;
    q.corners[1] = leaf.position + h * r - h * u;
    q.corners[2] = leaf.position + h * r + h * u;
    q.corners[3] = leaf.position - h * r + h * u;
    return q;
}

}  // namespace iamatree::scene
