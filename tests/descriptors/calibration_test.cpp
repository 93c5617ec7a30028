#include "descriptors/calibration.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "core/atomic_file.h"
#include "core/error.h"
#include "descriptors/summary.h"
#include "support/test_support.h"

namespace iamatree::descriptors {
namespace {

DescriptorTable ramp_table(int n, double offset) {
    DescriptorTable t;
    for (int k = 0; k < n; ++k) t.time_s.push_back(k / 200.0);
    for (const auto& name : descriptor_names())
        for (int k = 0; k < n; ++k) t.columns[name].push_back(offset + k);
    return t;
}

TEST(Calibration, MinMaxAndRobustOverTheSet) {
    const DescriptorTable a = ramp_table(101, 0.0), b = ramp_table(101, 100.0);  // 0..200
    const Calibration mm = calibrate({&a, &b}, CalibrationMode::MinMax);
    EXPECT_DOUBLE_EQ(mm.ranges.at("flow_effort").lo, 0.0);
    EXPECT_DOUBLE_EQ(mm.ranges.at("flow_effort").hi, 200.0);
    const Calibration r = calibrate({&a, &b}, CalibrationMode::Robust);
    const Range& f = r.ranges.at("flow_effort");
    EXPECT_DOUBLE_EQ(f.min, 0.0);
    EXPECT_DOUBLE_EQ(f.max, 200.0);
    EXPECT_NEAR(f.p1, 2.0, 0.05);
    EXPECT_NEAR(f.p99, 198.0, 0.05);
    EXPECT_DOUBLE_EQ(f.lo, f.p1);
    EXPECT_DOUBLE_EQ(f.hi, f.p99);
    EXPECT_DOUBLE_EQ(r.normalise("flow_effort", -5.0), 0.0);
    EXPECT_DOUBLE_EQ(r.normalise("flow_effort", 500.0), 1.0);
    EXPECT_FALSE(enum_from_name<CalibrationMode>("median"));
    EXPECT_THROW(calibrate({}, CalibrationMode::Robust), Error);
}

TEST(Calibration, NanFramesAreIgnored) {
    DescriptorTable a = ramp_table(11, 0.0);
    a.columns["space_effort"][3] = std::nan("");
    const Calibration c = calibrate({&a}, CalibrationMode::MinMax);
    EXPECT_DOUBLE_EQ(c.ranges.at("space_effort").hi, 10.0);
}

TEST(Calibration, JsonRoundTrip) {
    const DescriptorTable a = ramp_table(50, 0.5);
    Calibration c = calibrate({&a}, CalibrationMode::Robust);
    c.motions = {"a.bvh", "b.bvh"};
    const std::string path = (test::temp_dir() / "cal.json").string();
    save_calibration(c, path);
    const Calibration back = load_calibration(path);
    EXPECT_EQ(back.version, 1);
    EXPECT_EQ(back.mode, CalibrationMode::Robust);
    EXPECT_DOUBLE_EQ(back.rate_hz, 200.0);
    EXPECT_EQ(back.motions, c.motions);
    ASSERT_EQ(back.ranges.size(), descriptor_names().size());
    for (const auto& [name, r] : c.ranges) {
        const Range& q = back.ranges.at(name);
        EXPECT_DOUBLE_EQ(q.lo, r.lo);
        EXPECT_DOUBLE_EQ(q.hi, r.hi);
        EXPECT_DOUBLE_EQ(q.min, r.min);
        EXPECT_DOUBLE_EQ(q.max, r.max);
        EXPECT_DOUBLE_EQ(q.p1, r.p1);
        EXPECT_DOUBLE_EQ(q.p99, r.p99);
        EXPECT_EQ(q.quantiles, r.quantiles);  // the percentiles a quantile mapping row reads
    }
    EXPECT_NO_THROW(check_compatible(back, a, path));
    const std::string text = read_file(path);
    EXPECT_NE(text.find("\"format\": \"iamatree-calibration\""), std::string::npos);
}

TEST(Calibration, IncompatibleRateOrSetIsRefusedNamingTheFile) {
    const DescriptorTable a = ramp_table(20, 0.0);
    Calibration c = calibrate({&a}, CalibrationMode::MinMax);
    DescriptorTable t100 = a;
    t100.rate_hz = 100.0;
    try {
        check_compatible(c, t100, "cal.json");
        FAIL();
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("cal.json"), std::string::npos);
        EXPECT_NE(std::string(e.what()).find("100"), std::string::npos);
    }
    Calibration fewer = c;
    fewer.ranges.erase("weight_effort");
    EXPECT_THROW(check_compatible(fewer, a, "cal.json"), Error);
    Calibration more = c;
    more.ranges["not_a_descriptor"] = Range{};
    EXPECT_THROW(check_compatible(more, a, "cal.json"), Error);
}

TEST(Calibration, PercentilesOfTheSet) {
    const DescriptorTable a = ramp_table(101, 0.0), b = ramp_table(101, 100.0);  // 0..200
    const Calibration c = calibrate({&a, &b}, CalibrationMode::Robust);
    const Range& f = c.ranges.at("flow_effort");
    ASSERT_EQ(f.quantiles.size(), static_cast<std::size_t>(kQuantileCount));
    EXPECT_DOUBLE_EQ(f.quantiles.front(), f.min);
    EXPECT_DOUBLE_EQ(f.quantiles[1], f.p1);
    EXPECT_NEAR(f.quantiles[50], 100.0, 0.5);
    EXPECT_DOUBLE_EQ(f.quantiles.back(), f.max);
    // Optional on reading (files of earlier versions), checked when present.
    const auto dir = test::temp_dir();
    const std::string head =
        R"({"format":"iamatree-calibration","version":1,"rate_hz":200,"descriptors":{"flow_effort":{"lo":0,"hi":1)";
    write_file_atomically(dir / "noq.json", head + "}}}");
    EXPECT_TRUE(
        load_calibration((dir / "noq.json").string()).ranges.at("flow_effort").quantiles.empty());
    write_file_atomically(dir / "shortq.json", head + R"(,"quantiles":[0,1]}}})");
    EXPECT_THROW(load_calibration((dir / "shortq.json").string()), Error);
    std::string down = head + R"(,"quantiles":[)";
    for (int q = 0; q < kQuantileCount; ++q) down += (q ? "," : "") + std::to_string(100 - q);
    write_file_atomically(dir / "downq.json", down + "]}}}");
    EXPECT_THROW(load_calibration((dir / "downq.json").string()), Error);
}

TEST(Calibration, BadFilesAreInputErrors) {
    const auto dir = test::temp_dir();
    auto write = [&](const std::string& name, const std::string& text) {
        const std::string p = (dir / name).string();
        write_file_atomically(p, text);
        return p;
    };
    EXPECT_THROW(load_calibration((dir / "absent.json").string()), Error);
    EXPECT_THROW(load_calibration(write("bad.json", "{not json")), Error);
    EXPECT_THROW(load_calibration(write("fmt.json", R"({"format":"x","version":1})")), Error);
    EXPECT_THROW(
        load_calibration(write(
            "ver.json",
            R"({"format":"iamatree-calibration","version":2,"rate_hz":200,"descriptors":{}})")),
        Error);
    EXPECT_THROW(
        load_calibration(write(
            "lohi.json",
            R"({"format":"iamatree-calibration","version":1,"rate_hz":200,"descriptors":{"flow_effort":{"lo":"a","hi":1}}})")),
        Error);
    try {
        load_calibration(write("named.json", "[]"));
        FAIL();
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("named.json"), std::string::npos);
    }
}

TEST(Summary, StatsAndPercentiles) {
    std::vector<double> v;
    for (int k = 0; k <= 100; ++k) v.push_back(k);
    v.push_back(std::nan(""));
    const Stats s = stats_of(v);
    EXPECT_EQ(s.count, 101);
    EXPECT_DOUBLE_EQ(s.mean, 50.0);
    EXPECT_DOUBLE_EQ(s.min, 0.0);
    EXPECT_DOUBLE_EQ(s.max, 100.0);
    EXPECT_DOUBLE_EQ(s.p5, 5.0);
    EXPECT_DOUBLE_EQ(s.p95, 95.0);
    EXPECT_NEAR(s.std, std::sqrt(850.0), 1e-9);
}

}  // namespace
}  // namespace iamatree::descriptors
