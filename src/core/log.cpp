#include "core/log.h"

#include <atomic>
#include <cstdio>

namespace iamatree {
namespace {
std::atomic<int> g_level{static_cast<int>(LogLevel::Info)};

void emit(const char* prefix, const std::string& message) {
    // One fwrite per line so lines from different threads do not interleave.
    std::string line = std::string("iamatree: ") + prefix + message + "\n";
    std::fwrite(line.data(), 1, line.size(), stderr);
}
}  // namespace

void set_log_level(LogLevel level) { g_level = static_cast<int>(level); }
LogLevel log_level() { return static_cast<LogLevel>(g_level.load()); }

void warn(const std::string& message) {
    if (g_level >= static_cast<int>(LogLevel::Warning)) emit("warning: ", message);
}
void inform(const std::string& message) {
    if (g_level >= static_cast<int>(LogLevel::Info)) emit("", message);
}
void debug(const std::string& message) {
    if (g_level >= static_cast<int>(LogLevel::Debug)) emit("debug: ", message);
}

}  // namespace iamatree
