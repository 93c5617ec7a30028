#pragma once
// The descriptor -> physical parameter mapping (the paper's Table 1) as data, read from TOML
// (docs/MAPPING.md; default scenes/mappings/table1.toml, embedded in the binary).
#include <span>
#include <string>
#include <vector>

#include "core/toml_reader.h"
#include "mapping/control_fields.h"

namespace iamatree::mapping {

// How a row turns a descriptor value into the parameter (docs/MAPPING.md "Scaling"):
// calibrated (linear between the calibration's lo and hi), log (the linear value through
// ln(1 + g·m)/ln(1 + g): spreads the bottom of a heavy-tailed range), quantile (the value's rank
// in the calibration set: equal shares of the set's frames get equal shares of the range), or
// raw (parameter = scale · descriptor).
enum class Scaling { Calibrated, Log, Quantile, Raw };
inline constexpr EnumName<Scaling> kScalingNames[] = {{Scaling::Calibrated, "calibrated"},
                                                      {Scaling::Log, "log"},
                                                      {Scaling::Quantile, "quantile"},
                                                      {Scaling::Raw, "raw"},
                                                      {Scaling::Calibrated, "linear", kAlias}};
constexpr std::span<const EnumName<Scaling>> enum_names(Scaling) { return kScalingNames; }

// Calibrated rows: does the parameter grow or shrink with the descriptor?
enum class Direction { Increasing, Decreasing };
inline constexpr EnumName<Direction> kDirectionNames[] = {{Direction::Increasing, "increasing"},
                                                          {Direction::Decreasing, "decreasing"}};
constexpr std::span<const EnumName<Direction>> enum_names(Direction) { return kDirectionNames; }

struct MappingRow {
    std::string descriptor;  // column of the descriptor table ("com_offset" -> _x/_y/_z)
    int window = 1;          // frames at 200 Hz (the paper's windows)
    Parameter parameter = Parameter::RestLengthScale;
    Scaling scaling = Scaling::Calibrated;
    double range_lo = 0.0, range_hi = 1.0;
    bool decreasing = false;  // calibrated: param = hi - n (hi - lo)
    bool clamp = true;
    double scale = 1.0;      // raw: param = scale * x
    double log_gain = 30.0;  // log: g in ln(1 + g m) / ln(1 + g)
    std::string effect;
    std::string file;  // where the row was read, for messages
    int line = 0;
};

struct Mapping {
    std::string source = "table1";  // file name, or "table1" for the embedded default
    double leaf_velocity_unit_m_s = 0.5;
    std::vector<MappingRow> rows;
};

// The embedded scenes/mappings/table1.toml (Table 1 exactly).
Mapping default_mapping();
const std::string& default_mapping_text();
// Strict: unknown keys, unknown descriptors/parameters, duplicate parameters, bad ranges are
// input errors with file:line.
Mapping load_mapping(const std::string& path);
Mapping parse_mapping(const TomlTable& root);

}  // namespace iamatree::mapping
