// Load and analysis options from a scene table, and their record in calibrations
// (pipeline/motion_options.h).
#include "pipeline/motion_options.h"

#include <filesystem>
#include <optional>
#include <sstream>

#include "core/error.h"
#include "core/log.h"

namespace iamatree::pipeline {

namespace {

using scene::MotionOptionValue;
using scene::MotionOptionValues;

[[noreturn]] void unknown_value(const MotionOptionValues& vs, const MotionOptionValue& v,
                                const std::string& expected) {
    throw_input_error(vs.file, v.line,
                      "'" + vs.section + "." + v.key + "': unknown value '" + v.text +
                          "' (expected one of: " + expected + ")");
}

// One setter per member type of the table: closed vocabularies, optional ones, text, numbers.
template <class E>
void set_value(E& target, const MotionOptionValues& vs, const MotionOptionValue& v) {
    if (auto e = enum_from_name<E>(v.text)) {
        target = *e;
        return;
    }
    unknown_value(vs, v, enum_choices_text<E>());
}
template <class E>
void set_value(std::optional<E>& target, const MotionOptionValues& vs, const MotionOptionValue& v) {
    E e{};
    set_value(e, vs, v);
    target = e;
}
void set_value(std::string& target, const MotionOptionValues&, const MotionOptionValue& v) {
    target = v.text;
}
void set_value(double& target, const MotionOptionValues&, const MotionOptionValue& v) {
    target = v.number;
}

// The recorded spelling of a member's value.
template <class E>
std::string value_text(const E& v) {
    return std::string(enum_name(v));
}
template <class E>
std::string value_text(const std::optional<E>& v) {
    return v ? std::string(enum_name(*v)) : "auto";
}
std::string value_text(const std::string& v) {
    return v.empty() ? "none" : std::filesystem::path(v).filename().string();
}
std::string value_text(double v) {
    if (v == 0.0) return "off";
    std::ostringstream s;
    s << v;
    return s.str();
}

}  // namespace

descriptors::AnalysisOptions MotionOptions::analysis_used() const {
    descriptors::AnalysisOptions a = analysis;
    a.lowpass = lowpass_hz > 0.0;
    if (a.lowpass) a.lowpass_hz = lowpass_hz;
    return a;
}

MotionOptions motion_options(const MotionOptionValues& values) {
    MotionOptions o;
#define IAT_SET_ROW(key, flag, group, member, kind, help) \
    if (const MotionOptionValue* v = values.find(key)) set_value(o.member, values, *v);
    IAT_MOTION_OPTIONS(IAT_SET_ROW)
#undef IAT_SET_ROW
    return o;
}

descriptors::DescriptorTable load_and_analyze(const std::string& path, const MotionOptions& o) {
    const motion::Motion m = motion::load_motion(path, o.load);
    try {
        return descriptors::analyze_motion(m, o.analysis_used());
    } catch (const Error& e) {
        if (e.kind() == ErrorKind::Input && e.loc().file.empty())
            throw_input_error(path, 0, e.message());
        throw;
    }
}

std::vector<std::pair<std::string, std::string>> motion_options_record(const MotionOptions& o) {
    std::vector<std::pair<std::string, std::string>> out;
#define IAT_RECORD_ROW(key, flag, group, member, kind, help)                \
    if (scene::MotionOptionGroup::group != scene::MotionOptionGroup::Guard) \
        out.emplace_back(key, value_text(o.member));
    IAT_MOTION_OPTIONS(IAT_RECORD_ROW)
#undef IAT_RECORD_ROW
    return out;
}

void check_calibration_options(const descriptors::Calibration& calibration,
                               const std::string& calibration_name, const MotionOptions& used,
                               const std::string& where_file, int where_line,
                               const std::string& what) {
    if (calibration.options.empty()) return;
    for (const auto& [key, value] : motion_options_record(used)) {
        std::string recorded;
        bool found = false;
        for (const auto& [k, v] : calibration.options)
            if (k == key) {
                recorded = v;
                found = true;
            }
        if (!found || recorded == value) continue;
        bool analysis = false;
        for (const scene::MotionOptionRow& row : scene::kMotionOptionRows)
            if (row.key == key) analysis = row.group == scene::MotionOptionGroup::Analysis;
        const std::string message = calibration_name + " was made with " + key + " = " + recorded +
                                    ", but " + what + " is analysed with " + key + " = " + value;
        if (analysis)
            throw_input_error(where_file, where_line,
                              message + ": the scaling would not match the descriptors; use " +
                                  key + " = " + recorded + " or recalibrate with the same option");
        warn(where_file + (where_line > 0 ? ":" + std::to_string(where_line) : "") + ": " +
             message + " (fine if the files differ in format; else recalibrate)");
    }
}

}  // namespace iamatree::pipeline
