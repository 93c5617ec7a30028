#include "scene/camera_section.h"

#include <algorithm>
#include <cstdio>

#include "core/error.h"
#include "core/strings.h"
#include "scene/camera_keys.h"
#include "scene/scene_file.h"

namespace iamatree::scene {
namespace {

// The keys [camera] and a shot read besides parse_camera's own.
constexpr const char* kMoveKeys[] = {"key", "frame", "frame_margin", "frame_over"};

std::string seconds(double t) {
    char b[32];
    std::snprintf(b, sizeof b, "%g s", t);
    return b;
}

CameraKey parse_key(const TomlTable& t) {
    CameraKey k;
    k.line = t.line();
    k.time_s = t.required_number("time", 0.0, 1e6);
    k.position = t.required_vec3("position");
    k.look_at = t.required_vec3("look_at");
    k.fov_deg = t.number("fov_deg", k.fov_deg, 1.0, 170.0);
    k.focus_distance = t.number("focus_distance", k.focus_distance, 0.0, 1e6);
    k.aperture_radius = t.number("aperture_radius", k.aperture_radius, 0.0, 10.0);
    if (!(glm::length(k.look_at - k.position) > 1e-6))
        t.fail("look_at", "must differ from position");
    t.reject_unknown();
    return k;
}

// [[key]] of a camera table. A field animated by one key must be given by every key, and a
// field the keys animate must not also be given on the camera itself (which would be ignored).
CameraKeys parse_keys(const TomlTable& camera, Camera& base) {
    CameraKeys out;
    const std::vector<TomlTable> tables = camera.table_array("key");
    if (tables.empty()) return out;
    for (const char* placed : {"position", "look_at"})
        if (camera.has(placed))
            camera.fail(placed, std::string("the camera is keyed ([[") + camera.section() +
                                    ".key]]): give " + placed + " in every key instead");
    struct Optional {
        const char* name;
        bool CameraKeys::*flag;
    };
    const Optional optional[] = {{"fov_deg", &CameraKeys::fov},
                                 {"focus_distance", &CameraKeys::focus},
                                 {"aperture_radius", &CameraKeys::aperture}};
    for (const Optional& o : optional) out.*o.flag = tables.front().has(o.name);
    for (std::size_t i = 0; i < tables.size(); ++i) {
        const TomlTable& t = tables[i];
        CameraKey k = parse_key(t);
        if (glm::length(glm::cross(glm::normalize(k.look_at - k.position), base.up)) < 1e-6)
            t.fail("look_at",
                   "the view direction (look_at - position) is parallel to the "
                   "camera's up");
        for (const Optional& o : optional) {
            if (t.has(o.name) == out.*o.flag) continue;
            const std::string first = camera.section() + ".key[0]";
            if (out.*o.flag)
                t.fail("", std::string("no ") + o.name + ", but " + first +
                               " has one (a field animated by one key must be in every key)");
            t.fail(o.name, std::string("not in ") + first +
                               " (a field animated by one key must be in every key)");
        }
        if (!out.keys.empty() && !(k.time_s > out.keys.back().time_s))
            t.fail("time", "key at " + seconds(k.time_s) + " is not after the previous key (" +
                               seconds(out.keys.back().time_s) +
                               "): keys must be in increasing time order, no two at one time");
        out.keys.push_back(k);
    }
    for (const Optional& o : optional)
        if (out.*o.flag && camera.has(o.name))
            camera.fail(o.name, std::string("also given in every [[") + camera.section() +
                                    ".key]] (remove one)");
    // The keys' own unanimated fields are the camera's.
    for (CameraKey& k : out.keys) {
        if (!out.fov) k.fov_deg = base.fov_deg;
        if (!out.focus) k.focus_distance = base.focus_distance;
        if (!out.aperture) k.aperture_radius = base.aperture_radius;
    }
    base = camera_at_time(base, out, 0.0);
    return out;
}

// camera.frame = "trees" | "tree:NAME" | "performer" | "performer:NAME" | "all".
CameraFraming parse_framing(const TomlTable& t, const Scene& scene, bool keyed) {
    CameraFraming f;
    if (!t.has("frame")) {
        for (const char* k : {"frame_margin", "frame_over"})
            if (t.has(k)) t.fail(k, "only used with frame (camera.frame = \"trees\" …)");
        return f;
    }
    if (keyed) t.fail("frame", "give either frame or [[key]]s, not both");
    const std::string v = t.string("frame", "");
    const std::string expected = "expected trees, tree:NAME, performer, performer:NAME or all";
    auto named = [&](const std::string& prefix, const auto& list, const char* what) {
        const std::string name = v.substr(prefix.size());
        std::vector<std::string> names;
        for (std::size_t i = 0; i < list.size(); ++i) {
            if (list[i].name == name) return static_cast<int>(i);
            names.push_back(list[i].name);
        }
        t.fail("frame", std::string("no ") + what + " named '" + name +
                            "' (expected one of: " + join(names, ", ") + ")");
    };
    if (v == "trees") {
        f.target = FrameTarget::Trees;
    } else if (v == "performer") {
        f.target = FrameTarget::Performers;
    } else if (v == "all") {
        f.target = FrameTarget::All;
    } else if (v.rfind("tree:", 0) == 0) {
        f.target = FrameTarget::Tree;
        f.index = named("tree:", scene.trees, "[[tree]]");
    } else if (v.rfind("performer:", 0) == 0) {
        f.target = FrameTarget::Performer;
        f.index = named("performer:", scene.performers, "[[performer]]");
    } else {
        t.fail("frame", "unknown value '" + v + "' (" + expected + ")");
    }
    const bool trees = f.target == FrameTarget::Trees || f.target == FrameTarget::All;
    const bool performers = f.target == FrameTarget::Performers || f.target == FrameTarget::All;
    if (trees && performers ? scene.trees.empty() && scene.performers.empty()
        : trees             ? scene.trees.empty()
        : performers        ? scene.performers.empty()
                            : false)
        t.fail("frame", "'" + v + "': the scene has nothing of that kind to frame");
    f.margin = t.number("frame_margin", f.margin, 0.0, 0.45);
    f.over = t.choice("frame_over", f.over);
    f.has_direction = t.has("position") || t.has("look_at");
    return f;
}

// One camera table ([camera] or a shot): the camera, its keys and its framing.
CameraSection parse_one_camera(const TomlTable& t, const Scene& scene) {
    for (const char* k : kMoveKeys) t.accept(k);
    CameraSection s;
    s.camera = parse_camera(t);  // rejects unknown keys
    s.move.keys = parse_keys(t, s.camera);
    s.move.framing = parse_framing(t, scene, !s.move.keys.keys.empty());
    return s;
}

}  // namespace

CameraSection parse_camera_section(const TomlTable& table, const Scene& scene) {
    table.accept("shots");
    const std::string chosen = table.string("shot", "");
    CameraSection base = parse_one_camera(table, scene);
    std::vector<std::pair<std::string, CameraSection>> shots;
    if (auto list = table.table("shots")) {
        for (const auto& [name, node] : list->raw()) {
            const std::string key(name.str());
            if (!node.is_table()) list->fail(key, "a shot is a table ([camera.shots." + key + "])");
            shots.emplace_back(key, parse_one_camera(*list->table(key), scene));
        }
        list->reject_unknown();
    }
    std::vector<std::string> names;
    for (const auto& s : shots) names.push_back(s.first);
    CameraSection out = base;
    if (!chosen.empty()) {
        auto it = std::find_if(shots.begin(), shots.end(),
                               [&](const auto& s) { return s.first == chosen; });
        if (it == shots.end())
            throw_input_error(scene.file, 0,
                              "no camera shot \"" + chosen + "\" (expected one of: " +
                                  (names.empty() ? std::string("none, the scene has no "
                                                               "[camera.shots.NAME]")
                                                 : join(names, ", ")) +
                                  ")");
        out = it->second;
    }
    out.move.shot = chosen;
    out.move.shots = names;
    return out;
}

}  // namespace iamatree::scene
