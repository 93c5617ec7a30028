#pragma once
// Running a helper program (ffmpeg, ffprobe) as a documented subprocess: an argv array through
// posix_spawn, never a shell, so file names with spaces or quotes need no escaping. The child is
// registered with core/interrupt.h, so SIGTERM/SIGINT to iamatree stops it too.
#include <sys/types.h>

#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace iamatree::video {

// The absolute path of `name` found on PATH (an executable regular file), or nullopt.
std::optional<std::string> find_on_path(const std::string& name);

class Subprocess {
public:
    // Starts argv[0] (an absolute path) with a pipe on its stdin; stdout and stderr are read by
    // background threads: stderr line by line into `on_stderr_line`, stdout into stdout_text().
    Subprocess(const std::vector<std::string>& argv,
               std::function<void(const std::string& line)> on_stderr_line);
    ~Subprocess();  // closes stdin, waits (never leaves a zombie or a running child)
    Subprocess(const Subprocess&) = delete;
    Subprocess& operator=(const Subprocess&) = delete;

    // Writes all bytes to the child's stdin; false if the child closed it (it exited or failed).
    bool write_stdin(const void* data, std::size_t size);
    void close_stdin();
    // Closes stdin, waits, joins the readers. Exit status, or 128 + signal if it was killed.
    int wait();
    const std::string& stdout_text() const { return m_stdout; }

private:
    pid_t m_pid = -1;
    int m_stdin = -1;
    int m_status = -1;
    std::string m_stdout;
    struct Readers;
    Readers* m_readers = nullptr;
};

// Runs argv to completion with no input; returns the exit status and stdout, stderr in `err`.
int run_capture(const std::vector<std::string>& argv, std::string& out, std::string& err);

}  // namespace iamatree::video
