// `iamatree figure FIGURE.toml [-o OUT.png]`: the paper's Figures 11–13 as labelled two-panel
// stills (docs/FIGURES.md). The scene is simulated once (all its trees, so a "scene" calibration
// is the one the animation uses); each panel's frame is the moment `at` of that tree's own demo
// performer (motion/synth/action_time.h), checked to be the motion the tree plays; each panel is
// rendered with only its tree, and the contrasts the figure is about are measured at the panels'
// frames and over the whole animation.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>

#include "app/commands.h"
#include "app/figure_file.h"
#include "app/frame_renderer.h"
#include "app/render_plan.h"
#include "app/version.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "image/film.h"
#include "image/image_output.h"
#include "image/mosaic.h"
#include "image/png_writer.h"
#include "image/rgb_image_io.h"
#include "motion/bvh_writer.h"
#include "motion/synth/emotion_style.h"

namespace iamatree::app {
namespace {
namespace fs = std::filesystem;

struct FigureOptions {
    std::string file, output, res;
    std::optional<int> spp;
    bool measure_only = false;
    std::vector<std::string> defines;
};

struct PanelFrame {
    int tree = 0;  // index in the scene's trees
    double time_s = 0.0;
    int frame = 0;
};

std::string synth_command(const motion::synth::SynthOptions& p) {
    std::ostringstream s;
    s << "iamatree synth --emotion " << motion::synth::emotion_name(p.emotion) << " --seconds "
      << p.seconds << " --seed " << p.seed << " --rate " << p.rate_hz;
    return s.str();
}

int tree_index(const FigureFile& fig, const FigurePanel& panel, const scene::Scene& scene) {
    std::string names;
    for (std::size_t i = 0; i < scene.trees.size(); ++i) {
        if (scene.trees[i].name == panel.tree) return static_cast<int>(i);
        names += (names.empty() ? "" : ", ") + scene.trees[i].name;
    }
    throw_input_error(
        fig.file, panel.line,
        "the scene " + scene.file + " has no tree '" + panel.tree + "' (trees: " + names + ")");
}

// The panel's time is read from its performer's timeline, so the tree must play exactly that
// performance: the motion file must be byte for byte what `iamatree synth` writes for it.
void check_performer(const FigureFile& fig, const FigurePanel& panel, const scene::TreeSpec& tree) {
    const std::string expected =
        motion::format_bvh(motion::synth::synthesize_performance(panel.performer));
    const std::string actual = read_file(tree.motion);
    if (actual != expected)
        throw_input_error(fig.file, panel.line,
                          "tree '" + panel.tree + "' plays " + tree.motion +
                              ", which is not the output of `" + synth_command(panel.performer) +
                              "`, so its scenario timeline is unknown (expected [panel.performer] "
                              "to say how the motion was made)");
}

std::string format_value(double v, pipeline::LookQuantity q) {
    char buf[64];
    const std::string unit = pipeline::look_unit(q);
    std::snprintf(buf, sizeof buf, "%.3g%s%s", v, unit.empty() ? "" : " ", unit.c_str());
    return buf;
}

std::string short_name(pipeline::LookQuantity q) {
    std::string s(enum_name(q));
    for (char& c : s)
        if (c == '_') c = ' ';
    return s;
}

int run_figure(const FigureOptions& o) {
    const FigureFile fig = load_figure_file(o.file);
    RenderOptions ro;
    ro.scene = fig.scene;
    ro.defines = fig.defines;
    ro.defines.insert(ro.defines.end(), o.defines.begin(), o.defines.end());
    ro.spp = o.spp;
    ro.res = o.res;
    ro.frames = "0";            // the panels' frames are chosen below, from the animation's fps
    ro.whole_animation = true;  // the measures read every frame
    ro.progress = ProgressMode::None;
    const RenderPlan plan = plan_render(ro);
    if (!plan.animation) throw_input_error(fig.scene, 0, "the scene has no [[tree]] to show");
    const pipeline::SceneAnimation& anim = *plan.animation;

    std::vector<PanelFrame> frames;
    for (const FigurePanel& panel : fig.panels) {
        PanelFrame pf;
        pf.tree = tree_index(fig, panel, plan.scene);
        check_performer(fig, panel, plan.scene.trees[static_cast<std::size_t>(pf.tree)]);
        pf.time_s =
            motion::synth::action_time(motion::synth::performer_timeline(panel.performer), fig.at);
        pf.frame =
            std::min(static_cast<int>(std::lround(pf.time_s * anim.fps())), anim.frame_count() - 1);
        frames.push_back(pf);
    }

    // The numbers: at each panel's frame, and the share of the animation's frames that agree.
    nlohmann::ordered_json report;
    report["figure"] = fig.file;
    report["title"] = fig.title;
    report["scene"] = fig.scene;
    report["at"] = fig.at_text;
    std::printf("%s: at %s\n", fig.title.c_str(), fig.at_text.c_str());
    std::vector<std::string> labels;
    for (std::size_t i = 0; i < fig.panels.size(); ++i) {
        const PanelFrame& pf = frames[i];
        const sim::TreeState& state = anim.state(pf.frame).trees[static_cast<std::size_t>(pf.tree)];
        nlohmann::ordered_json values = nlohmann::ordered_json::object();
        std::string label = fig.panels[i].label;
        char when[64];
        std::snprintf(when, sizeof when, "  %.2f s", pf.time_s);
        label += when;
        for (const FigureContrast& c : fig.contrasts) {
            const auto v = pipeline::look_value(state, c.quantity);
            values[std::string(enum_name(c.quantity))] =
                v ? nlohmann::ordered_json(*v) : nlohmann::ordered_json();
            label +=
                "  " + short_name(c.quantity) + " " + (v ? format_value(*v, c.quantity) : "n/a");
        }
        labels.push_back(label);
        std::printf("  %s: %s, frame %d (%.3f s), %zu live leaves\n", fig.panels[i].label.c_str(),
                    fig.panels[i].tree.c_str(), pf.frame, pf.time_s, state.leaves.size());
        report["panels"].push_back({{"tree", fig.panels[i].tree},
                                    {"label", fig.panels[i].label},
                                    {"performer", synth_command(fig.panels[i].performer)},
                                    {"time_s", pf.time_s},
                                    {"frame", pf.frame},
                                    {"live_leaves", state.leaves.size()},
                                    {"values", values}});
    }
    for (const FigureContrast& c : fig.contrasts) {
        const PanelFrame &a = frames[static_cast<std::size_t>(c.larger)],
                         &b = frames[static_cast<std::size_t>(c.smaller)];
        const auto va = pipeline::look_value(
            anim.state(a.frame).trees[static_cast<std::size_t>(a.tree)], c.quantity);
        const auto vb = pipeline::look_value(
            anim.state(b.frame).trees[static_cast<std::size_t>(b.tree)], c.quantity);
        const pipeline::ContrastShare share =
            pipeline::contrast_share(anim, a.tree, b.tree, c.quantity);
        const std::string &la = fig.panels[static_cast<std::size_t>(c.larger)].label,
                          &lb = fig.panels[static_cast<std::size_t>(c.smaller)].label;
        const bool holds = va && vb && *va > *vb;
        std::printf(
            "  %s: %s %s, %s %s (%s at the figure's moment); %s > %s in %.1f %% of %d "
            "frames (mean difference %s)\n",
            std::string(enum_name(c.quantity)).c_str(), la.c_str(),
            va ? format_value(*va, c.quantity).c_str() : "n/a", lb.c_str(),
            vb ? format_value(*vb, c.quantity).c_str() : "n/a", holds ? "holds" : "does NOT hold",
            la.c_str(), lb.c_str(), 100.0 * share.fraction, share.frames,
            format_value(share.mean_difference, c.quantity).c_str());
        report["contrasts"].push_back(
            {{"quantity", std::string(enum_name(c.quantity))},
             {"larger", fig.panels[static_cast<std::size_t>(c.larger)].tree},
             {"smaller", fig.panels[static_cast<std::size_t>(c.smaller)].tree},
             {"holds_at_figure", holds},
             {"share_of_frames", share.fraction},
             {"mean_difference", share.mean_difference},
             {"frames_counted", share.frames}});
    }

    const fs::path out = o.output.empty() ? fs::path(fig.output) : fs::absolute(o.output);
    if (out.extension() != ".png")
        throw_input_error("", 0, "-o " + out.string() + ": expected a .png file");
    fs::create_directories(out.parent_path());
    const fs::path json_path = fs::path(out).replace_extension(".json");
    if (!o.measure_only) {
        std::vector<image::MosaicTile> tiles;
        for (std::size_t i = 0; i < fig.panels.size(); ++i) {
            const PanelFrame& pf = frames[i];
            // Only this panel's tree, seen from the figure's camera placed relative to its base.
            scene::Scene one = plan.scene;
            const scene::TreeSpec tree = one.trees[static_cast<std::size_t>(pf.tree)];
            one.trees = {tree};
            one.performers.clear();
            one.camera.position = tree.position + fig.camera_position;
            one.camera.look_at = tree.position + fig.camera_look_at;
            one.camera.fov_deg = fig.camera_fov_deg;
            one.camera.focus_distance = 0.0;
            scene::FrameGeometry all = anim.frame_geometry(pf.frame);
            scene::FrameGeometry g;
            g.frame = pf.frame;
            g.time_s = all.time_s;
            g.trees = {all.trees[static_cast<std::size_t>(pf.tree)]};
            for (scene::LeafGeometry leaf : all.leaves)
                if (leaf.tree == pf.tree) {
                    leaf.tree = 0;
                    g.leaves.push_back(leaf);
                }
            FrameRenderer renderer(one);
            image::Film film;
            renderer.render(g, pf.frame, film, [](double) {});
            const fs::path panel_png =
                fs::path(out).replace_extension("").string() + "." + fig.panels[i].tree + ".png";
            image::write_png(film, panel_png, scene::view_transform(one.render),
                             std::string("iamatree ") + kVersion, one.hash);
            std::printf("Saved: '%s'\n", panel_png.c_str());
            tiles.push_back({image::read_display_rgb(panel_png), labels[i]});
        }
        const image::Rgb8Image mosaic = image::compose_mosaic(tiles);
        image::write_srgb8_image(
            out, mosaic.width, mosaic.height, mosaic.rgb,
            {{"Software", std::string("iamatree figure ") + kVersion}, {"Title", fig.title}});
        std::printf("Saved: '%s'\n", out.c_str());
        report["image"] = out.string();
    }
    write_file_atomically(json_path, report.dump(2) + "\n");
    std::printf("Saved: '%s'\n", json_path.c_str());
    std::fflush(stdout);
    return 0;
}

}  // namespace

void add_figure_command(CLI::App& app, int& exit_code) {
    auto o = std::make_shared<FigureOptions>();
    CLI::App* sub = app.add_subcommand(
        "figure",
        "The paper's Figures 11-13: a labelled two-panel still at a moment of the performers' "
        "scenario, with the numbers of its contrast (scenes/figure11.toml ...)");
    sub->add_option("figure", o->file, "Figure file (TOML, docs/FIGURES.md)")
        ->required()
        ->check(CLI::ExistingFile);
    sub->add_option("-o,--output", o->output,
                    "The two-panel PNG (default: the file's `output`); the panels and the JSON "
                    "of numbers go beside it");
    sub->add_option("--spp", o->spp, "Samples per pixel (overrides render.spp)")
        ->check(CLI::Range(1, 1 << 20));
    sub->add_option("--res", o->res, "Resolution of each panel WIDTHxHEIGHT");
    sub->add_option("-D,--define", o->defines, "Scene override key=value (as render -D)");
    sub->add_flag("--measure-only", o->measure_only,
                  "Only the numbers (JSON and stdout): no rendering");
    sub->callback([&exit_code, o] { exit_code = run_figure(*o); });
}

}  // namespace iamatree::app
