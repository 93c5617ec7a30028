#pragma once
// SIGTERM / SIGINT for farms and terminals (docs/FARM.md "Exit codes"): Slurm pre-empts or
// `scancel`s a job with SIGTERM, a terminal sends SIGINT on Ctrl-C. Either way the process stops
// at once and leaves no file at a final path:
//   - final paths are only ever produced by rename(2) of a complete temporary, which is atomic;
//   - the handler unlink(2)s every temporary registered here (a half-written frame or clip),
//     sends SIGTERM to every registered child process (ffmpeg), and exits with 128 + signal:
//     143 for SIGTERM, 130 for SIGINT — what schedulers and shells expect of a killed job.
// Everything the handler does is async-signal-safe (unlink, kill, _exit on fixed slots; no
// allocation, no locks), so it may arrive at any instruction of any thread.
#include <sys/types.h>

#include <string>

namespace iamatree {

// Installs the SIGTERM and SIGINT handlers (main calls it once, before any work).
void install_interrupt_handlers();

// True once SIGTERM or SIGINT arrived. The handler exits the process itself, so this is for code
// that runs with the signals blocked or in a child that wants to poll instead of exiting.
bool interrupted();

// A temporary file the handler must remove. Register BEFORE creating the file and unregister
// AFTER renaming it (or removing it): a signal in between then unlinks a name that no longer
// exists, which is harmless. Paths longer than PATH_MAX or more than 64 at once throw an internal
// error. Safe to call from any thread.
void register_temporary(const std::string& path);
void unregister_temporary(const std::string& path);

// A child process (e.g. ffmpeg writing a clip) the handler must stop with SIGTERM before exiting.
void register_child(pid_t pid);
void unregister_child(pid_t pid);

// RAII forms of the above for a scope that owns a temporary or a child.
class ScopedTemporary {
public:
    explicit ScopedTemporary(std::string path) : m_path(std::move(path)) {
        register_temporary(m_path);
    }
    ~ScopedTemporary() { unregister_temporary(m_path); }
    ScopedTemporary(const ScopedTemporary&) = delete;
    ScopedTemporary& operator=(const ScopedTemporary&) = delete;
    const std::string& path() const { return m_path; }

private:
    std::string m_path;
};

}  // namespace iamatree
