#pragma once
// The study file (TOML, strict): which motions (one per emotion), which chunks of them, which
// rendering conditions, which rating items, how many participants, the practice trial, the seed
// and the render settings. Format: docs/STUDY.md. Paths in it are relative to the file.
#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "core/enum_names.h"

namespace iamatree::study {

// One emotion's stimulus source: a motion file put into the study's base scene as tree[0]'s
// motion, or a whole scene of its own.
struct MotionSpec {
    std::string emotion;           // "happy"
    std::filesystem::path motion;  // absolute; empty when `scene` is used
    std::filesystem::path scene;   // absolute; empty when `motion` is used
};

// A time window of every motion (the paper's "incantations", "showing the result", "final bow").
struct ChunkSpec {
    std::string name;
    double start_s = 0.0;
    double end_s = 0.0;
};

// A rendering condition. `path` and `raster` are the two renderers of `iamatree render
// --renderer`; `character` is the performer drawn as a stick figure, rendered from `scene`
// (a scene with a [[performer]] section, issue #12) with the same motion.
struct ConditionSpec {
    std::string name;             // "path", "raster", "character"
    std::string renderer;         // "path" or "raster"
    std::filesystem::path scene;  // absolute; empty = the study's base scene
};

struct LikertItem {
    std::string id;  // "valence", "arousal"
    std::string question;
    int min = 1, max = 7;
    std::string low_anchor, high_anchor;  // meaning of min and of max
};

NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(LikertItem, id, question, min, max, low_anchor, high_anchor)

// Adjectives counted together in the grouped confusion table, as the paper's Table 2 grouped
// Happy with Very Happy and Sad with Very Sad and left Calm and Soft out.
struct AdjectiveGroup {
    std::string name;
    std::vector<std::string> adjectives;
};
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(AdjectiveGroup, name, adjectives)

struct PracticeSpec {
    std::string emotion, chunk, condition;
};

struct RenderSettings {
    int width = 640, height = 360;
    int spp = 16;
    int fps = 25;
    std::filesystem::path base_scene;  // absolute; the scene each motion is put into
    // Optional calibration JSON (`iamatree calibrate` over all the study's motions) given to
    // tree[0], so every emotion is scaled alike as in the paper; empty = the scene's own rule.
    std::filesystem::path calibration;
};

// How participant orders are made (docs/STUDY.md): "auto" = Williams when the participant count
// is a multiple of the Williams square's rows, else a seeded shuffle per participant.
enum class OrderDesign { Auto, Williams, Shuffle };
inline constexpr EnumName<OrderDesign> kOrderDesignNames[] = {{OrderDesign::Auto, "auto"},
                                                              {OrderDesign::Williams, "williams"},
                                                              {OrderDesign::Shuffle, "shuffle"}};
constexpr std::span<const EnumName<OrderDesign>> enum_names(OrderDesign) {
    return kOrderDesignNames;
}

// The conditions `study` understands, in a fixed order, and the renderers they use.
enum class ConditionName { Character, Raster, Path };
inline constexpr EnumName<ConditionName> kConditionNames[] = {
    {ConditionName::Character, "character"},
    {ConditionName::Raster, "raster"},
    {ConditionName::Path, "path"}};
constexpr std::span<const EnumName<ConditionName>> enum_names(ConditionName) {
    return kConditionNames;
}
enum class StudyRenderer { Path, Raster };
inline constexpr EnumName<StudyRenderer> kStudyRendererNames[] = {
    {StudyRenderer::Path, "path"}, {StudyRenderer::Raster, "raster"}};
constexpr std::span<const EnumName<StudyRenderer>> enum_names(StudyRenderer) {
    return kStudyRendererNames;
}

struct Study {
    std::filesystem::path file;  // the study file itself (absolute)
    std::string title;
    std::uint64_t seed = 1;
    int participants = 1;
    OrderDesign order = OrderDesign::Auto;
    std::vector<MotionSpec> motions;
    std::vector<ChunkSpec> chunks;
    std::vector<ConditionSpec> conditions;
    std::vector<LikertItem> likert;                // valence then arousal
    std::vector<std::string> adjectives;           // the forced-choice item
    std::vector<AdjectiveGroup> adjective_groups;  // optional
    std::string consent_text;
    std::optional<PracticeSpec> practice;
    RenderSettings render;
};

// Reads and validates a study file; every problem is an input error with file:line.
Study load_study(const std::filesystem::path& path);
Study parse_study(const std::string& text, const std::filesystem::path& path);

}  // namespace iamatree::study
