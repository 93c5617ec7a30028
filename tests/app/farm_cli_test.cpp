// The farm side of the CLI: render chunks, Slurm tokens, threads from the allocation, SIGTERM,
// and the `farm slurm` job set (its run on a real scheduler: tests/farm/).
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <filesystem>
#include <thread>

#include "app/farm_test_util.h"
#include "core/atomic_file.h"
#include "support/test_support.h"

namespace fs = std::filesystem;

namespace iamatree {
namespace {

std::string list_chunk(const fs::path& scene, std::vector<std::string> extra) {
    std::vector<std::string> args = {"render", scene.string(), "--frames", "0-9", "--list-frames"};
    args.insert(args.end(), extra.begin(), extra.end());
    const auto r = test::run_cli(args);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return r.out;
}

TEST(RenderChunks, SelectConsecutiveFramesOfTheList) {
    const test::ScopedEnv no_task("SLURM_ARRAY_TASK_ID", std::nullopt);
    const fs::path scene = test::write_sky_scene(test::temp_dir());
    EXPECT_EQ(list_chunk(scene, {"--chunk-size", "4", "--chunk-index", "0"}), "0-3\n");
    EXPECT_EQ(list_chunk(scene, {"--chunk-size", "4", "--chunk-index", "2"}), "8-9\n");
    const test::ScopedEnv task("SLURM_ARRAY_TASK_ID", "1");
    EXPECT_EQ(list_chunk(scene, {"--chunk-size", "4"}), "4-7\n");
}

TEST(RenderChunks, PastTheEndOrNoIndexIsExit2) {
    const test::ScopedEnv no_task("SLURM_ARRAY_TASK_ID", std::nullopt);
    const fs::path scene = test::write_sky_scene(test::temp_dir());
    auto r = test::run_cli(
        {"render", scene.string(), "--frames", "0-9", "--chunk-size", "4", "--chunk-index", "3"});
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find("make 3 chunk(s), indices 0-2"), std::string::npos) << r.err;
    r = test::run_cli({"render", scene.string(), "--frames", "0-9", "--chunk-size", "4"});
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find("SLURM_ARRAY_TASK_ID"), std::string::npos) << r.err;
}

