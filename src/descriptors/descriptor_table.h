#pragma once
// The output of analysis: descriptor time series at the analysis rate, one named column per
// descriptor (names = the CSV header of `iamatree analyze`), plus the calibration that scales
// them to [0, 1]. The mapping reads columns by name, so any descriptor can drive any parameter.
#include <map>
#include <string>
#include <vector>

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
    int frame_count() const { return static_cast<int>(time_s.size()); }
    // Throws an input error naming the column if absent.
    const std::vector<double>& column(const std::string& name) const;
};

// Per-descriptor scaling to [0, 1] (the paper scales all five motions by the same factors).
struct Range {
    double lo = 0.0, hi = 1.0;  // the scaling range used by normalise()
    // Statistics over the calibration set (informative; lo/hi are min/max or p1/p99 of these).
    double min = 0.0, max = 1.0, p1 = 0.0, p99 = 1.0;
};
struct Calibration {
    int version = 1;
    double rate_hz = 200.0;
    std::string mode = "robust";  // "robust" (p1/p99) or "minmax"
    std::map<std::string, Range> ranges;
    std::vector<std::string> motions;  // sources of the calibration set (informative)
    // clamp((x - lo) / (hi - lo), 0, 1); hi == lo gives 0.5. Throws if name is absent.
    double normalise(const std::string& name, double x) const;
};

}  // namespace iamatree::descriptors
