// `iamatree compare`: image mode JSON (fields, perfect scores, --metric, --diff), its errors
// (size mismatch, missing or unreadable file: exit 2), and scene mode on a tiny scene.
#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/atomic_file.h"
#include "support/test_support.h"

namespace fs = std::filesystem;

namespace iamatree {
namespace {

// Ground, sky and sun: noisy enough at 2 spp for two seeds to differ.
const std::string kTinyScene = test::ground_sky_scene(40, 24, 2);

// Renders the tiny scene with `seed` to DIR/NAME.exr (+ .png beside it).
fs::path render_tiny(const fs::path& dir, const std::string& name, int seed,
                     const std::string& res = "40x24") {
    const fs::path scene = test::write_text(dir / "tiny.toml", kTinyScene);
    const fs::path out = dir / (name + ".exr");
    const auto r = test::run_cli({"render", scene.string(), "-o", out.string(), "--seed",
                                  std::to_string(seed), "--res", res, "--progress", "none"});
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return out;
}

nlohmann::json parse_json(const std::string& text) {
    try {
        return nlohmann::json::parse(text);
    } catch (const std::exception& e) {
        ADD_FAILURE() << "not JSON: " << e.what() << "\n" << text;
        return {};
    }
}

TEST(CompareCli, ImageModeReportsEveryMetricOverLinearAndDisplay) {
    const fs::path dir = test::temp_dir();
    const fs::path a = render_tiny(dir, "a", 1), b = render_tiny(dir, "b", 2);
    const auto r = test::run_cli({"compare", a.string(), b.string()});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const nlohmann::json j = parse_json(r.out);
    EXPECT_EQ(j["reference"], a.string());
    EXPECT_EQ(j["test"], b.string());
    EXPECT_EQ(j["width"], 40);
    EXPECT_EQ(j["height"], 24);
    EXPECT_NEAR(j["flip_ppd"].get<double>(), 67.02, 0.01);
    for (const char* domain : {"linear", "display"}) {
        const nlohmann::json& m = j[domain];
        ASSERT_TRUE(m.is_object()) << domain;
        EXPECT_GT(m["rmse"].get<double>(), 0.0) << domain;
        EXPECT_GT(m["psnr"].get<double>(), 5.0) << domain;
        EXPECT_LT(m["ssim"].get<double>(), 1.0) << domain;
        EXPECT_GT(m["ssim"].get<double>(), -1.0) << domain;
        EXPECT_GT(m["flip"].get<double>(), 0.0) << domain;
        EXPECT_LT(m["flip"].get<double>(), 1.0) << domain;
    }
    // The displayed images are the PNGs render wrote beside the EXRs.
    EXPECT_EQ(j["display_source"]["reference"], (dir / "a.png").string());
    EXPECT_EQ(j["display_source"]["test"], (dir / "b.png").string());
}

TEST(CompareCli, IdenticalImagesScorePerfectlyAndMetricPicksColumns) {
    const fs::path dir = test::temp_dir();
    const fs::path a = render_tiny(dir, "a", 1);
    auto r = test::run_cli({"compare", a.string(), a.string()});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    nlohmann::json j = parse_json(r.out);
    for (const char* domain : {"linear", "display"}) {
        EXPECT_EQ(j[domain]["rmse"], 0.0);
        EXPECT_EQ(j[domain]["psnr"], "inf");  // JSON has no infinity
        EXPECT_EQ(j[domain]["ssim"], 1.0);
        EXPECT_EQ(j[domain]["flip"], 0.0);
    }
    r = test::run_cli({"compare", a.string(), a.string(), "--metric", "ssim,rmse"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    j = parse_json(r.out);
    ASSERT_EQ(j["linear"].size(), 2u);
    EXPECT_TRUE(j["linear"].contains("ssim"));
    EXPECT_TRUE(j["display"].contains("rmse"));
    EXPECT_FALSE(j["display"].contains("flip"));
}

TEST(CompareCli, PngInputsAndExrWithoutPngUseTheirOwnDisplay) {
    const fs::path dir = test::temp_dir();
    const fs::path a = render_tiny(dir, "a", 1), b = render_tiny(dir, "b", 2);
    auto r = test::run_cli({"compare", (dir / "a.png").string(), (dir / "b.png").string()});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    nlohmann::json j = parse_json(r.out);
    EXPECT_EQ(j["display_source"]["test"], (dir / "b.png").string());
    EXPECT_GT(j["linear"]["rmse"].get<double>(), 0.0);
    // Without a PNG beside it, an EXR is displayed through the default view transform.
    fs::create_directories(dir / "alone");
    fs::copy_file(b, dir / "alone" / "b.exr");
    r = test::run_cli({"compare", a.string(), (dir / "alone" / "b.exr").string()});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    j = parse_json(r.out);
    EXPECT_EQ(
        j["display_source"]["test"].get<std::string>().rfind("view transform: aces-narkowicz", 0),
        0u)
        << j["display_source"];
}

TEST(CompareCli, DiffWritesAnExrOfDifferencesAndTheFlipMap) {
    const fs::path dir = test::temp_dir();
    const fs::path a = render_tiny(dir, "a", 1), b = render_tiny(dir, "b", 2);
    const fs::path diff = dir / "out" / "diff.exr";
    const auto r = test::run_cli({"compare", a.string(), b.string(), "--diff", diff.string()});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(parse_json(r.out)["diff"], diff.string());
    auto in = OIIO::ImageInput::open(diff.string());
    ASSERT_TRUE(in) << OIIO::geterror();
    const OIIO::ImageSpec& spec = in->spec();
    EXPECT_EQ(spec.width, 40);
    ASSERT_EQ(spec.nchannels, 4);
    EXPECT_EQ(spec.channelnames[3], "flip");
    std::vector<float> px(static_cast<std::size_t>(40) * 24 * 4);
    ASSERT_TRUE(in->read_image(0, 0, 0, 4, OIIO::TypeDesc::FLOAT, px.data()));
    float max_diff = 0.0f, max_flip = 0.0f;
    for (std::size_t i = 0; i < px.size(); i += 4) {
        for (int c = 0; c < 3; ++c) EXPECT_GE(px[i + c], 0.0f);
        max_diff = std::max(max_diff, px[i]);
        max_flip = std::max(max_flip, px[i + 3]);
        EXPECT_LE(px[i + 3], 1.0f);
    }
    EXPECT_GT(max_diff, 0.0f);
    EXPECT_GT(max_flip, 0.0f);
    for (const auto& e : fs::directory_iterator(dir / "out"))
        EXPECT_EQ(e.path().string().find(".tmp-"), std::string::npos) << e.path();
}

TEST(CompareCli, BadInputsExitWith2AndNameTheFile) {
    const fs::path dir = test::temp_dir();
    const fs::path a = render_tiny(dir, "a", 1);
    const fs::path small = render_tiny(dir, "small", 1, "20x12");
    auto r = test::run_cli({"compare", a.string(), small.string()});
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find("iamatree: error: " + small.string() + ": image is 20x12 but"),
              std::string::npos)
        << r.err;
    EXPECT_TRUE(r.out.empty()) << r.out;

    const fs::path missing = dir / "missing.exr";
    r = test::run_cli({"compare", a.string(), missing.string()});
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find("iamatree: error: " + missing.string() + ": "), std::string::npos)
        << r.err;

    const fs::path garbage = test::write_text(dir / "garbage.exr", "not an image at all\n");
    r = test::run_cli({"compare", garbage.string(), a.string()});
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find("iamatree: error: " + garbage.string() + ": "), std::string::npos)
        << r.err;

