// Munsell notation parsing and canonical formatting.
#include "color/munsell_spec.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/error.h"

namespace iamatree::color {
namespace {

TEST(MunsellSpec, ParsesChromatic) {
    const MunsellColor a = parse_munsell("5GY 6/8");
    EXPECT_EQ(a.hue100, 35.0);
    EXPECT_EQ(a.value, 6.0);
    EXPECT_EQ(a.chroma, 8.0);
    const MunsellColor b = parse_munsell("7.5R 4.5/10.2");
    EXPECT_EQ(b.hue100, 7.5);
    EXPECT_EQ(b.value, 4.5);
    EXPECT_EQ(b.chroma, 10.2);
    EXPECT_EQ(parse_munsell("2.5YR 3/4").hue100, 12.5);
    EXPECT_EQ(parse_munsell("  10rp  2 / 6 ").hue100, 100.0);  // as munsell.js; case, spaces free
    EXPECT_EQ(parse_munsell("0R 2/6").hue100, 0.0);
    EXPECT_EQ(parse_munsell("5 PB 3/12").hue100, 75.0);
    EXPECT_EQ(parse_munsell("5Y8/9.25").chroma, 9.25);
}

TEST(MunsellSpec, ParsesNeutralAndHue100) {
    for (const char* s : {"N 5", "N5", "n 5", "N 5/", "N 5/0"}) {
        const MunsellColor n = parse_munsell(s);
        EXPECT_EQ(n.value, 5.0) << s;
        EXPECT_EQ(n.chroma, 0.0) << s;
    }
    EXPECT_EQ(parse_munsell("N 0.5").value, 0.5);
    const MunsellColor h = parse_munsell("37.5 6/8");
    EXPECT_EQ(h.hue100, 37.5);
    EXPECT_EQ(h.value, 6.0);
    EXPECT_EQ(h.chroma, 8.0);
    EXPECT_EQ(parse_munsell("100 5/2").hue100, 100.0);
    EXPECT_EQ(parse_munsell("5R 5/0").chroma, 0.0);  // zero chroma keeps its hue (munsell.js)
    EXPECT_EQ(parse_munsell("6.5YR 6.5/0").hue100, 16.5);
}

TEST(MunsellSpec, RejectsBadSpecsListingTheForms) {
    for (const char* s : {"", "5XY 6/8", "5GY 6", "5GY 6/", "GY 6/8", "11R 5/4", "5R 11/4",
                          "5R 5/-2", "N", "N 5/3", "N 11", "5R 5/4 extra", "hello", "-5R 5/4",
                          "101 5/4", "5R 5/4/3", "nan 5/4", "5R inf/4"}) {
        try {
            parse_munsell(s);
            ADD_FAILURE() << "accepted '" << s << "'";
        } catch (const Error& e) {
            EXPECT_EQ(e.exit_code(), 2);
            EXPECT_THAT(e.what(),
                        ::testing::HasSubstr(std::string("bad Munsell spec '") + s + "'"));
            EXPECT_THAT(e.what(),
                        ::testing::HasSubstr("expected H V/C (e.g. 5GY 6/8, 7.5R 4.5/10.2), "
                                             "N V (e.g. N 5), or hue100 form (e.g. 37.5 6/8)"));
        }
    }
}

TEST(MunsellSpec, FormatsCanonically) {
    EXPECT_EQ(format_munsell({35.0, 6.0, 8.0}), "5GY 6/8");
    EXPECT_EQ(format_munsell({7.5, 4.5, 10.2}), "7.5R 4.5/10.2");
    EXPECT_EQ(format_munsell({0.0, 5.0, 8.0}), "10RP 5/8");
    EXPECT_EQ(format_munsell({40.0, 5.0, 8.0}), "10GY 5/8");
    EXPECT_EQ(format_munsell({0.0, 5.0, 0.0}), "N 5");
    EXPECT_EQ(format_munsell({12.5, 5.0, 0.0}), "2.5YR 5/0");
    EXPECT_EQ(format_munsell(parse_munsell("7.3GY 5/4")), "7.3GY 5/4");
    EXPECT_EQ(format_munsell_hue(25.5), "5.5Y");
}

TEST(MunsellSpec, RoundTripsExactly) {
    // parse(format(c)) == c for every hue100 on a fine grid and awkward decimals.
    for (int i = 0; i < 1000; ++i) {
        const MunsellColor c{i * 0.1 + (i % 7) * 1e-3, (i % 101) * 0.1, (i % 53) * 0.37};
        const MunsellColor back = parse_munsell(format_munsell(c));
        // hue100 0 is written 10RP, which reads back as 100: the same hue.
        EXPECT_EQ(back.hue100, c.hue100 == 0.0 && c.chroma != 0.0 ? 100.0 : c.hue100)
            << format_munsell(c);
        EXPECT_EQ(back.value, c.value) << format_munsell(c);
        EXPECT_EQ(back.chroma, c.chroma) << format_munsell(c);
    }
    for (const char* s : {"5GY 6/8", "7.5R 4.5/10.2", "N 5", "10RP 2/6", "0.1R 0.3/1.7"})
        EXPECT_EQ(format_munsell(parse_munsell(s)), s);
}

TEST(MunsellSpec, ParsesHueAlone) {
    EXPECT_EQ(parse_munsell_hue("5R"), 5.0);
    EXPECT_EQ(parse_munsell_hue("10RP"), 100.0);
    EXPECT_EQ(parse_munsell_hue("37.5"), 37.5);
    EXPECT_THROW(parse_munsell_hue("5Q"), Error);
    EXPECT_THROW(parse_munsell_hue("5R 5/4"), Error);
}

}  // namespace
}  // namespace iamatree::color
