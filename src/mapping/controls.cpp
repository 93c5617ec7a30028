// Mapping + descriptors + calibration -> Controls (docs/MAPPING.md).
#include "mapping/controls.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "core/error.h"

namespace iamatree::mapping {

ControlSample lerp(const ControlSample& a, const ControlSample& b, double t) {
    ControlSample s;
    for_each_control_field(
        [&](Parameter, auto member) { s.*member = a.*member + (b.*member - a.*member) * t; });
    return s;
}

Controls::Controls(double rate_hz, std::vector<ControlSample> samples,
                   double leaf_velocity_unit_m_s)
    : m_rate_hz(rate_hz), m_samples(std::move(samples)), m_velocity_unit(leaf_velocity_unit_m_s) {
    if (m_samples.empty()) m_samples.emplace_back();
}

Controls Controls::constant(const ControlSample& s, double rate_hz, int frames, double unit) {
    return Controls(rate_hz,
                    std::vector<ControlSample>(static_cast<std::size_t>(std::max(frames, 1)), s),
                    unit);
}

double Controls::duration_s() const {
    return static_cast<double>(m_samples.size() - 1) / m_rate_hz;
}

ControlSample Controls::at(long long k, double frac) const {
    const long long last = static_cast<long long>(m_samples.size()) - 1;
    if (k >= last) return m_samples.back();
    if (k < 0) return m_samples.front();
    const auto i = static_cast<std::size_t>(k);
    if (frac <= 0.0) return m_samples[i];
    return lerp(m_samples[i], m_samples[i + 1], std::min(frac, 1.0));
}

ControlSample Controls::at_time(double t_s) const {
    const double x = t_s * m_rate_hz;
    const double k = std::floor(x);
    return at(static_cast<long long>(k), x - k);
}

ColumnSource resolve_column(const MappingRow& row, const std::string& base,
                            const descriptors::DescriptorTable& table) {
    // Rows give windows in frames at 200 Hz (the paper's); the table's are at its own rate.
    const double per_200 = table.rate_hz / 200.0;
    const int native = table.window_of(base);
    const int wanted = std::max(1, static_cast<int>(std::lround(row.window * per_200)));
    if (wanted == native) return {base, 1};
    // A different window is built from the per-frame column by a trailing mean in the mapping:
    // the column itself when it is per-frame, else its per-frame twin `<base>_1` if analysed.
    std::string per_frame;
    if (native == 1)
        per_frame = base;
    else if (table.columns.count(base + "_1") && table.window_of(base + "_1") == 1)
        per_frame = base + "_1";
    if (per_frame.empty()) {
        const std::string n200 = std::to_string(std::lround(native / per_200));
        throw_input_error(row.file, row.line,
                          "descriptor " + base + " is computed by analyze with a window of " +
                              n200 + " frames; window " + std::to_string(row.window) +
                              " is not available (expected window = " + n200 + ")");
    }
    return {per_frame, wanted};
}

namespace {

// One series per row component: the resolved column, trailing-mean smoothed if asked, NaN kept.
std::vector<double> read_series(const MappingRow& row, const descriptors::DescriptorTable& table,
                                const ColumnSource& src) {
    auto it = table.columns.find(src.column);
    if (it == table.columns.end())
        throw_input_error(row.file, row.line,
                          "descriptor column '" + src.column + "' is not in the descriptor table");
    const std::vector<double>& x = it->second;
    if (x.size() != table.time_s.size())
        throw_internal_error("descriptor column " + src.column + " has the wrong length");
    if (src.extra_window <= 1) return x;
    // Trailing mean over the last `extra_window` finite values' frames (shrinks at the start).
    std::vector<double> out(x.size());
    double sum = 0.0;
    int count = 0;
    const auto w = static_cast<std::size_t>(src.extra_window);
    for (std::size_t k = 0; k < x.size(); ++k) {
        if (std::isfinite(x[k])) sum += x[k], ++count;
        if (k >= w && std::isfinite(x[k - w])) sum -= x[k - w], --count;
        out[k] = count > 0 ? sum / count : std::nan("");
    }
    return out;
}

const descriptors::Range& range_of(const MappingRow& row, const descriptors::Calibration& c,
                                   const std::string& column) {
    auto it = c.ranges.find(column);
    if (it == c.ranges.end())
        throw_input_error(row.file, row.line,
                          "the calibration has no range for descriptor '" + column + "'");
    return it->second;
}

// The rank of x in the calibration set, in [0, 1], from its percentiles p0 … p100 (linear
// between them; a run of equal percentiles, e.g. many frames at 0, gives its middle rank).
double quantile_rank(const std::vector<double>& q, double x) {
    const auto last = static_cast<double>(q.size() - 1);
    if (x < q.front()) return 0.0;
    if (x > q.back()) return 1.0;
    const auto lo = std::lower_bound(q.begin(), q.end(), x);
    const auto hi = std::upper_bound(q.begin(), q.end(), x);
    if (lo != hi)  // x equals one or more percentiles
        return 0.5 * static_cast<double>((lo - q.begin()) + (hi - q.begin()) - 1) / last;
    const auto i = static_cast<std::size_t>(lo - q.begin()) - 1;  // q[i] < x < q[i + 1]
    return (static_cast<double>(i) + (x - q[i]) / (q[i + 1] - q[i])) / last;
}

// Descriptor value -> parameter value for one row (docs/MAPPING.md "Scaling").
double apply_row(const MappingRow& row, const descriptors::Range& r, double x) {
    if (row.scaling == Scaling::Raw) {
        if (row.clamp) x = std::clamp(x, std::min(r.lo, r.hi), std::max(r.lo, r.hi));
        return std::clamp(row.scale * x, row.range_lo, row.range_hi);
    }
    // n = (x - lo) / (hi - lo); a degenerate range gives 0.5 (as Calibration::normalise).
    double n = r.hi == r.lo ? 0.5 : (x - r.lo) / (r.hi - r.lo);
    if (row.scaling == Scaling::Log)  // below lo there is no logarithm: held at 0
        n = std::log1p(row.log_gain * std::max(n, 0.0)) / std::log1p(row.log_gain);
    else if (row.scaling == Scaling::Quantile)
        n = quantile_rank(r.quantiles, x);
    if (row.clamp) n = std::clamp(n, 0.0, 1.0);
    return row.decreasing ? row.range_hi - n * (row.range_hi - row.range_lo)
                          : row.range_lo + n * (row.range_hi - row.range_lo);
}

void set_component(Vec3& field, int component, double v) { field[component] = v; }
void set_component(double& field, int, double v) { field = v; }

void assign(ControlSample& s, Parameter p, int component, double v) {
    for_each_control_field([&](Parameter q, auto member) {
        if (q == p) set_component(s.*member, component, v);
    });
}

}  // namespace

Controls compute_controls(const Mapping& mapping, const descriptors::DescriptorTable& table,
                          const descriptors::Calibration& calibration) {
    const std::size_t n = table.time_s.size();
    std::vector<ControlSample> samples(std::max<std::size_t>(n, 1));
    for (const MappingRow& row : mapping.rows) {
        const int components = parameter_components(row.parameter);
        const bool vector = components == 3;
        for (int c = 0; c < components; ++c) {
            const std::string base = vector ? row.descriptor + "_" + "xyz"[c] : row.descriptor;
            const ColumnSource src = resolve_column(row, base, table);
            const std::vector<double> x = read_series(row, table, src);
            const descriptors::Range& r = range_of(row, calibration, src.column);
            if (row.scaling == Scaling::Quantile && r.quantiles.empty())
                throw_input_error(
                    row.file, row.line,
                    "scaling = \"quantile\" needs the calibration's percentiles of '" + src.column +
                        "', which this calibration file lacks (expected one "
                        "written by this version's `iamatree calibrate`)");
            // Gaps (NaN) hold the last valid control; before the first, the neutral value.
            double held = 0.0;
            bool have = false;
            for (std::size_t k = 0; k < n; ++k) {
                if (std::isfinite(x[k])) {
                    held = apply_row(row, r, x[k]);
                    have = true;
                }
                if (have) assign(samples[k], row.parameter, c, held);
            }
        }
    }
    return Controls(table.rate_hz, std::move(samples), mapping.leaf_velocity_unit_m_s);
}

}  // namespace iamatree::mapping
