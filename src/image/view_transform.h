#pragma once
// Scene-linear Rec.709 -> display sRGB for the PNG/TIFF beside each EXR (the EXR itself is never
// display-transformed). Every view first scales by 2^exposure_ev.
//   srgb:           clamp to [0,1], then the sRGB OETF (IEC 61966-2-1):
//                   v <= 0.0031308 ? 12.92 v : 1.055 v^(1/2.4) - 0.055
//   aces-narkowicz: Krzysztof Narkowicz's 2015 curve fit of the ACES RRT+ODT ("ACES Filmic Tone
//                   Mapping Curve"), per channel, on 0.6·v as in his post (so mid-grey 0.18 maps
//                   near the sRGB view's value): f(x) = x(2.51x + 0.03) / (x(2.43x + 0.59) +
//                   0.14), clamped to [0,1], then the sRGB OETF. Highlights roll off instead of
//                   clipping. It is not Blender's Filmic nor AgX; its old name "filmic" is still
//                   accepted (with a deprecation warning, scene/scene_file.cpp).
//   OCIO:           render.view = "ocio:VIEW" — a view of an OpenColorIO config's default display
//                   (image/ocio_view.h), from the config's scene_linear role.
#include <memory>
#include <span>
#include <string>

#include "core/enum_names.h"
#include "core/math.h"

namespace iamatree::image {

enum class ViewKind { Srgb, AcesNarkowicz };
inline constexpr EnumName<ViewKind> kViewKindNames[] = {
    {ViewKind::AcesNarkowicz, "aces-narkowicz"},
    {ViewKind::Srgb, "srgb"},
    {ViewKind::AcesNarkowicz, "filmic", kAlias}};  // deprecated: the curve's old private name
constexpr std::span<const EnumName<ViewKind>> enum_names(ViewKind) { return kViewKindNames; }

// The deprecated name of the built-in curve, for the warning readers print when it is used.
inline constexpr std::string_view kDeprecatedViewName = "filmic";

class OcioView;  // an OpenColorIO display/view processor (image/ocio_view.h)

struct ViewTransform {
    ViewKind kind = ViewKind::AcesNarkowicz;
    double exposure_ev = 0.0;
    std::shared_ptr<const OcioView> ocio;  // set: this OCIO view replaces `kind`
    // Linear RGB -> display-encoded RGB in [0,1].
    Vec3f apply(const Vec3f& linear) const;
    std::string describe() const;  // for image metadata, e.g. "sRGB OETF, exposure +0.00 EV"
};

float srgb_oetf(float v);

}  // namespace iamatree::image
