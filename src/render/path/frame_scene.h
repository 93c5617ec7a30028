#pragma once
// One frame's ray-traceable world, queried with ONE Embree call per ray (two queries — a static
// scene then a leaf scene — cost ~20 % more per frame):
//  - trunks and branches: one quad mesh (render/path/bark_mesh.h), re-created only when its
//    content hash changes, in the same quad BVH as the leaves;
//  - leaves: one quad geometry re-filled every frame from eye-facing quads (scene::leaf_quad),
//    the leaf outline cut out by an intersection/occlusion filter;
//  - performers (stick figures): round linear curves and sphere points, re-created every frame
//    (render/path/performer_shapes.h), hits reported as HitPart::Bark with their own material;
//  - motion blur (FrameGeometry::motion_blurred): the bark gets one vertex buffer per
//    FrameGeometry::tree_steps instant, the leaf quads two (shutter open and close, moved by
//    their velocity); rays carry their instant (RTCRay::time). Performers and ground are still;
//  - the ground: an analytic square in z = height, tested before Embree and clipping its ray
//    (as a quad in the BVH its huge box overlapped every other primitive).
// Embree keeps one BVH per primitive type inside the scene (the quads: bark and leaves; the
// performers' curves and points apart) and rebuilds them on every commit; one scene traces ~20 %
// faster than two (docs/PERFORMANCE.md). RTC_SCENE_FLAG_DYNAMIC (per-geometry BVHs) measured the
// same.
#include <embree3/rtcore.h>

#include <cstdint>
#include <optional>
#include <vector>

#include "core/math.h"
#include "image/image_reader.h"
#include "render/path/bark_mesh.h"
#include "scene/frame_geometry.h"
#include "scene/scene.h"

namespace iamatree::render {

class Device;

enum class HitPart : std::uint8_t { None, Ground, Bark, Leaf };

struct Hit {
    HitPart part = HitPart::None;
    float t = 0.0f;
    Vec3f ng{0.0f};      // unit geometric normal (not yet flipped towards the ray)
    Vec3f ns{0.0f};      // unit shading normal, on ng's side: the bark's smooth normal, else ng
    int material = 0;    // index into the renderer's material table
    Vec3f albedo{0.0f};  // leaves: per-leaf albedo; others: unused
};

// Material indices the scene resolves for each part (filled by the renderer).
struct PartMaterials {
    int ground = 0;
    std::vector<int> bark;       // per tree
    std::vector<int> leaf;       // per tree
    std::vector<int> leaf_mask;  // per tree: index into masks, -1 = analytic outline
    std::vector<float>
        leaf_opacity;            // per tree: geometry_opacity of the leaf material (1 if absent)
    std::vector<int> performer;  // per [[performer]] (+1 default): bones and joints
};

// Leaf outline in quad coordinates x ∈ [-1,1] (across), y ∈ [-1,1] (stem -> tip):
// inside iff |x| <= 3.4 s(1-s)(1.2 - 0.4s), s = (y+1)/2 (widest a little below the middle).
bool analytic_leaf_inside(float x, float y);

// Leaf BVH build quality: MEDIUM (binned SAH) traces clearly faster than LOW (Morton) and still
// builds 10k leaves in a few ms (docs/PERFORMANCE.md).
inline constexpr RTCBuildQuality kLeafBuildQuality = RTC_BUILD_QUALITY_MEDIUM;
// Without an explicit quality (the renderer's case), the scene's quad BVH (bark + leaves) is
// built at HIGH (spatial splits) while it has at most this many quads: on the anchor frame HIGH
// traces ~11 % faster for ~8 ms more build, and gives the same hits bit for bit; beyond it the
// build would dominate, so kLeafBuildQuality. An explicit quality is used as given (benchmarks).
inline constexpr std::size_t kHighQualityMaxQuads = 100000;

class FrameScene {
public:
    // The part of a leaf quad's uv square [0,1]² that the outline can cover: the Embree quad is
    // cropped to it, so fewer rays hit a leaf's quad only to be rejected by the filter (a mask
    // covering 35 % of its square had 65 % of its hits rejected).
    using UvRect = image::UvRect;
    struct LeafMask {
        int width = 0, height = 0;
        std::vector<std::uint8_t> inside;  // row 0 = leaf tip
        UvRect bounds;                     // of the inside texels
    };
    FrameScene(const Device& device, const std::vector<image::FloatImage>& masks,
               std::optional<RTCBuildQuality> quality = std::nullopt);
    ~FrameScene();
    FrameScene(const FrameScene&) = delete;
    FrameScene& operator=(const FrameScene&) = delete;

