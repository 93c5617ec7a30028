// render --claim's claims raced by forked processes (app/frame_claim.h, app/claim_file.h): four
// workers walk the same frames, every one pre-planted with a stale claim (a dead pid on this
// host, another host's claim older than the limit, an unreadable one, one with a dead worker's
// takeover lock left beside it). Each worker that gets a claim checks, before "rendering" and
// again just before releasing, that the claim file still holds its own text: a fresh claim
// removed by someone else's takeover would show there. Every frame must be rendered once.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <ctime>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "app/claim_file.h"
#include "app/frame_claim.h"
#include "support/test_support.h"

namespace fs = std::filesystem;

namespace iamatree {
namespace {

constexpr int kWorkers = 4;
constexpr int kFrames = 48;
constexpr int kRounds = 3;

std::string frame_path(const fs::path& dir, int f) {
    return (dir / ("f." + std::to_string(f) + ".exr")).string();
}

// A pid that no longer exists (a child that has exited and been reaped).
pid_t dead_pid() {
    const pid_t p = fork();
    if (p == 0) _exit(0);
    waitpid(p, nullptr, 0);
    return p;
}

// One line to the shared log, whole (O_APPEND writes of one line do not interleave).
void log_line(const fs::path& log, const std::string& line) {
    const int fd = ::open(log.c_str(), O_WRONLY | O_APPEND | O_CREAT, 0644);
    const std::string l = line + "\n";
    if (fd >= 0) {
        (void)!::write(fd, l.data(), l.size());
        ::close(fd);
    }
}

// A worker: the render loop's claim protocol, with the frame's "render" a done file.
void run_worker(const fs::path& dir, const fs::path& log) {
    const std::string me = std::to_string(getpid());
    for (int f = 0; f < kFrames; ++f) {
        const std::string frame = frame_path(dir, f);
        std::optional<app::FrameClaim> claim = app::FrameClaim::acquire(frame, 3600.0);
        if (!claim) continue;
        if (fs::exists(frame)) continue;  // current already: released at once
        if (app::read_text(claim->path()) != std::optional<std::string>(claim->text()))
            log_line(log, "LOST " + std::to_string(f) + " " + me + " before rendering");
        usleep(static_cast<useconds_t>((getpid() * 7919 + f * 104729) % 3000));  // "rendering"
        if (!app::publish_exclusively(frame, me)) log_line(log, "TWICE " + std::to_string(f));
        log_line(log, "RENDERED " + std::to_string(f) + " " + me);
        if (app::read_text(claim->path()) != std::optional<std::string>(claim->text()))
            log_line(log, "LOST " + std::to_string(f) + " " + me + " while rendering");
    }
}

// The stale claims of the frames: four kinds in turn.
void plant_stale_claims(const fs::path& dir) {
    const std::string host = app::this_host();
    for (int f = 0; f < kFrames; ++f) {
        const std::string claim = app::claim_path(frame_path(dir, f));
        std::string text;
        switch (f % 4) {
            case 0:
                text = "host " + host + "\npid " + std::to_string(dead_pid()) + "\ntime " +
                       std::to_string(time(nullptr)) + "\ntoken planted" + std::to_string(f) + "\n";
                break;
            case 1:
                text = "host elsewhere\npid 1\ntime 1000\n";
                break;
            case 2:
                text = "";  // unreadable: no holder, no time
                break;
            default:
                text = "host elsewhere\npid 2\ntime 2000\n";
                // A worker died holding the takeover lock of this claim.
                test::write_text(app::takeover_lock_path(claim, text),
                                 "host " + host + "\npid " + std::to_string(dead_pid()) +
                                     "\ntime " + std::to_string(time(nullptr)) + "\n");
        }
        test::write_text(claim, text);
    }
}

TEST(FrameClaimRace, FourWorkersOverStaleClaimsRenderEveryFrameOnceAndLoseNoClaim) {
    for (int round = 0; round < kRounds; ++round) {
        const fs::path dir = test::temp_dir() / ("round" + std::to_string(round));
        fs::create_directories(dir);
        const fs::path log = dir / "log.txt";
        plant_stale_claims(dir);
        std::vector<pid_t> workers;
        for (int w = 0; w < kWorkers; ++w) {
            const pid_t p = fork();
            if (p == 0) {
                try {
                    run_worker(dir, log);
                } catch (...) {
                    _exit(3);
                }
                _exit(0);
            }
            ASSERT_GT(p, 0);
            workers.push_back(p);
        }
        for (pid_t p : workers) {
            int status = 0;
            ASSERT_EQ(waitpid(p, &status, 0), p);
            EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << status;
        }
        std::map<int, int> rendered;
        std::ifstream in(log);
        std::string word;
        int frame = 0;
        std::string rest;
        while (in >> word >> frame && std::getline(in, rest)) {
            EXPECT_EQ(word, "RENDERED")
                << "round " << round << ": " << word << " " << frame << rest;
            if (word == "RENDERED") ++rendered[frame];
        }
        for (int f = 0; f < kFrames; ++f)
            EXPECT_EQ(rendered[f], 1) << "round " << round << ", frame " << f;
        for (const auto& e : fs::directory_iterator(dir)) {  // no claim, lock or temporary left
            const std::string name = e.path().filename().string();
            EXPECT_TRUE(name == "log.txt" || name.find(".exr") + 4 == name.size()) << name;
        }
    }
}

}  // namespace
}  // namespace iamatree
