// `iamatree study` through the real binary: make --no-render, make without ffmpeg,
// bad study files, the server killed mid-study (nothing answered is lost), SIGTERM stops it
// cleanly, and analyze writes the report.
#include <gtest/gtest.h>
#include <httplib.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "core/atomic_file.h"
#include "study/answers.h"
#include "study/design.h"
#include "study/study_fixture.h"

namespace iamatree::study {
namespace {
namespace fs = std::filesystem;
using iamatree::test::run_cli;
using nlohmann::json;

std::string binary() {
    const char* env = std::getenv("IAT_BINARY");
    return env ? env : IAT_STUDY_TEST_BINARY;
}

// `iamatree study serve DIR --port 0` as a child; its first stdout line names the port.
struct ServerProcess {
    pid_t pid = -1;
    int port = 0;
    explicit ServerProcess(const fs::path& dir) {
        int fds[2];
        if (pipe(fds) != 0) return;
        pid = fork();
        if (pid == 0) {
            dup2(fds[1], 1);
            close(fds[0]);
            close(fds[1]);
            const std::string bin = binary(), d = dir.string();
            execl(bin.c_str(), bin.c_str(), "study", "serve", d.c_str(), "--port", "0",
                  static_cast<char*>(nullptr));
            _exit(127);
        }
        close(fds[1]);
        std::string line;
        char c = 0;
        while (read(fds[0], &c, 1) == 1 && c != '\n') line += c;
        close(fds[0]);
        const auto colon = line.rfind(':');
        if (colon != std::string::npos) port = std::atoi(line.c_str() + colon + 1);
    }
    int stop(int sig) {
        kill(pid, sig);
        int status = 0;
        waitpid(pid, &status, 0);
        pid = -1;
        return status;
    }
    ~ServerProcess() {
        if (pid > 0) stop(SIGKILL);
    }
};

json answer(const Design& d, const std::string& p, int trial) {
    return {{"participant", p},     {"stimulus", d.orders.at(p)[static_cast<std::size_t>(trial)]},
            {"trial", trial},       {"valence", 1 + trial},
            {"arousal", 7 - trial}, {"adjective", "Soft"},
            {"rt_ms", 10 * trial}};
}

TEST(StudyCli, MakeNoRenderWritesTheDesign) {
    const fs::path dir = iamatree::test::temp_dir();
    const fs::path file = test::write_study(dir, test::study_toml(12, test::kPathOnly));
    const auto r =
        run_cli({"study", "make", file.string(), "-o", (dir / "s").string(), "--no-render"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const json out = json::parse(r.out);
    EXPECT_EQ(out["stimuli"], 6);
    EXPECT_EQ(out["orders"], "williams");  // 12 participants, 6 stimuli
    EXPECT_EQ(out["clips"], false);
    const Design d = load_design(dir / "s");
    EXPECT_EQ(d.participants.size(), 12u);
    // The page written into DIR is the one in the source tree.
    EXPECT_EQ(read_file(dir / "s/study.js"),
              read_file(iamatree::test::source_dir() / "src/study/page/study.js"));
}

TEST(StudyCli, MakeRefusesToRelabelStoredAnswers) {
    const fs::path dir = iamatree::test::temp_dir();
    const fs::path file = test::write_study(dir, test::study_toml(2, test::kPathOnly));
    const std::string out = (dir / "s").string();
    ASSERT_EQ(run_cli({"study", "make", file.string(), "-o", out, "--no-render"}).exit_code, 0);
    std::ofstream(dir / "s/answers.jsonl") << "{}\n";
    // The same study again is fine (e.g. to render the clips later)...
    EXPECT_EQ(run_cli({"study", "make", file.string(), "-o", out, "--no-render"}).exit_code, 0);
    // ...another seed (other orders) is refused, and nothing is rewritten.
    const std::string orders = read_file(dir / "s/orders.json");
    std::string changed = test::study_toml(2, test::kPathOnly);
    changed.replace(changed.find("seed = 7"), 8, "seed = 8");
    std::ofstream(file) << changed;
    const auto r = run_cli({"study", "make", file.string(), "-o", out, "--no-render"});
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find("already holds answers"), std::string::npos) << r.err;
    EXPECT_EQ(read_file(dir / "s/orders.json"), orders);
}

// `make` checks its tools before writing anything: without ffmpeg on PATH it stops at once.
TEST(StudyCli, MakeWithoutFfmpegStopsClearly) {
    const fs::path dir = iamatree::test::temp_dir();
    const fs::path file = test::write_study(dir, test::study_toml(1, test::kPathOnly));
    const fs::path no_tools = dir / "no-tools";
    fs::create_directories(no_tools);
    const char* path = std::getenv("PATH");
    const std::string saved = path ? path : "";
    setenv("PATH", no_tools.c_str(), 1);  // the child inherits it; the binary is run by path
    const auto r = run_cli({"study", "make", file.string(), "-o", (dir / "s").string()});
    setenv("PATH", saved.c_str(), 1);
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_NE(r.err.find("iamatree: error: "), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("needs ffmpeg on PATH"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(dir / "s/manifest.json"));
}

// The real rendering path, once `render --renderer` (issue #12) and `clip` (issue #13) are in the
// build: a one-clip study of the demo motion is rendered and encoded, then kept by its hash.
TEST(StudyCli, MakeRendersThenReusesClipsByHash) {
    if (run_cli({"clip", "--help"}).out.find("iamatree clip") == std::string::npos)
        GTEST_SKIP() << "this build has no `clip` command (issue #13)";
    const fs::path src = iamatree::test::source_dir();
    if (run_cli(
            {"render", (src / "scenes/demo.toml").string(), "--renderer", "path", "--list-frames"})
            .exit_code != 0)
        GTEST_SKIP() << "this build's `render` has no --renderer option (issue #12)";
    const fs::path dir = iamatree::test::temp_dir();
    const fs::path file = dir / "one.toml";
    std::ofstream(file) << "participants = 1\n[render]\nscene = \""
                        << (src / "scenes/demo.toml").string()
                        << "\"\nwidth = 64\nheight = 36\nspp = 1\nfps = 10\n"
                           "[[motion]]\nemotion = \"happy\"\nmotion = \""
                        << (src / "motions/happy.bvh").string()
                        << "\"\n[[chunk]]\nname = \"a\"\nstart_s = 0\nend_s = 0.4\n"
                           "[[condition]]\nname = \"path\"\n";
    const std::string out = (dir / "s").string();
    auto r = run_cli({"study", "make", file.string(), "-o", out, "--threads", "1"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(json::parse(r.out)["rendered"], 1);
    EXPECT_GT(fs::file_size(dir / "s/clips/s01.mp4"), 0u);
    EXPECT_TRUE(load_design(dir / "s").clips_rendered);
    r = run_cli({"study", "make", file.string(), "-o", out});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(json::parse(r.out)["reused"], 1);
    EXPECT_EQ(json::parse(r.out)["rendered"], 0);
}

// The paper's character condition: each emotion's capture as a stick figure alone, from a scene
// that also holds a tree (scenes/character.toml; render.subjects drops the tree).
TEST(StudyCli, MakeRendersTheCharacterCondition) {
    const fs::path src = iamatree::test::source_dir();
    const fs::path dir = iamatree::test::temp_dir();
    const fs::path file = dir / "character.toml";
    std::ofstream(file) << "participants = 1\n[render]\nscene = \""
                        << (src / "scenes/demo.toml").string()
                        << "\"\nwidth = 64\nheight = 36\nfps = 10\n"
                           "[[motion]]\nemotion = \"sad\"\nmotion = \""
                        << (src / "motions/sad.bvh").string()
                        << "\"\n[[chunk]]\nname = \"a\"\nstart_s = 0\nend_s = 0.4\n"
                           "[[condition]]\nname = \"character\"\nscene = \""
                        << (src / "scenes/character.toml").string() << "\"\n";
    const std::string out = (dir / "s").string();
    auto r = run_cli({"study", "make", file.string(), "-o", out, "--threads", "1"});
    if (r.exit_code == 2 && r.err.find("refuses this scene") != std::string::npos &&
        run_cli({"render", (src / "scenes/character.toml").string(), "--renderer", "raster",
                 "--frames", "0", "-o", (dir / "probe.png").string()})
                .exit_code == 1)
        GTEST_SKIP() << "no GL here: " << r.err;
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(json::parse(r.out)["rendered"], 1);
    EXPECT_GT(fs::file_size(dir / "s/clips/s01.mp4"), 0u);
    // What make asks render for (-D render.subjects=performers) drops the scene's tree: it is
    // not even simulated.
    const std::string attrs = run_cli({"render", (src / "scenes/character.toml").string(), "-D",
                                       "render.subjects=performers", "--list-frames"})
                                  .err;
    EXPECT_EQ(attrs.find("simulating"), std::string::npos) << attrs;
}

TEST(StudyCli, BadStudyFileIsAnInputError) {
    const fs::path dir = iamatree::test::temp_dir();
    const fs::path file =
        test::write_study(dir, test::study_toml(1, test::kPathOnly) + "[render]\nspp = 0\n");
    const auto r =
        run_cli({"study", "make", file.string(), "-o", (dir / "s").string(), "--no-render"});
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find("study.toml:"), std::string::npos) << r.err;
}

TEST(StudyCli, KilledServerLosesNothingAnswered) {
    const fs::path dir = test::make_study_dir(test::study_toml(2, test::kPathOnly));
    const Design d = load_design(dir);
    {
        ServerProcess server(dir);
        ASSERT_GT(server.port, 0);
        httplib::Client c("127.0.0.1", server.port);
        for (int t = 0; t < 4; ++t) {
            auto r = c.Post("/api/answer", answer(d, "P01", t).dump(), "application/json");
            ASSERT_TRUE(r);
            ASSERT_EQ(r->status, 200) << r->body;
        }
        const int status = server.stop(SIGKILL);
        EXPECT_TRUE(WIFSIGNALED(status));
    }
    // Every acknowledged answer is on disk, whole.
    AnswerFile f = read_answers(dir / "answers.jsonl");
    EXPECT_TRUE(f.problems.empty());
    ASSERT_EQ(f.answers.size(), 4u);
    // Restarted, the participant resumes at trial 4; SIGTERM then stops it cleanly (exit 0).
    ServerProcess again(dir);
    ASSERT_GT(again.port, 0);
    httplib::Client c("127.0.0.1", again.port);
    auto p = c.Get("/api/progress?participant=P01");
    ASSERT_TRUE(p);
    EXPECT_EQ(json::parse(p->body)["next_trial"], 4);
    auto r = c.Post("/api/answer", answer(d, "P01", 4).dump(), "application/json");
    ASSERT_TRUE(r);
    EXPECT_EQ(r->status, 200);
    const int status = again.stop(SIGTERM);
    ASSERT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), 0);
    f = read_answers(dir / "answers.jsonl");
    EXPECT_EQ(f.answers.size(), 5u);
}

TEST(StudyCli, AnalyzeWritesTheReport) {
    const fs::path dir = test::make_study_dir(test::study_toml(2, test::kRasterAndPath));
    const Design d = load_design(dir);
    std::string lines;
    for (const std::string& p : d.participants)
        for (int t = 0; t < 12; ++t) {
            json a = answer(d, p, t);
            a["valence"] = 1 + t % 7;
            a["arousal"] = 1 + (t + 3) % 7;
            lines += a.dump() + "\n";
        }
    lines += "{\"participant\": \"P01\", \"stim";  // a torn tail, reported and skipped
    write_file_atomically(dir / "answers.jsonl", lines);
    const fs::path out = dir / "report";
    const auto r = run_cli({"study", "analyze", dir.string(), "-o", out.string(), "--no-plots"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.err.find("unterminated"), std::string::npos) << r.err;
    const json summary = json::parse(r.out);
    EXPECT_EQ(summary["answers"], 24);
    for (const char* f : {"confusion.csv", "ratings.csv", "paired.csv", "report.json", "report.md"})
        EXPECT_TRUE(fs::is_regular_file(out / f)) << f;
    const auto missing =
        run_cli({"study", "analyze", (dir / "nothing").string(), "-o", out.string()});
    EXPECT_EQ(missing.exit_code, 2);
    EXPECT_NE(missing.err.find("manifest.json"), std::string::npos) << missing.err;
}

}  // namespace
}  // namespace iamatree::study
