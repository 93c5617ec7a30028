#pragma once
// Materials by name: `<name>.toml` files with OpenPBR-named keys (docs/SCENES.md §Materials).
// Search order for a scene in directory D: D/<name>.toml, D/materials/<name>.toml,
// D/../materials/<name>.toml, then the copies of the repository's materials/*.toml embedded
// into the binary at build time (so the default scene works from any directory).
#include <map>
#include <string>
#include <vector>

#include "core/toml_reader.h"
#include "scene/scene.h"

namespace iamatree::scene {

// Reads the material keys of `table` over `base` (unknown keys and out-of-range values are
// errors with file:line). Relative paths (opacity_mask) resolve against `dir`; when
// `mask_optional` is set a missing mask file falls back to "" (the analytic leaf shape).
Material parse_material(const TomlTable& table, Material base, const std::string& dir,
                        bool mask_optional = false);

// A material file read from disk or from the embedded copies.
Material load_material_file(const std::string& path);

class MaterialLibrary {
public:
    explicit MaterialLibrary(std::vector<std::string> search_dirs);
    // Loads (once) and returns the material `name`; an unknown name is an input error at
    // `file`:`line` listing the directories searched.
    const Material& get(const std::string& name, const std::string& file, int line);
    const std::vector<std::string>& search_dirs() const { return m_dirs; }

private:
    std::vector<std::string> m_dirs;
    std::map<std::string, Material> m_cache;
};

// Names of the materials compiled into the binary (materials/*.toml at build time).
std::vector<std::string> embedded_material_names();

}  // namespace iamatree::scene
