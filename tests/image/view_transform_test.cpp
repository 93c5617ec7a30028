#include "image/view_transform.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/error.h"

namespace iamatree::image {
namespace {

TEST(ViewTransform, SrgbOetfMatchesTheStandard) {
    EXPECT_FLOAT_EQ(srgb_oetf(0.0f), 0.0f);
    EXPECT_NEAR(srgb_oetf(0.0031308f), 0.04045f, 1e-5f);
    EXPECT_NEAR(srgb_oetf(0.18f), 0.4613561f, 1e-5f);
    EXPECT_FLOAT_EQ(srgb_oetf(1.0f), 1.0f);
    EXPECT_FLOAT_EQ(srgb_oetf(4.0f), 1.0f);
}

TEST(ViewTransform, ExposureAndFilmicRollOff) {
    const ViewTransform srgb{ViewKind::Srgb, 1.0};
    EXPECT_NEAR(srgb.apply(Vec3f(0.09f)).g, srgb_oetf(0.18f), 1e-6f);
    const ViewTransform filmic{ViewKind::AcesNarkowicz, 0.0};
    // Monotonic, below 1 for bright values (no hard clip), mid-grey in a sensible range.
    float prev = -1.0f;
    for (float v : {0.0f, 0.05f, 0.18f, 0.5f, 1.0f, 2.0f, 8.0f}) {
        const float d = filmic.apply(Vec3f(v)).r;
        EXPECT_GT(d, prev);
        prev = d;
    }
    EXPECT_LT(filmic.apply(Vec3f(2.0f)).r, 0.99f);
    EXPECT_NEAR(filmic.apply(Vec3f(0.18f)).r, 0.46f, 0.08f);
    // Narkowicz's formula itself at x = 0.6 (v = 1): 0.6(1.506 + 0.03) / (0.6(1.458 + 0.59) +
    // 0.14) = 0.6957, then the sRGB OETF.
    EXPECT_NEAR(filmic.apply(Vec3f(1.0f)).r, srgb_oetf(0.92160f / 1.3688f), 1e-5f);
    EXPECT_EQ(filmic.apply(Vec3f(NAN)).r, 0.0f);
    EXPECT_EQ(enum_from_name<ViewKind>("srgb"), ViewKind::Srgb);
    // The curve is Narkowicz's ACES fit; its old private name "filmic" is a deprecated alias.
    EXPECT_EQ(enum_from_name<ViewKind>("aces-narkowicz"), ViewKind::AcesNarkowicz);
    EXPECT_EQ(enum_from_name<ViewKind>("filmic"), ViewKind::AcesNarkowicz);
    EXPECT_EQ(enum_name(ViewKind::AcesNarkowicz), "aces-narkowicz");
    EXPECT_EQ(enum_choices<ViewKind>(), (std::vector<std::string>{"aces-narkowicz", "srgb"}));
    EXPECT_THROW(parse_enum<ViewKind>("agx", "view transform"), Error);
}

}  // namespace
}  // namespace iamatree::image
