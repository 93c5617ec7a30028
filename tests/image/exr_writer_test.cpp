// EXR channels, pixel types, compression and metadata read back with OIIO; PNG beside it.
#include "image/exr_writer.h"

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include <filesystem>

#include "core/error.h"
#include "image/image_reader.h"
#include "image/png_writer.h"
#include "support/test_support.h"

namespace iamatree::image {
namespace {

Film test_film() {
    Film f(8, 4);
    for (std::size_t i = 0; i < f.pixel_count(); ++i) {
        f.beauty[i] = Vec4f(0.25f * static_cast<float>(i % 8), 0.5f, 2.0f, 1.0f);
        f.albedo[i] = Vec3f(0.1f, 0.2f, 0.3f);
        f.normal[i] = Vec3f(0.0f, 0.0f, 1.0f);
        f.depth[i] = 3.0f + 0.001f * static_cast<float>(i);
        f.sample_count[i] = 16.0f;
    }
    return f;
}

TEST(ExrWriter, ChannelsTypesAndMetadataReadBack) {
    const Film f = test_film();
    ExrMetadata md;
    md.world_to_camera[3][0] = 5.0f;  // translation, to see it survives
    md.samples_per_pixel = 16;
    md.seed = 12345678901234ULL;
    md.frame = 42;
    md.software = "iamatree test";
    md.embree_config = "max_isa=avx2";
    const auto path = test::temp_dir() / "out.exr";
    write_exr(f, path, md);
    // No temporary left behind.
    for (const auto& e : std::filesystem::directory_iterator(path.parent_path()))
        EXPECT_EQ(e.path().filename().string().find(".tmp-"), std::string::npos);

    auto in = OIIO::ImageInput::open(path.string());
    ASSERT_TRUE(in);
    const OIIO::ImageSpec& spec = in->spec();
    EXPECT_EQ(spec.width, 8);
    EXPECT_EQ(spec.height, 4);
    std::vector<std::string> names(spec.channelnames.begin(), spec.channelnames.end());
    for (const std::string& want : exr_channel_names())
        EXPECT_NE(std::find(names.begin(), names.end(), want), names.end()) << want;
    auto format_of = [&](const std::string& ch) {
        const int i = spec.channelindex(ch);
        return spec.channelformats.empty() ? spec.format
                                           : spec.channelformats[static_cast<std::size_t>(i)];
    };
    EXPECT_EQ(format_of("R"), OIIO::TypeDesc::HALF);
    EXPECT_EQ(format_of("N.X"), OIIO::TypeDesc::HALF);
    EXPECT_EQ(format_of("Z"), OIIO::TypeDesc::FLOAT);
    EXPECT_EQ(format_of("sampleCount"), OIIO::TypeDesc::FLOAT);
    EXPECT_EQ(spec.get_string_attribute("compression"), "zip");
    EXPECT_EQ(spec.get_int_attribute("samplesPerPixel"), 16);
    // The run's own facts (render time, command line, date) stay out of the file.
    EXPECT_EQ(spec.find_attribute("renderTimeSeconds"), nullptr);
    EXPECT_EQ(spec.find_attribute("DateTime"), nullptr);
    EXPECT_EQ(spec.get_string_attribute("pixelHash").size(), 16u);
    EXPECT_EQ(spec.get_string_attribute("seed"), "12345678901234");
    EXPECT_EQ(spec.get_int_attribute("frame"), 42);
    EXPECT_EQ(spec.get_string_attribute("software"), "iamatree test");
    EXPECT_EQ(spec.find_attribute("commandLine"), nullptr);
    EXPECT_EQ(spec.get_string_attribute("embreeConfig"), "max_isa=avx2");
    const OIIO::ParamValue* w2c = spec.find_attribute("worldToCamera", OIIO::TypeMatrix44);
    ASSERT_NE(w2c, nullptr);
    EXPECT_FLOAT_EQ(static_cast<const float*>(w2c->data())[12], 5.0f);
    EXPECT_NE(spec.find_attribute("worldToNDC", OIIO::TypeMatrix44), nullptr);

    // Pixel values: half beauty, float depth exactly.
    std::vector<float> z(32);
    const int zi = spec.channelindex("Z");
    ASSERT_TRUE(in->read_image(0, 0, zi, zi + 1, OIIO::TypeDesc::FLOAT, z.data()));
    EXPECT_EQ(z[7], f.depth[7]);
    in->close();
    const FloatImage back = read_float_image(path.string());
    EXPECT_FLOAT_EQ(back.at(3, 0, spec.channelindex("R")), 0.75f);
}

TEST(PngWriter, WritesAnSrgbImageBesideTheExr) {
    const Film f = test_film();
    const auto path = test::temp_dir() / "out.png";
    write_png(f, path, ViewTransform{ViewKind::Srgb, 0.0, nullptr});
    const FloatImage img = read_float_image(path.string());
    EXPECT_EQ(img.width, 8);
    EXPECT_EQ(img.channels, 3);
    EXPECT_NEAR(img.at(1, 0, 0), srgb_oetf(0.25f), 1.0f / 255.0f);
    EXPECT_NEAR(img.at(0, 0, 2), 1.0f, 1e-6f);  // 2.0 clips in the sRGB view
}

TEST(ImageReader, MissingFileIsAnInputError) {
    try {
        read_float_image("/nonexistent/env.exr");
        FAIL();
    } catch (const Error& e) {
        EXPECT_EQ(e.kind(), ErrorKind::Input);
        EXPECT_NE(std::string(e.what()).find("/nonexistent/env.exr"), std::string::npos);
    }
}

}  // namespace
}  // namespace iamatree::image
