// `iamatree analyze` / `calibrate` through the real binary: outputs, header, calibration,
// errors, plots; and the emotion orderings on the shared Bandai captures (skipped when absent).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/atomic_file.h"
#include "support/test_support.h"

namespace iamatree {
namespace {
namespace fs = std::filesystem;

constexpr const char* kHeader =
    "frame,time_s,com_x,com_y,com_z,com_offset_x,com_offset_y,com_offset_z,bounding_volume,"
    "shape_directional,flow_effort,time_effort,time_effort_1,space_effort,weight_effort,"
    "extensiveness";

// A small CMU-named BVH (cm, Y up, 30 fps) whose arms wave at `hz` with amplitude `deg`.
std::string wave_bvh(double hz, double deg, int frames = 60) {
    std::ostringstream b;
    b << "HIERARCHY\nROOT Hips\n{\n OFFSET 0 94 0\n CHANNELS 6 Xposition Yposition Zposition "
         "Zrotation Xrotation Yrotation\n"
      << " JOINT Spine\n {\n  OFFSET 0 10 0\n  CHANNELS 3 Zrotation Xrotation Yrotation\n"
      << "  JOINT Neck\n  {\n   OFFSET 0 40 0\n   CHANNELS 3 Zrotation Xrotation Yrotation\n"
      << "   JOINT Head\n   {\n    OFFSET 0 10 0\n    CHANNELS 3 Zrotation Xrotation Yrotation\n"
      << "    End Site\n    {\n     OFFSET 0 15 0\n    }\n   }\n  }\n";
    for (int side : {1, -1}) {
        const char* s = side > 0 ? "Left" : "Right";
        b << "  JOINT " << s << "Shoulder\n  {\n   OFFSET " << 5 * side
          << " 35 0\n   CHANNELS 3 Zrotation Xrotation Yrotation\n"
          << "   JOINT " << s << "Arm\n   {\n    OFFSET " << 12 * side
          << " 0 0\n    CHANNELS 3 Zrotation Xrotation Yrotation\n"
          << "    JOINT " << s << "ForeArm\n    {\n     OFFSET " << 26 * side
          << " 0 0\n     CHANNELS 3 Zrotation Xrotation Yrotation\n"
          << "     JOINT " << s << "Hand\n     {\n      OFFSET " << 24 * side
          << " 0 0\n      CHANNELS 3 Zrotation Xrotation Yrotation\n"
          << "      End Site\n      {\n       OFFSET " << 8 * side
          << " 0 0\n      }\n     }\n    }\n   }\n  }\n";
    }
    b << " }\n";
    for (int side : {1, -1}) {
        const char* s = side > 0 ? "Left" : "Right";
        b << " JOINT " << s << "UpLeg\n {\n  OFFSET " << 9 * side
          << " -3 0\n  CHANNELS 3 Zrotation Xrotation Yrotation\n"
          << "  JOINT " << s
          << "Leg\n  {\n   OFFSET 0 -41 0\n   CHANNELS 3 Zrotation Xrotation Yrotation\n"
          << "   JOINT " << s
          << "Foot\n   {\n    OFFSET 0 -42 0\n    CHANNELS 3 Zrotation Xrotation Yrotation\n"
          << "    JOINT " << s
          << "ToeBase\n    {\n     OFFSET 0 -8 12\n     CHANNELS 3 Zrotation Xrotation Yrotation\n"
          << "     End Site\n     {\n      OFFSET 0 0 5\n     }\n    }\n   }\n  }\n }\n";
    }
    b << "}\nMOTION\nFrames: " << frames << "\nFrame Time: 0.0333333\n";
    // Channel order: Hips(6), Spine, Neck, Head, L shoulder/arm/forearm/hand, R ..., L leg x4, R
    // leg x4.
    for (int k = 0; k < frames; ++k) {
        const double t = k / 30.0, w = deg * std::sin(2 * 3.14159265358979 * hz * t);
        b << 20.0 * t << " 94 " << 2.0 * std::sin(t) << " 0 0 0";
        b << " 0 " << 0.1 * w << " 0 0 0 0 0 0 0";  // spine, neck, head
        for (int side : {1, -1})
            b << " 0 0 0 " << side * w << " 0 0 " << side * 0.5 * w << " 0 0 0 0 0";
        for (int q = 0; q < 8; ++q) b << " 0 0 0";
        b << "\n";
    }
    return b.str();
}

std::vector<std::string> lines_of(const std::string& text) {
    std::vector<std::string> out;
    std::istringstream in(text);
    for (std::string l; std::getline(in, l);) out.push_back(l);
    return out;
}

std::vector<double> column(const std::string& csv_text, const std::string& name) {
    const auto lines = lines_of(csv_text);
    std::vector<std::string> head;
    {
        std::istringstream h(lines.at(0));
        for (std::string c; std::getline(h, c, ',');) head.push_back(c);
    }
    const auto idx = std::find(head.begin(), head.end(), name) - head.begin();
    std::vector<double> v;
    for (std::size_t r = 1; r < lines.size(); ++r) {
        std::istringstream row(lines[r]);
        std::string c;
        for (long q = 0; q <= idx; ++q) std::getline(row, c, ',');
        v.push_back(c == "nan" ? std::nan("") : std::stod(c));
    }
    return v;
}

// test::run_cli() empties test::temp_dir() (it puts its stdout/stderr there), so the inputs and
// outputs of these tests live in a sibling directory.
fs::path data_dir() {
    const fs::path p = test::temp_dir().string() + ".data";
    fs::remove_all(p);
    fs::create_directories(p);
    return p;
}

struct Files {
    fs::path dir, calm, lively;
};
Files make_files() {
    Files f;
    f.dir = data_dir();
    f.calm = f.dir / "calm.bvh";
    f.lively = f.dir / "lively.bvh";
    write_file_atomically(f.calm, wave_bvh(0.5, 20));
    write_file_atomically(f.lively, wave_bvh(2.0, 60));
    return f;
}

TEST(AnalyzeCli, WritesCsvWithExactHeaderAndSummary) {
    const Files f = make_files();
    const fs::path out = f.dir / "out";
    const auto r =
        test::run_cli({"analyze", f.calm.string(), f.lively.string(), "-o", out.string()});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const std::string csv = read_file(out / "calm.descriptors.csv");
    const auto lines = lines_of(csv);
    EXPECT_EQ(lines.at(0), kHeader);
    // 60 frames at 30 fps span 59/30 s: floor(59/30·200) + 1 = 394 frames at 200 Hz.
    EXPECT_EQ(lines.size(), 1u + 394u);
    for (const std::string name :
         {"bounding_volume", "flow_effort", "time_effort", "weight_effort", "extensiveness"})
        for (double v : column(csv, name)) ASSERT_TRUE(std::isfinite(v)) << name;
    EXPECT_NEAR(column(csv, "time_s").at(200), 1.0, 1e-12);
    const auto j = nlohmann::json::parse(read_file(out / "lively.summary.json"));
    EXPECT_EQ(j["interpolant"], "natural cubic spline");
    EXPECT_EQ(j["rate_hz"], 200.0);
    EXPECT_EQ(j["options"]["weights"], "uniform");
    for (const char* k : {"mean", "std", "min", "max", "p5", "p95"})
        EXPECT_TRUE(j["descriptors"]["weight_effort"].contains(k)) << k;
    // The livelier wave has the larger Time and Weight Effort.
    const auto jc = nlohmann::json::parse(read_file(out / "calm.summary.json"));
    for (const char* d : {"time_effort", "weight_effort", "flow_effort"})
        EXPECT_GT(j["descriptors"][d]["mean"].get<double>(),
                  jc["descriptors"][d]["mean"].get<double>())
            << d;
}

TEST(AnalyzeCli, CalibrationAddsNormalisedColumnsAndMismatchIsRefused) {
    const Files f = make_files();
    const fs::path cal = f.dir / "cal.json", out = f.dir / "out";
    auto r = test::run_cli({"calibrate", f.calm.string(), f.lively.string(), "-o", cal.string()});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const auto j = nlohmann::json::parse(read_file(cal));
    EXPECT_EQ(j["format"], "iamatree-calibration");
    EXPECT_EQ(j["version"], 1);
    EXPECT_EQ(j["mode"], "robust");
    EXPECT_EQ(j["motions"].size(), 2u);
    for (const char* k : {"lo", "hi", "min", "max", "p1", "p99"})
        EXPECT_TRUE(j["descriptors"]["flow_effort"].contains(k));

    r = test::run_cli(
        {"analyze", f.lively.string(), "-o", out.string(), "--calibration", cal.string()});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const std::string csv = read_file(out / "lively.descriptors.csv");
    EXPECT_EQ(lines_of(csv).at(0).rfind(std::string(kHeader) + ",n_com_x,", 0), 0u);
    for (const std::string name : {"n_bounding_volume", "n_flow_effort", "n_extensiveness"})
        for (double v : column(csv, name)) {
            ASSERT_GE(v, 0.0);
            ASSERT_LE(v, 1.0);
        }
    // Calibration at 200 Hz, analysis at 100 Hz: a clear input error naming the file.
    r = test::run_cli({"analyze", f.lively.string(), "-o", out.string(), "--calibration",
                       cal.string(), "--rate", "100"});
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find("cal.json"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("Hz"), std::string::npos) << r.err;
    // A calibration missing a descriptor is refused too.
    auto j2 = j;
    j2["descriptors"].erase("space_effort");
    write_file_atomically(f.dir / "partial.json", j2.dump());
    r = test::run_cli({"analyze", f.lively.string(), "-o", out.string(), "--calibration",
                       (f.dir / "partial.json").string()});
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find("space_effort"), std::string::npos) << r.err;
    write_file_atomically(f.dir / "junk.json", "{oops");
    r = test::run_cli({"analyze", f.lively.string(), "-o", out.string(), "--calibration",
                       (f.dir / "junk.json").string()});
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find("junk.json"), std::string::npos) << r.err;
}

