// `iamatree color` and `iamatree palette` through the real binary.
#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "support/test_support.h"

namespace iamatree {
namespace {

const std::string kForms =
    "expected H V/C (e.g. 5GY 6/8, 7.5R 4.5/10.2), N V (e.g. N 5), or hue100 form (e.g. 37.5 6/8)";

TEST(ColorCli, PrintsJsonPerSpec) {
    const auto r = test::run_cli({"color", "5GY 6/8", "N 5", "37.5 6/8", "7.5R", "4.5/10.2"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    ASSERT_TRUE(j.is_array());
    ASSERT_EQ(j.size(), 4u);  // "7.5R" "4.5/10.2" split by the shell is one spec
    EXPECT_EQ(j[0]["munsell"], "5GY 6/8");
    EXPECT_EQ(j[0]["hue100"], 35.0);
    EXPECT_EQ(j[1]["munsell"], "N 5");
    EXPECT_EQ(j[2]["munsell"], "7.5GY 6/8");
    EXPECT_EQ(j[3]["munsell"], "7.5R 4.5/10.2");
    for (const auto& c : j) {
        for (const char* key : {"munsell", "hue100", "value", "chroma", "xyz_d65", "linear_srgb",
                                "albedo", "srgb8", "in_gamut"})
            EXPECT_TRUE(c.contains(key)) << key;
        for (int k = 0; k < 3; ++k) {
            EXPECT_GE(c["albedo"][k].get<double>(), 0.0);
            EXPECT_LE(c["albedo"][k].get<double>(), 1.0);
        }
    }
    // N 5 is an exact grey.
    EXPECT_NEAR(j[1]["linear_srgb"][0].get<double>(), j[1]["linear_srgb"][1].get<double>(), 1e-12);
    EXPECT_NEAR(j[1]["linear_srgb"][1].get<double>(), j[1]["linear_srgb"][2].get<double>(), 1e-12);
}

TEST(ColorCli, MatchesSharedVectors) {
    IAT_REQUIRE_SHARED(path, "color/munsell_vectors.csv");
    std::ifstream in(path);
    std::string line;
    std::getline(in, line);  // header
    std::vector<std::string> args;
    std::vector<std::vector<double>> want;
    while (std::getline(in, line)) {
        std::stringstream ss(line);
        std::string f;
        std::vector<std::string> fields;
        while (std::getline(ss, f, ',')) fields.push_back(f);
        args.push_back(fields[0]);
        std::vector<double> w;
        for (std::size_t k = 1; k < fields.size(); ++k) w.push_back(std::stod(fields[k]));
        want.push_back(w);
    }
    std::vector<std::string> cli{"color"};
    cli.insert(cli.end(), args.begin(), args.end());
    const auto r = test::run_cli(cli);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    ASSERT_EQ(j.size(), want.size());
    for (std::size_t i = 0; i < want.size(); ++i) {
        const auto& w = want[i];
        EXPECT_NEAR(j[i]["hue100"].get<double>(), w[0], 1e-9) << args[i];
        bool in_gamut = true;
        for (int k = 0; k < 3; ++k) {
            EXPECT_NEAR(j[i]["linear_srgb"][k].get<double>(), w[3 + k], 1e-4) << args[i];
            in_gamut = in_gamut && w[3 + k] >= 0.0 && w[3 + k] <= 1.0;
        }
        if (in_gamut) {
            EXPECT_TRUE(j[i]["in_gamut"].get<bool>()) << args[i];
            for (int k = 0; k < 3; ++k)
                EXPECT_LE(std::abs(j[i]["srgb8"][k].get<int>() - static_cast<int>(w[6 + k])), 1)
                    << args[i];
        } else {
            EXPECT_FALSE(j[i]["in_gamut"].get<bool>()) << args[i];
        }
    }
}

TEST(ColorCli, BadSpecExitsTwoWithForms) {
    const auto r = test::run_cli({"color", "5GY 6/8", "5XY 6/8"});
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_EQ(r.out, "");
    EXPECT_NE(r.err.find("iamatree: error: bad Munsell spec '5XY 6/8': " + kForms),
              std::string::npos)
        << r.err;
    const auto none = test::run_cli({"color"});
    EXPECT_EQ(none.exit_code, 2);
}

TEST(ColorCli, PaletteWritesSwatch) {
    const auto dir = test::temp_dir();
    const auto png = dir / "swatch.png";
    const auto r = test::run_cli({"palette", std::string(IAT_MATERIALS_DIR) + "/leaves.toml", "-o",
                                  png.string(), "--size", "200x100"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["output"], png.string());
    EXPECT_GT(j["in_gamut_fraction"].get<double>(), 0.5);
    auto in = OIIO::ImageInput::open(png.string());
    ASSERT_TRUE(in);
    EXPECT_EQ(in->spec().width, 200);
    EXPECT_EQ(in->spec().height, 100);
    EXPECT_EQ(in->spec().nchannels, 3);
    in->close();
    // No temporary left behind.
    int files = 0;
    for (const auto& e : std::filesystem::directory_iterator(dir)) files += e.is_regular_file();
    EXPECT_EQ(files, 1);
}

TEST(ColorCli, PaletteErrors) {
    const auto dir = test::temp_dir();
    const auto bad = dir / "bad.toml";
    std::ofstream(bad) << "[hue]\nstart = 5\n[chroma]\nmode = \"spiral\"\n";
    const auto r = test::run_cli({"palette", bad.string(), "-o", (dir / "x.png").string()});
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find("bad.toml:4"), std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir / "x.png"));
    const auto s = test::run_cli({"palette", std::string(IAT_MATERIALS_DIR) + "/leaves.toml", "-o",
                                  (dir / "y.png").string(), "--size", "big"});
    EXPECT_EQ(s.exit_code, 2);
    EXPECT_NE(s.err.find("WxH"), std::string::npos) << s.err;
}

}  // namespace
}  // namespace iamatree
