#include "core/error.h"

#include <gtest/gtest.h>

namespace iamatree {

TEST(Error, FormatsFileAndLine) {
    try {
        throw_input_error("a.bvh", 12, "bad channel count");
        FAIL();
    } catch (const Error& e) {
        EXPECT_STREQ(e.what(), "a.bvh:12: bad channel count");
        EXPECT_EQ(e.exit_code(), 2);
        EXPECT_EQ(e.loc().line, 12);
    }
}

TEST(Error, FormatsByteOffsetAndPlainMessages) {
    EXPECT_EQ(format_located(SourceLoc{"x.c3d", 0, 512}, "bad"), "x.c3d: byte 512: bad");
    EXPECT_EQ(format_located(SourceLoc{"x.c3d"}, "bad"), "x.c3d: bad");
    EXPECT_EQ(format_located(SourceLoc{}, "bad"), "bad");
    try {
        throw_internal_error("oops");
    } catch (const Error& e) {
        EXPECT_EQ(e.exit_code(), 1);
    }
}

}  // namespace iamatree
