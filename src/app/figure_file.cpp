#include "app/figure_file.h"

#include <filesystem>

#include "core/error.h"
#include "core/toml_reader.h"
#include "motion/synth/emotion_style.h"

namespace iamatree::app {
namespace fs = std::filesystem;
namespace {

motion::synth::SynthOptions parse_performer(const TomlTable& t) {
    motion::synth::SynthOptions o;
    const std::string emotion = t.required_string("emotion");
    const auto e = motion::synth::emotion_from_name(emotion);
    if (!e)
        t.fail("emotion",
               "unknown emotion '" + emotion + "' (expected cool, happy, neutral, sad, stressed)");
    o.emotion = *e;
    o.seconds = t.number("seconds", o.seconds, 1e-3, 600.0);
    o.seed = static_cast<std::uint64_t>(t.integer("seed", 1, 0));
    o.rate_hz = t.number("rate", o.rate_hz, 10.0, 1000.0);
    t.reject_unknown();
    return o;
}

int panel_index(const TomlTable& t, const std::string& key,
                const std::vector<FigurePanel>& panels) {
    const std::string name = t.required_string(key);
    for (std::size_t i = 0; i < panels.size(); ++i)
        if (panels[i].tree == name) return static_cast<int>(i);
    t.fail(key, "'" + name + "' is not the tree of a [[panel]]");
}

}  // namespace

FigureFile load_figure_file(const std::string& path) {
    const TomlDocument doc = parse_toml_file(path);
    const TomlTable root = doc.root();
    FigureFile f;
    f.file = fs::absolute(path).string();
    const fs::path dir = fs::path(f.file).parent_path();
    if (root.string("format", "iamatree-figure") != "iamatree-figure")
        root.fail("format", "expected \"iamatree-figure\"");
    f.title = root.string("title", fs::path(path).stem().string());
    f.scene = (dir / root.required_string("scene")).lexically_normal().string();
    f.at_text = root.required_string("at");
    try {
        f.at = motion::synth::parse_action_moment(f.at_text);
    } catch (const Error& e) {
        root.fail("at", e.message());
    }
    f.defines = root.string_array("defines");
    f.output =
        fs::absolute(root.string("output", "output/" + fs::path(path).stem().string() + ".png"))
            .string();
    if (fs::path(f.output).extension() != ".png") root.fail("output", "expected a .png file");
    if (auto cam = root.table("camera")) {
        f.camera_position = cam->vec3("position", f.camera_position);
        f.camera_look_at = cam->vec3("look_at", f.camera_look_at);
        f.camera_fov_deg = cam->number("fov_deg", f.camera_fov_deg, 1.0, 170.0);
        cam->reject_unknown();
    }
    for (const TomlTable& p : root.table_array("panel")) {
        FigurePanel panel;
        panel.line = p.line();
        panel.tree = p.required_string("tree");
        panel.label = p.string("label", panel.tree);
        panel.performer = parse_performer(p.required_table("performer"));
        for (const FigurePanel& other : f.panels)
            if (other.tree == panel.tree)
                p.fail("tree", "tree '" + panel.tree + "' has a panel already");
        p.reject_unknown();
        f.panels.push_back(std::move(panel));
    }
    if (f.panels.size() < 2)
        throw_input_error(f.file, root.line(), "a figure needs at least two [[panel]] tables");
    for (const TomlTable& c : root.table_array("contrast")) {
        FigureContrast k;
        k.line = c.line();
        if (!c.has("quantity"))
            c.fail("quantity", "missing (expected one of: " +
                                   enum_choices_text<pipeline::LookQuantity>() + ")");
        k.quantity = c.choice("quantity", pipeline::LookQuantity::TipSpread);
        k.larger = panel_index(c, "larger", f.panels);
        k.smaller = panel_index(c, "smaller", f.panels);
        if (k.larger == k.smaller) c.fail("smaller", "larger and smaller name the same panel");
        c.reject_unknown();
        f.contrasts.push_back(k);
    }
    if (f.contrasts.empty())
        throw_input_error(f.file, root.line(),
                          "a figure needs at least one [[contrast]] (the number it is about)");
    root.reject_unknown();
    return f;
}

}  // namespace iamatree::app
