// Reading EXR beauty / PNG display RGB, the float EXR writer, and the labelled mosaic.
#include "image/rgb_image_io.h"

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include "core/error.h"
#include "image/image_output.h"
#include "image/mosaic.h"
#include "support/test_support.h"

namespace iamatree::image {
namespace {
namespace fs = std::filesystem;

FloatImage ramp(int w, int h, int channels) {
    FloatImage img{w, h, channels, {}};
    for (int i = 0; i < w * h * channels; ++i)
        img.pixels.push_back(0.01f * static_cast<float>(i % 97));
    return img;
}

TEST(RgbImageIo, BeautyChannelsAreFoundByName) {
    const fs::path dir = test::temp_dir();
    // Channels in an order where R, G, B are not first: Z, B, G, R, A.
    const FloatImage img = ramp(5, 4, 5);
    write_float_exr(dir / "a.exr", img, {"Z", "B", "G", "R", "A"});
    const FloatImage rgb = read_beauty_rgb(dir / "a.exr");
    ASSERT_EQ(rgb.channels, 3);
    ASSERT_EQ(rgb.width, 5);
    EXPECT_FLOAT_EQ(rgb.at(2, 1, 0), img.at(2, 1, 3));  // R
    EXPECT_FLOAT_EQ(rgb.at(2, 1, 1), img.at(2, 1, 2));  // G
    EXPECT_FLOAT_EQ(rgb.at(2, 1, 2), img.at(2, 1, 1));  // B
    EXPECT_TRUE(is_float_image_file(dir / "a.exr"));

    write_float_exr(dir / "nob.exr", ramp(3, 3, 2), {"R", "G"});
    try {
        read_beauty_rgb(dir / "nob.exr");
        FAIL() << "expected an input error";
    } catch (const Error& e) {
        EXPECT_EQ(e.exit_code(), 2);
        EXPECT_NE(std::string(e.what()).find("no channel 'B'"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("nob.exr"), std::string::npos);
    }
    EXPECT_THROW(read_beauty_rgb(dir / "missing.exr"), Error);
}

TEST(RgbImageIo, PngIsReadAsDisplayRgbAndLinearised) {
    const fs::path dir = test::temp_dir();
    const std::vector<std::uint8_t> px = {0, 128, 255, 10, 20, 30};
    write_srgb8_image(dir / "a.png", 2, 1, px);
    const FloatImage d = read_display_rgb(dir / "a.png");
    ASSERT_EQ(d.channels, 3);
    EXPECT_FLOAT_EQ(d.at(0, 0, 1), 128.0f / 255.0f);
    EXPECT_FLOAT_EQ(d.at(1, 0, 2), 30.0f / 255.0f);
    EXPECT_FALSE(is_float_image_file(dir / "a.png"));
    const FloatImage lin = srgb_to_linear_image(d);
    EXPECT_NEAR(lin.at(0, 0, 2), 1.0f, 1e-6f);
    EXPECT_NEAR(lin.at(0, 0, 1), 0.2158605f, 1e-5f);  // sRGB 128/255 -> linear
    EXPECT_NEAR(srgb_oetf(lin.at(1, 0, 0)), d.at(1, 0, 0), 1e-5f);
}

TEST(RgbImageIo, ToDisplayAppliesTheViewTransform) {
    FloatImage lin{1, 1, 3, {0.18f, 0.5f, 2.0f}};
    const ViewTransform view{ViewKind::Srgb, 0.0, nullptr};
    const FloatImage d = to_display(lin, view);
    EXPECT_NEAR(d.pixels[0], srgb_oetf(0.18f), 1e-6f);
    EXPECT_NEAR(d.pixels[2], 1.0f, 1e-6f);
}

TEST(Mosaic, TilesSideBySideUnderLabelBands) {
    try {
        label_font_path();
    } catch (const Error& e) {
        GTEST_SKIP() << e.what();
    }
    FloatImage red{40, 30, 3, {}}, blue{40, 30, 3, {}};
    for (int i = 0; i < 40 * 30; ++i) {
        red.pixels.insert(red.pixels.end(), {1.0f, 0.0f, 0.0f});
        blue.pixels.insert(blue.pixels.end(), {0.0f, 0.0f, 1.0f});
    }
    const Rgb8Image m = compose_mosaic({{red, "path"}, {blue, "raster"}});
    EXPECT_EQ(m.width, 40 + 4 + 40);
    const int band = m.height - 30;
    ASSERT_GE(band, 18);
    auto px = [&](int x, int y, int c) {
        return m.rgb[(static_cast<std::size_t>(y) * m.width + x) * 3 + c];
    };
    EXPECT_EQ(px(10, band + 5, 0), 255);  // red tile copied
    EXPECT_EQ(px(50, band + 5, 2), 255);  // blue tile to its right
    EXPECT_EQ(px(50, band + 5, 0), 0);
    // The label was drawn: bright pixels in each band, which is otherwise dark grey.
    for (int x0 : {0, 44}) {
        int bright = 0;
        for (int y = 0; y < band; ++y)
            for (int x = x0; x < x0 + 40; ++x) bright += px(x, y, 1) > 128;
        EXPECT_GT(bright, 5) << "no label text in the band at x " << x0;
    }
    FloatImage small{40, 20, 3, std::vector<float>(40 * 20 * 3, 0.5f)};
    EXPECT_THROW(compose_mosaic({{red, "a"}, {small, "b"}}), Error);
}

}  // namespace
}  // namespace iamatree::image
