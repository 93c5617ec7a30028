// SSIM of src/image/metrics.cpp against an independent implementation: the npm package ssim.js
// 3.5.0 (a port of Wang's ssim_index.m) run by tools/metrics/ssim_reference.mjs on PNG pairs
// written here. Grey PNGs (R = G = B) make both grey conversions the identity, so the two
// implementations see the same numbers. Skips with the reason when node or the package is
// missing (the package is installed by the CTest fixture image.ssim_js_install).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <random>
#include <string>

#include "image/image_output.h"
#include "image/metrics.h"
#include "image/rgb_image_io.h"
#include "support/test_support.h"

namespace iamatree::image {
namespace {
namespace fs = std::filesystem;

// Runs a shell command, returns its stdout (empty on failure).
std::string capture(const std::string& command) {
    std::string out;
    FILE* p = popen(command.c_str(), "r");
    if (!p) return out;
    char buf[256];
    while (std::fgets(buf, sizeof buf, p)) out += buf;
    if (pclose(p) != 0) out.clear();
    return out;
}

using GreyFn = std::function<int(int, int)>;

fs::path write_grey_png(const fs::path& path, int w, int h, const GreyFn& f) {
    std::vector<std::uint8_t> rgb(static_cast<std::size_t>(w) * h * 3);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            for (int c = 0; c < 3; ++c)
                rgb[(static_cast<std::size_t>(y) * w + x) * 3 + c] =
                    static_cast<std::uint8_t>(std::clamp(f(x, y), 0, 255));
    write_srgb8_image(path, w, h, rgb);
    return path;
}

TEST(SsimReference, MatchesSsimJsWithin1e3) {
    if (capture("command -v node").empty()) GTEST_SKIP() << "node not found: cannot run ssim.js";
    const fs::path modules = IAT_SSIM_JS_DIR;
    if (!fs::exists(modules / "node_modules" / "ssim.js" / "package.json"))
        GTEST_SKIP() << "ssim.js 3.5.0 not installed in " << modules
                     << " (run tools/metrics/install-ssim-js.sh " << modules << ")";
    const fs::path script = test::source_dir() / "tools" / "metrics" / "ssim_reference.mjs";
    const fs::path dir = test::temp_dir();

    std::mt19937 rng(7);
    std::normal_distribution<double> noise(0.0, 1.0);
    const GreyFn gradient = [](int x, int y) { return 30 + 2 * x + y; };
    const GreyFn checker = [](int x, int y) { return ((x / 6 + y / 6) % 2) ? 200 : 40; };
    std::vector<std::uint8_t> noisy_values(96 * 64);
    for (auto& v : noisy_values)
        v = static_cast<std::uint8_t>(std::clamp(noise(rng) * 40 + 128, 0.0, 255.0));
    struct Pair {
        std::string name;
        int w, h;
        GreyFn a, b;
    };
    const std::vector<Pair> pairs = {
        {"gradient_noise", 96, 64, gradient,
         [&](int x, int y) {
             return gradient(x, y) + static_cast<int>(noisy_values[y * 96 + x]) / 8 - 16;
         }},
        {"checker_shift", 80, 48, checker,
         [&](int x, int y) { return checker(x + 2, y) / 2 + 60; }},
        {"noise_vs_gradient", 96, 64,
         [&](int x, int y) { return static_cast<int>(noisy_values[y * 96 + x]); }, gradient},
        {"near_identical", 40, 40, checker, [&](int x, int y) { return checker(x, y) + (x == y); }},
    };
    for (const Pair& p : pairs) {
        const fs::path a = write_grey_png(dir / (p.name + "_a.png"), p.w, p.h, p.a);
        const fs::path b = write_grey_png(dir / (p.name + "_b.png"), p.w, p.h, p.b);
        const std::string out =
            capture("node '" + script.string() + "' --modules '" + modules.string() + "' '" +
                    a.string() + "' '" + b.string() + "'");
        ASSERT_FALSE(out.empty()) << "ssim_reference.mjs failed on " << p.name;
        const double reference = std::stod(out);
        const double ours = ssim(read_display_rgb(a), read_display_rgb(b));
        EXPECT_NEAR(ours, reference, 1e-3) << p.name;
        std::printf("%s: ours %.6f, ssim.js %.6f\n", p.name.c_str(), ours, reference);
    }
}

}  // namespace
}  // namespace iamatree::image