    // build_ms: curve geometry (when re-created) + leaf quads + the scene commit.
    struct BuildTimes {
        double build_ms = 0.0;
        bool static_rebuilt = false;
    };
    // Ground: z = ground_height, half-extent ground_size (disabled when ground_size <= 0).
    BuildTimes update(const scene::FrameGeometry& geometry, const scene::Camera& camera,
                      const PartMaterials& materials, float ground_height, float ground_size);

    // time: the ray's instant in the shutter interval (0 = open, 1 = close; motion blur).
    bool intersect(const Vec3f& org, const Vec3f& dir, float tfar, Hit& hit,
                   float time = 0.0f) const;
    // Up to kPacket coherent rays (a pixel's camera rays) as one Embree packet query: the same
    // hits as intersect() ray by ray, traversed together. found[i] as intersect()'s result.
    static constexpr int kPacket = 8;
    // time: one instant per ray, or nullptr = all at 0.
    void intersect_packet(const Vec3f* org, const Vec3f* dir, int count, Hit* hits, bool* found,
                          const float* time = nullptr) const;
    bool occluded(const Vec3f& org, const Vec3f& dir, float tfar, float time = 0.0f) const;

    struct LeafRecord {
        Vec3f albedo;
        int material;
        int mask;       // -1 = analytic
        float opacity;  // geometry_opacity: a hit inside the outline is kept with this probability
    };
    // Public for the filter callback.
    struct FilterData {
        const LeafRecord* leaves = nullptr;
        const LeafMask* masks = nullptr;
        const UvRect* crops = nullptr;  // [0]: analytic outline, [1 + i]: masks[i]
    };

private:
    void build_static(const scene::FrameGeometry& geometry, const PartMaterials& materials);
    void build_leaves(const scene::FrameGeometry& geometry, const scene::Camera& camera,
                      const PartMaterials& materials);
    // The leaf quad geometry with `steps` time steps (1 = still, 2 = moving over the shutter).
    void ensure_leaf_geometry(unsigned steps);
    void build_performers(const scene::FrameGeometry& geometry, const PartMaterials& materials);
    bool any_attached() const {
        return m_leaf_attached || m_bark_attached || m_bone_attached || m_joint_attached;
    }

    bool ground_hit(const Vec3f& org, const Vec3f& dir, float tfar, float& t) const;
    float ground_first(const Vec3f& org, const Vec3f& dir, float tfar, Hit& hit) const;
    // u, v: Embree's hit coordinates; time: the ray's instant (the bark's normal moves with it).
    bool embree_hit(unsigned geom_id, unsigned prim_id, float t, const Vec3f& ng, float u, float v,
                    float time, Hit& hit) const;

    const Device& m_device;
    RTCScene m_scene = nullptr;
    RTCGeometry m_leaf_geom = nullptr;
    bool m_leaf_attached = false, m_bark_attached = false;
    std::size_t m_leaf_capacity = 0;
    std::uint64_t m_static_hash = 0;
    bool m_has_static = false;
    float m_ground_height = 0.0f, m_ground_half = 0.0f;  // half-extent 0 = no ground
    int m_ground_material = 0;
    BarkMesh m_bark;  // trunks and branches (quad primID -> material, smooth normals)
    bool m_bone_attached = false, m_joint_attached = false;
    std::vector<int> m_bone_material, m_joint_material;  // performer primID -> material
    std::vector<LeafRecord> m_leaf_records;
    unsigned m_leaf_steps = 0;                                  // time steps of m_leaf_geom
    std::vector<float> m_leaf_vertices, m_leaf_vertices_close;  // close: motion blur only
    std::vector<unsigned> m_leaf_indices;
    std::vector<LeafMask> m_masks;
    std::vector<UvRect> m_crops;
    std::optional<RTCBuildQuality> m_quality;  // nullopt: the automatic rule above
    RTCBuildQuality m_leaf_quality;            // the geometries': m_quality or kLeafBuildQuality
    FilterData m_filter_data;
};

}  // namespace iamatree::render
