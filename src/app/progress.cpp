#include "app/progress.h"

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>

#include "app/cli_choice.h"
#include "core/error.h"

namespace iamatree::app {

ProgressMode resolve_progress_mode(ProgressMode mode) {
    if (mode != ProgressMode::Auto) return mode;
    return isatty(STDERR_FILENO) ? ProgressMode::Bar : ProgressMode::Lines;
}

std::string format_hms(double seconds) {
    if (!std::isfinite(seconds) || seconds < 0) return "--:--:--";
    const long long s = static_cast<long long>(seconds + 0.5);
    char buf[32];
    std::snprintf(buf, sizeof buf, "%02lld:%02lld:%02lld", s / 3600, (s / 60) % 60, s % 60);
    return buf;
}

FrameProgress::FrameProgress(ProgressMode mode, int frame, int spp, double interval_s)
    : m_mode(mode),
      m_frame(frame),
      m_spp(spp),
      m_interval_s(interval_s),
      m_start(std::chrono::steady_clock::now()) {}

void FrameProgress::update(double fraction) {
    if (m_mode == ProgressMode::None || m_done) return;
    fraction = std::min(1.0, std::max(0.0, fraction));
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - m_start).count();
    // Remaining time, linear in the finished fraction: t_left = t (1 - f) / f.
    const double remaining = fraction > 0 ? elapsed * (1.0 - fraction) / fraction : -1.0;
    const int sample = static_cast<int>(std::lround(fraction * m_spp));
    if (m_mode == ProgressMode::Bar) {
        const int percent = static_cast<int>(fraction * 100.0);
        if (percent == m_last_percent && fraction < 1.0 && elapsed - m_last_print_s < 1.0) return;
        m_last_percent = percent;
        m_last_print_s = elapsed;
        constexpr int kWidth = 30;
        const int filled = static_cast<int>(fraction * kWidth);
        std::string bar(filled, '#');
        bar.append(kWidth - filled, ' ');
        std::fprintf(stderr, "\rFra:%d [%s] %3d%%  Sample %d/%d  %s | ETA %s ", m_frame,
                     bar.c_str(), percent, sample, m_spp, format_hms(elapsed).c_str(),
                     format_hms(remaining).c_str());
        std::fflush(stderr);
    } else {
        if (fraction < 1.0 && elapsed - m_last_print_s < m_interval_s) return;
        m_last_print_s = elapsed;
        std::fprintf(stdout, "Fra:%d Sample %d/%d | Elapsed:%s | Remaining:%s\n", m_frame, sample,
                     m_spp, format_hms(elapsed).c_str(), format_hms(remaining).c_str());
        std::fflush(stdout);
    }
    if (fraction >= 1.0) m_done = true;
}

void FrameProgress::finish() {
    if (m_mode == ProgressMode::Bar) {
        std::fputc('\n', stderr);
        std::fflush(stderr);
    }
    m_mode = ProgressMode::None;
}

void add_progress_options(CLI::App& sub, ProgressMode& mode, double& interval_s) {
    add_choice_option(sub, "--progress", mode,
                      "auto = a bar on a terminal, else lines (for farm log parsers)");
    sub.add_option("--progress-interval", interval_s, "Seconds between progress lines (default 10)")
        ->check(CLI::Range(0.0, 3600.0));
}

std::string process_command_line() {
    std::ifstream f("/proc/self/cmdline", std::ios::binary);
    std::string raw((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
    std::string out;
    std::string arg;
    auto flush = [&] {
        const bool quote = arg.empty() || arg.find_first_of(" \t\"'\\$") != std::string::npos;
        if (!out.empty()) out += ' ';
        out += quote ? "'" + arg + "'" : arg;
        arg.clear();
    };
    for (char c : raw) {
        if (c == '\0')
            flush();
        else
            arg += c;
    }
    if (!arg.empty()) flush();
    return out;
}

}  // namespace iamatree::app
