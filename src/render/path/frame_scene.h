#pragma once
// One frame's Embree scenes: a "static" BVH (ground, trunks, branches) rebuilt only when its
// content hash changes, and a leaf BVH rebuilt every frame (RTC_BUILD_QUALITY_LOW) from
// eye-facing quads (scene::leaf_quad) whose leaf outline is cut out by an intersection/occlusion filter.
// Rays query both BVHs (the leaf query is clipped at the static hit).
#include <embree3/rtcore.h>

#include <cstdint>
#include <vector>

#include "core/math.h"
#include "image/image_reader.h"
#include "scene/frame_geometry.h"
#include "scene/scene.h"

namespace iamatree::render {

class Device;

enum class HitPart : std::uint8_t { None, Ground, Bark, Leaf };

struct Hit {
    HitPart part = HitPart::None;
    float t = 0.0f;
    Vec3f ng{0.0f};       // unit geometric normal (not yet flipped towards the ray)
    int material = 0;     // index into the renderer's material table
    Vec3f albedo{0.0f};   // leaves: per-leaf albedo; others: unused
};

// Material indices the scene resolves for each part (filled by the renderer).
struct PartMaterials {
    int ground = 0;
    std::vector<int> bark;  // per tree
    std::vector<int> leaf;  // per tree
    std::vector<int> leaf_mask;  // per tree: index into masks, -1 = analytic outline
};

// Leaf outline in quad coordinates x ∈ [-1,1] (across), y ∈ [-1,1] (stem -> tip):
// inside iff |x| <= 3.4 s(1-s)(1.2 - 0.4s), s = (y+1)/2 (widest a little below the middle).
bool analytic_leaf_inside(float x, float y);

// Number of Bézier segments each Hermite branch is split into (one long segment traces ~3× slower).
inline constexpr int kBranchSegments = 4;
// Leaf BVH build quality: MEDIUM (binned SAH) traces clearly faster than LOW (Morton) and still
// builds 10k leaves in a few ms (docs/PERFORMANCE.md).
inline constexpr RTCBuildQuality kLeafBuildQuality = RTC_BUILD_QUALITY_MEDIUM;

class FrameScene {
public:
    struct LeafMask {
        int width = 0, height = 0;
        std::vector<std::uint8_t> inside;  // row 0 = leaf tip
    };
    FrameScene(const Device& device, const std::vector<image::FloatImage>& masks,
               RTCBuildQuality leaf_quality = kLeafBuildQuality);
    ~FrameScene();
    FrameScene(const FrameScene&) = delete;
    FrameScene& operator=(const FrameScene&) = delete;

    struct BuildTimes { double static_ms = 0.0, leaves_ms = 0.0; bool static_rebuilt = false; };
    // Ground: z = ground_height, half-extent ground_size (disabled when ground_size <= 0).
    BuildTimes update(const scene::FrameGeometry& geometry, const scene::Camera& camera, const PartMaterials& materials,
                      float ground_height, float ground_size);

    bool intersect(const Vec3f& org, const Vec3f& dir, float tfar, Hit& hit) const;
    bool occluded(const Vec3f& org, const Vec3f& dir, float tfar) const;

    struct LeafRecord {
        Vec3f albedo;
        int material;
        int mask;  // -1 = analytic
    };
    // Public for the filter callback.
    struct FilterData {
        const LeafRecord* leaves = nullptr;
        const LeafMask* masks = nullptr;
    };

private:
    void build_static(const scene::FrameGeometry& geometry, const PartMaterials& materials, float gh, float gs);
    void build_leaves(const scene::FrameGeometry& geometry, const scene::Camera& camera, const PartMaterials& materials);

    const Device& m_device;
    RTCScene m_static = nullptr;
    RTCScene m_leaves = nullptr;
    RTCGeometry m_leaf_geom = nullptr;
    std::size_t m_leaf_capacity = 0;
    std::size_t m_leaf_count = 0;
    std::uint64_t m_static_hash = 0;
    bool m_has_static = false;
    unsigned m_ground_id = RTC_INVALID_GEOMETRY_ID, m_curve_id = RTC_INVALID_GEOMETRY_ID;
    int m_ground_material = 0;
    std::vector<int> m_segment_material;  // curve primID -> material
    std::vector<LeafRecord> m_leaf_records;
    std::vector<float> m_leaf_vertices;
    std::vector<unsigned> m_leaf_indices;
    std::vector<LeafMask> m_masks;
    RTCBuildQuality m_leaf_quality;
    FilterData m_filter_data;
};

}  // namespace iamatree::render
