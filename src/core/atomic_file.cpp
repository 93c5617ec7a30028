#include "core/atomic_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <random>
#include <system_error>

#include "core/error.h"
#include "core/input_file.h"
#include "core/interrupt.h"

namespace iamatree {
namespace fs = std::filesystem;

namespace {

[[noreturn]] void fail(const fs::path& target, const std::string& what, int err) {
    throw Error(ErrorKind::Input, SourceLoc{target.string()},
                what + ": " + std::strerror(err) + " (errno " + std::to_string(err) + ")");
}

std::string random_hex16() {
    std::uint64_t r = 0;
    std::random_device rd;  // /dev/urandom on Linux
    r = (static_cast<std::uint64_t>(rd()) << 32) ^ rd();
    char buf[17];
    std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(r));
    return buf;
}

std::string host_name() {
    char h[256] = {};
    if (gethostname(h, sizeof h - 1) != 0 || !h[0]) return "host";
    std::string s(h);
    for (char& c : s)
        if (!std::isalnum(static_cast<unsigned char>(c)) && c != '-') c = '_';
    return s;
}

void fsync_path(const fs::path& p, const fs::path& target, bool directory) {
    const int fd = ::open(p.c_str(), (directory ? O_RDONLY | O_DIRECTORY : O_RDONLY) | O_CLOEXEC);
    if (fd < 0) fail(target, "cannot open to sync", errno);
    if (::fsync(fd) != 0 && !(directory && errno == EINVAL)) {
        const int e = errno;
        ::close(fd);
        fail(target, "cannot sync output", e);
    }
    ::close(fd);
}

void ensure_parent(const fs::path& target) {
    if (!target.has_parent_path()) return;
    std::error_code ec;
    fs::create_directories(target.parent_path(), ec);
    if (ec)
        fail(target, "cannot create the output folder " + target.parent_path().string(),
             ec.value());
}

// rename(2), then the directory entry made durable.
void commit(const fs::path& tmp, const fs::path& target) {
    if (::rename(tmp.c_str(), target.c_str()) != 0) fail(target, "cannot rename the output", errno);
    const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
    fsync_path(dir, target, true);
}

}  // namespace

fs::path temporary_name(const fs::path& target) {
    fs::path tmp = target;
    tmp.replace_filename(target.stem().string() + ".tmp-" + host_name() + "-" +
                         std::to_string(::getpid()) + "-" + random_hex16() +
                         target.extension().string());
    return tmp;
}

bool is_temporary_name(const fs::path& path) {
    return path.filename().string().find(".tmp-") != std::string::npos;
}

void write_atomically(const fs::path& target, const std::function<void(const fs::path&)>& write,
                      const std::function<void(const fs::path&)>& verify) {
    ensure_parent(target);
    const fs::path tmp = temporary_name(target);
    // SIGTERM/SIGINT while writing removes the temporary (core/interrupt.h).
    const ScopedTemporary guard(tmp.string());
    std::error_code ec;
    try {
        write(tmp);
        fsync_path(tmp, target, false);
        if (verify) verify(tmp);
        commit(tmp, target);
    } catch (...) {
        fs::remove(tmp, ec);
        throw;
    }
}

void write_file_atomically(const fs::path& target, std::string_view contents) {
    ensure_parent(target);
    const fs::path tmp = temporary_name(target);
    const ScopedTemporary guard(tmp.string());
    const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd < 0) fail(target, "cannot create a temporary for the output", errno);
    auto abandon = [&](const std::string& what, int err) {
        ::close(fd);
        ::unlink(tmp.c_str());
        fail(target, what, err);
    };
    const char* p = contents.data();
    std::size_t left = contents.size();
    while (left > 0) {
        const ssize_t n = ::write(fd, p, left);
        if (n < 0) {
            if (errno == EINTR) continue;
            abandon("write failed", errno);
        }
        if (n == 0) abandon("write made no progress", EIO);
        p += n;
        left -= static_cast<std::size_t>(n);
    }
    if (::fsync(fd) != 0) abandon("cannot sync output", errno);
    if (::close(fd) != 0) {
        const int e = errno;
        ::unlink(tmp.c_str());
        fail(target, "cannot close output", e);
    }
    try {
        commit(tmp, target);
    } catch (...) {
        ::unlink(tmp.c_str());
        throw;
    }
}

void check_writable_directory(const fs::path& path) {
    const fs::path probe = (path.has_parent_path() ? path.parent_path() : fs::path(".")) /
                           temporary_name(".iamatree-probe").filename();
    ensure_parent(probe);
    const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd < 0) fail(path, "cannot write in the output folder", errno);
    ::close(fd);
    ::unlink(probe.c_str());
}

std::string read_file(const fs::path& path, std::size_t max_bytes) {
    return read_regular_file(path, max_bytes);
}

}  // namespace iamatree
