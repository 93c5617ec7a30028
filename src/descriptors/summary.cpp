#include "descriptors/summary.h"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

namespace iamatree::descriptors {

double percentile_sorted(const std::vector<double>& s, double p) {
    if (s.empty()) return std::nan("");
    const double pos = std::clamp(p, 0.0, 100.0) / 100.0 * static_cast<double>(s.size() - 1);
    const std::size_t i = static_cast<std::size_t>(std::floor(pos));
    const double f = pos - static_cast<double>(i);
    return i + 1 < s.size() ? s[i] + f * (s[i + 1] - s[i]) : s[i];
}

Stats stats_of(const std::vector<double>& values) {
    std::vector<double> s;
    s.reserve(values.size());
    for (double v : values)
        if (std::isfinite(v)) s.push_back(v);
    Stats st;
    st.count = static_cast<int>(s.size());
    if (s.empty()) {
        st.mean = st.std = st.min = st.max = st.p5 = st.p95 = std::nan("");
        return st;
    }
    std::sort(s.begin(), s.end());
    double sum = 0.0;
    for (double v : s) sum += v;
    st.mean = sum / s.size();
    double ss = 0.0;
    for (double v : s) ss += (v - st.mean) * (v - st.mean);
    st.std = std::sqrt(ss / s.size());
    st.min = s.front();
    st.max = s.back();
    st.p5 = percentile_sorted(s, 5.0);
    st.p95 = percentile_sorted(s, 95.0);
    return st;
}

std::string summary_json(const DescriptorTable& t, const std::string& source,
                         const AnalysisOptions& o) {
    nlohmann::ordered_json j;
    j["format"] = "iamatree-descriptor-summary";
    j["version"] = 1;
    j["source"] = source;
    j["rate_hz"] = t.rate_hz;
    j["frames"] = t.frame_count();
    j["interpolant"] = "natural cubic spline";
    j["options"] = {{"weights", std::string(enum_name(o.weights))},
                    {"window", std::string(enum_name(o.window))},
                    {"flow_window_s", o.flow_window_s},
                    {"time_window_s", o.time_window_s},
                    {"time_1_window_frames", 1},
                    {"space_window_s", o.space_window_s},
                    {"weight_window_s", o.weight_window_s},
                    {"shape_block_s", o.shape_block_s},
                    {"shape_joints", "hands"},
                    {"lowpass", o.lowpass ? nlohmann::ordered_json(o.lowpass_hz)
                                          : nlohmann::ordered_json(nullptr)},
                    {"gaps", std::string(enum_name(o.gaps))},
                    {"com_model", o.com == ComModel::Body ? "de Leva male" : "markers mean"}};
    nlohmann::ordered_json d = nlohmann::ordered_json::object();
    auto num = [](double v) {
        return std::isfinite(v) ? nlohmann::ordered_json(v) : nlohmann::ordered_json(nullptr);
    };
    for (const std::string& name : descriptor_names()) {
        auto it = t.columns.find(name);
        if (it == t.columns.end()) continue;
        const Stats s = stats_of(it->second);
        d[name] = {{"mean", num(s.mean)},     {"std", num(s.std)}, {"min", num(s.min)},
                   {"max", num(s.max)},       {"p5", num(s.p5)},   {"p95", num(s.p95)},
                   {"finite_frames", s.count}};
    }
    j["descriptors"] = d;
    return j.dump(2) + "\n";
}

}  // namespace iamatree::descriptors
