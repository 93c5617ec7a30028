#pragma once
// The output of analysis: descriptor time series at the analysis rate, one named column per
// descriptor (names = the CSV header of `iamatree analyze`), plus the calibration that scales
// them to [0, 1]. The mapping reads columns by name, so any descriptor can drive any parameter.
#include <map>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "core/enum_names.h"

namespace iamatree::descriptors {

// Column names, in CSV order (after frame, time_s).
inline const std::vector<std::string>& descriptor_names() {
    static const std::vector<std::string> k = {
        "com_x",         "com_y",        "com_z",           "com_offset_x",
        "com_offset_y",  "com_offset_z", "bounding_volume", "shape_directional",
        "flow_effort",   "time_effort",  "time_effort_1",   "space_effort",
        "weight_effort", "extensiveness"};
    return k;
}

struct DescriptorTable {
    double rate_hz = 200.0;
    std::vector<double> time_s;                          // one per analysis frame
    std::map<std::string, std::vector<double>> columns;  // name -> values (same length as time_s)
    // The window each column was computed with, in frames at rate_hz, written by the analysis
    // (descriptors::column_windows) and read by the mapping; absent = 1 (per frame).
    std::map<std::string, int> window_frames;
    int window_of(const std::string& name) const {
        auto it = window_frames.find(name);
        return it == window_frames.end() ? 1 : it->second;
    }
    int frame_count() const { return static_cast<int>(time_s.size()); }
    // Throws an input error naming the column if absent.
    const std::vector<double>& column(const std::string& name) const;
};

// Per-descriptor scaling to [0, 1] (the paper scales all five motions by the same factors).
struct Range {
    double lo = 0.0, hi = 1.0;  // the scaling range used by normalise()
    // Statistics over the calibration set (informative; lo/hi are min/max or p1/p99 of these).
    double min = 0.0, max = 1.0, p1 = 0.0, p99 = 1.0;
    // The calibration set's percentiles p0, p1, ..., p100 (kQuantileCount values, non-decreasing),
    // the distribution a mapping row with scaling = "quantile" reads; empty when a calibration
    // file made before they were recorded has none.
    std::vector<double> quantiles{};
};
inline constexpr int kQuantileCount = 101;
// How a calibration picks each descriptor's range: p1/p99 (robust to outliers) or min/max
// (the paper's literal wording).
enum class CalibrationMode { Robust, MinMax };
inline constexpr EnumName<CalibrationMode> kCalibrationModeNames[] = {
    {CalibrationMode::Robust, "robust"}, {CalibrationMode::MinMax, "minmax"}};
constexpr std::span<const EnumName<CalibrationMode>> enum_names(CalibrationMode) {
    return kCalibrationModeNames;
}

struct Calibration {
    int version = 1;
    double rate_hz = 200.0;
    CalibrationMode mode = CalibrationMode::Robust;
    std::map<std::string, Range> ranges;
    std::vector<std::string> motions;  // sources of the calibration set (informative)
    // How those motions were loaded and analysed, (key, value) in the scene file's spelling
    // (pipeline/motion_options.h); empty in files written before it was recorded.
    std::vector<std::pair<std::string, std::string>> options;
    // clamp((x - lo) / (hi - lo), 0, 1); hi == lo gives 0.5. Throws if name is absent.
    double normalise(const std::string& name, double x) const;
};

}  // namespace iamatree::descriptors
