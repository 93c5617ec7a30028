#pragma once
// Scene-linear Rec.709 -> display sRGB for the PNG beside each EXR (the EXR itself is never
// display-transformed). Both views first scale by 2^exposure_ev.
//   srgb:   clamp to [0,1], then the sRGB OETF (IEC 61966-2-1):
//           v <= 0.0031308 ? 12.92 v : 1.055 v^(1/2.4) - 0.055
//   filmic: Narkowicz's fit of the ACES RRT+ODT per channel on 0.6·v (so mid-grey 0.18 maps
//           near the sRGB view's value): f(x) = x(2.51x + 0.03) / (x(2.43x + 0.59) + 0.14),
//           clamped to [0,1], then the sRGB OETF. Highlights roll off instead of clipping.
#include <span>
#include <string>

#include "core/enum_names.h"
#include "core/math.h"

namespace iamatree::image {

enum class ViewKind { Srgb, Filmic };
inline constexpr EnumName<ViewKind> kViewKindNames[] = {{ViewKind::Filmic, "filmic"},
                                                        {ViewKind::Srgb, "srgb"}};
constexpr std::span<const EnumName<ViewKind>> enum_names(ViewKind) { return kViewKindNames; }

struct ViewTransform {
    ViewKind kind = ViewKind::Filmic;
    double exposure_ev = 0.0;
    // Linear RGB -> display-encoded RGB in [0,1].
    Vec3f apply(const Vec3f& linear) const;
    std::string describe() const;  // for PNG metadata, e.g. "filmic (ACES fit), exposure +0.0 EV"
};

float srgb_oetf(float v);

}  // namespace iamatree::image
