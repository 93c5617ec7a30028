// Load and analysis options in scenes (docs/SCENES.md "Loading and analysis"): a [[tree]] with
// the options gives the same descriptors as `analyze` with the same flags; the options are
// recorded in calibrations and checked; calibration sets; bad values are located errors.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "support/test_support.h"

namespace iamatree {
namespace {
namespace fs = std::filesystem;

std::string slurp(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// analyze MOTION FLAGS -o a/ against analyze --scene (a [[tree]] with KEYS) -o b/: the CSVs are
// byte-identical.
void expect_same_descriptors(const fs::path& motion, const std::vector<std::string>& flags,
                             const std::string& keys) {
    const fs::path dir = test::temp_dir();
    std::vector<std::string> a = {"analyze", motion.string(), "-o", (dir / "a").string()};
    a.insert(a.end(), flags.begin(), flags.end());
    const auto ra = test::run_cli(a);
    ASSERT_EQ(ra.exit_code, 0) << ra.err;
    const fs::path scene = test::write_text(
        dir / "s.toml", "[[tree]]\nname = \"t\"\nmotion = \"" + motion.string() + "\"\n" + keys);
    const auto rb =
        test::run_cli({"analyze", "--scene", scene.string(), "-o", (dir / "b").string()});
    ASSERT_EQ(rb.exit_code, 0) << rb.err;
    const std::string csv_a = slurp(dir / "a" / (motion.stem().string() + ".descriptors.csv"));
    const std::string csv_b = slurp(dir / "b" / "t.descriptors.csv");
    ASSERT_GT(csv_a.size(), 1000u);
    EXPECT_TRUE(csv_a == csv_b) << "scene options differ from the same flags";
    // And differ from the defaults, so the options were applied at all.
    const auto rc = test::run_cli({"analyze", motion.string(), "-o", (dir / "c").string()});
    ASSERT_EQ(rc.exit_code, 0) << rc.err;
    EXPECT_NE(slurp(dir / "c" / (motion.stem().string() + ".descriptors.csv")), csv_a);
}

TEST(SceneOptionsCli, TreeOptionsGiveTheSameDescriptorsAsAnalyzeFlags) {
    IAT_REQUIRE_SHARED(bvh, "motions/bandai/dataset-1_bow_angry_001.bvh");
    expect_same_descriptors(
        bvh,
        {"--units", "cm", "--up-axis", "y", "--lowpass", "6", "--weights", "mass", "--window",
         "centred", "--com", "markers-mean", "--gaps", "skip", "--max-duration", "600"},
        "units = \"cm\"\nup_axis = \"y\"\nlowpass = 6\nweights = \"mass\"\n"
        "window = \"centred\"\ncom = \"markers-mean\"\ngaps = \"skip\"\n"
        "max_duration_s = 600\n");
}

TEST(SceneOptionsCli, C3dTreeOptionsGiveTheSameDescriptorsAsAnalyzeFlags) {
    IAT_REQUIRE_SHARED(c3d, "motions/c3d/Qualisys.c3d");
    expect_same_descriptors(c3d,
                            {"--units", "mm", "--up-axis", "z", "--gaps", "skip", "--lowpass", "8",
                             "--com", "markers-mean"},
                            "units = \"mm\"\nup_axis = \"z\"\ngaps = \"skip\"\nlowpass = 8\n"
                            "com = \"markers-mean\"\n");
}

TEST(SceneOptionsCli, BadValuesAreLocatedExit2Errors) {
    const fs::path dir = test::temp_dir();
    const std::string m = (test::source_dir() / "motions" / "sad.bvh").string();
    auto expect_error = [&](const std::string& keys, const std::string& where,
                            const std::string& what) {
        const fs::path scene =
            test::write_text(dir / "bad.toml", "[[tree]]\nmotion = \"" + m + "\"\n" + keys);
        for (const char* cmd : {"simulate", "analyze"}) {
            const auto r =
                std::string(cmd) == "simulate"
                    ? test::run_cli({"simulate", scene.string(), "-o", (dir / "x.cache").string()})
                    : test::run_cli(
                          {"analyze", "--scene", scene.string(), "-o", (dir / "x").string()});
            EXPECT_EQ(r.exit_code, 2) << cmd << " " << keys << r.err;
            EXPECT_NE(r.err.find("bad.toml" + where), std::string::npos) << cmd << r.err;
            EXPECT_NE(r.err.find(what), std::string::npos) << cmd << r.err;
            EXPECT_EQ(r.err.find("analysing"), std::string::npos) << "before any analysis";
        }
    };
    expect_error("units = \"furlongs\"\n", ":3", "expected one of: mm, cm, m, in, cmu");
    expect_error("\nweights = \"heavy\"\n", ":4", "uniform, mass");
    expect_error("window = \"left\"\n", ":3", "trailing");
    expect_error("gaps = \"fill\"\n", ":3", "fail, skip");
    expect_error("com = \"head\"\n", ":3", "markers-mean");
    expect_error("lowpass = -3\n", ":3", "lowpass");
    expect_error("max_duration_s = 0\n", ":3", "max_duration_s");
    expect_error("roles = \"nowhere.toml\"\n", ":3", "file not found");
    expect_error("markerset = \"nowhere.toml\"\n", ":3", "file not found");
    expect_error("units = \"\"\n", ":3", "must not be empty");
    expect_error("unitz = \"cm\"\n", ":3", "unitz");
    expect_error("calibration = \"set:lab\"\n", ":3", "no [[calibration_set]]");
    // A performer is drawn, not analysed.
    const fs::path p =
        test::write_text(dir / "perf.toml", "[[performer]]\nmotion = \"" + m + "\"\nlowpass = 6\n");
    const auto r = test::run_cli({"render", p.string(), "-o", (dir / "p.exr").string()});
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_NE(r.err.find("perf.toml:3"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("not analysed"), std::string::npos) << r.err;
    // --scene with a flag: the scene's own options are the ones used.
    const fs::path ok = test::write_text(dir / "ok.toml", "[[tree]]\nmotion = \"" + m + "\"\n");
    const auto both = test::run_cli(
        {"analyze", "--scene", ok.string(), "--weights", "mass", "-o", (dir / "y").string()});
    EXPECT_EQ(both.exit_code, 2);
    EXPECT_NE(both.err.find("--weights with --scene"), std::string::npos) << both.err;
}

TEST(SceneOptionsCli, CalibrationsRecordTheOptionsAndScenesCheckThem) {
    const fs::path dir = test::temp_dir();
    const fs::path motions = test::source_dir() / "motions";
    const std::string happy = (motions / "happy.bvh").string(),
                      sad = (motions / "sad.bvh").string();
    const auto c = test::run_cli({"calibrate", happy, sad, "--weights", "mass", "--lowpass", "6",
                                  "-o", (dir / "cal.json").string()});
    ASSERT_EQ(c.exit_code, 0) << c.err;
    const auto j = nlohmann::json::parse(slurp(dir / "cal.json"));
    ASSERT_TRUE(j.contains("options")) << j.dump();
    EXPECT_EQ(j["options"]["weights"], "mass");
    EXPECT_EQ(j["options"]["lowpass"], "6");
    EXPECT_EQ(j["options"]["window"], "trailing");
    EXPECT_EQ(j["options"]["units"], "auto");
    EXPECT_FALSE(j["options"].contains("max_duration_s"));  // a guard, not compared

    auto simulate = [&](const std::string& keys) {
        const fs::path scene = test::write_text(
            dir / "s.toml", "[[tree]]\nmotion = \"" + happy + "\"\ncalibration = \"" +
                                (dir / "cal.json").string() + "\"\n" + keys);
        return test::run_cli({"simulate", scene.string(), "-o", (dir / "s.cache").string()});
    };
    auto r = simulate("weights = \"mass\"\nlowpass = 6\n");
    EXPECT_EQ(r.exit_code, 0) << r.err;
    r = simulate("lowpass = 6\n");  // another analysis: an error naming both values
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_NE(r.err.find("s.toml:3"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("weights = mass"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("weights = uniform"), std::string::npos) << r.err;
    r = simulate("weights = \"mass\"\nlowpass = 6\nunits = \"cm\"\n");  // another load: a warning
    EXPECT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.err.find("warning"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("units = auto"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("units = cm"), std::string::npos) << r.err;
    // analyze --calibration checks the same way.
    const auto a = test::run_cli({"analyze", happy, "--calibration", (dir / "cal.json").string(),
                                  "-o", (dir / "a").string()});
    EXPECT_EQ(a.exit_code, 2) << a.err;
    EXPECT_NE(a.err.find("lowpass = 6"), std::string::npos) << a.err;
    EXPECT_NE(a.err.find("lowpass = off"), std::string::npos) << a.err;
}

// One tree calibrated on a set of captures gets what `calibrate` with the same motions gives;
// a one-motion scene calibration warns with the problem and the fix.
TEST(SceneOptionsCli, CalibrationSetsScaleOneTreeAgainstSeveralCaptures) {
    const fs::path dir = test::temp_dir();
    const fs::path motions = test::source_dir() / "motions";
    const std::string happy = (motions / "happy.bvh").string();
    std::string list;
    for (const char* m : {"happy", "sad", "cool", "stressed", "neutral"})
        list += std::string(list.empty() ? "" : ", ") + "\"" + (motions / m).string() + ".bvh\"";
    std::vector<std::string> cal = {"calibrate"};
    for (const char* m : {"happy", "sad", "cool", "stressed", "neutral"})
        cal.push_back((motions / (std::string(m) + ".bvh")).string());
    cal.insert(cal.end(), {"-o", (dir / "cal.json").string()});
    ASSERT_EQ(test::run_cli(cal).exit_code, 0);

    auto cache_of = [&](const std::string& name, const std::string& text) {
        const fs::path scene = test::write_text(dir / (name + ".toml"), text);
        const auto r = test::run_cli({"simulate", scene.string(), "--format", "json", "-o",
                                      (dir / (name + ".json")).string()});
        EXPECT_EQ(r.exit_code, 0) << r.err;
        auto j = nlohmann::json::parse(slurp(dir / (name + ".json")));
        return std::make_pair(j["frames"], r.err);
    };
    const std::string tree = "[[tree]]\nmotion = \"" + happy + "\"\n";
    const auto [by_set, set_err] =
        cache_of("set", tree +
                            "calibration = \"set:five\"\n[[calibration_set]]\nname = "
                            "\"five\"\nmotions = [" +
                            list + "]\n");
    const auto [by_file, file_err] =
        cache_of("file", tree + "calibration = \"" + (dir / "cal.json").string() + "\"\n");
    const auto [alone, alone_err] = cache_of("alone", tree);
    EXPECT_EQ(by_set, by_file) << "a set and `calibrate` over the same motions scale alike";
    EXPECT_NE(by_set, alone) << "one motion calibrated against itself scales otherwise";
    EXPECT_EQ(set_err.find("warning"), std::string::npos) << set_err;
    EXPECT_NE(alone_err.find("scaled against itself"), std::string::npos) << alone_err;
    EXPECT_NE(alone_err.find("calibration_set"), std::string::npos) << alone_err;
    // A set of one motion warns too; sets are checked like files.
    const auto [one, one_err] = cache_of(
        "one", tree + "calibration = \"set:s\"\n[[calibration_set]]\nname = \"s\"\nmotions = [\"" +
                   happy + "\"]\n");
    EXPECT_NE(one_err.find("has one motion"), std::string::npos) << one_err;
    const fs::path mismatch = test::write_text(
        dir / "mismatch.toml", tree +
                                   "calibration = \"set:s\"\n[[calibration_set]]\nname = "
                                   "\"s\"\nweights = \"mass\"\nmotions = [" +
                                   list + "]\n");
    const auto r = test::run_cli({"simulate", mismatch.string(), "-o", (dir / "m.cache").string()});
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_NE(r.err.find("calibration set 's' was made with weights = mass"), std::string::npos)
        << r.err;
}

}  // namespace
}  // namespace iamatree
