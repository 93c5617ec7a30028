// core/input_file: FIFOs, devices, sockets and directories are refused before any open that
// could block; regular files are read whole.
#include "core/input_file.h"

#include <gtest/gtest.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/un.h>
#include <unistd.h>

#include <cstring>
#include <fstream>

#include "core/atomic_file.h"
#include "core/error.h"
#include "support/test_support.h"

namespace iamatree {
namespace {
namespace fs = std::filesystem;

// The message of the input error `f` throws, or "" when it does not throw one.
template <class F>
std::string input_error_of(F&& f) {
    try {
        f();
    } catch (const Error& e) {
        EXPECT_EQ(e.kind(), ErrorKind::Input);
        return e.what();
    }
    return {};
}

TEST(InputFile, FifoIsRefusedWithoutOpening) {
    const fs::path fifo = test::temp_dir() / "motion.bvh";
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0644), 0) << std::strerror(errno);
    // Opening a FIFO for reading blocks until a writer comes: reaching the asserts at all shows
    // that neither function opened it.
    const std::string want = fifo.string() + ": is a FIFO (expected a regular file)";
    EXPECT_EQ(input_error_of([&] { read_file(fifo); }), want);
    EXPECT_EQ(input_error_of([&] { require_regular_file(fifo); }), want);
    EXPECT_EQ(irregular_file_problem(fifo), "is a FIFO (expected a regular file)");
}

TEST(InputFile, DirectoryDeviceAndSocketAreRefused) {
    const fs::path dir = test::temp_dir();
    EXPECT_EQ(input_error_of([&] { read_file(dir); }),
              dir.string() + ": is a directory (expected a regular file)");
    EXPECT_EQ(input_error_of([] { read_file("/dev/null"); }),
              "/dev/null: is a character device (expected a regular file)");
    EXPECT_EQ(input_error_of([] { read_file("/dev/zero"); }),
              "/dev/zero: is a character device (expected a regular file)");

    const fs::path sock = dir / "s";
    const int fd = ::socket(AF_UNIX, SOCK_STREAM, 0);
    ASSERT_GE(fd, 0);
    sockaddr_un addr{};
    addr.sun_family = AF_UNIX;
    ASSERT_LT(sock.string().size(), sizeof(addr.sun_path)) << "temp path too long for a socket";
    std::strncpy(addr.sun_path, sock.c_str(), sizeof(addr.sun_path) - 1);
    ASSERT_EQ(::bind(fd, reinterpret_cast<sockaddr*>(&addr), sizeof(addr)), 0);
    EXPECT_EQ(input_error_of([&] { read_file(sock); }),
              sock.string() + ": is a socket (expected a regular file)");
    ::close(fd);
}

TEST(InputFile, RegularFilesAndLinksToThemAreRead) {
    const fs::path dir = test::temp_dir();
    std::string bytes(100000, '\0');
    for (std::size_t i = 0; i < bytes.size(); ++i) bytes[i] = static_cast<char>(i * 7);
    std::ofstream(dir / "a.bin", std::ios::binary) << bytes;
    fs::create_symlink(dir / "a.bin", dir / "link.bin");
    EXPECT_EQ(read_file(dir / "a.bin"), bytes);
    EXPECT_EQ(read_file(dir / "link.bin"), bytes);
    EXPECT_EQ(irregular_file_problem(dir / "a.bin"), "");
    EXPECT_NE(input_error_of([&] { read_file(dir / "a.bin", 10); }).find("file too large"),
              std::string::npos);
    // A missing file is the caller's to report: require_regular_file lets it through.
    EXPECT_EQ(input_error_of([&] { require_regular_file(dir / "missing"); }), "");
    EXPECT_NE(input_error_of([&] { read_file(dir / "missing"); }).find("cannot open"),
              std::string::npos);
}

}  // namespace
}  // namespace iamatree
