#include "core/atomic_file.h"

#include <gtest/gtest.h>

#include "core/error.h"
#include "support/test_support.h"

namespace iamatree {
namespace fs = std::filesystem;

TEST(AtomicFile, WritesAndLeavesNoTemporary) {
    fs::path dir = test::temp_dir();
    fs::path target = dir / "sub" / "out.txt";
    write_file_atomically(target, "hello");
    EXPECT_EQ(read_file(target), "hello");
    int n = 0;
    for (auto& e : fs::directory_iterator(dir / "sub")) ++n, (void)e;
    EXPECT_EQ(n, 1);
}

TEST(AtomicFile, FailedWriteKeepsOldFileAndRemovesTemporary) {
    fs::path dir = test::temp_dir();
    fs::path target = dir / "out.txt";
    write_file_atomically(target, "old");
    EXPECT_THROW(write_atomically(target,
                                  [](const fs::path& tmp) {
                                      write_file_atomically(tmp, "partial");
                                      throw std::runtime_error("fail mid-way");
                                  }),
                 std::runtime_error);
    EXPECT_EQ(read_file(target), "old");
    int n = 0;
    for (auto& e : fs::directory_iterator(dir)) ++n, (void)e;
    EXPECT_EQ(n, 1);
}

TEST(AtomicFile, ReadErrorsAreInputErrors) {
    fs::path dir = test::temp_dir();
    EXPECT_THROW(read_file(dir / "missing"), Error);
    EXPECT_THROW(read_file(dir), Error);
    write_file_atomically(dir / "big", std::string(100, 'x'));
    EXPECT_THROW(read_file(dir / "big", 10), Error);
}

}  // namespace iamatree
