#pragma once
// Central finite differences of joint positions (docs/DESCRIPTORS.md spec §0.2), computed once per
// analysis so every descriptor reads the same v, a, j arrays.
//   v(k) = (x(k+1) - x(k-1)) / (2Δt)                               valid k ∈ [1, N-2]
//   a(k) = (x(k+1) - 2x(k) + x(k-1)) / Δt²                         valid k ∈ [1, N-2]
//   j(k) = (x(k+2) - 2x(k+1) + 2x(k-1) - x(k-2)) / (2Δt³)         valid k ∈ [2, N-3]
// The 1–2 frames at each end get the nearest valid value (no wrapping). NaN positions
// propagate to every derivative whose stencil touches them.
#include <cstddef>
#include <vector>

#include "core/math.h"

namespace iamatree::descriptors {

// Frame-major positions (data[frame * points + point]), not owned.
struct SeriesView {
    const Vec3* data = nullptr;
    int frames = 0;
    int points = 0;
    const Vec3& at(int frame, int point) const {
        return data[static_cast<std::size_t>(frame) * points + point];
    }
};

struct Kinematics {
    int frames = 0, points = 0;
    double dt = 0.0;
    std::vector<Vec3> v, a, j;  // same layout as the positions
    // First/last frame where each derivative is valid (not an end copy).
    int va_min() const { return 1; }
    int va_max() const { return frames - 2; }
    int j_min() const { return 2; }
    int j_max() const { return frames - 3; }
    const Vec3& vel(int k, int i) const { return v[static_cast<std::size_t>(k) * points + i]; }
    const Vec3& acc(int k, int i) const { return a[static_cast<std::size_t>(k) * points + i]; }
    const Vec3& jerk(int k, int i) const { return j[static_cast<std::size_t>(k) * points + i]; }
};

inline constexpr int kMinAnalysisFrames = 5;  // jerk needs a 5-frame stencil

// Fills `out` (resizing its arrays once). Requires x.frames >= kMinAnalysisFrames.
void central_differences(const SeriesView& x, double dt, Kinematics& out);

}  // namespace iamatree::descriptors
