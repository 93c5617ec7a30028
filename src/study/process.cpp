#include "study/process.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <filesystem>

extern char** environ;

namespace iamatree::study {

namespace {

// Spawns argv with stdin from /dev/null; stdout to `out_fd` (or inherited when -1, /dev/null
// when -2), stderr inherited or /dev/null. Returns the pid, or -1.
pid_t spawn(const std::vector<std::string>& argv, int out_fd, bool quiet_err) {
    std::vector<std::string> args = argv;
    std::vector<char*> cargv;
    for (std::string& a : args) cargv.push_back(a.data());
    cargv.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
    if (out_fd >= 0)
        posix_spawn_file_actions_adddup2(&actions, out_fd, 1);
    else if (out_fd == -2)
        posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
    if (quiet_err) posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0);
    pid_t pid = 0;
    const bool has_slash = args[0].find('/') != std::string::npos;
    const int rc = has_slash
                       ? posix_spawn(&pid, cargv[0], &actions, nullptr, cargv.data(), environ)
                       : posix_spawnp(&pid, cargv[0], &actions, nullptr, cargv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    return rc == 0 ? pid : -1;
}

int wait_for(pid_t pid) {
    if (pid < 0) return -1;
    int status = 0;
    while (waitpid(pid, &status, 0) < 0)
        if (errno != EINTR) return -1;
    if (WIFEXITED(status)) return WEXITSTATUS(status);
    if (WIFSIGNALED(status)) return 128 + WTERMSIG(status);
    return -1;
}

}  // namespace

int run_process(const std::vector<std::string>& argv, bool quiet) {
    // A child's stdout (render's "Saved:" lines) goes to our stderr: `study make` prints its
    // JSON summary on stdout, and that must stay parseable.
    return wait_for(spawn(argv, quiet ? -2 : STDERR_FILENO, quiet));
}

int run_process_output(const std::vector<std::string>& argv, std::string& out) {
    out.clear();
    int fds[2];
    if (pipe2(fds, O_CLOEXEC) != 0) return -1;
    const pid_t pid = spawn(argv, fds[1], true);
    close(fds[1]);
    char buf[4096];
    for (;;) {
        const ssize_t n = read(fds[0], buf, sizeof buf);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) break;
        out.append(buf, static_cast<std::size_t>(n));
    }
    close(fds[0]);
    return wait_for(pid);
}

std::string self_executable() {
    std::error_code ec;
    const auto p = std::filesystem::read_symlink("/proc/self/exe", ec);
    return ec ? std::string("/proc/self/exe") : p.string();
}

}  // namespace iamatree::study
