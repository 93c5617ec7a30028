#pragma once
// The repository's materials/*.toml, compiled in by src/scene/rendering.cmake.
#include <string>
#include <vector>

namespace iamatree::scene {

struct EmbeddedMaterial {
    std::string name;        // file stem
    std::string text;        // TOML text
    std::string source_dir;  // materials/ of the source tree it came from (for the leaf mask)
};

const std::vector<EmbeddedMaterial>& embedded_materials();

}  // namespace iamatree::scene