TEST(RenderChunks, StatsPathTakesSlurmTokensAndThreadsTheAllocation) {
    const fs::path dir = test::temp_dir();
    const fs::path scene = test::write_sky_scene(dir);
    const test::ScopedEnv job("SLURM_JOB_ID", "78"), array("SLURM_ARRAY_JOB_ID", "77"),
        task("SLURM_ARRAY_TASK_ID", "1"), cpus("SLURM_CPUS_PER_TASK", "1");
    const auto r = test::run_cli({"render", scene.string(), "--frames", "0-3", "--chunk-size", "2",
                                  "-o", (dir / "f.####.exr").string(), "--stats-json",
                                  (dir / "s_%A_%a_%j_%%.json").string(), "--progress", "none"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const fs::path stats = dir / "s_77_1_78_%.json";
    ASSERT_TRUE(fs::exists(stats)) << r.out;
    const std::string json = read_file(stats);
    EXPECT_NE(json.find("\"threads\": 1"), std::string::npos) << json;
    EXPECT_NE(json.find("\"index\": 1"), std::string::npos) << json;
    EXPECT_TRUE(fs::exists(dir / "f.0002.exr"));
    EXPECT_TRUE(fs::exists(dir / "f.0003.exr"));
    EXPECT_FALSE(fs::exists(dir / "f.0001.exr")) << "chunk 1 of 2-frame chunks is frames 2-3";
}

TEST(RenderThreads, AffinityMaskLimitsTheDefault) {
    if (test::shell_output("command -v taskset").empty() || std::thread::hardware_concurrency() < 2)
        GTEST_SKIP() << "needs taskset and at least 2 cores";
    const test::ScopedEnv cpus("SLURM_CPUS_PER_TASK", std::nullopt);
    const fs::path dir = test::temp_dir();
    const fs::path scene = test::write_sky_scene(dir);
    test::shell_output("taskset -c 0 '" + test::cli_binary() + "' -q render '" + scene.string() +
                       "' -o '" + (dir / "f.exr").string() + "' --progress none --stats-json '" +
                       (dir / "s.json").string() + "'");
    ASSERT_TRUE(fs::exists(dir / "s.json"));
    EXPECT_NE(read_file(dir / "s.json").find("\"threads\": 1"), std::string::npos)
        << read_file(dir / "s.json");
}

// SIGTERM in the middle of a run: exit 143, no temporary left, only whole frames.
TEST(RenderSignals, SigtermExits143AndLeavesNoTemporary) {
    const fs::path dir = test::temp_dir();
    const fs::path scene = test::write_sky_scene(dir, 320, 240, 64);
    const std::string bin = test::cli_binary(), s = scene.string(),
                      out = (dir / "f.####.exr").string();
    const pid_t pid = fork();
    if (pid == 0) {
        ::freopen("/dev/null", "w", stdout);
        ::freopen("/dev/null", "w", stderr);
        ::execl(bin.c_str(), bin.c_str(), "render", s.c_str(), "--frames", "0-999", "-o",
                out.c_str(), "--progress", "none", static_cast<char*>(nullptr));
        _exit(127);
    }
    // Wait for the first finished frame, so the signal lands while later frames are in flight.
    for (int i = 0; i < 600 && !fs::exists(dir / "f.0000.png"); ++i)
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
    ::kill(pid, SIGTERM);
    int status = 0;
    ::waitpid(pid, &status, 0);
    ASSERT_TRUE(WIFEXITED(status)) << "killed by signal " << WTERMSIG(status);
    EXPECT_EQ(WEXITSTATUS(status), 143);
    EXPECT_TRUE(fs::exists(dir / "f.0000.exr"));
    for (const auto& e : fs::directory_iterator(dir))
        EXPECT_EQ(e.path().filename().string().find(".tmp-"), std::string::npos) << e.path();
}

TEST(FarmSlurm, WritesACommentedJobSet) {
    const fs::path dir = test::temp_dir();
    const fs::path scene = test::write_sky_scene(dir);
    const auto r = test::run_cli({"farm", "slurm", scene.string(), "--frames", "0-23",
                                  "--chunk-size", "6", "-o", (dir / "out/f.####.exr").string(),
                                  "--job-dir", (dir / "job").string(), "--partition", "render",
                                  "--time", "01:00:00", "--cpus-per-task", "4", "--mem", "8G"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.out.find("24 frame(s) in 4 chunk(s) of 6"), std::string::npos) << r.out;
    for (const char* f : {"simulate.sbatch", "render.sbatch", "assemble.sbatch", "submit.sh"}) {
        ASSERT_TRUE(fs::exists(dir / "job" / f)) << f;
        EXPECT_EQ(std::system(("bash -n '" + (dir / "job" / f).string() + "'").c_str()), 0) << f;
    }
    const std::string render = read_file(dir / "job/render.sbatch");
    for (const char* want :
         {"#SBATCH --array=0-3", "#SBATCH --requeue", "#SBATCH --cpus-per-task=4",
          "#SBATCH --partition=render", "#SBATCH --time=01:00:00", "#SBATCH --mem=8G",
          "--chunk-size 6", "--skip-existing", "stats/%A_%a.json", "--cache "})
        EXPECT_NE(render.find(want), std::string::npos) << want << "\n" << render;
    EXPECT_NE(render.find(test::cli_binary().substr(test::cli_binary().rfind('/'))),
              std::string::npos)
        << "absolute path of the binary";
    EXPECT_NE(read_file(dir / "job/simulate.sbatch").find("--fps 12"), std::string::npos)
        << "the cache is simulated at the scene's render.fps";
    const std::string submit = read_file(dir / "job/submit.sh");
    EXPECT_NE(submit.find("--dependency=afterok:$sim"), std::string::npos);
    EXPECT_NE(submit.find("--dependency=afterok:$render"), std::string::npos);
    EXPECT_NE(read_file(dir / "job/assemble.sbatch").find(" clip "), std::string::npos);
}

TEST(FarmSlurm, SubmitWithoutSbatchOrBadOutputIsExit2) {
    const fs::path dir = test::temp_dir();
    const fs::path scene = test::write_sky_scene(dir);
    auto r = test::run_cli({"farm", "slurm", scene.string(), "--frames", "0-3", "--chunk-size", "2",
                            "-o", (dir / "f.####.png").string()});
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find("expected .exr"), std::string::npos) << r.err;
    const test::ScopedEnv path("PATH", (dir / "nothing").string());
    r = test::run_cli({"farm", "slurm", scene.string(), "--frames", "0-3", "--chunk-size", "2",
                       "-o", (dir / "f.####.exr").string(), "--submit"});
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find("sbatch not found"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace iamatree
