#include "core/rng.h"

#include <gtest/gtest.h>

#include <set>

namespace iamatree {

TEST(Rng, SameKeySameStream) {
    Rng a = Rng::for_key(42, RngPurpose::Test, 1, 2, 3);
    Rng b = Rng::for_key(42, RngPurpose::Test, 1, 2, 3);
    for (int i = 0; i < 100; ++i) EXPECT_EQ(a.next_u32(), b.next_u32());
}

TEST(Rng, DifferentKeysDiffer) {
    std::set<std::uint32_t> firsts;
    for (std::uint64_t i = 0; i < 1000; ++i)
        firsts.insert(Rng::for_key(7, RngPurpose::Test, i).next_u32());
    EXPECT_GT(firsts.size(), 995u);
    EXPECT_NE(Rng::for_key(7, RngPurpose::Synth).next_u32(),
              Rng::for_key(7, RngPurpose::Render).next_u32());
}

TEST(Rng, KnownPcg32Sequence) {
    // Reference values of the PCG32 demo (pcg32_srandom(42, 54)).
    Rng r;
    r.seed(42u, 54u);
    const std::uint32_t expected[] = {0xa15c02b7, 0x7b47f409, 0xba1d3330,
                                      0x83d2f293, 0xbfa4784b, 0xcbed606e};
    for (std::uint32_t e : expected) EXPECT_EQ(r.next_u32(), e);
}

TEST(Rng, UniformInRangeAndMeanHalf) {
    Rng r = Rng::for_key(1, RngPurpose::Test);
    double sum = 0;
    const int n = 100000;
    for (int i = 0; i < n; ++i) {
        double u = r.uniform_double();
        float f = r.uniform_float();
        ASSERT_GE(u, 0.0);
        ASSERT_LT(u, 1.0);
        ASSERT_GE(f, 0.0f);
        ASSERT_LT(f, 1.0f);
        sum += u;
    }
    EXPECT_NEAR(sum / n, 0.5, 0.005);
}

}  // namespace iamatree
