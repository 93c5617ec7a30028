// Per-frame claim files for workers sharing a range (app/frame_claim.h).
#include "app/frame_claim.h"

#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <ctime>
#include <filesystem>
#include <sstream>

#include "app/claim_file.h"
#include "core/error.h"
#include "core/interrupt.h"
#include "core/log.h"

namespace fs = std::filesystem;

namespace iamatree::app {

namespace {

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

bool text_is_stale(const std::string& text, double stale_after_s) {
    return is_stale(parse_holder(text), stale_after_s);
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
    const std::string own = new_claim_text();
    for (int attempt = 0; attempt < 8; ++attempt) {
        if (publish_exclusively(path, own)) return FrameClaim(path, own, stale_after_s);
        const std::optional<std::string> read = read_text(path);
        if (!read) continue;  // released meanwhile: try again
        const std::string& text = *read;
        race_window();
        const ClaimHolder h = parse_holder(text);
        if (!is_stale(h, stale_after_s)) {
            if (holder) *holder = h;
            return std::nullopt;
        }
        // Remove exactly the stale claim read above (claim_file.h), then claim the frame as
        // anyone else would: the first to publish its claim renders it.
        const Removal r = remove_exact(path, text, text_is_stale, stale_after_s);
        if (r == Removal::Removed)
            warn("took over the stale claim " + path + " (" + h.describe() + ")");
        if (r == Removal::Busy) {  // another worker is taking it over: the frame is theirs
            if (holder)
                *holder = parse_holder(read_text(takeover_lock_path(path, text)).value_or(""));
            return std::nullopt;
        }
    }
    if (holder) *holder = parse_holder(read_text(path).value_or(""));
    return std::nullopt;
}

FrameClaim::FrameClaim(std::string path, std::string text, double stale_after_s)
    : m_path(std::move(path)), m_text(std::move(text)), m_stale_after_s(stale_after_s) {}

FrameClaim::FrameClaim(FrameClaim&& other) noexcept
    : m_path(std::move(other.m_path)),
      m_text(std::move(other.m_text)),
      m_stale_after_s(other.m_stale_after_s) {
    other.m_path.clear();
}

FrameClaim::~FrameClaim() {
    if (m_path.empty()) return;
    // Only our own text: if a worker took this claim over (we outlived --claim-stale-after),
    // the claim now at this name is theirs and stays.
    try {
        remove_exact(m_path, m_text, text_is_stale, m_stale_after_s);
    } catch (const Error&) {
        // Cannot make the lock (the folder went read-only): the claim goes stale with us.
    }
    unregister_temporary(m_path);
}

}  // namespace iamatree::app
