#include "video/subprocess.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <sstream>
#include <thread>

#include "core/error.h"
#include "core/interrupt.h"

extern char** environ;

namespace iamatree::video {

std::optional<std::string> find_on_path(const std::string& name) {
    const char* path = std::getenv("PATH");
    std::stringstream dirs(path ? path : "");
    std::string dir;
    while (std::getline(dirs, dir, ':')) {
        if (dir.empty()) continue;
        const std::string candidate = dir + "/" + name;
        struct stat st {};
        if (::stat(candidate.c_str(), &st) == 0 && S_ISREG(st.st_mode) &&
            ::access(candidate.c_str(), X_OK) == 0)
            return candidate;
    }
    return std::nullopt;
}

struct Subprocess::Readers {
    std::thread out, err;
};

namespace {

void make_pipe(int fds[2]) {
    if (::pipe2(fds, O_CLOEXEC) != 0)
        throw_internal_error(std::string("pipe: ") + std::strerror(errno));
}

void read_all(int fd, const std::function<void(const char*, std::size_t)>& sink) {
    char buf[8192];
    for (;;) {
        const ssize_t n = ::read(fd, buf, sizeof buf);
        if (n > 0) {
            sink(buf, static_cast<std::size_t>(n));
        } else if (n < 0 && errno == EINTR) {
            continue;
        } else {
            break;
        }
    }
    ::close(fd);
}

}  // namespace

Subprocess::Subprocess(const std::vector<std::string>& argv,
                       std::function<void(const std::string& line)> on_stderr_line) {
    if (argv.empty()) throw_internal_error("Subprocess: empty argv");
    // A child that exits early must not kill us with SIGPIPE when we write its stdin; the write
    // then fails with EPIPE and the exit status tells why.
    std::signal(SIGPIPE, SIG_IGN);
    int in[2], out[2], err[2];
    make_pipe(in);
    make_pipe(out);
    make_pipe(err);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_adddup2(&actions, in[0], STDIN_FILENO);
    posix_spawn_file_actions_adddup2(&actions, out[1], STDOUT_FILENO);
    posix_spawn_file_actions_adddup2(&actions, err[1], STDERR_FILENO);
    std::vector<char*> args;
    for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    const int rc = ::posix_spawn(&m_pid, argv[0].c_str(), &actions, nullptr, args.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    ::close(in[0]);
    ::close(out[1]);
    ::close(err[1]);
    if (rc != 0) {
        ::close(in[1]);
        ::close(out[0]);
        ::close(err[0]);
        throw_input_error(SourceLoc{argv[0]}, std::string("cannot run: ") + std::strerror(rc));
    }
    register_child(m_pid);
    m_stdin = in[1];
    m_readers = new Readers;
    const int out_fd = out[0], err_fd = err[0];
    m_readers->out = std::thread([this, out_fd] {
        read_all(out_fd, [this](const char* p, std::size_t n) { m_stdout.append(p, n); });
    });
    m_readers->err = std::thread([err_fd, cb = std::move(on_stderr_line)] {
        std::string line;
        read_all(err_fd, [&](const char* p, std::size_t n) {
            for (std::size_t i = 0; i < n; ++i) {
                if (p[i] == '\n' || p[i] == '\r') {
                    if (!line.empty() && cb) cb(line);
                    line.clear();
                } else {
                    line += p[i];
                }
            }
        });
        if (!line.empty() && cb) cb(line);
    });
}

Subprocess::~Subprocess() {
    if (m_pid > 0 && m_status < 0) wait();
}

bool Subprocess::write_stdin(const void* data, std::size_t size) {
    const char* p = static_cast<const char*>(data);
    while (size > 0) {
        if (m_stdin < 0) return false;
        const ssize_t n = ::write(m_stdin, p, size);
        if (n < 0) {
            if (errno == EINTR) continue;
            return false;
        }
        p += n;
        size -= static_cast<std::size_t>(n);
    }
    return true;
}

void Subprocess::close_stdin() {
    if (m_stdin >= 0) ::close(m_stdin);
    m_stdin = -1;
}

int Subprocess::wait() {
    if (m_status >= 0) return m_status;
    close_stdin();
    int status = 0;
    while (::waitpid(m_pid, &status, 0) < 0 && errno == EINTR) {
    }
    unregister_child(m_pid);
    if (m_readers) {
        m_readers->out.join();
        m_readers->err.join();
        delete m_readers;
        m_readers = nullptr;
    }
    m_status = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    return m_status;
}

int run_capture(const std::vector<std::string>& argv, std::string& out, std::string& err) {
    err.clear();
    Subprocess p(argv, [&err](const std::string& line) { err += line + "\n"; });
    const int status = p.wait();
    out = p.stdout_text();
    return status;
}

}  // namespace iamatree::video
