// `iamatree info` on BVH: JSON fields, --pose, options, and every malformed fixture in
// tests/data/bvh ending in exit 2 with "iamatree: error: FILE:LINE: ..." and no signal.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "motion/bvh_test_util.h"
#include "support/test_support.h"

namespace iamatree {
namespace {

namespace fs = std::filesystem;

// temp_dir() empties the test's directory on each call, so it is taken once per test.
fs::path write_temp(const std::string& name, const std::string& text) {
    static std::string current_test;
    static fs::path dir;
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    const std::string test_name = std::string(info->test_suite_name()) + "." + info->name();
    if (test_name != current_test) {
        current_test = test_name;
        dir = test::temp_dir();
    }
    const fs::path p = dir / name;
    {
        std::ofstream out(p, std::ios::binary);
        out << text;
    }
    EXPECT_TRUE(fs::exists(p)) << p;
    return p;
}

TEST(InfoCli, HumanoidJson) {
    const fs::path p = write_temp("h.bvh", motion::testing::humanoid_bvh(3));
    const auto r = test::run_cli({"info", p.string()});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["format"], "bvh");
    EXPECT_EQ(j["frames"], 3);
    EXPECT_NEAR(j["fps"].get<double>(), 30.0, 1e-12);
    EXPECT_NEAR(j["duration_s"].get<double>(), 0.1, 1e-12);
    EXPECT_EQ(j["joints"].size(), 21u);
    EXPECT_EQ(j["joints"][0], "Hips");
    EXPECT_EQ(j["roles"]["pelvis"], "Hips");
    EXPECT_EQ(j["roles"]["left_shoulder"], "LeftArm");
    EXPECT_EQ(j["units_in"], "cm");
    EXPECT_EQ(j["up_axis_in"], "y");
    EXPECT_GT(j["stature_m"].get<double>(), 1.5);
    EXPECT_LT(j["stature_m"].get<double>(), 1.9);
    EXPECT_FALSE(j.contains("pose"));
}

TEST(InfoCli, PoseAndCom) {
    const fs::path p = write_temp("h.bvh", motion::testing::humanoid_bvh(3));
    const auto r = test::run_cli({"info", p.string(), "--pose", "0"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_NEAR(j["pose"]["Head"][2].get<double>(), 1.55, 1e-6);
    EXPECT_NEAR(j["pose"]["Hips"][2].get<double>(), 0.95, 1e-6);
    ASSERT_TRUE(j["com"].is_array());
    EXPECT_GT(j["com"][2].get<double>(), 0.8);
    // Options: units and up axis.
    const auto mm = nlohmann::json::parse(
        test::run_cli({"info", p.string(), "--pose", "0", "--units", "mm", "--up-axis", "z"}).out);
    EXPECT_EQ(mm["units_in"], "mm");
    EXPECT_NEAR(mm["pose"]["Head"][1].get<double>(), 0.155, 1e-6);
}

TEST(InfoCli, BadArgumentsExitTwo) {
    const fs::path p = write_temp("h.bvh", motion::testing::humanoid_bvh(3));
    for (const std::vector<std::string>& args :
         {std::vector<std::string>{"info", p.string(), "--pose", "3"},
          {"info", p.string(), "--pose", "-1"},
          {"info", p.string(), "--units", "furlong"},
          {"info", p.string(), "--up-axis", "w"},
          {"info", p.string(), "--roles", "/nonexistent/roles.toml"},
          {"info", "/nonexistent/x.bvh"},
          {"info", write_temp("x.txt", "hello").string()}}) {
        const auto r = test::run_cli(args);
        EXPECT_EQ(r.exit_code, 2) << args.back() << "\n" << r.err;
        EXPECT_EQ(r.signal, 0);
        EXPECT_EQ(r.err.rfind("iamatree: error: ", 0), 0u) << r.err;
    }
}

TEST(InfoCli, BandaiMatchesReadme) {
    IAT_REQUIRE_SHARED(path, "motions/bandai/dataset-1_bow_normal_001.bvh");
    const auto r = test::run_cli({"info", path.string(), "--pose", "0"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["frames"], 138);
    EXPECT_EQ(j["fps"], 30.0);
    EXPECT_EQ(j["joints"].size(), 22u);
    EXPECT_EQ(j["roles"]["pelvis"], "Hips");
    EXPECT_EQ(j["roles"]["head_top"], "Head_end");
    const auto head = j["pose"]["Head"];
    EXPECT_NEAR(head[0].get<double>(), -0.003, 0.001);
    EXPECT_NEAR(head[1].get<double>(), 0.037, 0.001);
    EXPECT_NEAR(head[2].get<double>(), 1.413, 0.001);
    EXPECT_FALSE(j["pose"].contains("joint_Root"));
}

// Every fixture under tests/data/bvh named like a malformed case, plus generated ones (deep
// nesting, a very long line): exit 2, "iamatree: error: <file>", no signal, well under 5 s.
TEST(InfoCli, MalformedFilesExitTwoWithLocatedMessage) {
    std::vector<fs::path> files;
    for (const auto& e : fs::directory_iterator(IAT_BVH_TEST_DATA))
        if (e.path().extension() == ".bvh") files.push_back(e.path());
    std::string deep = "HIERARCHY\nROOT J0\n{\nOFFSET 0 0 0\nCHANNELS 1 Xrotation\n";
    for (int i = 1; i < 20000; ++i) deep += "JOINT J" + std::to_string(i) + "\n{\nOFFSET 0 1 0\n";
    files.push_back(write_temp("deep.bvh", deep));
    std::string longline =
        "HIERARCHY\nROOT A\n{\nOFFSET 0 0 0\nCHANNELS 1 Xrotation\n}\nMOTION\nFrames: 1\nFrame "
        "Time: 0.1\n";
    for (int i = 0; i < 3000000; ++i) longline += "1 ";
    files.push_back(write_temp("longline.bvh", longline));
    files.push_back(write_temp("nul.bvh", std::string(100000, '\0')));
    ASSERT_GE(files.size(), 20u);
    for (const fs::path& f : files) {
        const auto t0 = std::chrono::steady_clock::now();
        const auto r = test::run_cli({"info", f.string()});
        const double s =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        EXPECT_EQ(r.exit_code, 2) << f << "\n" << r.err << r.out;
        EXPECT_EQ(r.signal, 0) << f;
        EXPECT_EQ(r.err.rfind("iamatree: error: " + f.string() + ":", 0), 0u) << r.err;
        EXPECT_LT(s, 5.0) << f;
        EXPECT_TRUE(r.out.empty()) << f;
    }
}

}  // namespace
}  // namespace iamatree
