// Perceptual scalings of a mapping row (docs/MAPPING.md "Scaling"): log and quantile beside the
// linear "calibrated" one, and their errors.
#include <gtest/gtest.h>

#include <cmath>

#include "core/error.h"
#include "descriptors/analysis.h"
#include "descriptors/calibration.h"
#include "mapping/controls.h"
#include "mapping/mapping.h"
#include "mapping/mapping_text.h"

namespace iamatree::mapping {
namespace {

// weight_effort takes the given values; every other column 0.
descriptors::DescriptorTable table_of(const std::vector<double>& weight) {
    descriptors::DescriptorTable t;
    t.rate_hz = 200.0;
    t.window_frames = descriptors::column_windows({});
    for (std::size_t k = 0; k < weight.size(); ++k) t.time_s.push_back(k / 200.0);
    for (const auto& name : descriptors::descriptor_names())
        t.columns[name] = std::vector<double>(weight.size(), 0.0);
    t.columns["weight_effort"] = weight;
    return t;
}

std::string value_row(const std::string& scaling, const std::string& extra = "") {
    return "[[row]]\ndescriptor = \"weight_effort\"\nwindow = 20\nparameter = \"leaf_value\"\n"
           "range = [0.0, 1.0]\nscaling = \"" +
           scaling + "\"\n" + extra;
}

TEST(Scaling, LogSpreadsTheBottomOfTheRange) {
    descriptors::Calibration c;
    for (const auto& name : descriptors::descriptor_names()) c.ranges[name] = {0.0, 1.0};
    const auto t = table_of({0.0, 0.06, 0.28, 1.0, 2.0});
    const Controls lin = compute_controls(parse(value_row("calibrated")), t, c);
    const Controls log = compute_controls(parse(value_row("log")), t, c);
    const Controls log9 = compute_controls(parse(value_row("log", "log_gain = 9\n")), t, c);
    EXPECT_DOUBLE_EQ(lin.sample(1).leaf_value, 0.06);
    // ln(1 + 30 m) / ln(1 + 30): ends kept, the bottom lifted.
    EXPECT_DOUBLE_EQ(log.sample(0).leaf_value, 0.0);
    EXPECT_NEAR(log.sample(1).leaf_value, std::log1p(1.8) / std::log1p(30.0), 1e-12);
    EXPECT_NEAR(log.sample(2).leaf_value, std::log1p(8.4) / std::log1p(30.0), 1e-12);
    EXPECT_DOUBLE_EQ(log.sample(3).leaf_value, 1.0);
    EXPECT_DOUBLE_EQ(log.sample(4).leaf_value, 1.0);  // clamped
    EXPECT_NEAR(log9.sample(1).leaf_value, std::log1p(0.54) / std::log(10.0), 1e-12);
    EXPECT_GT(log.sample(1).leaf_value, 4.0 * lin.sample(1).leaf_value);
}

TEST(Scaling, QuantileIsTheRankInTheCalibrationSet) {
    // A heavy-tailed set: most frames small, a few large.
    std::vector<double> set;
    for (int k = 0; k < 1000; ++k) set.push_back(std::pow(k / 999.0, 4.0));
    const auto calib_table = table_of(set);
    const descriptors::Calibration c = descriptors::calibrate({&calib_table});
    ASSERT_EQ(c.ranges.at("weight_effort").quantiles.size(),
              static_cast<std::size_t>(descriptors::kQuantileCount));
    const auto t = table_of({0.0, std::pow(0.5, 4.0), std::pow(0.9, 4.0), 1.0, 5.0, -1.0});
    const Controls q = compute_controls(parse(value_row("quantile")), t, c);
    EXPECT_NEAR(q.sample(0).leaf_value, 0.0, 1e-9);
    EXPECT_NEAR(q.sample(1).leaf_value, 0.5, 2e-3);  // the median frame -> the middle
    EXPECT_NEAR(q.sample(2).leaf_value, 0.9, 2e-3);
    EXPECT_NEAR(q.sample(3).leaf_value, 1.0, 1e-9);
    EXPECT_DOUBLE_EQ(q.sample(4).leaf_value, 1.0);  // above the set
    EXPECT_DOUBLE_EQ(q.sample(5).leaf_value, 0.0);  // below
    // Ties: a set that is mostly one value gives that value its middle rank.
    std::vector<double> flat(800, 0.0);
    for (int k = 0; k < 200; ++k) flat.push_back(1.0 + k);
    const auto flat_table = table_of(flat);
    const descriptors::Calibration cf = descriptors::calibrate({&flat_table});
    const Controls qf = compute_controls(parse(value_row("quantile")), table_of({0.0}), cf);
    EXPECT_NEAR(qf.sample(0).leaf_value, 0.4, 0.01);
    // Decreasing direction is honoured.
    const Controls qd =
        compute_controls(parse(value_row("quantile", "direction = \"decreasing\"\n")), t, c);
    EXPECT_NEAR(qd.sample(1).leaf_value, 0.5, 2e-3);
    EXPECT_NEAR(qd.sample(2).leaf_value, 0.1, 2e-3);
}

TEST(Scaling, ErrorsNameTheRow) {
    EXPECT_NE(error_of(value_row("calibrated", "log_gain = 10\n")).find("m.toml:7"),
              std::string::npos);
    EXPECT_NE(error_of(value_row("calibrated", "log_gain = 10\n")).find("log_gain applies"),
              std::string::npos);
    EXPECT_NE(error_of(value_row("log", "log_gain = 0\n")).find("m.toml:7"), std::string::npos);
    EXPECT_NE(error_of(value_row("cubic")).find("expected one of: calibrated, log, quantile, raw"),
              std::string::npos);
    EXPECT_EQ(error_of(value_row("linear")), "");  // alias of calibrated
    // A calibration file without percentiles cannot serve a quantile row.
    descriptors::Calibration old;
    for (const auto& name : descriptors::descriptor_names()) old.ranges[name] = {0.0, 1.0};
    try {
        compute_controls(parse(value_row("quantile")), table_of({0.5}), old);
        FAIL() << "expected an error";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("m.toml:1"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("percentiles"), std::string::npos) << e.what();
    }
}

}  // namespace
}  // namespace iamatree::mapping
