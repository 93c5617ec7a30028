#include "mapping/controls.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/error.h"
#include "descriptors/analysis.h"

namespace iamatree::mapping {
namespace {

// A synthetic table: every descriptor ramps 0 -> 1 over `n` frames.
descriptors::DescriptorTable ramp_table(int n) {
    descriptors::DescriptorTable t;
    t.rate_hz = 200.0;
    t.window_frames = descriptors::column_windows({});
    for (int k = 0; k < n; ++k) t.time_s.push_back(k / 200.0);
    for (const auto& name : descriptors::descriptor_names()) {
        auto& c = t.columns[name];
        for (int k = 0; k < n; ++k) c.push_back(static_cast<double>(k) / (n - 1));
    }
    return t;
}

descriptors::Calibration unit_calibration() {
    descriptors::Calibration c;
    for (const auto& name : descriptors::descriptor_names()) c.ranges[name] = {0.0, 1.0};
    c.ranges["flow_effort"] = {0.0, 100.0};  // m/s³
    return c;
}

TEST(Controls, Table1DirectionsAndRanges) {
    auto t = ramp_table(101);
    for (auto& v : t.columns["flow_effort"]) v *= 100.0;
    const Controls c = compute_controls(default_mapping(), t, unit_calibration());
    ASSERT_EQ(c.size(), 101);
    const ControlSample& lo = c.sample(0);
    const ControlSample& hi = c.sample(100);
    // Bigger bounding volume -> longer springs (breathing).
    EXPECT_DOUBLE_EQ(lo.rest_length_scale, 0.8);
    EXPECT_DOUBLE_EQ(hi.rest_length_scale, 1.2);
    // m1.z is the opposite of scaled ShapeD.
    EXPECT_DOUBLE_EQ(lo.m1_z, -0.5);
    EXPECT_DOUBLE_EQ(hi.m1_z, -2.0);
    // f = F / 1000 (within the stability limits).
    EXPECT_DOUBLE_EQ(hi.spring_factor, 0.1);
    EXPECT_DOUBLE_EQ(lo.spring_factor, 0.0001);
    // v.z opposite of Time Effort; spread up to 0.01; rate proportional to Time Effort (T=1).
    EXPECT_DOUBLE_EQ(hi.leaf_vz, -2.0);
    EXPECT_DOUBLE_EQ(hi.leaf_spread, 0.01);
    EXPECT_DOUBLE_EQ(lo.leaf_rate, 0.0);
    EXPECT_DOUBLE_EQ(hi.leaf_rate, 1.0);
    EXPECT_DOUBLE_EQ(hi.leaf_hue, 1.0);
    EXPECT_DOUBLE_EQ(hi.leaf_value, 1.0);
    // Centre offset: calibration mid-range -> 0.
    EXPECT_NEAR(c.sample(50).center_offset.x, 0.0, 1e-12);
    EXPECT_DOUBLE_EQ(hi.center_offset.y, 0.12);
}

TEST(Controls, InterpolatesBetweenSamples) {
    const Controls c = compute_controls(default_mapping(), ramp_table(11), unit_calibration());
    const ControlSample a = c.sample(3), b = c.sample(4);
    const ControlSample m = c.at(3, 0.5);
    EXPECT_DOUBLE_EQ(m.rest_length_scale, 0.5 * (a.rest_length_scale + b.rest_length_scale));
    EXPECT_DOUBLE_EQ(c.at_time(3.5 / 200.0).m1_z, m.m1_z);
    // Clamped at the ends.
    EXPECT_DOUBLE_EQ(c.at(100, 0.3).rest_length_scale, c.sample(10).rest_length_scale);
}

TEST(Controls, ClampsOutsideTheCalibration) {
    auto t = ramp_table(5);
    t.columns["bounding_volume"] = {-5, -1, 0.5, 3, 9};
    const Controls c = compute_controls(default_mapping(), t, unit_calibration());
    EXPECT_DOUBLE_EQ(c.sample(0).rest_length_scale, 0.8);
    EXPECT_DOUBLE_EQ(c.sample(4).rest_length_scale, 1.2);
}

TEST(Controls, GapsHoldTheLastValue) {
    auto t = ramp_table(5);
    t.columns["bounding_volume"] = {std::nan(""), 1.0, std::nan(""), 0.0, std::nan("")};
    const Controls c = compute_controls(default_mapping(), t, unit_calibration());
    EXPECT_DOUBLE_EQ(c.sample(0).rest_length_scale, 1.0);  // neutral before the first value
    EXPECT_DOUBLE_EQ(c.sample(2).rest_length_scale, 1.2);
    EXPECT_DOUBLE_EQ(c.sample(4).rest_length_scale, 0.8);
}

TEST(Controls, OtherWindowsAreTrailingMeansOfPerFrameColumns) {
    auto t = ramp_table(5);
    t.columns["time_effort_1"] = {0, 1, 0, 1, 0};
    static auto doc = parse_toml_string(
        "[[row]]\ndescriptor = \"time_effort\"\nwindow = 2\nparameter = \"leaf_rate\"\nrange = [0, "
        "1]\n",
        "w.toml");
    const Controls c = compute_controls(parse_mapping(doc.root()), t, unit_calibration());
    EXPECT_DOUBLE_EQ(c.sample(0).leaf_rate, 0.0);
    EXPECT_DOUBLE_EQ(c.sample(1).leaf_rate, 0.5);
    EXPECT_DOUBLE_EQ(c.sample(3).leaf_rate, 0.5);
    // Flow exists only with its analysis window.
    static auto bad = parse_toml_string(
        "[[row]]\ndescriptor = \"flow_effort\"\nwindow = 5\nparameter = \"m1_z\"\nrange = [-2, "
        "-0.5]\n",
        "b.toml");
    try {
        compute_controls(parse_mapping(bad.root()), t, unit_calibration());
        FAIL();
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("b.toml:1"), std::string::npos) << e.what();
    }
}

TEST(Controls, MissingCalibrationRangeNamesTheRow) {
    descriptors::Calibration c = unit_calibration();
    c.ranges.erase("weight_effort");
    try {
        compute_controls(default_mapping(), ramp_table(3), c);
        FAIL();
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("weight_effort"), std::string::npos);
    }
}

}  // namespace
}  // namespace iamatree::mapping
