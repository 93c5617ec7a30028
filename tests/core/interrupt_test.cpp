#include "core/interrupt.h"

#include <gtest/gtest.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <filesystem>
#include <fstream>

#include "support/test_support.h"

namespace iamatree {
namespace fs = std::filesystem;
namespace {

// Runs `body` in a forked child that installed the handlers; returns the child's exit status.
template <typename Body>
int in_child(Body body) {
    const pid_t pid = fork();
    if (pid == 0) {
        install_interrupt_handlers();
        body();
        _exit(0);  // only reached if no signal arrived
    }
    int status = 0;
    waitpid(pid, &status, 0);
    return WIFEXITED(status) ? WEXITSTATUS(status) : -WTERMSIG(status);
}

TEST(Interrupt, SigtermRemovesRegisteredTemporariesAndExits143) {
    const fs::path dir = test::temp_dir();
    const fs::path tmp = dir / "frame.tmp-1.exr", kept = dir / "frame.0001.exr";
    const int status = in_child([&] {
        register_temporary(tmp.string());
        std::ofstream(tmp) << "half a frame";
        std::ofstream(kept) << "a finished frame";
        ::kill(::getpid(), SIGTERM);
        ::pause();
    });
    EXPECT_EQ(status, 143);
    EXPECT_FALSE(fs::exists(tmp)) << "the registered temporary must be removed";
    EXPECT_TRUE(fs::exists(kept)) << "files at final paths are never touched";
}

TEST(Interrupt, SigintExits130AndUnregisteredFilesStay) {
    const fs::path dir = test::temp_dir();
    const fs::path renamed = dir / "renamed.tmp", live = dir / "live.tmp";
    const int status = in_child([&] {
        register_temporary(renamed.string());
        std::ofstream(renamed) << "done";
        unregister_temporary(renamed.string());  // as after the rename
        register_temporary(live.string());
        std::ofstream(live) << "in progress";
        ::kill(::getpid(), SIGINT);
        ::pause();
    });
    EXPECT_EQ(status, 130);
    EXPECT_TRUE(fs::exists(renamed));
    EXPECT_FALSE(fs::exists(live));
}

TEST(Interrupt, RegisteredChildIsStoppedToo) {
    // As a subreaper we inherit the grandchild when the child exits, so we can see how it died.
    ASSERT_EQ(::prctl(PR_SET_CHILD_SUBREAPER, 1), 0);
    int fds[2], ready[2];
    ASSERT_EQ(::pipe(fds), 0);
    ASSERT_EQ(::pipe(ready), 0);
    const int status = in_child([&] {
        const pid_t grandchild = fork();
        if (grandchild == 0) {
            std::signal(SIGTERM, SIG_DFL);  // as after exec
            (void)!::write(ready[1], "r", 1);
            ::pause();  // like ffmpeg waiting for frames
            _exit(0);
        }
        char r;
        (void)!::read(ready[0], &r, 1);
        register_child(grandchild);
        (void)!::write(fds[1], &grandchild, sizeof grandchild);
        ::kill(::getpid(), SIGTERM);
        ::pause();
    });
    EXPECT_EQ(status, 143);
    pid_t grandchild = 0;
    ASSERT_EQ(::read(fds[0], &grandchild, sizeof grandchild),
              static_cast<ssize_t>(sizeof grandchild));
    ::close(fds[0]);
    ::close(fds[1]);
    int gstatus = 0;
    ASSERT_EQ(::waitpid(grandchild, &gstatus, 0), grandchild);
    ::prctl(PR_SET_CHILD_SUBREAPER, 0);
    ASSERT_TRUE(WIFSIGNALED(gstatus));
    EXPECT_EQ(WTERMSIG(gstatus), SIGTERM);
}

TEST(Interrupt, NotInterruptedByDefault) { EXPECT_FALSE(interrupted()); }

}  // namespace
}  // namespace iamatree
