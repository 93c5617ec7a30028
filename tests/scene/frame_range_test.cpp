#include "scene/frame_range.h"

#include <gtest/gtest.h>

#include "core/error.h"

namespace iamatree::scene {
namespace {

using V = std::vector<int>;

TEST(FrameRange, SingleFramesRangesAndLists) {
    EXPECT_EQ(parse_frame_range("12"), V({12}));
    EXPECT_EQ(parse_frame_range("1-5"), V({1, 2, 3, 4, 5}));
    EXPECT_EQ(parse_frame_range("1..4"), V({1, 2, 3, 4}));
    EXPECT_EQ(parse_frame_range("1,5,10-12"), V({1, 5, 10, 11, 12}));
    EXPECT_EQ(parse_frame_range(" 3 5, 7 "), V({3, 5, 7}));
}

TEST(FrameRange, Steps) {
    EXPECT_EQ(parse_frame_range("1-10x3"), V({1, 4, 7, 10}));
    EXPECT_EQ(parse_frame_range("1-7:2"), V({1, 3, 5, 7}));
    EXPECT_EQ(parse_frame_range("1-10y3"), V({2, 3, 5, 6, 8, 9}));  // OpenCue inverse step
    EXPECT_EQ(parse_frame_range("1,3,7-20:2"), V({1, 3, 7, 9, 11, 13, 15, 17, 19}));
}

TEST(FrameRange, NegativeFrames) {
    EXPECT_EQ(parse_frame_range("-8--5"), V({-8, -7, -6, -5}));
    EXPECT_EQ(parse_frame_range("-10--2x2"), V({-10, -8, -6, -4, -2}));
    EXPECT_EQ(parse_frame_range("-3"), V({-3}));
    EXPECT_EQ(parse_frame_range("-2-1"), V({-2, -1, 0, 1}));
}

TEST(FrameRange, DuplicatesRenderedOnceInOrder) {
    EXPECT_EQ(parse_frame_range("5,1-3,2,5"), V({5, 1, 2, 3}));
}

TEST(FrameRange, ErrorsAreClear) {
    for (const char* bad : {"", "  ", "a", "1-", "5-1", "1-10x0", "1-10x", "1--", "1-10z2", "1.5",
                            "1-3x2x2", "1-2000000000"}) {
        try {
            parse_frame_range(bad, "--frames");
            ADD_FAILURE() << "accepted '" << bad << "'";
        } catch (const Error& e) {
            EXPECT_NE(std::string(e.what()).find("--frames"), std::string::npos) << e.what();
            EXPECT_EQ(e.kind(), ErrorKind::Input);
        }
    }
}

TEST(FrameRange, CanonicalForm) {
    EXPECT_EQ(format_frame_range({1, 2, 3, 4}), "1-4");
    EXPECT_EQ(format_frame_range({1, 3, 5, 7}), "1-7x2");
    EXPECT_EQ(format_frame_range({12}), "12");
    EXPECT_EQ(format_frame_range({1, 5}), "1,5");
    EXPECT_EQ(format_frame_range({-3, -2, 9}), "-3--2,9");
    for (const char* e : {"1-100x7", "3,9,10-20,40", "-8--5,1-3"})
        EXPECT_EQ(parse_frame_range(format_frame_range(parse_frame_range(e))), parse_frame_range(e))
            << e;
}

}  // namespace
}  // namespace iamatree::scene
