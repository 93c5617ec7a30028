#pragma once
// One place for diagnostics on stderr. stdout is reserved for machine output (JSON).
#include <string>

namespace iamatree {

enum class LogLevel { Quiet = 0, Warning = 1, Info = 2, Debug = 3 };

void set_log_level(LogLevel level);
LogLevel log_level();

// "iamatree: warning: <message>" on stderr (unless quiet).
void warn(const std::string& message);
// "iamatree: <message>" on stderr at Info level and above.
void inform(const std::string& message);
void debug(const std::string& message);

}  // namespace iamatree
