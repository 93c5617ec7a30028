#include "scene/material_library.h"

#include <filesystem>

#include "core/error.h"
#include "core/log.h"
#include "scene/embedded_materials.h"

namespace fs = std::filesystem;

namespace iamatree::scene {
namespace {

Vec3 color3(const TomlTable& t, const std::string& key, const Vec3& def, double hi = 1.0) {
    const Vec3 c = t.vec3(key, def);
    for (int i = 0; i < 3; ++i)
        if (!(c[i] >= 0.0 && c[i] <= hi))
            t.fail(key, "each channel must be in [0, " + std::to_string(static_cast<int>(hi)) +
                            "] (linear Rec.709)");
    return c;
}

// OpenPBR parameters the path tracer does not render as OpenPBR means them: a located warning
// (once per material table read) instead of silence. Only for keys this table sets, so a
// material derived with `from` does not repeat its base's warnings.
void warn_unrendered(const TomlTable& t, const Material& m) {
    auto at = [&](const char* key, const char* alt) {
        return format_located(SourceLoc{t.file(), t.line_of(t.has(key) ? key : alt)}, "");
    };
    const bool solid_keys = t.has("geometry_thin_walled");
    if (!m.geometry_thin_walled && m.subsurface_weight > 0.0 &&
        (t.has("subsurface_weight") || solid_keys))
        warn(at("subsurface_weight", "geometry_thin_walled") +
             "subsurface_weight on a solid (not thin-walled) material is approximated by diffuse "
             "reflection in subsurface_color (no volumetric scattering; subsurface_radius is "
             "ignored)");
    if (!m.geometry_thin_walled && m.transmission_weight > 0.0 &&
        (t.has("transmission_weight") || solid_keys))
        warn(at("transmission_weight", "geometry_thin_walled") +
             "transmission_weight on a solid (not thin-walled) material is not rendered (no "
             "refraction); "
             "set geometry_thin_walled = true for diffuse translucency");
    if (!m.geometry_thin_walled && m.geometry_opacity < 1.0 &&
        (t.has("geometry_opacity") || solid_keys))
        warn(at("geometry_opacity", "geometry_thin_walled") +
             "geometry_opacity < 1 is rendered on thin-walled (leaf) materials only; this solid "
             "surface stays "
             "opaque");
}

}  // namespace

Material parse_material(const TomlTable& t, Material m, const std::string& dir,
                        bool mask_optional) {
    t.string("description", "");
    m.base_weight = t.number("base_weight", m.base_weight, 0.0, 1.0);
    m.base_color = color3(t, "base_color", m.base_color);
    m.base_metalness = t.number("base_metalness", m.base_metalness, 0.0, 1.0);
    m.base_diffuse_roughness =
        t.number("base_diffuse_roughness", m.base_diffuse_roughness, 0.0, 1.0);
    m.specular_weight = t.number("specular_weight", m.specular_weight, 0.0, 1.0);
    m.specular_color = color3(t, "specular_color", m.specular_color);
    m.specular_roughness = t.number("specular_roughness", m.specular_roughness, 0.0, 1.0);
    m.specular_ior = t.number("specular_ior", m.specular_ior, 1.0, 3.0);
    m.transmission_weight = t.number("transmission_weight", m.transmission_weight, 0.0, 1.0);
    m.transmission_color = color3(t, "transmission_color", m.transmission_color);
    m.subsurface_weight = t.number("subsurface_weight", m.subsurface_weight, 0.0, 1.0);
    m.subsurface_color = color3(t, "subsurface_color", m.subsurface_color);
    m.subsurface_radius = t.number("subsurface_radius", m.subsurface_radius, 0.0, 1e3);
    m.geometry_thin_walled = t.boolean("geometry_thin_walled", m.geometry_thin_walled);
    m.geometry_opacity = t.number("geometry_opacity", m.geometry_opacity, 0.0, 1.0);
    if (t.has("opacity_mask")) {
        const std::string mask = t.string("opacity_mask", "");
        if (mask.empty()) {
            m.opacity_mask.clear();
        } else {
            fs::path p(mask);
            if (p.is_relative()) p = fs::path(dir) / p;
            p = p.lexically_normal();
            if (fs::exists(p))
                m.opacity_mask = p.string();
            else if (mask_optional)
                m.opacity_mask.clear();
            else
                t.fail("opacity_mask", "file not found: " + p.string());
        }
    }
    t.reject_unknown();
    warn_unrendered(t, m);
    return m;
}

Material load_material_file(const std::string& path) {
    const TomlDocument doc = parse_toml_file(path);
    Material m;
    m.name = fs::path(path).stem().string();
    m.file = fs::absolute(path).lexically_normal().string();
    return parse_material(doc.root(), m, fs::path(m.file).parent_path().string());
}

MaterialLibrary::MaterialLibrary(std::vector<std::string> search_dirs)
    : m_dirs(std::move(search_dirs)) {}

const Material& MaterialLibrary::get(const std::string& name, const std::string& file, int line) {
    if (auto it = m_cache.find(name); it != m_cache.end()) return it->second;
    const bool plain = !name.empty() && name.find('/') == std::string::npos &&
                       name.find('\\') == std::string::npos && name != "." && name != "..";
    if (!plain)
        throw_input_error(file, line,
                          "material name '" + name + "' must be a plain name (no path)");
    for (const auto& dir : m_dirs) {
        const fs::path p = fs::path(dir) / (name + ".toml");
        std::error_code ec;
        if (fs::is_regular_file(p, ec)) return m_cache[name] = load_material_file(p.string());
    }
    for (const auto& e : embedded_materials()) {
        if (name == e.name) {
            const TomlDocument doc =
                parse_toml_string(e.text, "<embedded>/materials/" + name + ".toml");
            Material m;
            m.name = name;
            m.file = doc.file;
            return m_cache[name] =
                       parse_material(doc.root(), m, e.source_dir, /*mask_optional=*/true);
        }
    }
    std::string searched;
    for (const auto& dir : m_dirs) searched += " " + dir;
    std::string builtin;
    for (const auto& n : embedded_material_names()) builtin += (builtin.empty() ? "" : ", ") + n;
    throw_input_error(
        file, line,
        "unknown material '" + name + "' (searched" + searched + "; built in: " + builtin + ")");
}

std::vector<std::string> embedded_material_names() {
    std::vector<std::string> out;
    for (const auto& e : embedded_materials()) out.push_back(e.name);
    return out;
}

}  // namespace iamatree::scene
