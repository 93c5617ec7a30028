// The two executables behind one command (docs/ARCHITECTURE.md "Two executables, one
// command"): `iamatree` answers --version and the light commands itself, hands every other
// command line to `iamatree-render` beside it with the same output and exit status, and says
// clearly when that binary is missing.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

#include "support/test_support.h"

namespace fs = std::filesystem;

namespace iamatree {
namespace {

// run_cli with another binary (IAT_BINARY is read on every call).
test::CliResult run_binary(const std::string& binary, const std::vector<std::string>& args) {
    const char* old = std::getenv("IAT_BINARY");
    const std::string saved = old ? old : "";
    setenv("IAT_BINARY", binary.c_str(), 1);
    test::CliResult r = test::run_cli(args);
    if (old)
        setenv("IAT_BINARY", saved.c_str(), 1);
    else
        unsetenv("IAT_BINARY");
    return r;
}

std::string full_binary() {
    return (fs::path(test::cli_binary()).parent_path() / "iamatree-render").string();
}

TEST(Front, AnswersLikeTheFullBinary) {
    const std::string bvh = (test::source_dir() / "tests/data/bvh").string();
    const std::string happy = (test::source_dir() / "motions/happy.bvh").string();
    const std::vector<std::vector<std::string>> lines = {
        {"--version"},                 // the front itself
        {"-q", "info", happy},         // the front itself
        {"info", bvh + "/empty.bvh"},  // the front, an input error
        {"color", "5R 4/14"},          // the front itself
        {"--help"},                    // handed over
        {"render", "--help"},          // handed over
        {"no-such-command"},           // handed over: usage error
        {"-qv", "info", happy},        // a combined flag: handed over
    };
    for (const auto& args : lines) {
        const test::CliResult front = test::run_cli(args);
        const test::CliResult full = run_binary(full_binary(), args);
        EXPECT_EQ(front.exit_code, full.exit_code) << args[0];
        EXPECT_EQ(front.out, full.out) << args[0];
        EXPECT_EQ(front.err, full.err) << args[0];
    }
}

TEST(Front, AMissingFullBinaryIsAClearError) {
    const fs::path dir = test::temp_dir();
    const fs::path alone = dir / "iamatree";
    fs::copy_file(test::cli_binary(), alone);
    fs::permissions(alone, fs::perms::owner_all);
    const test::CliResult version = run_binary(alone.string(), {"--version"});
    EXPECT_EQ(version.exit_code, 0) << version.err;
    const test::CliResult render = run_binary(alone.string(), {"render", "--help"});
    EXPECT_EQ(render.exit_code, 1);
    EXPECT_NE(render.err.find("iamatree: error: " + (dir / "iamatree-render").string() +
                              ": cannot run it"),
              std::string::npos)
        << render.err;
}

}  // namespace
}  // namespace iamatree
