// `iamatree palette FILE.toml [-o swatch.png] [--size WxH]`: a swatch image of a leaf palette
// over its two controls (x: hue control n(Extensiveness) 0 -> 1 left to right; y: value control
// n(Weight Effort) 0 -> 1 bottom to top), with a thin grid every 0.1 of each control. The image is
// 8-bit sRGB of the gamut-mapped albedo (the colours the renderer uses). A JSON summary goes to
// stdout. See docs/COLOR.md.
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "app/commands.h"
#include "color/cie.h"
#include "color/gamut.h"
#include "color/leaf_palette.h"
#include "color/munsell_convert.h"
#include "core/error.h"
#include "image/image_output.h"

namespace iamatree::app {
namespace {

struct PaletteArgs {
    std::string file;
    std::string output;
    std::string size = "512x512";
};

void parse_size(const std::string& s, int& w, int& h) {
    const auto x = s.find('x');
    try {
        std::size_t a = 0, b = 0;
        if (x == std::string::npos) throw std::invalid_argument("no x");
        w = std::stoi(s.substr(0, x), &a);
        h = std::stoi(s.substr(x + 1), &b);
        if (a != x || b != s.size() - x - 1) throw std::invalid_argument("trailing");
    } catch (const std::exception&) {
        throw_input_error("", 0, "bad --size '" + s + "': expected WxH, e.g. 512x512");
    }
    if (w < 16 || h < 16 || w > 8192 || h > 8192)
        throw_input_error("", 0, "bad --size '" + s + "': each side must be in [16, 8192]");
}

int run_palette(const PaletteArgs& args) {
    const color::LeafPalette p = color::load_leaf_palette(args.file);
    int width = 0, height = 0;
    parse_size(args.size, width, height);
    const std::filesystem::path target =
        args.output.empty() ? std::filesystem::path("output") /
                                  (std::filesystem::path(args.file).stem().string() + ".swatch.png")
                            : std::filesystem::path(args.output);

    // Pixel centres sample the controls; grid lines where a multiple of 0.1 falls in a pixel.
    auto on_grid = [](int px, int n) {
        const double a = static_cast<double>(px) / n * 10.0,
                     b = static_cast<double>(px + 1) / n * 10.0;
        return std::floor(a) != std::floor(b) || px == 0;
    };
    std::vector<std::uint8_t> pixels(static_cast<std::size_t>(width) * height * 3);
    long in_gamut = 0;
    for (int y = 0; y < height; ++y) {
        const double w = 1.0 - (y + 0.5) / height;  // top row = value control 1
        const bool grid_row = on_grid(height - 1 - y, height);
        for (int x = 0; x < width; ++x) {
            const double u = (x + 0.5) / width;
            Vec3 albedo = color::leaf_albedo(p, u, w);
            const color::MunsellColor m = color::leaf_munsell(p, u, w);
            if (color::in_unit_cube(color::munsell_to_linear_srgb(m.hue100, m.value, m.chroma)))
                ++in_gamut;
            if (grid_row || on_grid(x, width)) albedo *= 0.55;  // grid: darker line, same hue
            const auto s8 = color::linear_to_srgb8(albedo);
            std::uint8_t* px = &pixels[(static_cast<std::size_t>(y) * width + x) * 3];
            for (int k = 0; k < 3; ++k) px[k] = static_cast<std::uint8_t>(s8[k]);
        }
    }

    // PNG, TIFF or JPEG by extension (anything else is an input error), written atomically.
    image::write_srgb8_image(target, width, height, pixels,
                             {{"ImageDescription", "iamatree leaf palette swatch: " + p.name}});

    nlohmann::ordered_json j;
    j["palette"] = p.name;
    j["file"] = args.file;
    j["output"] = target.string();
    j["width"] = width;
    j["height"] = height;
    j["in_gamut_fraction"] = static_cast<double>(in_gamut) / (static_cast<double>(width) * height);
    std::cout << j.dump(2) << "\n";
    return 0;
}

}  // namespace

void add_palette_command(CLI::App& app, int& exit_code) {
    auto args = std::make_shared<PaletteArgs>();
    auto* sub =
        app.add_subcommand("palette", "Swatch image of a leaf palette over its two controls");
    sub->add_option("file", args->file, "Leaf palette TOML (e.g. materials/leaves.toml)")
        ->required();
    sub->add_option("-o,--output", args->output,
                    "Swatch image (.png, .tif, .jpg); default output/<stem>.swatch.png");
    sub->add_option("--size", args->size, "Image size WxH")->capture_default_str();
    sub->footer(
        "x: hue control n(Extensiveness) 0 -> 1 (left to right); y: value control n(Weight "
        "Effort)\n"
        "0 -> 1 (bottom to top); grid every 0.1. Prints a JSON summary (in_gamut_fraction).");
    sub->callback([&exit_code, args] { exit_code = run_palette(*args); });
}

}  // namespace iamatree::app
