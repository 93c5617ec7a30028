// Mapping files: Table 1 as data (docs/MAPPING.md).
#include "mapping/mapping.h"

#include <algorithm>
#include <set>

#include "core/error.h"
#include "descriptors/descriptor_table.h"

namespace iamatree::mapping {

const std::string& default_mapping_text() {
    static const std::string k =
#include "mapping/table1_embedded.inc"
        ;
    return k;
}

namespace {

bool is_column(const std::string& name) {
    const auto& names = descriptors::descriptor_names();
    return std::find(names.begin(), names.end(), name) != names.end();
}

std::string known_descriptors(bool vector) {
    std::string s;
    if (vector) return "com, com_offset (vector descriptors: their _x, _y, _z columns)";
    for (const auto& n : descriptors::descriptor_names()) s += (s.empty() ? "" : ", ") + n;
    return s;
}

// A row's output range must stay inside its parameter's domain (mapping/control_fields.h).
void check_domain(const TomlTable& t, const std::string& param, Domain d, double a, double b) {
    const double lo = std::min(a, b), hi = std::max(a, b);
    switch (d) {
        case Domain::Any:
            return;
        case Domain::Positive:
            if (lo <= 0.0)
                t.fail("range", param + " must stay positive (expected e.g. [0.8, 1.2])");
            return;
        case Domain::NonNegative:
            if (lo < 0.0) t.fail("range", param + " must not be negative");
            return;
        case Domain::Fraction:
            if (lo < 0.0 || hi > 1.0)
                t.fail("range", param + " is a fraction (expected a range within [0, 1])");
            return;
    }
}

MappingRow parse_row(const TomlTable& t) {
    MappingRow r;
    r.file = t.file();
    r.line = t.line();
    if (!t.has("parameter"))
        t.fail("parameter", "missing (expected one of: " + enum_choices_text<Parameter>() + ")");
    r.parameter = t.choice("parameter", Parameter{});
    const std::string param(enum_name(r.parameter));
    r.descriptor = t.required_string("descriptor");
    const bool vector = parameter_components(r.parameter) == 3;
    const bool ok = vector ? is_column(r.descriptor + "_x") && is_column(r.descriptor + "_y") &&
                                 is_column(r.descriptor + "_z")
                           : is_column(r.descriptor);
    if (!ok)
        t.fail("descriptor", "unknown descriptor '" + r.descriptor + "' for " + param +
                                 " (expected one of: " + known_descriptors(vector) + ")");
    r.window = static_cast<int>(t.integer("window", 1, 1, 2000));
    r.scaling = t.choice("scaling", Scaling::Calibrated);
    const auto range = t.number_array("range");
    if (range.size() != 2) t.fail("range", "expected [lo, hi] (2 numbers)");
    r.range_lo = range[0];
    r.range_hi = range[1];
    r.decreasing = t.choice("direction", Direction::Increasing) == Direction::Decreasing;
    r.clamp = t.boolean("clamp", true);
    r.scale = t.number("scale", 1.0, -1e12, 1e12);
    r.log_gain = t.number("log_gain", 30.0, 1e-3, 1e6);
    if (t.has("log_gain") && r.scaling != Scaling::Log)
        t.fail("log_gain", "log_gain applies to scaling = \"log\" only");
    r.effect = t.string("effect", "");
    if (r.scaling == Scaling::Raw) {
        if (!(r.range_lo < r.range_hi))
            t.fail("range",
                   "raw scaling needs range = [min, max] with min < max (the limits of the "
                   "parameter)");
        if (r.decreasing)
            t.fail("direction", "direction applies to calibrated scaling (use a negative scale)");
        if (!t.has("scale"))
            t.fail("scale", "missing (raw scaling: parameter = scale * descriptor)");
    } else if (t.has("scale")) {
        t.fail("scale",
               "scale applies to raw scaling only (calibrated, log and quantile rows use "
               "range)");
    }
    check_domain(t, param, parameter_domain(r.parameter), r.range_lo, r.range_hi);
    t.reject_unknown();
    return r;
}

}  // namespace

Mapping parse_mapping(const TomlTable& root) {
    Mapping m;
    m.source = root.file();
    const std::string format = root.string("format", "iamatree-mapping");
    if (format != "iamatree-mapping") root.fail("format", "expected \"iamatree-mapping\"");
    root.integer("version", 1, 1, 1);
    if (auto units = root.table("units")) {
        m.leaf_velocity_unit_m_s = units->number("leaf_velocity_unit_m_s", 0.5, 1e-6, 100.0);
        units->reject_unknown();
    }
    std::set<Parameter> seen;
    for (const TomlTable& t : root.table_array("row")) {
        MappingRow r = parse_row(t);
        if (!seen.insert(r.parameter).second)
            throw_input_error(r.file, r.line,
                              "parameter " + std::string(enum_name(r.parameter)) +
                                  " is already driven by an earlier row (one row per parameter)");
        m.rows.push_back(std::move(r));
    }
    root.reject_unknown();
    return m;
}

Mapping load_mapping(const std::string& path) {
    const TomlDocument doc = parse_toml_file(path);
    return parse_mapping(doc.root());
}

Mapping default_mapping() {
    static const TomlDocument doc =
        parse_toml_string(default_mapping_text(), "table1.toml (embedded)");
    Mapping m = parse_mapping(doc.root());
    m.source = "table1";
    return m;
}

}  // namespace iamatree::mapping
