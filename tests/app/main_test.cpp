// The CLI shell: version, help, usage errors (exit 2 with a hint).
#include <gtest/gtest.h>

#include "support/test_support.h"

namespace iamatree {

TEST(Cli, VersionPrintsName) {
    auto r = test::run_cli({"--version"});
    EXPECT_EQ(r.exit_code, 0);
    EXPECT_NE(r.out.find("iamatree "), std::string::npos);
}

TEST(Cli, HelpExitsZero) {
    auto r = test::run_cli({"--help"});
    EXPECT_EQ(r.exit_code, 0);
    EXPECT_NE(r.out.find("iamatree"), std::string::npos);
}

TEST(Cli, UsageErrorsExitTwoWithHint) {
    for (auto args : std::vector<std::vector<std::string>>{{}, {"no-such-command"}, {"--bogus"}}) {
        auto r = test::run_cli(args);
        EXPECT_EQ(r.exit_code, 2);
        EXPECT_EQ(r.err.rfind("iamatree: error: ", 0), 0u) << r.err;
        EXPECT_NE(r.err.find("--help"), std::string::npos) << r.err;
    }
}

}  // namespace iamatree
