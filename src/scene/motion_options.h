#pragma once
// The load and analysis options of one scene table ([[tree]], [[performer]],
// [[calibration_set]]) as the scene file gives them: the keys of IAT_MOTION_OPTIONS
// (scene/motion_option_table.h), each with its line for messages. Kinds are checked here (a
// number > 0, a file that exists); names of closed vocabularies are checked against their enums
// by pipeline::motion_options, which reports them at the same file:line.
#include <string>
#include <string_view>
#include <vector>

#include "core/toml_reader.h"
#include "scene/motion_option_table.h"

namespace iamatree::scene {

enum class MotionOptionGroup { Load, Analysis, Guard };
enum class MotionOptionKind { Choice, File, NameOrFile, Positive };

struct MotionOptionRow {
    std::string_view key, flag;
    MotionOptionGroup group;
    MotionOptionKind kind;
};
// The table's rows in order (keys, flags, groups and kinds only).
inline constexpr MotionOptionRow kMotionOptionRows[] = {
#define IAT_MOTION_OPTION_ROW(key, flag, group, member, kind, help) \
    {key, flag, MotionOptionGroup::group, MotionOptionKind::kind},
    IAT_MOTION_OPTIONS(IAT_MOTION_OPTION_ROW)
#undef IAT_MOTION_OPTION_ROW
};

struct MotionOptionValue {
    std::string key;
    std::string text;     // Choice / NameOrFile: as written; File (and NameOrFile paths): absolute
    double number = 0.0;  // Positive
    int line = 0;
};

struct MotionOptionValues {
    std::string file;                       // the scene file
    std::string section;                    // "tree[0]", for messages
    std::vector<MotionOptionValue> values;  // only the keys the table gave, in table order
    const MotionOptionValue* find(std::string_view key) const;
    // Files the options pull in (roles, marker-set TOML), for the content hash.
    std::vector<std::string> files() const;
};

// A file a scene table names: resolved against the scene's directory, a regular file that exists
// (else an error at the key).
std::string existing_scene_file(const TomlTable& t, const std::string& key,
                                const std::string& value, const std::string& scene_dir);

// Reads the table's keys from `t`; Analysis and Guard keys only when `analysed` (a [[performer]]
// is drawn, not analysed: those keys are an error there naming the table).
MotionOptionValues read_motion_option_values(const TomlTable& t, const std::string& scene_dir,
                                             bool analysed = true);

}  // namespace iamatree::scene
