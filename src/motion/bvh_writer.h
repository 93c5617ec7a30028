#pragma once
// Writes a joint hierarchy and its channel values as BVH text (HIERARCHY + MOTION), the format
// every mocap tool reads. Used by the demo performer (`iamatree synth`); generic otherwise.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/math.h"

namespace iamatree::motion {

enum class BvhChannel { Xposition, Yposition, Zposition, Xrotation, Yrotation, Zrotation };

struct BvhJointDef {
    std::string name;
    int parent = -1;   // index of the parent joint; -1 for the ROOT
    Vec3 offset{0.0};  // from the parent joint, in the file's units
    std::vector<BvhChannel> channels;
    std::optional<Vec3> end_site;  // End Site OFFSET, for leaf joints that have one
};

struct BvhDocument {
    // Depth-first pre-order (a parent before its children, each subtree contiguous), exactly one
    // ROOT at index 0. The MOTION columns follow this order, each joint's channels as listed.
    std::vector<BvhJointDef> joints;
    double frame_time_s = 0.0;
    int frame_count = 0;
    std::vector<double> values;  // frame-major: frame_count × channel_count()

    int channel_count() const;
};

// BVH text; channel values in fixed notation with `decimals` digits after the point (so the
// output is locale-independent and byte-identical for identical input; "-0" is printed "0").
// Throws an internal error if the document is inconsistent (order, sizes, non-finite values).
std::string format_bvh(const BvhDocument& doc, int decimals = 4);

// format_bvh written atomically (never a half-written file).
void write_bvh(const std::filesystem::path& path, const BvhDocument& doc, int decimals = 4);

}  // namespace iamatree::motion
