// `iamatree render` figure options end to end: TIFF and 16-bit output, --dpi, --size, --crop,
// --film transparent, OCIO views and their errors (docs/CLI.md "Figure output").
#include <gtest/gtest.h>

#include <filesystem>

#include "core/atomic_file.h"
#include "support/test_support.h"

namespace fs = std::filesystem;

namespace iamatree {
namespace {

// Ground and sky only (the shadow catcher has nothing to catch: alpha 0 everywhere).
const char* kScene = R"(
[camera]
position = [0, -3, 1]
look_at = [0, 0, 0.5]
fov_deg = 40
[render]
width = 32
height = 24
spp = 2
)";

// Width and height from a PNG's IHDR (big-endian at bytes 16 and 20) and its colour type.
struct PngInfo {
    unsigned width = 0, height = 0, bit_depth = 0, colour_type = 0;
};
PngInfo png_info(const fs::path& p) {
    const std::string b = read_file(p);
    auto be32 = [&](std::size_t at) {
        unsigned v = 0;
        for (int k = 0; k < 4; ++k) v = (v << 8) | static_cast<unsigned char>(b.at(at + k));
        return v;
    };
    return {be32(16), be32(20), static_cast<unsigned char>(b.at(24)),
            static_cast<unsigned char>(b.at(25))};
}

TEST(FigureCli, TiffSixteenBitSizeAndCrop) {
    const fs::path dir = test::temp_dir();
    const fs::path scene = test::write_text(dir / "s.toml", kScene);
    auto r = test::run_cli({"render", scene.string(), "-o", (dir / "a.tif").string(), "--depth",
                            "16", "--dpi", "300"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(read_file(dir / "a.tif").substr(0, 4), std::string("II*\0", 4));
    EXPECT_FALSE(fs::exists(dir / "a.exr"));  // a display-image pattern writes no EXR

    // 1 in × 0.5 in at 40 dpi = 40 × 20 pixels; RGB 16-bit PNG (colour type 2).
    r = test::run_cli({"render", scene.string(), "-o", (dir / "b.png").string(), "--size",
                       "1inx0.5in", "--dpi", "40", "--depth", "16"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    PngInfo p = png_info(dir / "b.png");
    EXPECT_EQ(p.width, 40u);
    EXPECT_EQ(p.height, 20u);
    EXPECT_EQ(p.bit_depth, 16u);
    EXPECT_EQ(p.colour_type, 2u);

    // The right half, bottom half of 32×24: 16×12 pixels; transparent film -> RGBA (type 6).
    r = test::run_cli({"render", scene.string(), "-o", (dir / "c.exr").string(), "--crop",
                       "0.5,1,0.5,1", "--film", "transparent"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    p = png_info(dir / "c.png");
    EXPECT_EQ(p.width, 16u);
    EXPECT_EQ(p.height, 12u);
    EXPECT_EQ(p.colour_type, 6u);
}

TEST(FigureCli, BadFigureOptionsExitTwo) {
    const fs::path dir = test::temp_dir();
    const fs::path scene = test::write_text(dir / "s.toml", kScene);
    auto r = test::run_cli({"render", scene.string(), "-o", (dir / "a.jpg").string()});
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find(".png, .tif, .tiff"), std::string::npos) << r.err;
    r = test::run_cli({"render", scene.string(), "--size", "3.5inx2in"});
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find("needs --dpi"), std::string::npos) << r.err;
    r = test::run_cli(
        {"render", scene.string(), "--size", "3.5inx2in", "--dpi", "10", "--res", "10x10"});
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find("--size and --res"), std::string::npos) << r.err;
    r = test::run_cli({"render", scene.string(), "--size", "3.5furlongsx2in", "--dpi", "10"});
    EXPECT_EQ(r.exit_code, 2);
    r = test::run_cli({"render", scene.string(), "--crop", "0.5,0.2,0,1"});
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find("x0 < x1"), std::string::npos) << r.err;
    r = test::run_cli({"render", scene.string(), "--crop", "0,1,0"});
    EXPECT_EQ(r.exit_code, 2);
    r = test::run_cli({"render", scene.string(), "--film", "transparent", "--renderer", "raster"});
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find("path renderer"), std::string::npos) << r.err;
}

TEST(FigureCli, OcioViewsAndTheDeprecatedCurveName) {
    const fs::path dir = test::temp_dir();
    const fs::path scene = test::write_text(dir / "s.toml", kScene);
    const std::string config = (test::source_dir() / "tests/data/ocio/config.ocio").string();
    auto r = test::run_cli({"render", scene.string(), "-o", (dir / "o.png").string(), "-D",
                            "render.view=\"ocio:Standard\"", "-D",
                            "render.ocio_config=\"" + config + "\""});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(read_file(dir / "o.png").find("ocio:Standard (display sRGB"), std::string::npos);
    r = test::run_cli({"render", scene.string(), "-D", "render.view=\"ocio:AgX\"", "-D",
                       "render.ocio_config=\"" + config + "\""});
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find("has views: Standard, Gamma 2"), std::string::npos) << r.err;
    r = test::run_cli({"render", scene.string(), "-D", "render.view=\"ocio:AgX\"", "-D",
                       "render.ocio_config=\"" + (dir / "none.ocio").string() + "\""});
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find("OCIO config not found"), std::string::npos) << r.err;
    r = test::run_cli(
        {"render", scene.string(), "-o", (dir / "f.png").string(), "-D", "render.view=filmic"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.err.find("deprecated"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace iamatree