    r = test::run_cli({"compare", a.string(), a.string(), "--metric", "psnr,mse"});
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find("unknown metric"), std::string::npos) << r.err;
    r = test::run_cli({"compare", a.string(), a.string(), a.string()});
    EXPECT_EQ(r.exit_code, 2);
    r = test::run_cli({"compare", a.string()});  // one image is not a scene
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find("compare takes two images"), std::string::npos) << r.err;
    r = test::run_cli({"compare", a.string(), a.string(), "--frames", "1"});
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find("apply to scene mode only"), std::string::npos) << r.err;
}

std::vector<std::string> lines_of(const std::string& text) {
    std::vector<std::string> lines;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);) lines.push_back(line);
    return lines;
}

TEST(CompareCli, SceneModeWritesMosaicsCsvAndSummary) {
    const fs::path dir = test::temp_dir();
    const fs::path scene = test::write_text(dir / "tiny.toml", kTinyScene);
    const fs::path out = dir / "cmp";
    // Two conditions of the path tracer (another sample count): the test device of
    // docs/COMPARE.md until the raster renderer is there.
    const std::vector<std::string> args = {
        "compare",      scene.string(),    "--frames", "0-1", "-o",    out.string(),
        "--conditions", "path,path@spp=1", "--spp",    "4",   "--res", "32x20"};
    auto r = test::run_cli(args);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    for (const char* cond : {"path", "path@spp=1"})
        for (const char* f : {"tiny.0000.exr", "tiny.0001.png"})
            EXPECT_TRUE(fs::exists(out / cond / f)) << cond << "/" << f;

    // Mosaic: two 32x20 tiles and a gap side by side, under a label band.
    for (const char* f : {"tiny.0000.png", "tiny.0001.png"}) {
        auto in = OIIO::ImageInput::open((out / "mosaic" / f).string());
        ASSERT_TRUE(in) << f;
        EXPECT_EQ(in->spec().width, 32 + 4 + 32);
        EXPECT_GT(in->spec().height, 20);
    }

    const std::vector<std::string> csv = lines_of(read_file(out / "metrics.csv"));
    ASSERT_EQ(csv.size(), 3u);
    EXPECT_EQ(csv[0],
              "frame,condition,reference,psnr_linear,psnr_display,ssim_linear,ssim_display,"
              "flip_linear,flip_display,rmse_linear,rmse_display");
    EXPECT_EQ(csv[1].rfind("0,path@spp=1,path,", 0), 0u) << csv[1];
    EXPECT_EQ(csv[2].rfind("1,path@spp=1,path,", 0), 0u) << csv[2];

    const nlohmann::json s = parse_json(read_file(out / "summary.json"));
    EXPECT_EQ(s["reference"], "path");
    EXPECT_EQ(s["frame_count"], 2);
    ASSERT_EQ(s["comparisons"].size(), 1u);
    const nlohmann::json& c = s["comparisons"][0];
    EXPECT_EQ(c["condition"], "path@spp=1");
    const nlohmann::json& ssim = c["metrics"]["ssim_display"];
    EXPECT_LE(ssim["min"].get<double>(), ssim["mean"].get<double>());
    EXPECT_LE(ssim["mean"].get<double>(), ssim["max"].get<double>());
    EXPECT_LT(ssim["max"].get<double>(), 1.0);
    EXPECT_EQ(s["mosaics"].size(), 2u);

    // Again: the frames are reused (render --skip-existing), the results rewritten.
    r = test::run_cli(args);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.err.find("Skipped: '" + (out / "path" / "tiny.0000.exr").string()),
              std::string::npos)
        << r.err;
    for (const auto& e : fs::recursive_directory_iterator(out))
        EXPECT_EQ(e.path().string().find(".tmp-"), std::string::npos) << e.path();

    // A frame that says another renderer made it is not compared as this condition.
    const fs::path frame = out / "path" / "tiny.0000.exr";
    {
        OIIO::ImageBuf buf(frame.string());
        ASSERT_TRUE(buf.read(0, 0, true));
        buf.specmod().attribute("renderer", "raster");
        ASSERT_TRUE(buf.write((out / "relabelled.exr").string()));
    }
    fs::rename(out / "relabelled.exr", frame);
    r = test::run_cli(args);
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find("iamatree: error: " + frame.string() +
                         ": rendered by 'raster' but condition 'path' expects 'path'"),
              std::string::npos)
        << r.err;
}

TEST(CompareCli, SceneModeRejectsUnavailableAndUnknownConditions) {
    const fs::path dir = test::temp_dir();
    const fs::path scene = test::write_text(dir / "tiny.toml", kTinyScene);
    const std::string out = (dir / "cmp").string();
    auto run = [&](const std::string& conditions) {
        return test::run_cli(
            {"compare", scene.string(), "--frames", "0", "-o", out, "--conditions", conditions});
    };
    auto r = run("path,foo");
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find("'foo': unknown condition"), std::string::npos) << r.err;
    r = run("path");
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find("at least two conditions"), std::string::npos) << r.err;
    r = run("path,path@spp=0");
    EXPECT_EQ(r.exit_code, 2);
    // Until `render --renderer` exists, raster is refused with a message that says why.
    if (test::run_cli({"render", "--help"}).out.find("--renderer") == std::string::npos) {
        r = run("raster,path");
        EXPECT_EQ(r.exit_code, 2);
        EXPECT_NE(r.err.find("has no --renderer option"), std::string::npos) << r.err;
    }
    r = test::run_cli({"compare", scene.string(), "-o", out});
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find("needs --frames"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(out)) << "nothing is written for a rejected run";
}

}  // namespace
}  // namespace iamatree
