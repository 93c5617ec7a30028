// Figure output of src/image/: 16-bit and RGBA PNG/TIFF with DPI (display_image_writer.h), the
// EXR's chromaticities, xDensity and crop windows, read back with OIIO.
#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <vector>

#include "image/display_image_writer.h"
#include "image/exr_writer.h"
#include "support/test_support.h"

namespace iamatree::image {
namespace {

Film gradient_film(float alpha) {
    Film f(16, 8);
    for (std::size_t i = 0; i < f.pixel_count(); ++i) {
        const float v = static_cast<float>(i) / static_cast<float>(f.pixel_count());
        // Premultiplied, as the renderer's transparent film holds it.
        f.beauty[i] = Vec4f(v * alpha, 0.18f * alpha, 0.5f * alpha, alpha);
    }
    return f;
}

std::unique_ptr<OIIO::ImageInput> open(const std::filesystem::path& p) {
    auto in = OIIO::ImageInput::open(p.string());
    EXPECT_TRUE(in) << OIIO::geterror();
    return in;
}

TEST(FigureOutput, SixteenBitPngAndTiffWithDpiReadBack) {
    const Film f = gradient_film(1.0f);
    ViewTransform srgb;
    srgb.kind = ViewKind::Srgb;
    for (const char* name : {"deep.png", "deep.tif", "deep.tiff"}) {
        DisplayImageOptions o;
        o.view = srgb;
        o.bit_depth = 16;
        o.dpi = 300.0;
        const auto path = test::temp_dir() / name;
        write_display_image(f, path, o);
        auto in = open(path);
        ASSERT_TRUE(in);
        const OIIO::ImageSpec& spec = in->spec();
        EXPECT_EQ(spec.format, OIIO::TypeDesc::UINT16) << name;
        EXPECT_EQ(spec.nchannels, 3) << name;
        EXPECT_EQ(spec.width, 16);
        // PNG stores pixels per metre (pHYs): 300 dpi reads back within rounding.
        EXPECT_NEAR(spec.get_float_attribute("XResolution"), 300.0f, 0.1f) << name;
        EXPECT_NEAR(spec.get_float_attribute("YResolution"), 300.0f, 0.1f) << name;
        std::vector<std::uint16_t> px(f.pixel_count() * 3);
        ASSERT_TRUE(in->read_image(0, 0, 0, 3, OIIO::TypeDesc::UINT16, px.data()));
        // 0.18 linear -> sRGB 0.46136 -> 16-bit code 30235 (8-bit could only say 118/255).
        EXPECT_EQ(px[1], static_cast<std::uint16_t>(std::lround(srgb_oetf(0.18f) * 65535.0f)));
    }
}

TEST(FigureOutput, RgbaStoresStraightColourAndLinearAlpha) {
    const Film f = gradient_film(0.25f);
    DisplayImageOptions o;
    o.view.kind = ViewKind::Srgb;
    o.alpha = true;
    const auto path = test::temp_dir() / "alpha.png";
    write_display_image(f, path, o);
    auto in = open(path);
    ASSERT_TRUE(in);
    EXPECT_EQ(in->spec().nchannels, 4);
    EXPECT_EQ(in->spec().alpha_channel, 3);
    std::vector<std::uint8_t> px(f.pixel_count() * 4);
    OIIO::ImageSpec config;
    config.attribute("oiio:UnassociatedAlpha", 1);  // the stored bytes, not premultiplied again
    in = OIIO::ImageInput::open(path.string(), &config);
    ASSERT_TRUE(in->read_image(0, 0, 0, 4, OIIO::TypeDesc::UINT8, px.data()));
    // Colour divided by alpha before the view (0.045/0.25 = 0.18), alpha as 0.25·255.
    EXPECT_EQ(px[1], std::lround(srgb_oetf(0.18f) * 255.0f));
    EXPECT_EQ(px[3], 64);
}

TEST(FigureOutput, UnknownDisplayFormatIsAnInputError) {
    EXPECT_THROW(write_display_image(gradient_film(1.0f), test::temp_dir() / "x.jpg", {}), Error);
}

TEST(FigureOutput, ExrChromaticitiesDensityAndCropWindow) {
    Film f = gradient_film(1.0f);
    f.set_window(10, 4, 64, 32);
    ExrMetadata md;
    md.dpi = 300.0;
    const auto path = test::temp_dir() / "crop.exr";
    write_exr(f, path, md);
    auto in = open(path);
    ASSERT_TRUE(in);
    const OIIO::ImageSpec& spec = in->spec();
    float chroma[8] = {};
    ASSERT_TRUE(
        spec.getattribute("chromaticities", OIIO::TypeDesc(OIIO::TypeDesc::FLOAT, 8), chroma));
    for (int i = 0; i < 8; ++i) EXPECT_FLOAT_EQ(chroma[i], kRec709Chromaticities[i]);
    EXPECT_NEAR(spec.get_float_attribute("XResolution"), 300.0f, 1e-3f);
    // The data window is the crop, the display window the full frame.
    EXPECT_EQ(spec.x, 10);
    EXPECT_EQ(spec.y, 4);
    EXPECT_EQ(spec.width, 16);
    EXPECT_EQ(spec.height, 8);
    EXPECT_EQ(spec.full_x, 0);
    EXPECT_EQ(spec.full_y, 0);
    EXPECT_EQ(spec.full_width, 64);
    EXPECT_EQ(spec.full_height, 32);
}

}  // namespace
}  // namespace iamatree::image
