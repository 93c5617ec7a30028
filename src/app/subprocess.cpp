#include "app/subprocess.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "core/error.h"

extern char** environ;

namespace iamatree::app {

ChildResult run_self(const std::vector<std::string>& args, bool capture_stdout) {
    int pipe_fds[2] = {-1, -1};
    if (capture_stdout && pipe2(pipe_fds, O_CLOEXEC) != 0)
        throw_internal_error(std::string("pipe: ") + std::strerror(errno));
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
    if (capture_stdout)
        posix_spawn_file_actions_adddup2(&actions, pipe_fds[1], 1);
    else
        posix_spawn_file_actions_adddup2(&actions, 2, 1);

    const std::string exe = "/proc/self/exe";
    std::vector<char*> argv;
    argv.push_back(const_cast<char*>("iamatree"));
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    pid_t pid = 0;
    const int rc = posix_spawn(&pid, exe.c_str(), &actions, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    if (capture_stdout) close(pipe_fds[1]);
    if (rc != 0) {
        if (capture_stdout) close(pipe_fds[0]);
        throw_internal_error("cannot start " + exe + ": " + std::strerror(rc));
    }

    ChildResult r;
    if (capture_stdout) {
        char buf[4096];
        ssize_t n = 0;
        while ((n = read(pipe_fds[0], buf, sizeof buf)) > 0 || (n < 0 && errno == EINTR))
            if (n > 0) r.out.append(buf, static_cast<std::size_t>(n));
        close(pipe_fds[0]);
    }
    int status = 0;
    while (waitpid(pid, &status, 0) < 0)
        if (errno != EINTR) throw_internal_error(std::string("waitpid: ") + std::strerror(errno));
    if (WIFEXITED(status))
        r.exit_code = WEXITSTATUS(status);
    else if (WIFSIGNALED(status))
        r.signal = WTERMSIG(status);
    return r;
}

}  // namespace iamatree::app
