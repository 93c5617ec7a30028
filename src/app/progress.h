#pragma once
// Render progress for people and for farms (docs/CLI.md "Progress"):
//  - stderr is a terminal: one self-overwriting bar on stderr,
//      Fra:12 [##########          ]  50%  Sample 32/64  00:00:10 | ETA 00:00:10
//  - otherwise: plain, flushed lines on stdout at most every `interval_s` seconds (and at 100 %),
//      Fra:12 Sample 32/64 | Elapsed:00:00:10 | Remaining:00:00:10
//    which is what Deadline/OpenCue progress parsers scrape.
#include <CLI/CLI.hpp>
#include <chrono>
#include <span>
#include <string>

#include "core/enum_names.h"

namespace iamatree::app {

enum class ProgressMode { Auto, Bar, Lines, None };
inline constexpr EnumName<ProgressMode> kProgressModeNames[] = {{ProgressMode::Auto, "auto"},
                                                                {ProgressMode::Bar, "bar"},
                                                                {ProgressMode::Lines, "lines"},
                                                                {ProgressMode::None, "none"}};
constexpr std::span<const EnumName<ProgressMode>> enum_names(ProgressMode) {
    return kProgressModeNames;
}
// Auto resolved: a bar when stderr is a terminal, else lines.
ProgressMode resolve_progress_mode(ProgressMode mode);

std::string format_hms(double seconds);  // 00:01:02 (hours grow past 99)

class FrameProgress {
public:
    FrameProgress(ProgressMode mode, int frame, int spp, double interval_s = 10.0);
    // fraction in [0, 1]; calls arrive one at a time (may come from worker threads).
    void update(double fraction);
    void finish();  // ends the bar line

private:
    ProgressMode m_mode;
    int m_frame, m_spp;
    double m_interval_s;
    std::chrono::steady_clock::time_point m_start;
    double m_last_print_s = -1e9;
    int m_last_percent = -1;
    bool m_done = false;
};

// --progress MODE and --progress-interval S on a subcommand (render, clip).
void add_progress_options(CLI::App& sub, ProgressMode& mode, double& interval_s);

// The process's command line as one string (from /proc/self/cmdline), for metadata.
std::string process_command_line();

}  // namespace iamatree::app
