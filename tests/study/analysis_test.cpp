// A synthetic panel with known means, intervals, confusion matrix and paired tests, analysed
// and reproduced exactly; the report files, charts included.
#include "study/analysis.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "core/atomic_file.h"
#include "study/answers.h"
#include "study/plot_charts.h"
#include "study/process.h"
#include "study/study_fixture.h"

namespace iamatree::study {
namespace {
namespace fs = std::filesystem;
using nlohmann::json;

// 4 participants x (2 emotions x 3 chunks x 2 conditions). Valence = base + delta(participant)
// with deltas -1, 0, 0, +1 (so each cell's mean is the base exactly); arousal = a constant per
// cell; the adjective depends on the chunk, except participant 4 who always says "Calm".
const std::map<std::string, std::map<std::string, int>> kValence = {
    {"happy", {{"raster", 5}, {"path", 6}}}, {"sad", {{"raster", 3}, {"path", 3}}}};
const std::map<std::string, std::map<std::string, int>> kArousal = {
    {"happy", {{"raster", 6}, {"path", 5}}}, {"sad", {{"raster", 2}, {"path", 1}}}};
const int kDelta[4] = {-1, 0, 0, 1};

std::string adjective_for(const Stimulus& s, int p) {
    if (p == 3) return "Calm";
    if (s.emotion == "happy")
        return s.chunk == "a" ? "Happy" : s.chunk == "b" ? "Very Happy" : "Cool";
    return s.chunk == "c" ? "Very Sad" : "Sad";
}

AnswerFile panel(const Design& d) {
    AnswerFile f;
    for (int p = 0; p < 4; ++p) {
        const std::string id = d.participants[static_cast<std::size_t>(p)];
        const auto& order = d.orders.at(id);
        for (std::size_t t = 0; t < order.size(); ++t) {
            const Stimulus& s = *d.find_stimulus(order[t]);
            f.answers.push_back({{"participant", id},
                                 {"stimulus", s.id},
                                 {"trial", t},
                                 {"valence", kValence.at(s.emotion).at(s.condition) + kDelta[p]},
                                 {"arousal", kArousal.at(s.emotion).at(s.condition)},
                                 {"adjective", adjective_for(s, p)},
                                 {"rt_ms", 100}});
        }
    }
    return f;
}

const RatingCell& cell(const StudyAnalysis& a, const std::string& item,
                       const std::string& condition, const std::string& emotion,
                       const std::string& chunk = "") {
    for (const RatingCell& c : a.ratings)
        if (c.item == item && c.condition == condition && c.emotion == emotion && c.chunk == chunk)
            return c;
    throw std::runtime_error("no cell");
}

class AnalysisTest : public ::testing::Test {
protected:
    void SetUp() override {
        const std::string groups =
            "[[ratings.group]]\nname = \"Cool\"\nadjectives = [\"Cool\"]\n"
            "[[ratings.group]]\nname = \"Happy\"\nadjectives = [\"Happy\", \"Very Happy\"]\n"
            "[[ratings.group]]\nname = \"Sad\"\nadjectives = [\"Sad\", \"Very Sad\"]\n";
        dir = test::make_study_dir(test::study_toml(4, test::kRasterAndPath, groups));
        design = load_design(dir);
        analysis = analyze_answers(design, panel(design));
    }
    fs::path dir;
    Design design;
    StudyAnalysis analysis;
};

TEST_F(AnalysisTest, MeansAndIntervalsAreTheKnownOnes) {
    EXPECT_EQ(analysis.answers, 48);
    EXPECT_EQ(analysis.participants, 4);
    EXPECT_TRUE(analysis.problems.empty());
    const double t11 = student_t_quantile(0.975, 11);
    for (const auto& [emotion, by_condition] : kValence)
        for (const auto& [condition, base] : by_condition) {
            const RatingCell& v = cell(analysis, "valence", condition, emotion);
            EXPECT_EQ(v.stats.n, 12);
            EXPECT_DOUBLE_EQ(v.stats.mean, base);
            // Values base-1 x3, base x6, base+1 x3: sum of squares 6.
            EXPECT_NEAR(v.stats.sd, std::sqrt(6.0 / 11.0), 1e-12);
            EXPECT_NEAR(v.stats.ci_high - base, t11 * std::sqrt(6.0 / 11.0) / std::sqrt(12.0),
                        1e-12);
            const RatingCell& a = cell(analysis, "arousal", condition, emotion);
            EXPECT_DOUBLE_EQ(a.stats.mean, kArousal.at(emotion).at(condition));
            EXPECT_EQ(a.stats.sd, 0.0);
            EXPECT_EQ(a.stats.ci_low, a.stats.mean);
            // Per chunk: 4 answers, the same mean.
            EXPECT_EQ(cell(analysis, "valence", condition, emotion, "b").stats.n, 4);
            EXPECT_DOUBLE_EQ(cell(analysis, "valence", condition, emotion, "b").stats.mean, base);
        }
    // Pooled over conditions: happy valence (5 + 6) / 2, n = 24.
    EXPECT_EQ(cell(analysis, "valence", "all", "happy").stats.n, 24);
    EXPECT_DOUBLE_EQ(cell(analysis, "valence", "all", "happy").stats.mean, 5.5);
    EXPECT_DOUBLE_EQ(cell(analysis, "arousal", "all", "sad").stats.mean, 1.5);
}

TEST_F(AnalysisTest, ConfusionMatrixIsTheKnownOne) {
    auto row = [&](const std::string& condition, const std::string& emotion) {
        for (const ConfusionRow& r : analysis.confusion)
            if (r.condition == condition && r.emotion == emotion) return r;
        throw std::runtime_error("no row");
    };
    auto count = [&](const ConfusionRow& r, const std::string& adj) {
        for (std::size_t k = 0; k < design.adjectives.size(); ++k)
            if (design.adjectives[k] == adj) return r.counts[k];
        return -1;
    };
    for (const char* condition : {"raster", "path"}) {
        const ConfusionRow h = row(condition, "happy");
        EXPECT_EQ(h.total, 12);
        EXPECT_EQ(count(h, "Happy"), 3);
        EXPECT_EQ(count(h, "Very Happy"), 3);
        EXPECT_EQ(count(h, "Cool"), 3);
        EXPECT_EQ(count(h, "Calm"), 3);
        EXPECT_EQ(count(h, "Sad"), 0);
        const ConfusionRow s = row(condition, "sad");
        EXPECT_EQ(count(s, "Sad"), 6);
        EXPECT_EQ(count(s, "Very Sad"), 3);
        EXPECT_EQ(count(s, "Calm"), 3);
        EXPECT_EQ(count(s, "Neutral"), 0);
    }
    // Grouped as the paper's Table 2 (Calm in no group, left out): happy -> Cool 3, Happy 6.
    const ConfusionRow h = row("path", "happy");
    EXPECT_EQ(h.grouped_total, 9);
    EXPECT_EQ(h.group_counts, (std::vector<int>{3, 6, 0}));
    EXPECT_EQ(row("raster", "sad").group_counts, (std::vector<int>{0, 0, 9}));
    EXPECT_EQ(row("all", "sad").total, 24);
    EXPECT_EQ(count(row("all", "sad"), "Sad"), 12);
}

TEST_F(AnalysisTest, PairedComparisonsAreTheKnownOnes) {
    auto find = [&](const std::string& item, const std::string& emotion) {
        for (const PairedComparison& p : analysis.paired)
            if (p.item == item && p.emotion == emotion) return p;
        throw std::runtime_error("no comparison");
    };
    // happy valence raster - path = -1 for all 4: tied ranks 2.5, W+ 0, W- 10; normal with
    // tie correction: var = 4*5*9/24 - (4^3 - 4)/48 = 6.25, z = -(5 - 0.5)/2.5 = -1.8.
    const PairedComparison hv = find("valence", "happy");
    EXPECT_EQ(hv.condition_a, "raster");
    EXPECT_EQ(hv.condition_b, "path");
    EXPECT_EQ(hv.test.n, 4);
    EXPECT_EQ(hv.test.method, "normal");
    EXPECT_EQ(hv.test.w_plus, 0);
    EXPECT_EQ(hv.test.w_minus, 10);
    EXPECT_NEAR(hv.test.z, -1.8, 1e-12);
    EXPECT_NEAR(hv.test.p, std::erfc(1.8 / std::sqrt(2.0)), 1e-12);
    // sad valence: identical in both conditions -> every difference zero -> p = 1.
    const PairedComparison sv = find("valence", "sad");
    EXPECT_EQ(sv.test.method, "none");
    EXPECT_EQ(sv.test.n_zero, 4);
    EXPECT_EQ(sv.test.p, 1.0);
}

TEST_F(AnalysisTest, ReportFilesAndCompleteCharts) {
    if (run_process({"gnuplot", "--version"}, true) != 0)
        GTEST_SKIP() << "gnuplot not on PATH (Debian package gnuplot-nox)";
    const fs::path out = iamatree::test::temp_dir() / "report";
    write_report(design, analysis, out, true);
    for (const char* f : {"confusion.csv", "ratings.csv", "paired.csv", "report.json", "report.md"})
        EXPECT_TRUE(fs::is_regular_file(out / f)) << f;
    for (const char* e : {"happy", "sad"}) {
        EXPECT_TRUE(png_complete(out / (std::string("valence_arousal_") + e + ".png"))) << e;
        EXPECT_TRUE(pdf_complete(out / (std::string("valence_arousal_") + e + ".pdf"))) << e;
    }
    for (const auto& entry : fs::directory_iterator(out))
        EXPECT_EQ(entry.path().string().find(".tmp"), std::string::npos) << entry.path();
    const json report = json::parse(read_file(out / "report.json"));
    EXPECT_EQ(report["answers"], 48);
    const std::string csv = read_file(out / "confusion.csv");
    EXPECT_NE(csv.find("path,happy,Very Happy,3,25\n"), std::string::npos) << csv;
    const std::string grouped = read_file(out / "confusion_grouped.csv");
    EXPECT_NE(grouped.find("path,happy,Happy,6,66.66666667\n"), std::string::npos) << grouped;
    const std::string md = read_file(out / "report.md");
    EXPECT_NE(md.find("| Happy | 66.7% | 0.0% |"), std::string::npos) << md;
    EXPECT_NE(md.find("| valence | path | 6.000 ["), std::string::npos) << md;
}

TEST(ChartChecks, TruncatedFilesAreIncomplete) {
    const fs::path dir = iamatree::test::temp_dir();
    std::ofstream(dir / "a.png", std::ios::binary) << std::string("\x89PNG\r\n\x1a\n", 8) << "xx";
    std::ofstream(dir / "b.pdf") << "%PDF-1.5\n1 0 obj\n";
    std::ofstream(dir / "c.pdf") << "%PDF-1.5\n...\n%%EOF\n";
    EXPECT_FALSE(png_complete(dir / "a.png"));
    EXPECT_FALSE(png_complete(dir / "missing.png"));
    EXPECT_FALSE(pdf_complete(dir / "b.pdf"));
    EXPECT_TRUE(pdf_complete(dir / "c.pdf"));
}

}  // namespace
}  // namespace iamatree::study
