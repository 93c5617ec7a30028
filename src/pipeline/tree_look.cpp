#include "pipeline/tree_look.h"

#include <algorithm>
#include <cmath>

#include "color/cie.h"
#include "core/math.h"

namespace iamatree::pipeline {

std::string look_unit(LookQuantity q) {
    switch (q) {
        case LookQuantity::TipSpread:
            return "m";
        case LookQuantity::TipSpeed:
            return "m/s";
        case LookQuantity::LeafHueSpread:
            return "deg";
        case LookQuantity::SpringFactor:
        case LookQuantity::BranchM1z:
        case LookQuantity::LeafLightness:
            break;
    }
    return "";
}

namespace {

Vec3 tip(const sim::TreeState& t, int b) { return t.particles[sim::kTip0 + b]; }

double tip_spread(const sim::TreeState& t) {
    Vec3 c(0.0);
    for (int b = 0; b < sim::kBranchCount; ++b) c += tip(t, b);
    c /= static_cast<double>(sim::kBranchCount);
    double sum = 0.0;
    for (int b = 0; b < sim::kBranchCount; ++b) sum += glm::length(tip(t, b) - c);
    return sum / sim::kBranchCount;
}

double tip_speed(const sim::TreeState& t) {
    double sum = 0.0;
    for (int b = 0; b < sim::kBranchCount; ++b) sum += glm::length(t.velocities[sim::kTip0 + b]);
    return sum / sim::kBranchCount;
}

double mean_abs_m1z(const sim::TreeState& t) {
    double sum = 0.0;
    for (const sim::SplineState& s : t.splines) sum += std::abs(s.m1.z);
    return sum / static_cast<double>(t.splines.size());
}

Vec3 lab_of(const Vec3f& albedo) {
    return color::xyz_to_lab(color::linear_srgb_to_xyz(Vec3(albedo)), color::kWhiteD65);
}

// Circular standard deviation sqrt(-2 ln R) of the hue angles (R = length of the mean unit
// vector), in degrees: 0 for one hue, growing without bound as hues spread round the circle.
double hue_spread_deg(const std::vector<sim::LeafState>& leaves) {
    double c = 0.0, s = 0.0;
    for (const sim::LeafState& l : leaves) {
        const Vec3 lab = lab_of(l.albedo);
        const double h = std::atan2(lab.z, lab.y);
        c += std::cos(h);
        s += std::sin(h);
    }
    const double r = std::hypot(c, s) / static_cast<double>(leaves.size());
    return std::sqrt(-2.0 * std::log(std::max(r, 1e-12))) * 180.0 / kPi;
}

double lightness(const std::vector<sim::LeafState>& leaves) {
    double y = 0.0;
    for (const sim::LeafState& l : leaves) y += color::linear_srgb_to_xyz(Vec3(l.albedo)).y;
    y /= static_cast<double>(leaves.size());
    return color::xyz_to_lab(Vec3(y * color::kWhiteD65.x, y, y * color::kWhiteD65.z),
                             color::kWhiteD65)
        .x;
}

}  // namespace

std::optional<double> look_value(const sim::TreeState& t, LookQuantity q) {
    switch (q) {
        case LookQuantity::TipSpread:
            return tip_spread(t);
        case LookQuantity::TipSpeed:
            return tip_speed(t);
        case LookQuantity::SpringFactor:
            return t.controls.spring_factor;
        case LookQuantity::BranchM1z:
            return mean_abs_m1z(t);
        case LookQuantity::LeafHueSpread:
        case LookQuantity::LeafLightness:
            break;
    }
    if (t.leaves.size() < kMinLeavesForLook) return std::nullopt;
    return q == LookQuantity::LeafHueSpread ? hue_spread_deg(t.leaves) : lightness(t.leaves);
}

ContrastShare contrast_share(const SceneAnimation& animation, int larger, int smaller,
                             LookQuantity q) {
    int counted = 0, held = 0;
    double difference = 0.0;
    for (int k = 0; k < animation.frame_count(); ++k) {
        const sim::FrameState& f = animation.state(k);
        const auto a = look_value(f.trees.at(static_cast<std::size_t>(larger)), q);
        const auto b = look_value(f.trees.at(static_cast<std::size_t>(smaller)), q);
        if (!a || !b) continue;
        ++counted;
        difference += *a - *b;
        if (*a > *b) ++held;
    }
    if (counted == 0) return {};
    return {static_cast<double>(held) / counted, difference / counted, counted};
}

}  // namespace iamatree::pipeline
