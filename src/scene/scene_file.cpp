#include "scene/scene_file.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <set>
#include <sstream>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/hash.h"
#include "core/input_file.h"
#include "core/log.h"
#include "scene/camera_section.h"
#include "scene/frame_range.h"
#include "scene/material_library.h"

namespace fs = std::filesystem;

namespace iamatree::scene {
namespace {

[[noreturn]] void define_error(const std::string& define, const std::string& message) {
    throw_input_error("", 0, "-D " + define + ": " + message);
}

Vec3 nonnegative3(const TomlTable& t, const std::string& key, const Vec3& def) {
    const Vec3 v = t.vec3(key, def);
    for (int i = 0; i < 3; ++i)
        if (!(v[i] >= 0.0 && v[i] < 1e7)) t.fail(key, "each channel must be >= 0");
    return v;
}

Vec3 unit_direction(const TomlTable& t, const std::string& key, const Vec3& def) {
    const Vec3 v = t.vec3(key, def);
    const double len = glm::length(v);
    if (!(len > 1e-9)) t.fail(key, "must be a non-zero direction");
    return v / len;
}

}  // namespace

void apply_define(toml::table& root, const std::string& define) {
    const auto eq = define.find('=');
    if (eq == std::string::npos || eq == 0) define_error(define, "expected key=value");
    const std::string key = define.substr(0, eq);
    const std::string value = define.substr(eq + 1);

    // Split "a.b[2].c" into (name, index) parts; index -1 = none.
    std::vector<std::pair<std::string, int>> parts;
    std::size_t start = 0;
    while (start <= key.size()) {
        std::size_t dot = key.find('.', start);
        if (dot == std::string::npos) dot = key.size();
        std::string part = key.substr(start, dot - start);
        int index = -1;
        if (auto lb = part.find('['); lb != std::string::npos) {
            if (part.back() != ']' || lb + 2 > part.size() - 1)
                define_error(define, "bad index in '" + part + "'");
            const std::string digits = part.substr(lb + 1, part.size() - lb - 2);
            if (digits.empty() || digits.find_first_not_of("0123456789") != std::string::npos ||
                digits.size() > 6)
                define_error(define, "bad index in '" + part + "' (expected name[N])");
            index = std::stoi(digits);
            part = part.substr(0, lb);
        }
        if (part.empty() || part.find_first_of(" \t[]\"'") != std::string::npos)
            define_error(define,
                         "bad key '" + key + "' (expected e.g. render.spp or tree[0].seed)");
        parts.emplace_back(part, index);
        start = dot + 1;
    }

    // The value as TOML ("16", "true", "[1, 2]", "\"text\""), else a bare string ("filmic").
    toml::table parsed;
    try {
        parsed = toml::parse("v = " + value);
    } catch (const toml::parse_error&) {
        parsed = toml::table{};
    }
    if (parsed.size() != 1 || !parsed.contains("v")) {
        parsed = toml::table{};
        parsed.insert("v", value);
    }

    toml::table* table = &root;
    for (std::size_t i = 0; i < parts.size(); ++i) {
        const auto& [name, index] = parts[i];
        const bool last = (i + 1 == parts.size());
        if (index >= 0) {
            toml::array* arr = table->get_as<toml::array>(name);
            if (!arr) define_error(define, "the scene has no [[" + name + "]] tables");
            if (index >= static_cast<int>(arr->size()))
                define_error(define, "the scene has " + std::to_string(arr->size()) + " [[" + name +
                                         "]] table(s)");
            if (last) define_error(define, "cannot replace a whole table; set one of its keys");
            toml::table* element = (*arr)[index].as_table();
            if (!element) define_error(define, "'" + name + "' is not an array of tables");
            table = element;
            continue;
        }
        if (last) {
            parsed["v"].visit([&](auto&& node) { table->insert_or_assign(name, node); });
            break;
        }
        toml::node* child = table->get(name);
        if (!child) {
            table->insert(name, toml::table{});
            child = table->get(name);
        }
        if (!child->is_table()) define_error(define, "'" + name + "' is not a table");
        table = child->as_table();
    }
}

Camera parse_camera(const TomlTable& t) {
    Camera c;
    c.position = t.vec3("position", c.position);
    c.look_at = t.vec3("look_at", c.look_at);
    c.up = unit_direction(t, "up", c.up);
    c.fov_deg = t.number("fov_deg", c.fov_deg, 1.0, 170.0);
    c.aperture_radius = t.number("aperture_radius", c.aperture_radius, 0.0, 10.0);
    c.focus_distance = t.number("focus_distance", c.focus_distance, 0.0, 1e6);
    c.shutter = t.number("shutter", c.shutter, 0.0, 1.0);
    c.shutter_curve = t.choice("shutter_curve", c.shutter_curve);
    const Vec3 view = c.look_at - c.position;
    if (!(glm::length(view) > 1e-6)) t.fail("look_at", "must differ from position");
    if (glm::length(glm::cross(glm::normalize(view), c.up)) < 1e-6)
        t.fail("up", "must not be parallel to the view direction (look_at - position)");
    t.reject_unknown();
    return c;
}

Sun parse_sun(const TomlTable& t) {
    Sun s;
    s.enabled = t.boolean("enabled", s.enabled);
    const bool by_angles = t.has("elevation_deg") || t.has("azimuth_deg");
    if (by_angles && t.has("direction"))
        t.fail("direction", "give either direction or elevation_deg/azimuth_deg, not both");
    if (by_angles) {
        // Azimuth counter-clockwise from +X towards +Y; elevation above the XY plane:
        // d = (cos e cos a, cos e sin a, sin e).
        const double e = t.number("elevation_deg", 45.0, -90.0, 90.0) * kPi / 180.0;
        const double a = t.number("azimuth_deg", 0.0, -360.0, 360.0) * kPi / 180.0;
        s.direction = Vec3(std::cos(e) * std::cos(a), std::cos(e) * std::sin(a), std::sin(e));
    } else {
        s.direction = unit_direction(t, "direction", s.direction);
    }
    s.angular_diameter_deg = t.number("angular_diameter_deg", s.angular_diameter_deg, 0.0, 30.0);
    if (t.has("irradiance") && t.raw().get("irradiance")->is_number()) {
        const double e = t.number("irradiance", 0.0, 0.0, 1e7);
        s.irradiance = Vec3(e);
    } else {
        s.irradiance = nonnegative3(t, "irradiance", s.irradiance);
    }
    t.reject_unknown();
    return s;
}

Sky parse_sky(const TomlTable& t, const std::string& scene_dir) {
    Sky s;
    s.type = t.choice("type", s.type);
    s.zenith = nonnegative3(t, "zenith", s.zenith);
    s.horizon = nonnegative3(t, "horizon", s.horizon);
    s.ground = nonnegative3(t, "ground", s.ground);
    s.constant = nonnegative3(t, "constant", s.constant);
    s.intensity = t.number("intensity", s.intensity, 0.0, 1e6);
    s.rotation_deg = t.number("rotation_deg", s.rotation_deg, -360.0, 360.0);
    const std::string env = t.string("environment", "");
    if (!env.empty()) {
        fs::path p(env);
        if (p.is_relative()) p = fs::path(scene_dir) / p;
        p = p.lexically_normal();
        if (const std::string why = irregular_file_problem(p); !why.empty())
            t.fail("environment", p.string() + ": " + why);
        if (!fs::is_regular_file(p)) t.fail("environment", "file not found: " + p.string());
        s.environment = p.string();
    }
    if (s.type == SkyType::Environment && s.environment.empty())
        t.fail("type", "type = \"environment\" needs environment = \"FILE.exr\"");
    if (s.type == SkyType::None) {  // black sky: only the sun lights the scene
        s.type = SkyType::Constant;
        s.constant = Vec3(0.0);
    }
    t.reject_unknown();
    return s;
}

Ground parse_ground(const TomlTable& t) {
    Ground g;
    g.enabled = t.boolean("enabled", g.enabled);
    g.height = t.number("height", g.height, -1e4, 1e4);
    g.size = t.number("size", g.size, 1e-3, 1e6);
    g.material = t.string("material", g.material);
    t.reject_unknown();
    return g;
}

// render.view: a built-in curve's name, or "ocio:VIEW" (+ render.ocio_config, relative to the
// scene). The old name "filmic" still works, with a warning.
void parse_view(const TomlTable& t, const std::string& scene_dir, RenderSettings& r) {
    const std::string config = t.string("ocio_config", "");
    if (!config.empty()) {
        fs::path p(config);
        if (p.is_relative()) p = fs::path(scene_dir) / p;
        r.ocio_config = p.lexically_normal().string();
    }
    const std::string view = t.string("view", std::string(enum_name(r.view)));
    if (view.rfind("ocio:", 0) == 0) {
        r.ocio_view = view.substr(5);
        if (r.ocio_view.empty()) t.fail("view", "\"ocio:\" needs a view name, e.g. \"ocio:AgX\"");
        return;
    }
    r.view = t.choice("view", r.view);
    if (view == image::kDeprecatedViewName)
        warn(t.file() + ":" + std::to_string(t.line_of("view")) + ": render.view \"" + view +
             "\" is deprecated: the curve is Narkowicz's ACES fit, now named \"" +
             std::string(enum_name(r.view)) + "\" (docs/COLOR.md)");
}

CropWindow parse_crop(const TomlTable& t, CropWindow c) {
    if (!t.has("crop")) return c;
    const std::vector<double> v = t.number_array("crop");
    if (v.size() != 4) t.fail("crop", "expected [x0, x1, y0, y1] (fractions of the image)");
    c = {v[0], v[1], v[2], v[3]};
    const auto in01 = [](double a) { return a >= 0.0 && a <= 1.0; };
    if (!in01(c.x0) || !in01(c.x1) || !in01(c.y0) || !in01(c.y1) || !(c.x0 < c.x1) ||
        !(c.y0 < c.y1))
        t.fail("crop", "expected 0 <= x0 < x1 <= 1 and 0 <= y0 < y1 <= 1");
    return c;
}

RenderSettings parse_render_settings(const TomlTable& t, const std::string& scene_dir) {
    RenderSettings r;
    r.width = static_cast<int>(t.integer("width", r.width, 1, 16384));
    r.height = static_cast<int>(t.integer("height", r.height, 1, 16384));
    r.spp = static_cast<int>(t.integer("spp", r.spp, 1, 1 << 20));
    r.max_depth = static_cast<int>(t.integer("max_depth", r.max_depth, 1, 1024));
    r.noise_threshold = t.number("noise_threshold", r.noise_threshold, 0.0, 1.0);
    r.min_spp = static_cast<int>(t.integer("min_spp", r.min_spp, 0, 1 << 20));
    if (r.min_spp > r.spp) t.fail("min_spp", "must be <= render.spp (the maximum)");
    r.filter = t.choice("filter", r.filter);
    r.filter_radius_px = t.number("filter_radius_px", r.filter_radius_px, 0.5, 4.0);
    r.seed = static_cast<std::uint64_t>(t.integer("seed", 0, 0, INT64_MAX));
    r.lock_seed = t.boolean("lock_seed", r.lock_seed);
    r.threads = static_cast<int>(t.integer("threads", r.threads, 0, 4096));
    r.exposure_ev = t.number("exposure_ev", r.exposure_ev, -20.0, 20.0);
    parse_view(t, scene_dir, r);
    r.film = t.choice("film", r.film);
    r.bit_depth = static_cast<int>(t.integer("bit_depth", r.bit_depth, 8, 16));
    if (r.bit_depth != 8 && r.bit_depth != 16) t.fail("bit_depth", "must be 8 or 16");
    r.dpi = t.number("dpi", r.dpi, 0.0, 1e5);
    r.crop = parse_crop(t, r.crop);
    t.accept("frames");  // listed among the known keys in messages even when absent
    if (t.has("frames")) {
        const toml::node* n = t.raw().get("frames");
        if (auto i = n->as_integer()) {
            t.accept("frames");
            r.frames = std::to_string(i->get());
        } else {
            r.frames = t.string("frames", "");
        }
        try {
            parse_frame_range(r.frames, "frames");
        } catch (const Error& e) {
            t.fail("frames", e.message());
        }
    }
    r.fps = t.number("fps", r.fps, 1.0, 1000.0);
    r.renderer = t.choice("renderer", r.renderer);
    r.gl_backend = t.choice("gl_backend", r.gl_backend);
    r.gl_device = t.choice("gl_device", r.gl_device);
    r.msaa = static_cast<int>(t.integer("msaa", r.msaa, 1, 8));
    r.shadow_map = static_cast<int>(t.integer("shadow_map", r.shadow_map, 0, 8192));
    r.subjects = t.choice("subjects", r.subjects);
    t.reject_unknown();
    return r;
}

std::string resolve_output_path(const std::string& pattern, const std::string& scene_dir) {
    if (pattern.rfind("//", 0) == 0)
        return (fs::path(scene_dir) / pattern.substr(2)).lexically_normal().string();
    fs::path p(pattern);
    if (p.is_relative()) p = fs::current_path() / p;
    return p.lexically_normal().string();
}

namespace {

// A file's bytes, labelled by what the scene uses it for (never by its path: farm nodes mount
// the same files at different places).
std::uint64_t hash_file(std::uint64_t h, std::string_view role, const std::string& path) {
    if (path.empty()) return fnv1a(std::string("\n") + std::string(role) + " -\n", h);
    h = fnv1a("\n" + std::string(role) + "\n", h);
    return fnv1a(read_file(path), h);
}

// The scene after overrides, as TOML text in toml++'s canonical form (keys sorted, comments and
// layout gone), without the keys in `drop` ("render.frames" or a top-level key).
std::string canonical(toml::table table, std::initializer_list<std::string_view> drop) {
    for (std::string_view key : drop) {
        const auto dot = key.find('.');
        if (dot == std::string_view::npos) {
            table.erase(key);
        } else if (auto* t = table.get_as<toml::table>(key.substr(0, dot))) {
            t->erase(key.substr(dot + 1));
        }
    }
    std::ostringstream os;
    os << toml::toml_formatter(table);
    return os.str();
}

std::uint64_t hash_option_files(std::uint64_t h, const MotionOptionValues& options) {
    for (const std::string& f : options.files()) h = hash_file(h, "motion option", f);
    return h;
}

std::uint64_t hash_tree_inputs(std::uint64_t h, const Scene& scene) {
    for (const TreeSpec& t : scene.trees) {
        h = hash_file(h, "motion", t.motion);
        h = hash_file(h, "calibration", t.calibration.file);
        h = hash_file(h, "mapping", t.mapping);
        h = hash_file(h, "palette", t.palette);
        h = hash_option_files(h, t.options);
    }
    for (const CalibrationSetSpec& c : scene.calibration_sets) {
        for (const std::string& m : c.motions) h = hash_file(h, "calibration set motion", m);
        h = hash_option_files(h, c.options);
    }
    return h;
}

// Every set a tree names exists, and no two sets share a name.
void check_calibration_sets(const Scene& scene) {
    for (std::size_t i = 0; i < scene.calibration_sets.size(); ++i)
        for (std::size_t j = 0; j < i; ++j)
            if (scene.calibration_sets[i].name == scene.calibration_sets[j].name)
                throw_input_error(scene.file, scene.calibration_sets[i].source_line,
                                  "[[calibration_set]] '" + scene.calibration_sets[i].name +
                                      "' is defined twice (also at line " +
                                      std::to_string(scene.calibration_sets[j].source_line) + ")");
    for (const TreeSpec& t : scene.trees) {
        if (t.calibration.kind != CalibrationSource::Kind::Set) continue;
        std::string names;
        bool found = false;
        for (const CalibrationSetSpec& c : scene.calibration_sets) {
            found = found || c.name == t.calibration.set;
            names += (names.empty() ? "" : ", ") + c.name;
        }
        if (!found)
            throw_input_error(
                scene.file, t.calibration.line,
                "calibration = \"set:" + t.calibration.set +
                    "\": the scene has no [[calibration_set]] of that name (" +
                    (names.empty() ? std::string("it has none") : "it has: " + names) + ")");
    }
}

}  // namespace

std::string content_hash(const toml::table& table, const Scene& scene) {
    // What only says where or how fast frames are made does not change their pixels (the two GL
    // backends draw the same pixels on llvmpipe: render_raster tests).
    std::uint64_t h =
        fnv1a(canonical(table, {"render.frames", "render.threads", "render.gl_backend", "output"}));
    h = hash_tree_inputs(h, scene);
    // The shutter's default is not in the table: a blurred frame differs from a sharp one.
    if (scene.camera.shutter > 0.0)
        h = fnv1a("shutter " + std::to_string(scene.camera.shutter) + " " +
                      std::string(enum_name(scene.camera.shutter_curve)),
                  h);
    for (const Material& m : scene.materials) {
        h = hash_file(h, "material", m.file.rfind("<embedded>", 0) == 0 ? "" : m.file);
        h = hash_file(h, "opacity_mask", m.opacity_mask);
    }
    h = hash_file(h, "environment", scene.sky.environment);
    for (const PerformerSpec& p : scene.performers) {
        h = hash_file(h, "performer", p.motion);
        h = hash_option_files(h, p.options);
    }
    return hex16(h);
}

std::string animation_hash(const toml::table& table, const Scene& scene) {
    // The simulation reads the trees and the frame rate only.
    toml::table part;
    if (const toml::node* trees = table.get("tree")) part.insert("tree", *trees);
    if (const toml::node* sets = table.get("calibration_set"))
        part.insert("calibration_set", *sets);
    std::uint64_t h = fnv1a(canonical(part, {}) + "\nfps " + std::to_string(scene.render.fps));
    return hex16(hash_tree_inputs(h, scene));
}

namespace {

// render.subjects: the frame shows the trees alone or the performers alone, as if the scene
// listed nothing else (nothing else is simulated, loaded or drawn).
void keep_subjects(Scene& scene, const TomlTable& root) {
    const Subjects s = scene.render.subjects;
    if (s == Subjects::All) return;
    const auto& kept = s == Subjects::Trees ? "[[tree]]" : "[[performer]]";
    if (s == Subjects::Trees ? scene.trees.empty() : scene.performers.empty()) {
        const auto render = root.table("render");
        throw_input_error(scene.file, render ? render->line_of("subjects") : 0,
                          std::string("render.subjects = \"") + std::string(enum_name(s)) +
                              "\" but the scene has no " + kept +
                              " section (expected \"all\", or a scene with one)");
    }
    if (s == Subjects::Trees) scene.performers.clear();
    if (s == Subjects::Performers) scene.trees.clear();
}

}  // namespace

int Scene::material_index(const std::string& name) const {
    for (std::size_t i = 0; i < materials.size(); ++i)
        if (materials[i].name == name) return static_cast<int>(i);
    return -1;
}

Scene load_scene(const std::string& path, const std::vector<std::string>& defines) {
    Scene scene;
    std::error_code ec;
    require_regular_file(path);
    if (!fs::is_regular_file(path, ec)) throw_input_error(path, 0, "scene file not found");
    scene.file = fs::absolute(path).lexically_normal().string();
    scene.dir = fs::path(scene.file).parent_path().string();

    const std::string text = read_file(scene.file, 64u << 20);
    TomlDocument doc = parse_toml_string(text, path);
    for (const auto& d : defines) apply_define(doc.table, d);

    // Top-level typos first (before any section's own messages): the sections are listed once.
    const TomlTable root = doc.root();
    for (const SceneSection& s : kSceneSections) root.accept(std::string(s.key));
    root.reject_unknown();
    root.string("title", "");
    root.string("description", "");
    for (const auto& tree : root.table_array("tree"))
        scene.trees.push_back(parse_tree_spec(tree, scene.dir));
    for (const auto& performer : root.table_array("performer"))
        scene.performers.push_back(parse_performer_spec(performer, scene.dir));
    for (const auto& set : root.table_array("calibration_set"))
        scene.calibration_sets.push_back(parse_calibration_set(set, scene.dir));
    check_calibration_sets(scene);
    if (auto t = root.table("camera")) {
        CameraSection c = parse_camera_section(*t, scene);
        scene.camera = c.camera;
        scene.camera_move = std::move(c.move);
    }
    if (auto t = root.table("sun")) scene.sun = parse_sun(*t);
    if (auto t = root.table("sky")) scene.sky = parse_sky(*t, scene.dir);
    if (auto t = root.table("ground")) scene.ground = parse_ground(*t);
    if (auto t = root.table("render")) scene.render = parse_render_settings(*t, scene.dir);
    keep_subjects(scene, root);
    const std::string stem = fs::path(scene.file).stem().string();
    scene.output = resolve_output_path(root.string("output", "output/" + stem + ".exr"), scene.dir);

    // Materials: inline [[material]] tables first (optionally `from` a library material), then
    // every name the trees and the ground refer to, from the library.
    MaterialLibrary library(
        {scene.dir, (fs::path(scene.dir) / "materials").string(),
         (fs::path(scene.dir).parent_path() / "materials").lexically_normal().string()});
    for (const auto& t : root.table_array("material")) {
        const std::string name = t.required_string("name");
        if (scene.material_index(name) >= 0)
            t.fail("name", "material '" + name + "' is defined twice");
        Material base;
        if (t.has("from")) base = library.get(t.string("from", ""), t.file(), t.line_of("from"));
        base.name = name;
        base.file = scene.file;
        scene.materials.push_back(parse_material(t, base, scene.dir));
    }
    auto need = [&](const std::string& name, int line) {
        if (scene.material_index(name) < 0)
            scene.materials.push_back(library.get(name, scene.file, line));
    };
    for (const auto& tree : scene.trees) {
        need(tree.bark_material, tree.source_line);
        need(tree.leaf_material, tree.source_line);
    }
    for (const auto& performer : scene.performers) need(performer.material, performer.source_line);
    if (scene.ground.enabled) {
        int line = 0;
        if (auto g = root.table("ground")) line = g->line_of("material");
        need(scene.ground.material, line);
    }
    scene.hash = content_hash(doc.table, scene);
    scene.animation_hash = animation_hash(doc.table, scene);
    return scene;
}

}  // namespace iamatree::scene
