#pragma once
// What a still of a tree shows, as numbers: the quantities the paper's Figures 11–13 contrast
// (docs/VALIDATION.md "The paper's figures"). Computed from the simulated state of one tree at
// one output frame, so a figure can print them beside the picture and a whole animation can say
// in how many frames a contrast holds.
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "core/enum_names.h"
#include "pipeline/scene_animation.h"
#include "sim/frame_state.h"

namespace iamatree::pipeline {

enum class LookQuantity {
    TipSpread,      // mean distance of the 3 branch tips from their centroid [m] (expansion)
    TipSpeed,       // mean speed of the 3 tips [m/s] (how freely the branches move)
    SpringFactor,   // f of ks = kd = 1e-3 f in effect (lower = freer, the paper's "fluidity")
    BranchM1z,      // mean |m1.z| of the branch splines (curvature)
    LeafHueSpread,  // circular standard deviation of the live leaves' CIELAB hue angle [deg]
    LeafLightness,  // CIE L* of the live leaves' mean albedo luminance Y (brightness)
};
inline constexpr EnumName<LookQuantity> kLookQuantityNames[] = {
    {LookQuantity::TipSpread, "tip_spread"},
    {LookQuantity::TipSpeed, "tip_speed"},
    {LookQuantity::SpringFactor, "spring_factor"},
    {LookQuantity::BranchM1z, "branch_m1z"},
    {LookQuantity::LeafHueSpread, "leaf_hue_spread"},
    {LookQuantity::LeafLightness, "leaf_lightness"}};
constexpr std::span<const EnumName<LookQuantity>> enum_names(LookQuantity) {
    return kLookQuantityNames;
}

// The unit printed after a value ("m", "m/s", "deg", "" for a ratio).
std::string look_unit(LookQuantity q);

// Leaf quantities need this many live leaves; with fewer they are undefined.
inline constexpr std::size_t kMinLeavesForLook = 5;

// The quantity for one tree's state; none when it is undefined (a leaf quantity with fewer than
// kMinLeavesForLook live leaves). Leaf albedos must be filled (SceneAnimation does).
std::optional<double> look_value(const sim::TreeState& tree, LookQuantity q);

// Over every frame where both are defined: the share in which tree `larger`'s value exceeds
// tree `smaller`'s, the mean of the difference (larger − smaller: how far apart they look, e.g.
// in L* for leaf_lightness), and how many frames were counted.
struct ContrastShare {
    double fraction = 0.0;
    double mean_difference = 0.0;
    int frames = 0;
};
ContrastShare contrast_share(const SceneAnimation& animation, int larger, int smaller,
                             LookQuantity q);

}  // namespace iamatree::pipeline
