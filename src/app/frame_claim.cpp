// Per-frame claim files for workers sharing a range (app/frame_claim.h).
#include "app/frame_claim.h"

#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/error.h"
#include "core/interrupt.h"
#include "core/log.h"

namespace fs = std::filesystem;

namespace iamatree::app {

namespace {

std::string this_host() {
    char h[256] = {};
    if (gethostname(h, sizeof h - 1) != 0 || !h[0]) return "unknown";
    return h;
}

// The file's text ("" if it cannot be read: it was just removed).
std::string read_text(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

ClaimHolder parse_holder(const std::string& text) {
    ClaimHolder h;
    std::istringstream in(text);
    std::string key;
    while (in >> key) {
        if (key == "host")
            in >> h.host;
        else if (key == "pid")
            in >> h.pid;
        else if (key == "time")
            in >> h.time;
    }
    return h;
}

// A holder that can no longer finish the frame.
bool is_stale(const ClaimHolder& h, double stale_after_s) {
    const long long now = static_cast<long long>(std::time(nullptr));
    if (h.time > 0 && static_cast<double>(now - h.time) > stale_after_s) return true;
    if (h.host.empty() || h.pid <= 0) return h.time <= 0;  // unreadable claim: only by age
    if (h.host != this_host()) return false;
    return ::kill(static_cast<pid_t>(h.pid), 0) != 0 && errno == ESRCH;
}

// Creates the claim exclusively; false if it exists.
bool create_claim(const std::string& path) {
    register_temporary(path);  // before creating it: a signal in between removes it
    const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
    if (fd < 0) {
        const int e = errno;
        unregister_temporary(path);
        if (e == EEXIST) return false;
        throw_input_error(path, 0,
                          std::string("cannot create the frame's claim: ") + std::strerror(e));
    }
    const std::string text = "host " + this_host() + "\npid " + std::to_string(::getpid()) +
                             "\ntime " +
                             std::to_string(static_cast<long long>(std::time(nullptr))) + "\n";
    const bool ok = ::write(fd, text.data(), text.size()) == static_cast<ssize_t>(text.size());
    const int e = errno;
    ::close(fd);
    if (!ok) {
        ::unlink(path.c_str());
        unregister_temporary(path);
        throw_input_error(path, 0,
                          std::string("cannot write the frame's claim: ") + std::strerror(e));
    }
    return true;
}

}  // namespace

std::string ClaimHolder::describe() const {
    const long long age = static_cast<long long>(std::time(nullptr)) - time;
    return "host " + (host.empty() ? std::string("?") : host) + ", pid " + std::to_string(pid) +
           ", " + std::to_string(age) + " s ago";
}

std::string claim_path(const std::string& frame_path) { return frame_path + ".claim"; }

std::optional<FrameClaim> FrameClaim::acquire(const std::string& frame_path, double stale_after_s,
                                              ClaimHolder* holder) {
    const std::string path = claim_path(frame_path);
    std::error_code ec;
    fs::create_directories(fs::path(path).parent_path(), ec);
    for (int attempt = 0; attempt < 3; ++attempt) {
        if (create_claim(path)) return FrameClaim(path);
        const std::string text = read_text(path);
        if (text.empty() && !fs::exists(path, ec)) continue;  // released meanwhile: try again
        const ClaimHolder h = parse_holder(text);
        if (!is_stale(h, stale_after_s)) {
            if (holder) *holder = h;
            return std::nullopt;
        }
        // Take the stale claim aside under a name of our own; only the worker whose rename moved
        // the stale text (not a fresh claim made meanwhile) goes on to claim the frame.
        const std::string aside = path + ".stale-" + this_host() + "-" + std::to_string(::getpid());
        if (::rename(path.c_str(), aside.c_str()) != 0) continue;
        const bool moved_the_stale_one = read_text(aside) == text;
        if (!moved_the_stale_one && ::link(aside.c_str(), path.c_str()) != 0) {
            // Someone's fresh claim, and the name is taken again: leave both to their owners.
        }
        ::unlink(aside.c_str());
        if (!moved_the_stale_one) {
            if (holder) *holder = parse_holder(read_text(path));
            return std::nullopt;
        }
        warn("taking over the stale claim " + path + " (" + h.describe() + ")");
    }
    if (holder) *holder = parse_holder(read_text(path));
    return std::nullopt;
}

FrameClaim::FrameClaim(std::string path) : m_path(std::move(path)) {}

FrameClaim::FrameClaim(FrameClaim&& other) noexcept : m_path(std::move(other.m_path)) {
    other.m_path.clear();
}

FrameClaim::~FrameClaim() {
    if (m_path.empty()) return;
    ::unlink(m_path.c_str());
    unregister_temporary(m_path);
}

}  // namespace iamatree::app
