#include "image/filter.h"

#include <gtest/gtest.h>

#include "core/error.h"

namespace iamatree::image {
namespace {

TEST(Filter, ShapesArePeakedAndVanishAtTheRadius) {
    for (FilterKind k : {FilterKind::Triangle, FilterKind::Gaussian, FilterKind::BlackmanHarris}) {
        const Filter f{k, 1.5f};
        EXPECT_GT(f.evaluate(0, 0), f.evaluate(0.7f, 0.0f)) << enum_name(k);
        EXPECT_GT(f.evaluate(0.7f, 0.0f), f.evaluate(1.4f, 0.0f)) << enum_name(k);
        EXPECT_NEAR(f.evaluate_1d(1.5f), 0.0f, 1e-3f) << enum_name(k);
        EXPECT_EQ(f.evaluate_1d(1.6f), 0.0f);
        EXPECT_NEAR(f.evaluate(0.3f, -0.2f), f.evaluate(-0.3f, 0.2f), 1e-6f);
    }
    const Filter box{FilterKind::Box, 0.5f};
    EXPECT_EQ(box.evaluate(0.49f, -0.49f), 1.0f);
    EXPECT_EQ(box.evaluate(0.51f, 0.0f), 0.0f);
}

TEST(Filter, NamesRoundTripAndUnknownIsAnError) {
    for (const char* n : {"box", "triangle", "gaussian", "blackman-harris"})
        EXPECT_EQ(enum_name(*enum_from_name<FilterKind>(n)), n);
    EXPECT_THROW(parse_enum<FilterKind>("mitchell", "filter"), Error);
}

}  // namespace
}  // namespace iamatree::image
