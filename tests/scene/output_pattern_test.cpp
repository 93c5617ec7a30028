#include "scene/output_pattern.h"

#include <gtest/gtest.h>

namespace iamatree::scene {
namespace {

TEST(OutputPattern, HashPadding) {
    EXPECT_EQ(expand_output_pattern("out/happy.####.exr", 12), "out/happy.0012.exr");
    EXPECT_EQ(expand_output_pattern("out/f#.exr", 7), "out/f7.exr");
    EXPECT_EQ(expand_output_pattern("out/f##.exr", 1234), "out/f1234.exr");
    EXPECT_EQ(expand_output_pattern("out/f.####.exr", -7), "out/f.-0007.exr");
}

TEST(OutputPattern, HoudiniAndPrintfTokens) {
    EXPECT_EQ(expand_output_pattern("out/a.$F4.exr", 3), "out/a.0003.exr");
    EXPECT_EQ(expand_output_pattern("out/a.$F.exr", 3), "out/a.3.exr");
    EXPECT_EQ(expand_output_pattern("out/a.%04d.exr", 3), "out/a.0003.exr");
    EXPECT_EQ(expand_output_pattern("out/a.%d.exr", 42), "out/a.42.exr");
    EXPECT_EQ(expand_output_pattern("out/100%.exr", 42), "out/100%.exr");
}

TEST(OutputPattern, TokenDetectionAndAppend) {
    EXPECT_FALSE(has_frame_token("output/figure1.exr"));
    EXPECT_TRUE(has_frame_token("output/figure1.####.exr"));
    EXPECT_TRUE(has_frame_token("x$F4"));
    EXPECT_EQ(with_frame_token("output/figure1.exr"), "output/figure1.####.exr");
    EXPECT_EQ(with_frame_token("output/a.#.exr"), "output/a.#.exr");
    EXPECT_EQ(with_frame_token("output/noext"), "output/noext.####");
    EXPECT_EQ(replace_extension("a/b.0001.exr", ".png"), "a/b.0001.png");
}

}  // namespace
}  // namespace iamatree::scene
