// `iamatree info` on malformed C3D files: exit 2, a message naming the byte offset, no crash,
// quickly. Skips while the info command is not registered yet.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "motion/c3d_test_writer.h"
#include "support/test_support.h"

namespace iamatree {
namespace {

bool info_available() {
    static const bool ok = test::run_cli({"info", "--help"}).exit_code == 0;
    return ok;
}

std::string write_fixture(const std::filesystem::path& dir, const std::string& name,
                          const std::string& bytes) {
    const auto path = (dir / name).string();
    std::ofstream(path, std::ios::binary) << bytes;
    return path;
}

TEST(C3dCli, MalformedFilesExit2WithOffset) {
    if (!info_available()) GTEST_SKIP() << "iamatree info is not registered yet";
    const std::string good = test::write_c3d(test::C3dSpec{});
    std::vector<std::pair<std::string, std::string>> cases;
    cases.emplace_back("truncated_header.c3d", good.substr(0, 300));
    cases.emplace_back("truncated_data.c3d", good.substr(0, good.size() - 300));
    std::string b = good;
    b[0] = static_cast<char>(250);
    cases.emplace_back("param_pointer.c3d", b);
    b = good;
    b[512 + 3] = 1;
    cases.emplace_back("processor.c3d", b);
    test::C3dSpec s;
    s.rate = 0;
    cases.emplace_back("zero_rate.c3d", test::write_c3d(s));
    s = test::C3dSpec{};
    s.scale = std::nan("");
    cases.emplace_back("nan_scale.c3d", test::write_c3d(s));
    s = test::C3dSpec{};
    s.used = 30000;
    s.frames = 1;
    cases.emplace_back("absurd_points.c3d", test::write_c3d(s).substr(0, 4096));
    std::vector<std::string> paths;
    const auto dir = test::temp_dir();  // one directory: temp_dir() makes a fresh one per call
    for (const auto& [name, bytes] : cases) paths.push_back(write_fixture(dir, name, bytes));
    // The committed fixtures too (tests/data/c3d/bad_*.c3d, made by the same writer).
    for (const auto& e : std::filesystem::directory_iterator(test::source_dir() / "tests/data/c3d"))
        if (e.path().filename().string().rfind("bad_", 0) == 0) paths.push_back(e.path().string());
    EXPECT_GE(paths.size(), 15u);
    for (const auto& path : paths) {
        const std::string& name = path;
        const auto t0 = std::chrono::steady_clock::now();
        const auto r = test::run_cli({"info", path});
        const double secs =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        EXPECT_EQ(r.exit_code, 2) << name << ": " << r.err;
        EXPECT_EQ(r.signal, 0) << name;
        EXPECT_NE(r.err.find("byte "), std::string::npos) << name << ": " << r.err;
        EXPECT_NE(r.err.find("iamatree: error: "), std::string::npos) << name << ": " << r.err;
        EXPECT_LT(secs, 5.0) << name;
    }
    const auto ok = test::run_cli(
        {"info", (test::source_dir() / "tests/data/c3d/good_intel_int.c3d").string()});
    EXPECT_EQ(ok.exit_code, 0) << ok.err;
    EXPECT_NE(ok.out.find("\"format\": \"c3d\""), std::string::npos) << ok.out;
}

TEST(C3dCli, InfoReportsTheC3dFields) {
    if (!info_available()) GTEST_SKIP() << "iamatree info is not registered yet";
    IAT_REQUIRE_SHARED(path, "motions/c3d/Qualisys.c3d");
    const auto r = test::run_cli({"info", path.string()});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["format"], "c3d");
    EXPECT_EQ(j["processor"], "intel");
    EXPECT_EQ(j["storage"], "float");
    EXPECT_EQ(j["points"], 55);
    EXPECT_EQ(j["fps"], 200.0);
    EXPECT_EQ(j["frames"], 340);
    EXPECT_EQ(j["first_frame"], 705);
    EXPECT_EQ(j["units_in"], "mm");
    EXPECT_EQ(j["analog"]["channels"], 69);
    EXPECT_EQ(j["analog"]["rate"], 2000.0);
    EXPECT_EQ(j["markerset"], "qualisys-pyomeca");
    EXPECT_EQ(j["y_screen"], "-Z");
    EXPECT_TRUE(j.contains("gaps"));
    EXPECT_TRUE(j.contains("roles"));
}

}  // namespace
}  // namespace iamatree
