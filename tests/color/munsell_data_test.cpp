// The embedded renotation tables: shape and a few figures of munsell.js's MRD.
#include "color/munsell_data.h"

#include <gtest/gtest.h>

namespace iamatree::color {
namespace {

TEST(MunsellData, EmbeddedTablesAreComplete) {
    const RenotationTables& t = renotation_tables();
    EXPECT_EQ(t.lstar[0], 0.0);
    EXPECT_EQ(t.lstar[1], 10.40845);
    EXPECT_EQ(t.lstar[10], 100.0);
    EXPECT_EQ(t.lstar_dark[5], 10.40845);  // dark value 1 = main value 1
    EXPECT_EQ(t.main[0][1][1].cstar, 12.6247);
    EXPECT_EQ(t.main[0][1][1].hab, 350.56362);
    EXPECT_EQ(t.max_chroma[0][1], 16);
    EXPECT_EQ(t.max_chroma_dark[0][2], 10);
    // C* grows with chroma on every grid line up to the data's end.
    for (int h = 0; h < 40; ++h)
        for (int v = 1; v < 10; ++v)
            for (int c = 1; c < 26; ++c)
                EXPECT_GE(t.main[h][v][c].cstar, t.main[h][v][c - 1].cstar);
}

}  // namespace
}  // namespace iamatree::color
