// Header words that contradict the parameter section are reported naming both values; a file
// whose header and parameters agree gives no report.
#include "motion/c3d_header_check.h"

#include <gtest/gtest.h>

#include <cstring>

#include "motion/c3d_reader.h"
#include "motion/c3d_test_writer.h"

namespace iamatree::motion {
namespace {

using test::C3dSpec;
using test::write_c3d;

// Overwrites the Intel float32 at header byte `at`.
void patch_float(std::string& bytes, std::size_t at, float v) { std::memcpy(&bytes[at], &v, 4); }
void patch_u16(std::string& bytes, std::size_t at, int v) {
    bytes[at] = static_cast<char>(v & 0xFF);
    bytes[at + 1] = static_cast<char>((v >> 8) & 0xFF);
}

bool has(const std::vector<std::string>& notes, const std::string& text) {
    for (const auto& n : notes)
        if (n == text) return true;
    return false;
}

TEST(C3dHeaderCheck, ConsistentFileHasNoConflicts) {
    C3dSpec s;
    s.write_point_frames = true;
    const C3dFile f = parse_c3d(write_c3d(s), "ok.c3d");
    EXPECT_TRUE(f.header_conflicts.empty()) << f.header_conflicts.front();
}

TEST(C3dHeaderCheck, RateScaleAndPointCountNameBothValues) {
    C3dSpec s;  // 3 points, 100 Hz, scale 0.1
    std::string bytes = write_c3d(s);
    patch_float(bytes, 20, 120.0f);  // header words 11-12: frame rate
    patch_float(bytes, 12, 0.5f);    // words 7-8: scale
    patch_u16(bytes, 2, 4);          // word 2: points
    const C3dFile f = parse_c3d(bytes, "bad.c3d");
    const auto& c = f.header_conflicts;
    ASSERT_EQ(c.size(), 3u);
    EXPECT_TRUE(has(c, "header frame rate 120 Hz contradicts POINT:RATE 100 Hz")) << c[0];
    EXPECT_TRUE(has(c, "header scale 0.5 contradicts POINT:SCALE 0.100000001")) << c[1];
    EXPECT_TRUE(has(c, "header point count 4 contradicts POINT:USED 3")) << c[2];
    // The parameters still win where they fit the data.
    EXPECT_EQ(f.rate_hz, 100.0);
    EXPECT_EQ(f.point_count, 3);
}

TEST(C3dHeaderCheck, FrameRangeAgainstPointFrames) {
    C3dSpec s;
    s.frames = 20;
    s.first_frame = 5;
    s.write_point_frames = true;
    s.header_last_frame = 14;  // header says 10 frames, POINT:FRAMES 20
    const auto c =
        c3d_header_conflicts({3, 5, 14, 0.1f, 100.0f}, parse_c3d(write_c3d(s), "r.c3d").parameters);
    ASSERT_EQ(c.size(), 1u);
    EXPECT_EQ(c[0], "header frame range 5-14 (10 frames) contradicts POINT:FRAMES 20");
    // 65535 defers to the parameters: no contradiction.
    EXPECT_TRUE(c3d_header_conflicts({3, 5, 65535, 0.1f, 100.0f},
                                     parse_c3d(write_c3d(s), "r.c3d").parameters)
                    .empty());
}

}  // namespace
}  // namespace iamatree::motion
