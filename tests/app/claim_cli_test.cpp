// render --claim: workers sharing one range and one folder render every frame exactly once;
// live claims are respected, stale ones taken over. And frames past the animation's end fail
// before the simulation.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <future>
#include <map>
#include <regex>
#include <set>
#include <string>
#include <vector>

#include "support/test_support.h"

namespace fs = std::filesystem;

namespace iamatree {
namespace {

// One tree on the demo's sad motion (read in place), small frames.
fs::path tree_scene(const fs::path& dir) {
    const std::string motion = (test::source_dir() / "motions" / "sad.bvh").string();
    return test::write_text(dir / "s.toml", "[[tree]]\nmotion = \"" + motion +
                                                "\"\n[render]\nwidth = 64\nheight = 36\nspp = 2\n");
}

std::string host() {
    char h[256] = {};
    gethostname(h, sizeof h - 1);
    return h;
}

// Frame number -> how many times a "Saved: '....NNNN.exr'" line names it.
void count_saved(const std::string& out, std::map<int, int>& saved) {
    const std::regex re(R"(Saved: '[^']*\.(\d{4})\.exr')");
    for (std::sregex_iterator it(out.begin(), out.end(), re), end; it != end; ++it)
        ++saved[std::stoi((*it)[1].str())];
}

TEST(ClaimCli, TwoWorkersOverOneRangeRenderEveryFrameOnce) {
    const fs::path dir = test::temp_dir();
    const fs::path scene = tree_scene(dir);
    const std::string pattern = (dir / "out" / "f.####.exr").string();
    auto worker = [&] {
        return test::run_cli({"render", scene.string(), "--frames", "0-11", "-o", pattern,
                              "--claim", "--threads", "1", "--progress", "none"},
                             600);
    };
    auto a = std::async(std::launch::async, worker);
    auto b = std::async(std::launch::async, worker);
    const test::CliResult ra = a.get(), rb = b.get();
    ASSERT_EQ(ra.exit_code, 0) << ra.err;
    ASSERT_EQ(rb.exit_code, 0) << rb.err;
    std::map<int, int> saved;
    count_saved(ra.out, saved);
    count_saved(rb.out, saved);
    for (int f = 0; f <= 11; ++f)
        EXPECT_EQ(saved[f], 1) << "frame " << f << "\n" << ra.out << rb.out;
    EXPECT_EQ(saved.size(), 12u);
    for (const auto& e : fs::directory_iterator(dir / "out"))
        EXPECT_EQ(e.path().string().find(".claim"), std::string::npos) << e.path();
    const auto c = test::run_cli({"check", pattern, "--frames", "0-11", "--scene", scene.string()});
    EXPECT_EQ(c.exit_code, 0) << c.out << c.err;
}

TEST(ClaimCli, LiveClaimsAreSkippedAndStaleOnesTakenOver) {
    const fs::path dir = test::temp_dir();
    const fs::path scene = tree_scene(dir);
    const std::string pattern = (dir / "f.####.exr").string();
    // Frame 1: held by this (live) test process. Frame 2: by a process that has exited.
    test::write_text(dir / "f.0001.exr.claim", "host " + host() + "\npid " +
                                                   std::to_string(getpid()) + "\ntime " +
                                                   std::to_string(time(nullptr)) + "\n");
    const pid_t dead = fork();
    if (dead == 0) _exit(0);
    ASSERT_GT(dead, 0);
    ASSERT_EQ(waitpid(dead, nullptr, 0), dead);
    test::write_text(dir / "f.0002.exr.claim", "host " + host() + "\npid " + std::to_string(dead) +
                                                   "\ntime " + std::to_string(time(nullptr)) +
                                                   "\n");
    // Frame 3: another host's, but older than --claim-stale-after.
    test::write_text(dir / "f.0003.exr.claim", "host elsewhere\npid 1\ntime 1000\n");
    const auto r = test::run_cli({"render", scene.string(), "--frames", "0-3", "-o", pattern,
                                  "--claim", "--claim-stale-after", "3600", "--progress", "none"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    std::map<int, int> saved;
    count_saved(r.out, saved);
    EXPECT_EQ(saved[0], 1);
    EXPECT_EQ(saved[1], 0) << r.out;
    EXPECT_EQ(saved[2], 1) << r.out;
    EXPECT_EQ(saved[3], 1) << r.out;
    EXPECT_NE(r.out.find("Claimed: frame 1"), std::string::npos) << r.out;
    EXPECT_NE(r.err.find("stale claim"), std::string::npos) << r.err;
    EXPECT_TRUE(fs::exists(dir / "f.0001.exr.claim"));  // still the live holder's
    EXPECT_FALSE(fs::exists(dir / "f.0001.exr"));
    for (int f : {0, 2, 3})
        EXPECT_FALSE(fs::exists(dir / ("f.000" + std::to_string(f) + ".exr.claim"))) << f;
    // A frame that is already current is not rendered again by a claiming worker.
    fs::remove(dir / "f.0001.exr.claim");
    const auto again = test::run_cli({"render", scene.string(), "--frames", "0-3", "-o", pattern,
                                      "--claim", "--progress", "none"});
    ASSERT_EQ(again.exit_code, 0) << again.err;
    std::map<int, int> saved_again;
    count_saved(again.out, saved_again);
    EXPECT_EQ(saved_again[1], 1);
    EXPECT_EQ(saved_again.size(), 1u) << again.out;
}

// Four workers over one range whose every frame has a stale claim (dead pids on this host,
// another host's old claims): each frame is rendered once, each stale claim is taken over
// exactly once, and every takeover names a planted holder, never a live worker's claim.
TEST(ClaimCli, FourWorkersTakeOverPlantedStaleClaimsOnce) {
    const fs::path dir = test::temp_dir();
    const fs::path scene =
        test::write_text(dir / "s.toml", "[[tree]]\nmotion = \"" +
                                             (test::source_dir() / "motions" / "sad.bvh").string() +
                                             "\"\n[render]\nwidth = 32\nheight = 18\nspp = 1\n");
    const std::string pattern = (dir / "out" / "f.####.exr").string();
    fs::create_directories(dir / "out");
    constexpr int kFrames = 16;
    std::set<long long> planted;
    for (int f = 0; f < kFrames; ++f) {
        char name[32];
        std::snprintf(name, sizeof name, "f.%04d.exr.claim", f);
        long long pid = 0;
        std::string text;
        if (f % 2 == 0) {
            const pid_t dead = fork();
            if (dead == 0) _exit(0);
            ASSERT_GT(dead, 0);
            ASSERT_EQ(waitpid(dead, nullptr, 0), dead);
            pid = dead;
            text = "host " + host() + "\npid " + std::to_string(pid) + "\ntime " +
                   std::to_string(time(nullptr)) + "\n";
        } else {
            pid = 900000 + f;  // another host's, a day and more old
            text = "host elsewhere\npid " + std::to_string(pid) + "\ntime 1000\n";
        }
        planted.insert(pid);
        test::write_text(dir / "out" / name, text);
    }
    auto worker = [&] {
        return test::run_cli({"render", scene.string(), "--frames", "0-15", "-o", pattern,
                              "--claim", "--threads", "1", "--progress", "none"},
                             900);
    };
    std::vector<std::future<test::CliResult>> runs;
    for (int w = 0; w < 4; ++w) runs.push_back(std::async(std::launch::async, worker));
    std::map<int, int> saved;
    std::map<std::string, int> taken_over;  // claim file -> takeovers
    const std::regex took(
        R"(took over the stale claim \S*/(f\.\d{4}\.exr\.claim) \(host \S+, pid (\d+))");
    std::string all;
    for (auto& run : runs) {
        const test::CliResult r = run.get();
        ASSERT_EQ(r.exit_code, 0) << r.err;
        count_saved(r.out, saved);
        for (std::sregex_iterator it(r.err.begin(), r.err.end(), took), end; it != end; ++it) {
            ++taken_over[(*it)[1].str()];
            EXPECT_EQ(planted.count(std::stoll((*it)[2].str())), 1u)
                << "a takeover of a claim that was not planted:\n"
                << r.err;
        }
        all += r.out + r.err;
    }
    for (int f = 0; f < kFrames; ++f) EXPECT_EQ(saved[f], 1) << "frame " << f << "\n" << all;
    EXPECT_EQ(taken_over.size(), static_cast<std::size_t>(kFrames)) << all;
    for (const auto& [claim, n] : taken_over) EXPECT_EQ(n, 1) << claim << "\n" << all;
    for (const auto& e : fs::directory_iterator(dir / "out"))
        EXPECT_EQ(e.path().string().find(".claim"), std::string::npos) << e.path();
    const auto c = test::run_cli({"check", pattern, "--frames", "0-15", "--scene", scene.string()});
    EXPECT_EQ(c.exit_code, 0) << c.out << c.err;
}

// SIGTERM while a frame is being rendered: the claim goes with the temporaries.
TEST(ClaimCli, SigtermRemovesTheClaim) {
    const fs::path dir = test::temp_dir();
    fs::copy_file(test::source_dir() / "motions" / "sad.bvh", dir / "m.bvh");
    const fs::path scene = test::write_text(
        dir / "s.toml",
        "[[tree]]\nmotion = \"m.bvh\"\n[render]\nwidth = 640\nheight = 360\nspp = 4096\n");
    const std::string bin = test::cli_binary();
    const pid_t pid = fork();
    if (pid == 0) {
        execl(bin.c_str(), bin.c_str(), "render", scene.c_str(), "--frames", "5", "-o",
              (dir / "f.exr").c_str(), "--claim", "--progress", "none", "--threads", "1",
              static_cast<char*>(nullptr));
        _exit(127);
    }
    ASSERT_GT(pid, 0);
    bool claimed = false;
    for (int i = 0; i < 600 && !claimed; ++i) {  // up to 60 s for the simulation
        claimed = fs::exists(dir / "f.exr.claim");
        if (!claimed) usleep(100000);
    }
    kill(pid, SIGTERM);
    int status = 0;
    waitpid(pid, &status, 0);
    ASSERT_TRUE(claimed) << "the worker never claimed the frame";
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 143) << status;
    EXPECT_FALSE(fs::exists(dir / "f.exr.claim"));
    EXPECT_FALSE(fs::exists(dir / "f.exr"));
}

TEST(FramesCli, FramesPastTheEndFailBeforeSimulating) {
    const fs::path dir = test::temp_dir();
    const fs::path scene = tree_scene(dir);
    const auto r = test::run_cli({"render", scene.string(), "--frames", "99990-99999", "-o",
                                  (dir / "f.####.exr").string(), "--progress", "none"},
                                 60);
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_NE(r.err.find("frame 99990"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("outside the animation"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("99990-99999"), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find("simulating"), std::string::npos) << "checked before the simulation";
    // The frame count it names is the one the simulation gives: its last frame renders.
    const std::string msg = r.err;
    const std::smatch m = [&] {
        std::smatch s;
        std::regex_search(msg, s, std::regex(R"(\(frames 0-(\d+): (\d+) frames)"));
        return s;
    }();
    ASSERT_EQ(m.size(), 3u) << msg;
    const std::string last = m[1].str();
    const auto ok = test::run_cli({"render", scene.string(), "--frames", last, "--res", "16x9",
                                   "-o", (dir / "last.exr").string(), "--progress", "none"});
    EXPECT_EQ(ok.exit_code, 0) << ok.err;
    const auto past =
        test::run_cli({"render", scene.string(), "--frames", m[2].str(), "--res", "16x9", "-o",
                       (dir / "past.exr").string(), "--progress", "none"});
    EXPECT_EQ(past.exit_code, 2) << past.err;
    EXPECT_EQ(past.err.find("simulating"), std::string::npos) << past.err;
}

}  // namespace
}  // namespace iamatree
