#include "render/path/performer_shapes.h"

#include <algorithm>

#include "core/math.h"

namespace iamatree::render {

PerformerShapes build_performer_shapes(RTCDevice device, const scene::FrameGeometry& geometry,
                                       const std::vector<int>& materials) {
    PerformerShapes out;
    std::vector<Vec4f> bone_vertices, joint_vertices;
    std::vector<unsigned> bone_index;
    for (std::size_t i = 0; i < geometry.performers.size(); ++i) {
        const int material = materials.empty() ? 0 : materials[std::min(i, materials.size() - 1)];
        const scene::PerformerGeometry& p = geometry.performers[i];
        for (const scene::BoneGeometry& b : p.bones) {
            if (!(glm::length(b.p1 - b.p0) > 1e-6f)) continue;  // no axis: the joints cover it
            // Each bone its own segment (indices 2k, 2k+1 are never consecutive across bones,
            // so Embree caps every segment with its end spheres).
            bone_index.push_back(static_cast<unsigned>(bone_vertices.size()));
            bone_vertices.emplace_back(b.p0, b.radius);
            bone_vertices.emplace_back(b.p1, b.radius);
            out.bone_material.push_back(material);
        }
        for (const scene::JointGeometry& j : p.joints) {
            if (!(j.radius > 0.0f)) continue;
            joint_vertices.emplace_back(j.centre, j.radius);
            out.joint_material.push_back(material);
        }
    }
    if (!bone_index.empty()) {
        out.bones = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_ROUND_LINEAR_CURVE);
        auto* v = static_cast<Vec4f*>(rtcSetNewGeometryBuffer(out.bones, RTC_BUFFER_TYPE_VERTEX, 0,
                                                              RTC_FORMAT_FLOAT4, sizeof(Vec4f),
                                                              bone_vertices.size()));
        std::copy(bone_vertices.begin(), bone_vertices.end(), v);
        auto* idx = static_cast<unsigned*>(
            rtcSetNewGeometryBuffer(out.bones, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT,
                                    sizeof(unsigned), bone_index.size()));
        std::copy(bone_index.begin(), bone_index.end(), idx);
        rtcCommitGeometry(out.bones);
    }
    if (!joint_vertices.empty()) {
        out.joints = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_SPHERE_POINT);
        auto* v = static_cast<Vec4f*>(rtcSetNewGeometryBuffer(out.joints, RTC_BUFFER_TYPE_VERTEX, 0,
                                                              RTC_FORMAT_FLOAT4, sizeof(Vec4f),
                                                              joint_vertices.size()));
        std::copy(joint_vertices.begin(), joint_vertices.end(), v);
        rtcCommitGeometry(out.joints);
    }
    return out;
}

}  // namespace iamatree::render
