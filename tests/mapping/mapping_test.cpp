#include "mapping/mapping.h"

#include <gtest/gtest.h>

#include <fstream>

#include "core/error.h"
#include "mapping/mapping_text.h"
#include "support/test_support.h"

namespace iamatree::mapping {
namespace {

TEST(Mapping, DefaultReproducesTable1) {
    const Mapping m = default_mapping();
    ASSERT_EQ(m.rows.size(), 9u);
    struct Expect {
        const char* descriptor;
        int window;
        Parameter p;
    };
    // Table 1, in order: CoM, BVolume, ShapeD, Flow, Time (v.z), Space (v.xy), Time (rate), Ext,
    // Weight.
    const Expect e[] = {{"com_offset", 1, Parameter::CenterOffset},
                        {"bounding_volume", 1, Parameter::RestLengthScale},
                        {"shape_directional", 10, Parameter::M1Z},
                        {"flow_effort", 20, Parameter::SpringFactor},
                        {"time_effort", 10, Parameter::LeafVz},
                        {"space_effort", 10, Parameter::LeafSpread},
                        {"time_effort", 1, Parameter::LeafRate},
                        {"extensiveness", 1, Parameter::LeafHue},
                        {"weight_effort", 20, Parameter::LeafValue}};
    for (std::size_t i = 0; i < 9; ++i) {
        EXPECT_EQ(m.rows[i].descriptor, e[i].descriptor) << i;
        EXPECT_EQ(m.rows[i].window, e[i].window) << i;
        EXPECT_EQ(m.rows[i].parameter, e[i].p) << i;
    }
    // Flow: the paper's literal f = F / 1000.
    EXPECT_EQ(m.rows[3].scaling, Scaling::Raw);
    EXPECT_DOUBLE_EQ(m.rows[3].scale, 0.001);
    // Space: v.x, v.y within [-0.01, 0.01].
    EXPECT_DOUBLE_EQ(m.rows[5].range_hi, 0.01);
    // "opposite" of ShapeD and of Time Effort.
    EXPECT_TRUE(m.rows[2].decreasing);
    EXPECT_TRUE(m.rows[4].decreasing);
}

TEST(Mapping, TheRepositoryFileEqualsTheEmbeddedOne) {
    std::ifstream in(test::source_dir() / "scenes/mappings/table1.toml", std::ios::binary);
    ASSERT_TRUE(in.good());
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_EQ(text, default_mapping_text());
    const Mapping m = load_mapping((test::source_dir() / "scenes/mappings/table1.toml").string());
    EXPECT_EQ(m.rows.size(), 9u);
}

TEST(Mapping, RewiringAnyDescriptorWorks) {
    const Mapping m = parse(R"(
[[row]]
descriptor = "extensiveness"
parameter = "spring_factor"
scaling = "raw"
scale = 0.5
range = [0.001, 0.3]
)");
    ASSERT_EQ(m.rows.size(), 1u);
    EXPECT_EQ(m.rows[0].parameter, Parameter::SpringFactor);
}

TEST(Mapping, ErrorsCarryFileAndLine) {
    EXPECT_NE(error_of("[[row]]\ndescriptor = \"nope\"\nparameter = \"m1_z\"\nrange = [0, 1]\n")
                  .find("m.toml:2"),
              std::string::npos);
    EXPECT_NE(
        error_of("[[row]]\ndescriptor = \"flow_effort\"\nwindow = 20\nparameter = \"stiffness\"\n")
            .find("m.toml:4"),
        std::string::npos);
    EXPECT_NE(error_of("[[row]]\ndescriptor = \"flow_effort\"\nwindow = 20\nparameter = \"m1_z\"\n"
                       "range = [0, 1]\ntypo = 3\n")
                  .find("m.toml:6"),
              std::string::npos);
    // One row per parameter.
    const std::string dup =
        "[[row]]\ndescriptor = \"flow_effort\"\nwindow = 20\nparameter = \"m1_z\"\nrange = [0, 1]\n"
        "[[row]]\ndescriptor = \"time_effort\"\nwindow = 10\nparameter = \"m1_z\"\nrange = [0, "
        "1]\n";
    EXPECT_NE(error_of(dup).find("already driven"), std::string::npos);
    // Raw rows need a scale; rest length scale must stay positive; fractions within [0, 1].
    EXPECT_NE(
        error_of(
            "[[row]]\ndescriptor = \"flow_effort\"\nwindow = 20\nparameter = \"spring_factor\"\n"
            "scaling = \"raw\"\nrange = [0, 1]\n")
            .find("scale"),
        std::string::npos);
    EXPECT_NE(
        error_of("[[row]]\ndescriptor = \"bounding_volume\"\nparameter = \"rest_length_scale\"\n"
                 "range = [0, 1]\n")
            .find("positive"),
        std::string::npos);
    EXPECT_NE(error_of("[[row]]\ndescriptor = \"time_effort_1\"\nparameter = \"leaf_rate\"\n"
                       "range = [0, 2]\n")
                  .find("fraction"),
              std::string::npos);
    EXPECT_NE(error_of("bogus = 1\n").find("bogus"), std::string::npos);
}

}  // namespace
}  // namespace iamatree::mapping
