#pragma once
// Controls: the physical parameters over time, one sample per analysis frame, produced by
// applying a Mapping to a DescriptorTable scaled by a Calibration. Between samples, values are
// linearly interpolated (the descriptors are windowed, so the controls change smoothly).
#include <vector>

#include "core/math.h"
#include "descriptors/descriptor_table.h"
#include "mapping/control_fields.h"
#include "mapping/mapping.h"

namespace iamatree::mapping {

// a + (b - a) t, field by field.
ControlSample lerp(const ControlSample& a, const ControlSample& b, double t);

class Controls {
public:
    Controls() = default;
    Controls(double rate_hz, std::vector<ControlSample> samples, double leaf_velocity_unit_m_s);
    // Constant controls (tests, "no input").
    static Controls constant(const ControlSample& s, double rate_hz, int frames,
                             double leaf_velocity_unit_m_s = 0.5);

    double rate_hz() const { return m_rate_hz; }
    int size() const { return static_cast<int>(m_samples.size()); }
    double duration_s() const;  // (size - 1) / rate
    const ControlSample& sample(int i) const { return m_samples.at(static_cast<std::size_t>(i)); }
    // Sample k + frac (frac in [0, 1]), clamped to the series ends; allocation-free.
    ControlSample at(long long k, double frac) const;
    ControlSample at_time(double t_s) const;
    double leaf_velocity_unit_m_s() const { return m_velocity_unit; }

private:
    double m_rate_hz = 200.0;
    std::vector<ControlSample> m_samples;
    double m_velocity_unit = 0.5;
};

// Applies `mapping` to `table` scaled by `calibration`. Missing columns or calibration ranges are
// input errors naming the mapping row (file:line). NaN descriptor values (gaps) hold the last
// valid control (the neutral value before the first).
Controls compute_controls(const Mapping& mapping, const descriptors::DescriptorTable& table,
                          const descriptors::Calibration& calibration);

// The column and the extra trailing-mean length (in table frames, 1 = none) a row reads, given
// the window the analysis computed each column with (docs/MAPPING.md "Windows").
struct ColumnSource {
    std::string column;
    int extra_window = 1;
};
ColumnSource resolve_column(const MappingRow& row, const std::string& column_base,
                            const descriptors::DescriptorTable& table);

}  // namespace iamatree::mapping
