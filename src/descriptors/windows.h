#pragma once
// Sliding-window conventions (docs/DESCRIPTORS.md spec §0.4). T = window length in frames.
//   trailing: W_T(k) = { k-T+1, …, k }
//   centred:  W_T(k) = { k-⌊T/2⌋, …, k+⌈T/2⌉-1 }
// Both are clipped to the frames where the quantity is valid ([kmin, kmax]), so a window shrinks
// at the sequence ends and is never padded (T = 1 is the instantaneous value).
#include <span>
#include <vector>

#include "core/enum_names.h"

namespace iamatree::descriptors {

enum class WindowAlign { Trailing, Centred };
inline constexpr EnumName<WindowAlign> kWindowAlignNames[] = {
    {WindowAlign::Trailing, "trailing"},
    {WindowAlign::Centred, "centred"},
    {WindowAlign::Centred, "centered", kAlias}};
constexpr std::span<const EnumName<WindowAlign>> enum_names(WindowAlign) {
    return kWindowAlignNames;
}

struct FrameRange {
    int lo = 0, hi = 0;  // inclusive
    int size() const { return hi - lo + 1; }
};
FrameRange window_range(int k, int T, WindowAlign align, int kmin, int kmax);

// Scratch buffers reused across calls so the window loops allocate nothing after the first use.
struct WindowScratch {
    std::vector<double> prefix;
    std::vector<int> nan_prefix;
};

// out[k] = mean of per_frame over W_T(k) ∩ [kmin, kmax]; NaN if any member is NaN.
void windowed_mean(const std::vector<double>& per_frame, int T, WindowAlign align, int kmin,
                   int kmax, WindowScratch& scratch, std::vector<double>& out);
// out[k] = max of per_frame over W_T(k) ∩ [kmin, kmax]; NaN if any member is NaN.
void windowed_max(const std::vector<double>& per_frame, int T, WindowAlign align, int kmin,
                  int kmax, std::vector<double>& out);

}  // namespace iamatree::descriptors
