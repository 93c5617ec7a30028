#include "descriptors/calibration.h"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/atomic_file.h"
#include "core/error.h"
#include "descriptors/summary.h"

namespace iamatree::descriptors {

Calibration calibrate(const std::vector<const DescriptorTable*>& tables, CalibrationMode mode) {
    if (tables.empty()) throw_input_error("", 0, "calibration needs at least one motion");
    Calibration c;
    c.mode = mode;
    c.rate_hz = tables.front()->rate_hz;
    for (const DescriptorTable* t : tables)
        if (t->rate_hz != c.rate_hz)
            throw_input_error("", 0, "calibration motions were analysed at different rates");
    std::vector<double> values;
    for (const std::string& name : descriptor_names()) {
        values.clear();
        for (const DescriptorTable* t : tables)
            for (double v : t->column(name))
                if (std::isfinite(v)) values.push_back(v);
        if (values.empty())
            throw_input_error("", 0, "no finite values of '" + name + "' to calibrate on");
        std::sort(values.begin(), values.end());
        Range r;
        r.min = values.front();
        r.max = values.back();
        r.p1 = percentile_sorted(values, 1.0);
        r.p99 = percentile_sorted(values, 99.0);
        r.lo = mode == CalibrationMode::Robust ? r.p1 : r.min;
        r.hi = mode == CalibrationMode::Robust ? r.p99 : r.max;
        for (int q = 0; q < kQuantileCount; ++q)
            r.quantiles.push_back(percentile_sorted(values, 100.0 * q / (kQuantileCount - 1)));
        c.ranges[name] = r;
    }
    return c;
}

void save_calibration(const Calibration& c, const std::string& path) {
    nlohmann::ordered_json j;
    j["format"] = "iamatree-calibration";
    j["version"] = c.version;
    j["rate_hz"] = c.rate_hz;
    j["mode"] = std::string(enum_name(c.mode));
    nlohmann::ordered_json d = nlohmann::ordered_json::object();
    for (const std::string& name : descriptor_names()) {
        auto it = c.ranges.find(name);
        if (it == c.ranges.end()) continue;
        const Range& r = it->second;
        d[name] = {{"lo", r.lo},   {"hi", r.hi}, {"min", r.min},
                   {"max", r.max}, {"p1", r.p1}, {"p99", r.p99}};
        if (!r.quantiles.empty()) d[name]["quantiles"] = r.quantiles;
    }
    j["descriptors"] = d;
    j["motions"] = c.motions;
    if (!c.options.empty()) {
        nlohmann::ordered_json o = nlohmann::ordered_json::object();
        for (const auto& [key, value] : c.options) o[key] = value;
        j["options"] = o;
    }
    write_file_atomically(path, j.dump(2) + "\n");
}

Calibration load_calibration(const std::string& path) {
    const std::string text = read_file(path, std::size_t{64} << 20);
    nlohmann::json j;
    try {
        j = nlohmann::json::parse(text);
    } catch (const nlohmann::json::parse_error& e) {
        throw_input_error(path, 0, std::string("not valid JSON: ") + e.what());
    }
    auto fail = [&path](const std::string& what) -> void {
        throw_input_error(
            path, 0, what + " (expected an iamatree calibration written by `iamatree calibrate`)");
    };
    if (!j.is_object() || j.value("format", std::string()) != "iamatree-calibration")
        fail("\"format\" is not \"iamatree-calibration\"");
    if (!j.contains("version") || !j["version"].is_number_integer() || j["version"].get<int>() != 1)
        fail("unsupported calibration \"version\" (this build reads version 1)");
    Calibration c;
    c.version = 1;
    if (!j.contains("rate_hz") || !j["rate_hz"].is_number() || !(j["rate_hz"].get<double>() > 0.0))
        fail("\"rate_hz\" missing or not a positive number");
    c.rate_hz = j["rate_hz"].get<double>();
    const auto mode = enum_from_name<CalibrationMode>(j.value("mode", std::string("robust")));
    if (!mode) fail("\"mode\" must be one of: " + enum_choices_text<CalibrationMode>());
    c.mode = *mode;
    if (!j.contains("descriptors") || !j["descriptors"].is_object())
        fail("\"descriptors\" object missing");
    for (const auto& [name, v] : j["descriptors"].items()) {
        Range r;
        auto num = [&](const char* key, double& out, bool required) {
            if (!v.is_object() || !v.contains(key)) {
                if (required) fail("descriptor '" + name + "' has no \"" + key + "\"");
                return;
            }
            if (!v[key].is_number() || !std::isfinite(v[key].get<double>()))
                fail("descriptor '" + name + "' \"" + key + "\" is not a finite number");
            out = v[key].get<double>();
        };
        num("lo", r.lo, true);
        num("hi", r.hi, true);
        r.min = r.lo;
        r.max = r.hi;
        r.p1 = r.lo;
        r.p99 = r.hi;
        num("min", r.min, false);
        num("max", r.max, false);
        num("p1", r.p1, false);
        num("p99", r.p99, false);
        if (r.hi < r.lo) fail("descriptor '" + name + "' has hi < lo");
        if (v.is_object() && v.contains("quantiles")) {
            const auto& q = v["quantiles"];
            if (!q.is_array() || q.size() != static_cast<std::size_t>(kQuantileCount))
                fail("descriptor '" + name + "' \"quantiles\" must be an array of " +
                     std::to_string(kQuantileCount) + " numbers (p0 … p100)");
            for (const auto& e : q) {
                if (!e.is_number() || !std::isfinite(e.get<double>()) ||
                    (!r.quantiles.empty() && e.get<double>() < r.quantiles.back()))
                    fail("descriptor '" + name +
                         "' \"quantiles\" must be finite and non-decreasing");
                r.quantiles.push_back(e.get<double>());
            }
        }
        c.ranges[name] = r;
    }
    if (j.contains("motions") && j["motions"].is_array())
        for (const auto& s : j["motions"])
            if (s.is_string()) c.motions.push_back(s.get<std::string>());
    if (j.contains("options")) {
        if (!j["options"].is_object()) fail("\"options\" is not an object");
        for (const auto& [key, value] : j["options"].items()) {
            if (!value.is_string()) fail("option \"" + key + "\" is not a string");
            c.options.emplace_back(key, value.get<std::string>());
        }
    }
    return c;
}

void check_compatible(const Calibration& c, const DescriptorTable& t, const std::string& file) {
    if (std::abs(c.rate_hz - t.rate_hz) > 1e-9 * t.rate_hz) {
        std::ostringstream s;
        s << "calibration was made at " << c.rate_hz << " Hz but the analysis runs at " << t.rate_hz
          << " Hz; recalibrate with the same --rate";
        throw_input_error(file, 0, s.str());
    }
    std::string missing, extra;
    for (const std::string& name : descriptor_names())
        if (!c.ranges.count(name)) missing += (missing.empty() ? "" : ", ") + name;
    for (const auto& [name, r] : c.ranges)
        if (std::find(descriptor_names().begin(), descriptor_names().end(), name) ==
            descriptor_names().end())
            extra += (extra.empty() ? "" : ", ") + name;
    if (!missing.empty() || !extra.empty())
        throw_input_error(file, 0,
                          "calibration descriptor set does not match this build (missing: " +
                              (missing.empty() ? std::string("none") : missing) + "; unknown: " +
                              (extra.empty() ? std::string("none") : extra) + "); recalibrate");
}

}  // namespace iamatree::descriptors
