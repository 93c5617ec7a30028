// `simulate` → `render --cache` (cache format 3): the frame rendered from the cache is the
// in-process frame byte for byte; old, truncated and corrupt caches are exit 2 with the fix;
// one --max-cache-gib limit refuses both writing and reading before the work.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "support/test_support.h"

namespace iamatree {
namespace {
namespace fs = std::filesystem;

std::string slurp(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// One tree on the demo capture, dense leaves, a tiny film.
fs::path small_scene(const fs::path& dir) {
    const fs::path motion = test::source_dir() / "motions" / "happy.bvh";
    std::ofstream(dir / "s.toml") << "[[tree]]\nname = \"t\"\nmotion = \"" << motion.string()
                                  << "\"\n[tree.leaves]\nrate_max = 400\n"
                                     "[camera]\nposition = [0, -4, 1.2]\nlook_at = [0, 0, 1]\n"
                                     "[render]\nwidth = 48\nheight = 32\nspp = 2\n";
    return dir / "s.toml";
}

struct Simulated {
    fs::path dir, scene, cache;
};

Simulated simulated() {
    Simulated s;
    s.dir = test::temp_dir();
    s.scene = small_scene(s.dir);
    s.cache = s.dir / "s.cache";
    const auto r = test::run_cli({"simulate", s.scene.string(), "-o", s.cache.string()});
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return s;
}

TEST(CacheCli, RenderFromTheCacheIsTheInProcessRender) {
    if (!fs::exists(test::source_dir() / "motions/happy.bvh"))
        GTEST_SKIP() << "motions/happy.bvh not generated yet";
    const Simulated s = simulated();
    for (const std::string frame : {"3", "150"}) {
        const auto fresh = test::run_cli({"render", s.scene.string(), "--frames", frame, "-o",
                                          (s.dir / ("fresh" + frame + ".exr")).string()});
        const auto cached =
            test::run_cli({"render", s.scene.string(), "--frames", frame, "--cache",
                           s.cache.string(), "-o", (s.dir / ("cached" + frame + ".exr")).string()});
        ASSERT_EQ(fresh.exit_code, 0) << fresh.err;
        ASSERT_EQ(cached.exit_code, 0) << cached.err;
        const std::string a = slurp(s.dir / ("fresh" + frame + ".png"));
        EXPECT_GT(a.size(), 100u);
        EXPECT_EQ(a, slurp(s.dir / ("cached" + frame + ".png"))) << "frame " << frame;
    }
}

void expect_refused(const test::CliResult& r, const std::string& what) {
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_NE(r.err.find(what), std::string::npos) << r.err;
}

TEST(CacheCli, OldTruncatedAndCorruptCachesAreExit2) {
    if (!fs::exists(test::source_dir() / "motions/happy.bvh"))
        GTEST_SKIP() << "motions/happy.bvh not generated yet";
    const Simulated s = simulated();
    const std::string bytes = slurp(s.cache);
    auto render_with = [&](const std::string& contents) {
        std::ofstream(s.dir / "x.cache", std::ios::binary) << contents;
        return test::run_cli({"render", s.scene.string(), "--frames", "100", "--cache",
                              (s.dir / "x.cache").string(), "-o", (s.dir / "x.exr").string()});
    };
    std::string v2 = bytes;
    v2[8] = 2;
    const auto old = render_with(v2);
    expect_refused(old, "x.cache: cache format version 2 is not supported");
    EXPECT_NE(old.err.find("re-run 'iamatree simulate"), std::string::npos) << old.err;
    expect_refused(render_with(bytes.substr(0, bytes.size() / 2)), "truncated cache");
    // A flipped byte in the last frame's record (the index follows it: trailer = magic, header
    // size, index offset, checksum): frame 0 still reads, the last frame is refused.
    std::uint64_t index_offset = 0;
    std::memcpy(&index_offset, bytes.data() + bytes.size() - 16, 8);
    const auto frames = static_cast<int>((bytes.size() - 32 - index_offset) / 40);
    std::string corrupt = bytes;
    corrupt[index_offset - 10] ^= 0x10;
    std::ofstream(s.dir / "x.cache", std::ios::binary) << corrupt;
    auto export_frame = [&](int f) {
        return test::run_cli({"export", s.scene.string(), "--cache", (s.dir / "x.cache").string(),
                              "--frame", std::to_string(f), "-o", (s.dir / "e").string()});
    };
    const auto first = export_frame(0);
    EXPECT_EQ(first.exit_code, 0) << first.err;
    expect_refused(export_frame(frames - 1),
                   "checksum mismatch in frame " + std::to_string(frames - 1));
}

TEST(CacheCli, OneSizeLimitForWritingAndReading) {
    if (!fs::exists(test::source_dir() / "motions/happy.bvh"))
        GTEST_SKIP() << "motions/happy.bvh not generated yet";
    const fs::path dir = test::temp_dir();
    const fs::path scene = small_scene(dir);
    const auto w = test::run_cli(
        {"simulate", scene.string(), "--max-cache-gib", "0.0001", "-o", (dir / "c.cache").string()},
        30.0);
    ASSERT_FALSE(w.timed_out);
    expect_refused(w, scene.string() + ": the animation's cache (1 tree(s) × ");
    EXPECT_NE(w.err.find("--max-cache-gib"), std::string::npos) << w.err;
    EXPECT_NE(w.err.find("(expected at most"), std::string::npos) << w.err;
    EXPECT_FALSE(fs::exists(dir / "c.cache"));
    const auto ok = test::run_cli({"simulate", scene.string(), "-o", (dir / "c.cache").string()});
    ASSERT_EQ(ok.exit_code, 0) << ok.err;
    const auto r = test::run_cli({"render", scene.string(), "--cache", (dir / "c.cache").string(),
                                  "--max-cache-gib", "0.0001", "-o", (dir / "o.exr").string()});
    expect_refused(r, (dir / "c.cache").string() + ": the cache is ");
    EXPECT_NE(r.err.find("--max-cache-gib"), std::string::npos) << r.err;
    // The in-process render keeps the same records in memory: the same limit applies.
    expect_refused(test::run_cli({"render", scene.string(), "--max-cache-gib", "0.0001", "-o",
                                  (dir / "o.exr").string()}),
                   "--max-cache-gib");
}

}  // namespace
}  // namespace iamatree
