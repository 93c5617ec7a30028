// OpenColorIO views (image/ocio_view.h) with the small test config tests/data/ocio/config.ocio,
// whose two views have closed forms: "Standard" is the sRGB OETF, "Gamma 2" a square root.
#include "image/ocio_view.h"

#include <gtest/gtest.h>
#include <stdlib.h>

#include <cmath>
#include <string>

#include "core/error.h"
#include "support/test_support.h"

namespace iamatree::image {
namespace {

std::string test_config() { return (test::source_dir() / "tests/data/ocio/config.ocio").string(); }

TEST(OcioView, ViewsOfTheTestConfigMatchTheirFormulas) {
    const ViewTransform standard = make_ocio_view_transform("Standard", test_config(), 0.0);
    ASSERT_TRUE(standard.ocio);
    for (float v : {0.0f, 0.002f, 0.18f, 0.5f, 1.0f})
        EXPECT_NEAR(standard.apply(Vec3f(v)).g, srgb_oetf(v), 2e-4f) << v;
    EXPECT_FLOAT_EQ(standard.apply(Vec3f(4.0f)).r, 1.0f);  // clamped to the display range
    const ViewTransform gamma2 = make_ocio_view_transform("Gamma 2", test_config(), 1.0);
    EXPECT_NEAR(gamma2.apply(Vec3f(0.125f)).b, 0.5f, 1e-4f);  // +1 EV: sqrt(0.25)
    EXPECT_NE(gamma2.describe().find("ocio:Gamma 2"), std::string::npos);
    EXPECT_EQ(ocio_view_names(test_config()), (std::vector<std::string>{"Standard", "Gamma 2"}));
}

TEST(OcioView, MissingViewListsTheViews) {
    try {
        make_ocio_view_transform("AgX", test_config(), 0.0);
        FAIL() << "no error";
    } catch (const Error& e) {
        EXPECT_EQ(e.kind(), ErrorKind::Input);
        EXPECT_NE(e.message().find("'AgX' is not in this OCIO config"), std::string::npos);
        EXPECT_NE(e.message().find("Standard, Gamma 2"), std::string::npos) << e.message();
    }
}

TEST(OcioView, ConfigFromTheEnvironmentOrAnError) {
    const char* saved = std::getenv("OCIO");
    const std::string keep = saved ? saved : "";
    unsetenv("OCIO");
    EXPECT_THROW(make_ocio_view_transform("Standard", "", 0.0), Error);
    setenv("OCIO", test_config().c_str(), 1);
    EXPECT_TRUE(make_ocio_view_transform("Standard", "", 0.0).ocio);
    EXPECT_THROW(make_ocio_view_transform("Standard", "/nonexistent/config.ocio", 0.0), Error);
    if (saved)
        setenv("OCIO", keep.c_str(), 1);
    else
        unsetenv("OCIO");
}

}  // namespace
}  // namespace iamatree::image
