#pragma once
// Helpers for tests: shared data (skip when absent), the CLI binary, temporary directories.
#include <gtest/gtest.h>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace iamatree::test {

// ../shared (from IAT_SHARED_DIR), or nullopt when absent.
std::optional<std::filesystem::path> shared_dir();
// The repository root (IAT_SOURCE_DIR).
std::filesystem::path source_dir();
// A fresh, empty directory under the build tree, unique per test.
std::filesystem::path temp_dir();
// Writes `text` to `path` (creating its parent directories) and returns `path`.
std::filesystem::path write_text(const std::filesystem::path& path, const std::string& text);

// A scene of ground, sky and sun only (no motions), at width x height and spp: the whole render
// path at a thumbnail's cost.
std::string ground_sky_scene(int width, int height, int spp);

struct CliResult {
    int exit_code = -1;  // -1 if killed by a signal
    int signal = 0;
    bool timed_out = false;  // killed by run_cli's watchdog (timeout_s)
    std::string out, err;
};
// Runs the iamatree binary (IAT_BINARY) with `args`; stdin is /dev/null. Does not touch
// temp_dir(), so inputs prepared there survive. With timeout_s > 0 a watchdog kills the run
// (SIGKILL) after that many seconds and sets timed_out, so a hang fails the test instead of
// hanging the suite.
CliResult run_cli(const std::vector<std::string>& args, double timeout_s = 0);
// The iamatree binary run_cli runs (IAT_BINARY, else the one built with the tests).
std::string cli_binary();

}  // namespace iamatree::test

// Skips the current test with a clear message when ../shared (or a file in it) is missing.
#define IAT_REQUIRE_SHARED(var, relative)                                               \
    auto var##_root = ::iamatree::test::shared_dir();                                   \
    if (!var##_root || !std::filesystem::exists(*var##_root / (relative)))              \
        GTEST_SKIP() << "shared test data not found (" << (relative)                    \
                     << "); set IAT_SHARED_DIR to the shared/ folder to run this test"; \
    const std::filesystem::path var = *var##_root / (relative)
