#include "core/error.h"

#include <cstdio>
#include <cstdlib>

namespace iamatree {

std::string format_located(const SourceLoc& loc, const std::string& message) {
    if (loc.file.empty()) return message;
    std::string s = loc.file;
    if (loc.line > 0) s += ":" + std::to_string(loc.line);
    if (loc.byte_offset >= 0) s += ": byte " + std::to_string(loc.byte_offset);
    return s + ": " + message;
}

Error::Error(ErrorKind kind, SourceLoc loc, const std::string& message)
    : std::runtime_error(format_located(loc, message)),
      m_kind(kind),
      m_loc(std::move(loc)),
      m_message(message) {}

void throw_input_error(const SourceLoc& loc, const std::string& message) {
    throw Error(ErrorKind::Input, loc, message);
}

void throw_input_error(const std::string& file, int line, const std::string& message) {
    throw Error(ErrorKind::Input, SourceLoc{file, line}, message);
}

void throw_internal_error(const std::string& message) {
    throw Error(ErrorKind::Internal, SourceLoc{}, message);
}

namespace detail {
void check_failed(const char* file, int line, const char* cond) {
    std::fprintf(stderr, "iamatree: internal error: %s:%d: check failed: %s\n", file, line, cond);
    std::abort();
}
}  // namespace detail

}  // namespace iamatree
