// render --skip-existing and `check` on every output format: the frame's contentHash must come
// back from an EXR (+ its PNG), an 8- and 16-bit PNG and an 8- and 16-bit TIFF (where it lives
// in ImageDescription, image/tiff_description.h). Rendered frames are then skipped and current;
// a changed input makes all of them stale and re-rendered.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <ostream>
#include <string>
#include <vector>

#include "support/test_support.h"

namespace fs = std::filesystem;

namespace iamatree {
namespace {

struct Format {
    const char* name;
    const char* extension;
    int bit_depth;
};
void PrintTo(const Format& f, std::ostream* os) { *os << f.name; }  // test names, not bytes

// One tree on the demo's sad motion (read in place), 32x18 at 1 spp; `seed` is the input the
// test changes.
fs::path tiny_scene(const fs::path& dir, int bit_depth, int seed) {
    const std::string motion = (test::source_dir() / "motions" / "sad.bvh").string();
    return test::write_text(dir / "s.toml", "[[tree]]\nmotion = \"" + motion +
                                                "\"\nseed = " + std::to_string(seed) +
                                                "\n[render]\nwidth = 32\nheight = 18\nspp = 1\n"
                                                "bit_depth = " +
                                                std::to_string(bit_depth) + "\n");
}

int count(const std::string& text, const std::string& what) {
    int n = 0;
    for (auto p = text.find(what); p != std::string::npos; p = text.find(what, p + 1)) ++n;
    return n;
}

class SkipExistingFormat : public ::testing::TestWithParam<Format> {};

TEST_P(SkipExistingFormat, RenderedFramesAreSkippedAndCurrentUntilAnInputChanges) {
    const Format fmt = GetParam();
    const fs::path dir = test::temp_dir();
    fs::path scene = tiny_scene(dir, fmt.bit_depth, 1);
    const std::string pattern = (dir / (std::string("f.####") + fmt.extension)).string();
    auto render = [&] {
        return test::run_cli({"render", scene.string(), "--frames", "0-2", "-o", pattern,
                              "--skip-existing", "--threads", "1", "--progress", "none"},
                             600);
    };
    auto check = [&] {
        return test::run_cli(
            {"check", pattern, "--frames", "0-2", "--scene", scene.string(), "--format", "json"},
            600);
    };
    auto r = render();
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(count(r.out, "Skipped:"), 0) << r.out;

    r = render();
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(count(r.out, "Skipped:"), 3) << fmt.name << ": frames rendered again\n" << r.out;
    auto c = check();
    EXPECT_EQ(c.exit_code, 0) << fmt.name << "\n" << c.out << c.err;
    EXPECT_NE(c.out.find("\"current\": \"0-2\""), std::string::npos) << c.out;

    // Another seed: another contentHash, so every frame is stale and rendered again.
    scene = tiny_scene(dir, fmt.bit_depth, 2);
    c = check();
    EXPECT_EQ(c.exit_code, 3) << fmt.name << "\n" << c.out << c.err;
    EXPECT_NE(c.out.find("\"stale\": \"0-2\""), std::string::npos) << c.out;
    r = render();
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(count(r.out, "Skipped:"), 0) << r.out;
    EXPECT_EQ(check().exit_code, 0);
}

INSTANTIATE_TEST_SUITE_P(Formats, SkipExistingFormat,
                         ::testing::Values(Format{"exr", ".exr", 8}, Format{"png", ".png", 8},
                                           Format{"png16", ".png", 16}, Format{"tif", ".tif", 8},
                                           Format{"tiff16", ".tiff", 16}),
                         [](const ::testing::TestParamInfo<Format>& i) {
                             return std::string(i.param.name);
                         });

}  // namespace
}  // namespace iamatree
