#pragma once
// `render --claim`: a placeholder per frame, so workers sharing one range and one output folder
// split it instead of rendering frames twice (like Blender's "placeholders", plus stale-claim
// recovery; docs/FARM.md "Workers sharing a range").
//
// The claim is `<frame file>.claim` beside the frame's EXR (or PNG), published whole and
// exclusively (link(2) of a unique temporary: atomic on local filesystems and NFS), holding
// "host", "pid", "time" (Unix seconds) and "token" (random) lines. A worker renders a frame only
// while it holds its claim; the claim is released when the frame has landed, when the worker
// fails, and by the SIGTERM/SIGINT handler (core/interrupt.h). A claim is stale, and taken over,
// when its holder is gone: the same host and a pid that no longer exists, or older than
// `stale_after_s` whatever the host (a crashed node). Taking over and releasing both remove
// exactly the claim text they read, under a per-text lock (app/claim_file.h): a fresh claim is
// never removed, for any number of workers racing.
#include <optional>
#include <string>

namespace iamatree::app {

// What a claim file says about its holder.
struct ClaimHolder {
    std::string host;
    long long pid = 0;
    long long time = 0;            // Unix seconds
    std::string describe() const;  // "host h, pid 12, 30 s ago"
};

class FrameClaim {
public:
    // Claims `frame_path`: the claim, or none when a live worker holds it (then `*holder` says
    // who, if given). Throws an input error when the folder is not writable.
    static std::optional<FrameClaim> acquire(const std::string& frame_path, double stale_after_s,
                                             ClaimHolder* holder = nullptr);
    FrameClaim(FrameClaim&& other) noexcept;
    FrameClaim& operator=(FrameClaim&&) = delete;
    FrameClaim(const FrameClaim&) = delete;
    ~FrameClaim();  // removes the claim file
    const std::string& path() const { return m_path; }
    const std::string& text() const { return m_text; }  // host, pid, time, token

private:
    FrameClaim(std::string path, std::string text, double stale_after_s);
    std::string m_path;
    std::string m_text;  // what we published: released only while the claim still holds it
    double m_stale_after_s = 0.0;
};

// The claim file of a frame ("<frame_path>.claim").
std::string claim_path(const std::string& frame_path);

// Default `--claim-stale-after`: a day, longer than any one frame should take.
inline constexpr double kDefaultClaimStaleAfterS = 86400.0;

}  // namespace iamatree::app
