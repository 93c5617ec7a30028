// Load and analysis options in scene tables (scene/motion_options.h).
#include "scene/motion_options.h"

#include <filesystem>

#include "core/input_file.h"
#include "core/strings.h"

namespace fs = std::filesystem;

namespace iamatree::scene {

std::string existing_scene_file(const TomlTable& t, const std::string& key,
                                const std::string& value, const std::string& scene_dir) {
    fs::path p(value);
    if (p.is_relative()) p = fs::path(scene_dir) / p;
    const std::string path = p.lexically_normal().string();
    if (const std::string why = irregular_file_problem(path); !why.empty())
        t.fail(key, path + ": " + why);
    std::error_code ec;
    if (!fs::is_regular_file(path, ec)) t.fail(key, "file not found: " + path);
    return path;
}

const MotionOptionValue* MotionOptionValues::find(std::string_view key) const {
    for (const MotionOptionValue& v : values)
        if (v.key == key) return &v;
    return nullptr;
}

std::vector<std::string> MotionOptionValues::files() const {
    std::vector<std::string> out;
    for (const MotionOptionRow& row : kMotionOptionRows)
        if (const MotionOptionValue* v = find(row.key);
            v && (row.kind == MotionOptionKind::File ||
                  (row.kind == MotionOptionKind::NameOrFile && fs::path(v->text).is_absolute())))
            out.push_back(v->text);
    return out;
}

MotionOptionValues read_motion_option_values(const TomlTable& t, const std::string& scene_dir,
                                             bool analysed) {
    MotionOptionValues out;
    out.file = t.file();
    out.section = t.section();
    for (const MotionOptionRow& row : kMotionOptionRows) {
        const std::string key(row.key);
        if (!t.has(key)) {
            t.accept(key);  // listed among the known keys in messages
            continue;
        }
        if (!analysed && row.group != MotionOptionGroup::Load)
            t.fail(key,
                   "a [[performer]] is drawn, not analysed: it takes only the load options "
                   "(units, up_axis, roles, markerset)");
        MotionOptionValue v;
        v.key = key;
        v.line = t.line_of(key);
        switch (row.kind) {
            case MotionOptionKind::Positive:
                v.number = t.number(key, 1.0, 1e-9, 1e9);
                break;
            case MotionOptionKind::File:
                v.text = existing_scene_file(t, key, t.string(key, ""), scene_dir);
                break;
            case MotionOptionKind::NameOrFile:
                v.text = t.string(key, "");
                if (lower(fs::path(v.text).extension().string()) == ".toml")
                    v.text = existing_scene_file(t, key, v.text, scene_dir);
                break;
            case MotionOptionKind::Choice:
                v.text = t.string(key, "");
                break;
        }
        if (row.kind != MotionOptionKind::Positive && v.text.empty())
            t.fail(key, "must not be empty (leave the key out for the default)");
        out.values.push_back(std::move(v));
    }
    return out;
}

}  // namespace iamatree::scene
