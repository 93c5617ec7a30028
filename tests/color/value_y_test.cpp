// ASTM D1535 value <-> Y.
#include "color/value_y.h"

#include <gtest/gtest.h>

namespace iamatree::color {
namespace {

TEST(ValueY, KnownPoints) {
    EXPECT_EQ(munsell_value_to_y(0.0), 0.0);
    EXPECT_NEAR(munsell_value_to_y(5.0), 0.1927184375, 1e-12);  // ASTM D1535: V 5 -> Y 19.27 %
    EXPECT_NEAR(munsell_value_to_y(10.0), 1.0, 1e-12);          // V 10 -> Y 100 (the white)
}

TEST(ValueY, MonotoneAndInvertible) {
    double last = -1;
    for (int i = 0; i <= 1000; ++i) {
        const double v = i * 0.01;
        const double y = munsell_value_to_y(v);
        EXPECT_GT(y, last);
        last = y;
        EXPECT_NEAR(y_to_munsell_value(y), v, 1e-10) << v;
    }
    EXPECT_EQ(y_to_munsell_value(-1.0), 0.0);
    EXPECT_EQ(y_to_munsell_value(2.0), 10.0);
}

}  // namespace
}  // namespace iamatree::color
