#include "core/input_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "core/error.h"

namespace iamatree {
namespace fs = std::filesystem;

namespace {

// The file type in the words of the error message; nullptr for a regular file.
const char* irregular_kind(mode_t mode) {
    if (S_ISREG(mode)) return nullptr;
    if (S_ISFIFO(mode)) return "a FIFO";
    if (S_ISDIR(mode)) return "a directory";
    if (S_ISCHR(mode)) return "a character device";
    if (S_ISBLK(mode)) return "a block device";
    if (S_ISSOCK(mode)) return "a socket";
    return "a special file";
}

std::string problem_of(mode_t mode) {
    const char* kind = irregular_kind(mode);
    return kind ? std::string("is ") + kind + " (expected a regular file)" : std::string();
}

void refuse_irregular(const fs::path& path, mode_t mode) {
    if (const std::string why = problem_of(mode); !why.empty())
        throw_input_error(path.string(), 0, why);
}

// Closes the descriptor on every path out of read_regular_file.
struct FdCloser {
    int fd;
    ~FdCloser() { ::close(fd); }
};

}  // namespace

std::string irregular_file_problem(const fs::path& path) {
    struct stat st {};
    return ::stat(path.c_str(), &st) == 0 ? problem_of(st.st_mode) : std::string();
}

void require_regular_file(const fs::path& path) {
    struct stat st {};
    if (::stat(path.c_str(), &st) != 0) return;  // missing: the caller's open says so
    refuse_irregular(path, st.st_mode);
}

std::string read_regular_file(const fs::path& path, std::size_t max_bytes) {
    require_regular_file(path);
    const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
    if (fd < 0)
        throw_input_error(path.string(), 0, std::string("cannot open: ") + std::strerror(errno));
    const FdCloser closer{fd};
    struct stat st {};
    if (::fstat(fd, &st) != 0)
        throw_input_error(path.string(), 0, std::string("cannot stat: ") + std::strerror(errno));
    refuse_irregular(path, st.st_mode);
    const auto size = static_cast<std::uintmax_t>(st.st_size);
    if (size > max_bytes)
        throw_input_error(path.string(), 0,
                          "file too large (" + std::to_string(size) + " bytes, limit " +
                              std::to_string(max_bytes) + ")");
    std::string data(static_cast<std::size_t>(size), '\0');
    std::size_t done = 0;
    while (done < data.size()) {
        const ssize_t n = ::read(fd, data.data() + done, data.size() - done);
        if (n < 0 && errno == EINTR) continue;
        if (n < 0)
            throw_input_error(path.string(), 0,
                              std::string("read failed: ") + std::strerror(errno));
        if (n == 0) break;  // shrank while reading: keep what is there
        done += static_cast<std::size_t>(n);
    }
    data.resize(done);
    return data;
}

}  // namespace iamatree
