#include "study/study_file.h"

#include <algorithm>
#include <set>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/toml_reader.h"

namespace iamatree::study {
namespace fs = std::filesystem;

namespace {

// Study ids end up in file names and URLs: keep them to [a-z0-9_-].
// The required name `key` of one table of a [[list]]: a valid identifier, not seen before in
// the list (`what` names the list in the message: "emotion", "chunk").
std::string unique_identifier(const TomlTable& t, const std::string& key, const std::string& what,
                              std::set<std::string>& seen) {
    const std::string value = t.required_string(key);
    bool ok = !value.empty() && value.size() <= 40;
    for (char c : value)
        ok = ok && ((c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_' || c == '-');
    if (!ok) t.fail(key, "'" + value + "' is not a valid name (expected 1-40 of a-z 0-9 _ -)");
    if (!seen.insert(value).second) t.fail(key, what + " '" + value + "' is listed twice");
    return value;
}

fs::path resolve(const fs::path& base, const std::string& p) {
    return fs::absolute(base / p).lexically_normal();
}

fs::path existing_file(const TomlTable& t, const std::string& key, const fs::path& base) {
    const fs::path p = resolve(base, t.required_string(key));
    if (!fs::is_regular_file(p)) t.fail(key, "no such file: " + p.string());
    return p;
}

LikertItem read_likert(const TomlTable& t, const std::string& id, const std::string& question,
                       const std::string& low, const std::string& high) {
    LikertItem item;
    item.id = id;
    item.question = t.string("question", question);
    item.min = static_cast<int>(t.integer("min", 1, 0, 100));
    item.max = static_cast<int>(t.integer("max", 7, 1, 101));
    if (item.max <= item.min) t.fail("max", "must be greater than min");
    item.low_anchor = t.string("low", low);
    item.high_anchor = t.string("high", high);
    t.reject_unknown();
    return item;
}

}  // namespace

Study parse_study(const std::string& text, const fs::path& path) {
    const TomlDocument doc = parse_toml_string(text, path.string());
    const TomlTable root = doc.root();
    const fs::path base = fs::absolute(path).parent_path();
    Study s;
    s.file = fs::absolute(path);
    s.title = root.string("title", path.stem().string());
    s.seed = static_cast<std::uint64_t>(root.integer("seed", 1, 0));
    s.participants = static_cast<int>(root.integer("participants", 1, 1, 9999));
    s.order = root.choice("order", OrderDesign::Auto);
    s.consent_text = root.string(
        "consent",
        "You will watch short silent animations and rate each one. Taking part is voluntary; you "
        "may stop at any time. Only your ratings and response times are stored, under the "
        "participant code you were given.");

    if (auto r = root.table("render")) {
        s.render.width = static_cast<int>(r->integer("width", 640, 16, 16384));
        s.render.height = static_cast<int>(r->integer("height", 360, 16, 16384));
        s.render.spp = static_cast<int>(r->integer("spp", 16, 1, 1 << 20));
        s.render.fps = static_cast<int>(r->integer("fps", 25, 1, 1000));
        if (r->has("scene")) s.render.base_scene = existing_file(*r, "scene", base);
        if (r->has("calibration")) s.render.calibration = existing_file(*r, "calibration", base);
        r->reject_unknown();
    }

    std::set<std::string> emotions;
    for (const TomlTable& m : root.table_array("motion")) {
        MotionSpec spec;
        spec.emotion = unique_identifier(m, "emotion", "emotion", emotions);
        if (m.has("motion") == m.has("scene"))
            m.fail("", "give exactly one of 'motion' (a BVH/C3D file) or 'scene' (a scene file)");
        if (m.has("motion")) spec.motion = existing_file(m, "motion", base);
        if (m.has("scene")) spec.scene = existing_file(m, "scene", base);
        m.reject_unknown();
        s.motions.push_back(spec);
    }
    if (s.motions.empty()) root.fail("motion", "at least one [[motion]] is needed");
    for (const MotionSpec& m : s.motions)
        if (!m.motion.empty() && s.render.base_scene.empty())
            root.fail("render",
                      "[[motion]] with 'motion' needs [render] scene = the base scene "
                      "whose tree[0] plays it");

    std::set<std::string> chunk_names;
    for (const TomlTable& c : root.table_array("chunk")) {
        ChunkSpec spec;
        spec.name = unique_identifier(c, "name", "chunk", chunk_names);
        spec.start_s = c.required_number("start_s", 0.0, 1e6);
        spec.end_s = c.required_number("end_s", 0.0, 1e6);
        if (spec.end_s <= spec.start_s) c.fail("end_s", "must be after start_s");
        c.reject_unknown();
        s.chunks.push_back(spec);
    }
    if (s.chunks.empty()) root.fail("chunk", "at least one [[chunk]] is needed");

    std::set<std::string> condition_seen;
    for (const TomlTable& c : root.table_array("condition")) {
        ConditionSpec spec;
        if (!c.has("name"))
            c.fail("name", "missing (expected one of: " + enum_choices_text<ConditionName>() + ")");
        spec.name = std::string(enum_name(c.choice("name", ConditionName::Path)));
        if (!condition_seen.insert(spec.name).second)
            c.fail("name", "condition '" + spec.name + "' is listed twice");
        spec.renderer = std::string(enum_name(c.choice(
            "renderer", spec.name == "path" ? StudyRenderer::Path : StudyRenderer::Raster)));
        if (c.has("scene")) spec.scene = existing_file(c, "scene", base);
        if (spec.name == "character" && spec.scene.empty())
            c.fail("name",
                   "the character condition needs 'scene': a scene with a [[performer]] "
                   "section drawing the capture as a stick figure");
        for (const MotionSpec& m : s.motions)
            if (spec.name == "character" && m.motion.empty())
                c.fail("name",
                       "the character condition draws each [[motion]]'s 'motion' file; "
                       "emotion '" +
                           m.emotion + "' gives a scene instead");
        c.reject_unknown();
        s.conditions.push_back(spec);
    }
    if (s.conditions.empty()) root.fail("condition", "at least one [[condition]] is needed");

    const auto ratings = root.table("ratings");
    auto likert_table = [&](const std::string& key) -> std::optional<TomlTable> {
        return ratings ? ratings->table(key) : std::nullopt;
    };
    const toml::table empty;
    const TomlTable none(empty, path.string(), "ratings");
    const auto v = likert_table("valence");
    const auto a = likert_table("arousal");
    s.likert.push_back(read_likert(v ? *v : none, "valence",
                                   "How negative or positive is the motion?",
                                   "very negative / unpleasant", "very positive / pleasant"));
    s.likert.push_back(read_likert(a ? *a : none, "arousal", "How passive or active is the motion?",
                                   "very passive / calm", "very active / aroused"));
    if (ratings && ratings->has("adjectives")) {
        s.adjectives = ratings->string_array("adjectives");
        std::set<std::string> seen;
        for (const std::string& adj : s.adjectives)
            if (adj.empty() || !seen.insert(adj).second)
                ratings->fail("adjectives", "adjectives must be non-empty and distinct");
        if (s.adjectives.size() < 2) ratings->fail("adjectives", "at least two are needed");
    } else {
        s.adjectives = {"Cool",     "Happy", "Very Happy", "Sad",    "Very Sad",
                        "Stressed", "Calm",  "Soft",       "Neutral"};
    }
    if (ratings) {
        std::set<std::string> grouped, names;
        for (const TomlTable& g : ratings->table_array("group")) {
            AdjectiveGroup group;
            group.name = g.required_string("name");
            if (group.name.empty() || !names.insert(group.name).second)
                g.fail("name", "group names must be non-empty and distinct");
            group.adjectives = g.string_array("adjectives");
            if (group.adjectives.empty()) g.fail("adjectives", "a group needs adjectives");
            for (const std::string& a : group.adjectives) {
                if (std::find(s.adjectives.begin(), s.adjectives.end(), a) == s.adjectives.end())
                    g.fail("adjectives", "'" + a + "' is not one of [ratings] adjectives");
                if (!grouped.insert(a).second) g.fail("adjectives", "'" + a + "' is in two groups");
            }
            g.reject_unknown();
            s.adjective_groups.push_back(group);
        }
        ratings->reject_unknown();
    }

    if (auto p = root.table("practice")) {
        PracticeSpec spec;
        spec.emotion = p->required_string("emotion");
        spec.chunk = p->required_string("chunk");
        spec.condition = p->required_string("condition");
        if (!emotions.count(spec.emotion)) p->fail("emotion", "not an emotion of [[motion]]");
        if (!chunk_names.count(spec.chunk)) p->fail("chunk", "not a [[chunk]] name");
        if (!condition_seen.count(spec.condition)) p->fail("condition", "not a [[condition]] name");
        p->reject_unknown();
        s.practice = spec;
    }
    root.reject_unknown();
    return s;
}

Study load_study(const fs::path& path) { return parse_study(read_file(path), path); }

}  // namespace iamatree::study
