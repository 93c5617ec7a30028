#pragma once
// Mapping files given as text in the mapping tests: parsed as `m.toml`, or their error message.
#include <string>
#include <vector>

#include "core/error.h"
#include "core/toml_reader.h"
#include "mapping/mapping.h"

namespace iamatree::mapping {

inline Mapping parse(const std::string& text) {
    static std::vector<TomlDocument> keep;  // TomlTable views need their document alive
    keep.push_back(parse_toml_string(text, "m.toml"));
    return parse_mapping(keep.back().root());
}

// The error parsing `text` throws, or "" when it parses.
inline std::string error_of(const std::string& text) {
    try {
        parse(text);
    } catch (const Error& e) {
        return e.what();
    }
    return "";
}

}  // namespace iamatree::mapping
