#pragma once
// The file primitives of `render --claim` (app/frame_claim.h), correct for any number of
// workers on one filesystem, local or NFS, relying only on what both make atomic: link(2) to a
// name that exists fails, rename(2) and unlink(2) are atomic.
//
// - A claim (or lock) is published whole: its text goes to a unique temporary, which is then
//   link()ed to the claim's name (the classic NFS-safe lock file; O_EXCL creation is atomic on
//   NFSv3+ too, but a reader could then see the file before its text). So a reader never sees
//   a half-written claim and never mistakes a fresh one for an unreadable, stale one.
// - Every text is unique (host, pid, time and a random token), so a text, once removed, never
//   comes back under that name.
// - A claim is removed only by remove_exact: under the lock `<claim>.takeover-<hash of the text
//   seen>`, it unlinks the claim only if the claim still holds exactly the text seen. Everyone
//   who removes a claim (its owner releasing it, a worker taking a stale one over) does so under
//   that lock, so between the check and the unlink nobody else can remove that text, and no
//   fresh claim made meanwhile is ever removed — whatever the number of workers.
#include <optional>
#include <string>

namespace iamatree::app {

// A point inside a race window (between reading a claim and acting on it). The race test builds
// these files with IAT_CLAIM_RACE_WINDOW_US defined, and then each call sleeps up to that many
// microseconds (pseudo-random), so the racing workers really interleave there; otherwise a no-op.
void race_window();

// This machine's host name as claims record it ("unknown" if it has none).
std::string this_host();

// A unique claim text: "host H\npid P\ntime T\ntoken X\n" for this process, now.
std::string new_claim_text();

// Creates `path` holding `text` if no file has that name: true if this call made it, false if
// the name exists. Throws an input error when the folder is not writable.
bool publish_exclusively(const std::string& path, const std::string& text);

// The file's text, or none if it cannot be opened (e.g. it was just removed). A missing file is
// not an empty one: an empty claim must never match a name that holds nothing.
std::optional<std::string> read_text(const std::string& path);

// The lock that serialises removals of `path` while it holds `text`.
std::string takeover_lock_path(const std::string& path, const std::string& text);

enum class Removal {
    Removed,  // `path` held `text`, and this call removed it
    Changed,  // `path` holds something else now (or nothing): nothing removed
    Busy,     // another live worker holds the lock: it is removing (or has removed) `text`
};

// Removes `path` if and only if it still holds exactly `text` (see above). A lock left by a
// worker that died holding it is itself removed the same way (it is judged with
// `lock_is_stale`), up to two levels deep (a lock of a lock).
Removal remove_exact(const std::string& path, const std::string& text,
                     bool (*lock_is_stale)(const std::string& lock_text, double stale_after_s),
                     double stale_after_s);

}  // namespace iamatree::app
