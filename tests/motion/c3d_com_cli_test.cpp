// C3D honesty through the real binary: a marker set that covers only the legs gets no CoM from
// a body model it does not support (an input error naming the missing roles) unless the partial
// model is chosen explicitly (--com markers-mean); header words that contradict the parameters
// are warned about with both values.
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "motion/c3d_test_writer.h"
#include "support/test_support.h"

namespace iamatree {
namespace {
namespace fs = std::filesystem;

std::string write_file(const fs::path& p, const std::string& bytes) {
    std::ofstream(p, std::ios::binary) << bytes;
    return p.string();
}

// Plug-in Gait's lower body only, 2 s at 100 Hz, legs swinging.
test::C3dSpec legs_only() {
    test::C3dSpec s;
    s.frames = 200;
    s.labels = {"LASI", "RASI", "LPSI", "RPSI", "LKNE", "RKNE", "LANK", "RANK", "LTOE", "RTOE"};
    s.value = [](int f, int p) {
        const double side = p % 2 == 0 ? 1.0 : -1.0;
        const double height = p < 4 ? 950.0 : (p < 6 ? 500.0 : (p < 8 ? 80.0 : 30.0));
        return std::array<double, 3>{side * 120.0 + 40.0 * std::sin(0.1 * f + p),
                                     (p < 4 ? 0.0 : 60.0) + 5.0 * f, height};
    };
    return s;
}

TEST(C3dComCli, LegsOnlyMarkerSetNeedsAnExplicitPartialModel) {
    const fs::path dir = test::temp_dir();
    const std::string c3d = write_file(dir / "legs.c3d", test::write_c3d(legs_only()));
    const std::string pig = (test::source_dir() / "motions/markersets/plug-in-gait.toml").string();
    auto r = test::run_cli({"analyze", c3d, "--markerset", pig, "-o", (dir / "a").string()}, 20.0);
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_NE(r.err.find("cannot compute the centre of mass: missing roles"), std::string::npos)
        << r.err;
    EXPECT_NE(r.err.find("head"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("--com markers-mean"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(dir / "a" / "legs.descriptors.csv"));

    r = test::run_cli(
        {"analyze", c3d, "--markerset", pig, "--com", "markers-mean", "-o", (dir / "b").string()},
        20.0);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    std::ifstream in(dir / "b" / "legs.summary.json");
    const auto j = nlohmann::json::parse(in);
    EXPECT_EQ(j["options"]["com_model"], "markers mean");
}

TEST(C3dComCli, HeaderContradictionIsWarnedWithBothValues) {
    const fs::path dir = test::temp_dir();
    test::C3dSpec s;
    s.frames = 200;
    std::string bytes = test::write_c3d(s);  // POINT:RATE 100
    const float rate = 120.0f;
    std::memcpy(&bytes[20], &rate, 4);  // header words 11-12 (Intel float)
    const std::string c3d = write_file(dir / "rate.c3d", bytes);
    const auto a =
        test::run_cli({"analyze", c3d, "--com", "markers-mean", "-o", (dir / "a").string()}, 20.0);
    EXPECT_EQ(a.exit_code, 0) << a.err;
    EXPECT_NE(a.err.find(c3d + ": header frame rate 120 Hz contradicts POINT:RATE 100 Hz"),
              std::string::npos)
        << a.err;
    const auto r = test::run_cli({"info", c3d}, 20.0);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.out.find("header frame rate 120 Hz contradicts POINT:RATE 100 Hz"),
              std::string::npos)
        << "in info's notes: " << r.out;
}

}  // namespace
}  // namespace iamatree
