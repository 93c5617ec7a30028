// Leaf palettes: the path formulas, TOML loading with file:line errors, the lookup table.
#include "color/leaf_palette.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "color/gamut.h"
#include "core/error.h"
#include "support/test_support.h"

namespace iamatree::color {
namespace {

std::string write_file(const std::string& name, const std::string& text) {
    const auto path = test::temp_dir() / name;
    std::ofstream(path) << text;
    return path.string();
}

TEST(LeafPalette, DefaultFollowsThePaper) {
    const LeafPalette p = default_leaf_palette();
    // Hue from Extensiveness: 5R at 0 up the hue circle; value from Weight: brighter for more.
    const MunsellColor lo = leaf_munsell(p, 0.0, 0.0), hi = leaf_munsell(p, 1.0, 1.0);
    EXPECT_EQ(lo.hue100, p.hue_start);
    EXPECT_NEAR(hi.hue100, std::fmod(p.hue_start + p.hue_span, 100.0), 1e-12);
    EXPECT_EQ(lo.value, p.value_lo);
    EXPECT_EQ(hi.value, p.value_hi);
    EXPECT_LT(lo.value, hi.value);
    EXPECT_EQ(lo.chroma, p.chroma);
}

TEST(LeafPalette, MaterialsFileEqualsBuiltInDefault) {
    const LeafPalette file = load_leaf_palette(std::string(IAT_MATERIALS_DIR) + "/leaves.toml");
    const LeafPalette def = default_leaf_palette();
    EXPECT_EQ(file.name, def.name);
    EXPECT_EQ(file.hue_start, def.hue_start);
    EXPECT_EQ(file.hue_span, def.hue_span);
    EXPECT_EQ(file.value_lo, def.value_lo);
    EXPECT_EQ(file.value_hi, def.value_hi);
    EXPECT_EQ(file.value_direction, def.value_direction);
    EXPECT_EQ(file.chroma_mode, def.chroma_mode);
    EXPECT_EQ(file.chroma, def.chroma);
    for (double u = 0; u <= 1.0; u += 0.1)
        for (double w = 0; w <= 1.0; w += 0.1)
            EXPECT_EQ(leaf_albedo(file, u, w), leaf_albedo(def, u, w));
}

TEST(LeafPalette, VariantFilesLoad) {
    for (const char* f : {"leaves_elliptic.toml", "leaves_literal.toml"}) {
        const LeafPalette p = load_leaf_palette(std::string(IAT_MATERIALS_DIR) + "/" + f);
        EXPECT_FALSE(p.name.empty()) << f;
        EXPECT_TRUE(p.lut) << f;
    }
}

TEST(LeafPalette, TextDirectionReversesValue) {
    LeafPalette p = default_leaf_palette();
    p.value_direction = ValueDirection::Text;
    EXPECT_EQ(leaf_munsell(p, 0.3, 0.0).value, p.value_hi);
    EXPECT_EQ(leaf_munsell(p, 0.3, 1.0).value, p.value_lo);
    EXPECT_NEAR(leaf_munsell(p, 0.3, 0.25).value, p.value_hi - 0.25 * (p.value_hi - p.value_lo),
                1e-12);
}

TEST(LeafPalette, ControlsAreClamped) {
    const LeafPalette p = default_leaf_palette();
    EXPECT_EQ(leaf_albedo(p, -3.0, 7.0), leaf_albedo(p, 0.0, 1.0));
    EXPECT_EQ(leaf_albedo(p, std::nan(""), 0.5), leaf_albedo(p, 0.0, 0.5));
}

TEST(LeafPalette, EllipseChroma) {
    LeafPalette p = default_leaf_palette();
    p.chroma_mode = ChromaMode::Ellipse;
    p.ellipse_major = 10.0;
    p.ellipse_minor = 4.0;
    p.ellipse_major_hue = p.hue_start;  // at u = 0 the hue is on the major axis
    p.ellipse_value_height = 0.0;
    EXPECT_NEAR(leaf_munsell(p, 0.0, 0.5).chroma, 10.0, 1e-12);
    p.hue_span = 25.0;  // quarter turn: on the minor axis
    EXPECT_NEAR(leaf_munsell(p, 1.0, 0.5).chroma, 4.0, 1e-12);
    // Value term: chroma shrinks away from value_center like an ellipse in (chroma, value).
    p.ellipse_value_center = 5.5;
    p.ellipse_value_height = 5.0;
    const MunsellColor m = leaf_munsell(p, 0.0, 0.0);  // value_lo = 3 -> z = -0.5
    EXPECT_NEAR(m.chroma, 10.0 * std::sqrt(1.0 - 0.25), 1e-12);
}

TEST(LeafPalette, AlbedoInRangeContinuousAndLutAccurate) {
    for (const char* f : {"leaves.toml", "leaves_elliptic.toml", "leaves_literal.toml"}) {
        const LeafPalette p = load_leaf_palette(std::string(IAT_MATERIALS_DIR) + "/" + f);
        double worst = 0.0;
        Vec3 prev = leaf_albedo(p, 0.0, 0.37);
        for (int i = 0; i <= 2000; ++i) {
            const double u = i / 2000.0;
            // Deterministic scatter over the square for the accuracy check.
            const double w = std::fmod(i * 0.6180339887498949, 1.0);
            const Vec3 a = leaf_albedo(p, u, w), e = leaf_albedo_exact(p, u, w);
            for (int k = 0; k < 3; ++k) {
                EXPECT_GE(a[k], 0.0);
                EXPECT_LE(a[k], 1.0);
                worst = std::max(worst, std::abs(a[k] - e[k]));
            }
            const Vec3 c = leaf_albedo(p, u, 0.37);  // a line at fixed value: small steps
            EXPECT_LT(glm::length(c - prev), 0.02) << f << " u=" << u;
            prev = c;
        }
        EXPECT_LT(worst, 1e-3) << f;
    }
}

TEST(LeafPalette, TomlErrorsCarryFileAndLine) {
    const std::string bad_key =
        write_file("bad_key.toml", "name = \"x\"\n[hue]\nstart = 5\nsapn = 40\n");
    try {
        load_leaf_palette(bad_key);
        FAIL();
    } catch (const Error& e) {
        EXPECT_THAT(e.what(), ::testing::HasSubstr("bad_key.toml:4"));
        EXPECT_THAT(e.what(), ::testing::HasSubstr("sapn"));
    }
    const std::string bad_dir =
        write_file("bad_dir.toml", "[value]\nlow = 3\nhigh = 8\ndirection = \"up\"\n");
    try {
        load_leaf_palette(bad_dir);
        FAIL();
    } catch (const Error& e) {
        EXPECT_THAT(e.what(), ::testing::HasSubstr("bad_dir.toml:4"));
    }
    const std::string bad_hue = write_file("bad_hue.toml", "[hue]\nstart = \"5Q\"\n");
    try {
        load_leaf_palette(bad_hue);
        FAIL();
    } catch (const Error& e) {
        EXPECT_THAT(e.what(), ::testing::HasSubstr("bad_hue.toml:2"));
        EXPECT_THAT(e.what(), ::testing::HasSubstr("5Q"));
    }
    const std::string bad_range = write_file("bad_range.toml", "[value]\nlow = 3\nhigh = 12\n");
    EXPECT_THROW(load_leaf_palette(bad_range), Error);
    EXPECT_THROW(load_leaf_palette((test::temp_dir() / "missing.toml").string()), Error);
}

}  // namespace
}  // namespace iamatree::color