TEST(AnalyzeCli, BadInputsAreExitTwo) {
    const Files f = make_files();
    write_file_atomically(f.dir / "broken.bvh", "HIERARCHY\nROOT Hips\n{\n");
    auto r =
        test::run_cli({"analyze", (f.dir / "broken.bvh").string(), "-o", (f.dir / "o").string()});
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_FALSE(fs::exists(f.dir / "o" / "broken.descriptors.csv"));
    r = test::run_cli({"analyze", f.calm.string(), "--weights", "heavy"});
    EXPECT_EQ(r.exit_code, 2);
    fs::create_directories(f.dir / "sub");
    fs::copy_file(f.calm, f.dir / "sub" / "calm.bvh");
    r = test::run_cli({"analyze", f.calm.string(), (f.dir / "sub" / "calm.bvh").string(), "-o",
                       (f.dir / "o").string()});
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find("stem"), std::string::npos) << r.err;
    r = test::run_cli(
        {"calibrate", f.calm.string(), "-o", (f.dir / "c.json").string(), "--mode", "median"});
    EXPECT_EQ(r.exit_code, 2);
}

TEST(AnalyzeCli, OptionsRun) {
    const Files f = make_files();
    const auto r =
        test::run_cli({"analyze", f.lively.string(), "-o", (f.dir / "o").string(), "--weights",
                       "mass", "--window", "centred", "--lowpass", "10", "--gaps", "skip"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const auto j = nlohmann::json::parse(read_file(f.dir / "o" / "lively.summary.json"));
    EXPECT_EQ(j["options"]["weights"], "mass");
    EXPECT_EQ(j["options"]["window"], "centred");
    EXPECT_EQ(j["options"]["lowpass"], 10.0);
}

TEST(AnalyzeCli, PlotWritesPngAndPdfPerDescriptor) {
    if (std::system("command -v gnuplot >/dev/null 2>&1") != 0)
        GTEST_SKIP() << "gnuplot not installed";
    const Files f = make_files();
    const fs::path out = f.dir / "out";
    const auto r = test::run_cli(
        {"analyze", f.calm.string(), f.lively.string(), "-o", out.string(), "--plot"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    for (const char* d : {"flow_effort", "com_x", "extensiveness"})
        for (const char* ext : {".png", ".pdf"}) {
            const fs::path p = out / "plots" / (std::string(d) + ext);
            ASSERT_TRUE(fs::exists(p)) << p;
            EXPECT_GT(fs::file_size(p), 1000u) << p;
        }
    const std::string gp = read_file(out / "plots" / "descriptors.gp");
    EXPECT_NE(gp.find("'calm'"), std::string::npos);
    EXPECT_NE(gp.find("Flow Effort [m/s³]"), std::string::npos);
}

// Width and height of a PNG from its IHDR chunk.
std::pair<int, int> png_size(const fs::path& p) {
    const std::string b = read_file(p);
    auto be32 = [&](std::size_t at) {
        return (static_cast<unsigned char>(b[at]) << 24) |
               (static_cast<unsigned char>(b[at + 1]) << 16) |
               (static_cast<unsigned char>(b[at + 2]) << 8) | static_cast<unsigned char>(b[at + 3]);
    };
    return {static_cast<int>(be32(16)), static_cast<int>(be32(20))};
}

TEST(AnalyzeCli, PlotFigureViewSizeLabelsAndAMovableScript) {
    if (std::system("command -v gnuplot >/dev/null 2>&1") != 0)
        GTEST_SKIP() << "gnuplot not installed";
    const Files f = make_files();
    const fs::path out = f.dir / "paper";
    const auto r = test::run_cli({"analyze", f.calm.string(), f.lively.string(), "-o", out.string(),
                                  "--plot", "--plot-view", "both", "--plot-size", "9x5cm",
                                  "--labels", "calm=Calm motion"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    for (const char* name : {"figure.png", "figure.pdf", "weight_effort.png", "com_x.pdf"})
        EXPECT_TRUE(fs::exists(out / "plots" / name)) << name;
    // 9 x 5 cm at 200 dpi; the PDF's page is 9 x 5 cm (255.1 x 141.7 pt, cairo writes whole pt).
    EXPECT_EQ(png_size(out / "plots" / "figure.png"), std::make_pair(709, 394));
    const std::string pdf = read_file(out / "plots" / "figure.pdf");
    EXPECT_NE(pdf.find("/MediaBox [ 0 0 255 141 ]"), std::string::npos);
    const std::string gp = read_file(out / "plots" / "descriptors.gp");
    EXPECT_NE(gp.find("title 'Calm motion'"), std::string::npos);
    EXPECT_NE(gp.find("title 'lively'"), std::string::npos);  // unlabelled stems stay
    EXPECT_EQ(gp.find(out.string()), std::string::npos) << "the script names absolute paths";
    // Move the folder, delete the figures, rerun the script from elsewhere: they come back.
    const fs::path moved = f.dir / "elsewhere" / "moved";
    fs::create_directories(moved.parent_path());
    fs::rename(out, moved);
    fs::remove(moved / "plots" / "figure.png");
    fs::remove(moved / "plots" / "flow_effort.pdf");
    const std::string cmd =
        "cd / && gnuplot '" + (moved / "plots" / "descriptors.gp").string() + "' > /dev/null 2>&1";
    ASSERT_EQ(std::system(cmd.c_str()), 0);
    EXPECT_EQ(png_size(moved / "plots" / "figure.png"), std::make_pair(709, 394));
    EXPECT_TRUE(fs::exists(moved / "plots" / "flow_effort.pdf"));
}

TEST(AnalyzeCli, BadPlotOptionsExit2NamingTheValue) {
    const Files f = make_files();
    const std::string o = (f.dir / "bad").string();
    auto run = [&](std::vector<std::string> extra) {
        std::vector<std::string> args = {"analyze", f.calm.string(), "-o", o};
        args.insert(args.end(), extra.begin(), extra.end());
        return test::run_cli(args);
    };
    struct Case {
        std::vector<std::string> args;
        const char* message;
    };
    const Case cases[] = {
        {{"--plot", "--plot-size", "3.5x2"}, "--plot-size '3.5x2': no unit"},
        {{"--plot", "--plot-size", "0.2x2in"}, "more than 0.5 in"},
        {{"--plot", "--plot-size", "wide"}, "no 'x'"},
        {{"--plot", "--labels", "sad=Sad"}, "'sad' is not the file stem of an input"},
        {{"--plot", "--labels", "calm"}, "expected STEM=LABEL"},
        {{"--plot", "--labels", "calm=A,calm=B"}, "given twice"},
        {{"--labels", "calm=Calm"}, "apply to --plot"},
        {{"--plot-view", "figure"}, "apply to --plot"},
        {{"--plot", "--plot-view", "stacked"}, "stacked"},
    };
    for (const Case& c : cases) {
        const auto r = run(c.args);
        EXPECT_EQ(r.exit_code, 2) << c.message;
        EXPECT_NE(r.err.find(c.message), std::string::npos) << r.err;
    }
    EXPECT_FALSE(fs::exists(f.dir / "bad" / "calm.descriptors.csv"));  // refused before work
}

// Orderings that hold robustly in the raw kinematics (issue 4, "Checked by"): Time and Weight
// Effort of angry and happy above sad, on both shared contents.
TEST(AnalyzeCli, BandaiEmotionOrderings) {
    IAT_REQUIRE_SHARED(bandai, "motions/bandai/dataset-1_bow_sad_001.bvh");
    const fs::path dir = bandai.parent_path(), out = data_dir();
    for (const std::string content : {"bow", "bye"}) {
        std::vector<std::string> args = {"analyze", "-o", out.string()};
        for (const char* s : {"happy", "angry", "sad"})
            args.push_back((dir / ("dataset-1_" + content + "_" + s + "_001.bvh")).string());
        const auto r = test::run_cli(args);
        ASSERT_EQ(r.exit_code, 0) << r.err;
        auto mean = [&](const char* style, const char* d) {
            const auto j = nlohmann::json::parse(
                read_file(out / ("dataset-1_" + content + "_" + style + "_001.summary.json")));
            return j["descriptors"][d]["mean"].get<double>();
        };
        for (const char* d : {"time_effort", "weight_effort"}) {
            EXPECT_GT(mean("happy", d), mean("sad", d)) << content << " " << d;
            EXPECT_GT(mean("angry", d), mean("sad", d)) << content << " " << d;
        }
    }
}

}  // namespace
}  // namespace iamatree
