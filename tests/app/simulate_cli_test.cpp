#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "support/test_support.h"

namespace iamatree {
namespace {

std::string slurp(const std::filesystem::path& p) {
    std::ifstream in(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST(SimulateCli, RealCaptureTwiceGivesIdenticalBytes) {
    IAT_REQUIRE_SHARED(motion, "motions/bandai/dataset-1_bow_happy_001.bvh");
    const auto dir = test::temp_dir();
    std::ofstream(dir / "one.toml")
        << "[[tree]]\nname = \"happy\"\nmotion = \"" << motion.string() << "\"\n";
    const auto a =
        test::run_cli({"simulate", (dir / "one.toml").string(), "-o", (dir / "a.cache").string()});
    ASSERT_EQ(a.exit_code, 0) << a.err;
    const auto b =
        test::run_cli({"simulate", (dir / "one.toml").string(), "-o", (dir / "b.cache").string()});
    ASSERT_EQ(b.exit_code, 0) << b.err;
    const std::string ca = slurp(dir / "a.cache");
    EXPECT_GT(ca.size(), 1000u);
    EXPECT_EQ(ca, slurp(dir / "b.cache"));
    EXPECT_EQ(ca.substr(0, 8), "IATCACHE");

    // -D overrides a scene value (another seed: other leaves), unknown keys stay errors.
    const auto d = test::run_cli({"simulate", (dir / "one.toml").string(), "-D", "tree[0].seed=7",
                                  "-o", (dir / "d.cache").string()});
    ASSERT_EQ(d.exit_code, 0) << d.err;
    EXPECT_NE(slurp(dir / "d.cache"), ca);
    const auto u = test::run_cli({"simulate", (dir / "one.toml").string(), "-D", "tree[0].sede=7"});
    EXPECT_EQ(u.exit_code, 2);
    EXPECT_NE(u.err.find("sede"), std::string::npos) << u.err;

    const auto j = test::run_cli({"simulate", (dir / "one.toml").string(), "--fps", "10",
                                  "--format", "json", "-o", (dir / "a.json").string()});
    ASSERT_EQ(j.exit_code, 0) << j.err;
    const auto doc = nlohmann::json::parse(slurp(dir / "a.json"));
    EXPECT_EQ(doc["format"], "iamatree-cache");
    EXPECT_EQ(doc["fps"], 10.0);
    ASSERT_GT(doc["frames"].size(), 10u);
    std::size_t leaves = 0;
    for (const auto& f : doc["frames"]) leaves += f["trees"][0]["leaves"].size();
    EXPECT_GT(leaves, 0u);
}

TEST(SimulateCli, BadScenesAreErrorsWithFileAndLine) {
    const auto dir = test::temp_dir();
    std::ofstream(dir / "bad.toml") << "[[tree]]\nmotion = \"nowhere.bvh\"\n";
    const auto r =
        test::run_cli({"simulate", (dir / "bad.toml").string(), "-o", (dir / "x.cache").string()});
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find("bad.toml:2"), std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir / "x.cache"));

    std::ofstream(dir / "syntax.toml") << "[[tree]\n";
    const auto s = test::run_cli({"simulate", (dir / "syntax.toml").string()});
    EXPECT_EQ(s.exit_code, 2);
    EXPECT_NE(s.err.find("syntax.toml:1"), std::string::npos) << s.err;

    std::ofstream(dir / "empty.toml") << "title = \"nothing\"\n";
    const auto e = test::run_cli({"simulate", (dir / "empty.toml").string()});
    EXPECT_EQ(e.exit_code, 2);
    EXPECT_NE(e.err.find("[[tree]]"), std::string::npos) << e.err;

    const auto m = test::run_cli({"simulate", (dir / "missing.toml").string()});
    EXPECT_EQ(m.exit_code, 2);
    const auto f = test::run_cli({"simulate", (dir / "bad.toml").string(), "--format", "xml"});
    EXPECT_EQ(f.exit_code, 2);
}

TEST(SimulateCli, DemoScene) {
    const auto demo = test::source_dir() / "scenes/demo.toml";
    if (!std::filesystem::exists(test::source_dir() / "motions/happy.bvh"))
        GTEST_SKIP() << "motions/happy.bvh not generated yet";
    const auto dir = test::temp_dir();
    const auto r = test::run_cli(
        {"simulate", demo.string(), "-o", (dir / "demo.cache").string(), "--fps", "5"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_GT(std::filesystem::file_size(dir / "demo.cache"), 1000u);
}

// A full disk: a 16 KiB tmpfs (needs root and mount; skipped where not allowed). The cache does
// not fit: exit 2 with the system's reason, no cache at the final path, no temporary left.
TEST(SimulateCli, FullDiskIsExit2AndLeavesNoCache) {
    namespace fs = std::filesystem;
    const auto dir = test::temp_dir();
    fs::copy_file(test::source_dir() / "motions" / "sad.bvh", dir / "m.bvh");
    test::write_text(dir / "s.toml", "[[tree]]\nmotion = \"m.bvh\"\n");
    const fs::path small = dir / "small";
    fs::create_directories(small);
    if (std::system(
            ("mount -t tmpfs -o size=16k tmpfs '" + small.string() + "' 2>/dev/null").c_str()) != 0)
        GTEST_SKIP() << "cannot mount a small tmpfs here (needs root and mount permission)";
    std::size_t left[2] = {0, 0};
    test::CliResult r[2];
    for (int json = 0; json < 2; ++json) {
        r[json] = test::run_cli({"simulate", (dir / "s.toml").string(), "--format",
                                 json ? "json" : "binary", "-o", (small / "s.cache").string()});
        for (const auto& e : fs::directory_iterator(small)) ++left[json], (void)e;
    }
    std::system(("umount '" + small.string() + "'").c_str());
    for (int json = 0; json < 2; ++json) {
        EXPECT_EQ(r[json].exit_code, 2) << r[json].err;
        EXPECT_NE(r[json].err.find("No space left on device"), std::string::npos) << r[json].err;
        EXPECT_NE(r[json].err.find("s.cache"), std::string::npos) << r[json].err;
        EXPECT_EQ(left[json], 0u) << "no cache and no temporary on the full disk";
    }
}

}  // namespace
}  // namespace iamatree
