#pragma once
// The descriptor -> physical parameter mapping (the paper's Table 1) as data, read from TOML
// (docs/MAPPING.md; default scenes/mappings/table1.toml, embedded in the binary).
#include <string>
#include <vector>

#include "core/toml_reader.h"

namespace iamatree::mapping {

// What a row drives. Each parameter is driven by at most one row; an unmapped parameter keeps
// its neutral value (ControlSample defaults).
enum class Parameter {
    CenterOffset,     // Vec3 [m] added to the centre particle's rest position (vector row)
    RestLengthScale,  // L = L0 * scale, all 9 springs
    SpringFactor,     // f: ks = kd = 1e-3 * f (paper units, sim/lattice.h)
    M1Z,              // m1.z of every branch spline
    LeafRate,         // fraction of leaves.rate_max (particles/s per emitter)
    LeafVz,           // v.z at birth [paper velocity units]
    LeafSpread,       // v.x, v.y uniform in [-spread, spread] at birth [paper velocity units]
    LeafHue,          // hue control in [0, 1] (the palette maps it to a Munsell hue)
    LeafValue,        // value control in [0, 1] (the palette maps it to a Munsell value)
};
const std::vector<std::string>& parameter_names();  // TOML names, in enum order
std::string parameter_name(Parameter p);

enum class Scaling { Calibrated, Raw };

struct MappingRow {
    std::string descriptor;  // column of the descriptor table ("com_offset" -> _x/_y/_z)
    int window = 1;          // frames at 200 Hz (the paper's windows)
    Parameter parameter = Parameter::RestLengthScale;
    Scaling scaling = Scaling::Calibrated;
    double range_lo = 0.0, range_hi = 1.0;
    bool decreasing = false;  // calibrated: param = hi - n (hi - lo)
    bool clamp = true;
    double scale = 1.0;  // raw: param = scale * x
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
