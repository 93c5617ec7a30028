#pragma once
// The project's one exception type. Library code throws; only app/main catches, prints
// "iamatree: error: <what()>" and exits 2 (bad input) or 1 (internal failure).
#include <cstdint>
#include <stdexcept>
#include <string>

namespace iamatree {

// Where in an input file a problem is. line/byte_offset are 0 when unknown.
struct SourceLoc {
    std::string file;
    int line = 0;
    std::int64_t byte_offset = -1;  // for binary formats (C3D); -1 = not given
};

enum class ErrorKind { Input, Internal };

class Error : public std::runtime_error {
public:
    // `message` says what is wrong and, where it helps, what was expected.
    Error(ErrorKind kind, SourceLoc loc, const std::string& message);
    ErrorKind kind() const { return m_kind; }
    const SourceLoc& loc() const { return m_loc; }
    const std::string& message() const { return m_message; }  // without the location
    int exit_code() const { return m_kind == ErrorKind::Input ? 2 : 1; }

private:
    ErrorKind m_kind;
    SourceLoc m_loc;
    std::string m_message;
};

// "FILE:LINE: message", "FILE: byte N: message", "FILE: message" or "message".
std::string format_located(const SourceLoc& loc, const std::string& message);

[[noreturn]] void throw_input_error(const SourceLoc& loc, const std::string& message);
[[noreturn]] void throw_input_error(const std::string& file, int line, const std::string& message);
[[noreturn]] void throw_internal_error(const std::string& message);

}  // namespace iamatree

// Programmer errors: always on, abort with file:line and the condition (pbrt check.h).
#define IAT_CHECK(cond)                                                           \
    do {                                                                          \
        if (!(cond)) ::iamatree::detail::check_failed(__FILE__, __LINE__, #cond); \
    } while (0)

namespace iamatree::detail {
[[noreturn]] void check_failed(const char* file, int line, const char* cond);
}
