// Atomic claim and lock files (app/claim_file.h).
#include "app/claim_file.h"

#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdint>
#include <cstring>
#include <ctime>
#include <fstream>
#include <random>
#include <sstream>

#include "core/error.h"
#include "core/hash.h"
#include "core/interrupt.h"

namespace iamatree::app {

std::string this_host() {
    char h[256] = {};
    if (gethostname(h, sizeof h - 1) != 0 || !h[0]) return "unknown";
    return h;
}

namespace {

std::uint64_t random_token() {
    static std::atomic<std::uint64_t> counter{0};
    std::random_device device;
    const std::uint64_t r = (static_cast<std::uint64_t>(device()) << 32) ^ device();
    return r ^ (static_cast<std::uint64_t>(::getpid()) << 20) ^ ++counter;
}

// Writes `text` to a new file `path` (O_EXCL); throws on failure.
void write_new_file(const std::string& path, const std::string& text) {
    std::FILE* f = std::fopen(path.c_str(), "wbx");
    if (!f)
        throw_input_error(path, 0,
                          std::string("cannot create the frame's claim: ") + std::strerror(errno));
    const bool ok = std::fwrite(text.data(), 1, text.size(), f) == text.size();
    const int e = errno;
    if (std::fclose(f) != 0 || !ok) {
        ::unlink(path.c_str());
        throw_input_error(path, 0,
                          std::string("cannot write the frame's claim: ") + std::strerror(e));
    }
}

}  // namespace

void race_window() {
#ifdef IAT_CLAIM_RACE_WINDOW_US
    ::usleep(static_cast<useconds_t>(random_token() % IAT_CLAIM_RACE_WINDOW_US));
#endif
}

std::string new_claim_text() {
    return "host " + this_host() + "\npid " + std::to_string(::getpid()) + "\ntime " +
           std::to_string(static_cast<long long>(std::time(nullptr))) + "\ntoken " +
           hex16(random_token()) + "\n";
}

bool publish_exclusively(const std::string& path, const std::string& text) {
    const std::string temporary = path + ".tmp-" + hex16(random_token());
    register_temporary(path);  // before creating either: a signal in between removes them
    register_temporary(temporary);
    bool made = false;
    try {
        write_new_file(temporary, text);
        race_window();
        made = ::link(temporary.c_str(), path.c_str()) == 0;
        if (!made) {
            // NFS may report a link that did happen as failed (a lost reply): the temporary's
            // link count says what the server did.
            struct stat st {};
            made = ::stat(temporary.c_str(), &st) == 0 && st.st_nlink == 2;
        }
    } catch (...) {
        unregister_temporary(temporary);
        unregister_temporary(path);
        throw;
    }
    ::unlink(temporary.c_str());
    unregister_temporary(temporary);
    if (!made) unregister_temporary(path);
    return made;
}

std::optional<std::string> read_text(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) return std::nullopt;
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

std::string takeover_lock_path(const std::string& path, const std::string& text) {
    return path + ".takeover-" + hex16(fnv1a(text));
}

namespace {

Removal remove_exact_at(const std::string& path, const std::string& text,
                        bool (*lock_is_stale)(const std::string&, double), double stale_after_s,
                        int depth) {
    const std::string lock = takeover_lock_path(path, text);
    for (int attempt = 0; attempt < 2; ++attempt) {
        if (publish_exclusively(lock, new_claim_text())) {
            // Under the lock nobody else removes `text`, so if `path` holds it now, the unlink
            // below removes exactly it. The lock is ours alone, held for these few calls.
            const bool same = read_text(path) == std::optional<std::string>(text);
            race_window();
            if (same) ::unlink(path.c_str());
            ::unlink(lock.c_str());
            unregister_temporary(lock);
            return same ? Removal::Removed : Removal::Changed;
        }
        const std::optional<std::string> lock_text = read_text(lock);
        if (!lock_text) continue;  // released meanwhile: try again
        if (depth >= 2 || !lock_is_stale(*lock_text, stale_after_s)) return Removal::Busy;
        // Its holder died between taking it and releasing it: remove that lock (exactly it).
        if (remove_exact_at(lock, *lock_text, lock_is_stale, stale_after_s, depth + 1) ==
            Removal::Busy)
            return Removal::Busy;
    }
    return Removal::Busy;
}

}  // namespace

Removal remove_exact(const std::string& path, const std::string& text,
                     bool (*lock_is_stale)(const std::string&, double), double stale_after_s) {
    return remove_exact_at(path, text, lock_is_stale, stale_after_s, 0);
}

}  // namespace iamatree::app
