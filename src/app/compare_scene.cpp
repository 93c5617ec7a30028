#include "app/compare_scene.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "app/compare_conditions.h"
#include "app/compare_metrics.h"
#include "app/subprocess.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "core/log.h"
#include "image/image_output.h"
#include "image/mosaic.h"
#include "image/rgb_image_io.h"
#include "scene/frame_range.h"
#include "scene/output_pattern.h"
#include "scene/scene.h"

namespace iamatree::app {
namespace fs = std::filesystem;

namespace {

// DIR/<label>/<stem>.####.exr: one directory per condition, the scene's name per frame.
std::string frame_pattern(const fs::path& dir, const Condition& c, const std::string& stem) {
    return (dir / c.label / (stem + ".####.exr")).string();
}

// `iamatree render` of one condition; frames already there with the same scene hash, spp and
// size are skipped by render itself (--skip-existing).
void render_condition(const SceneCompareOptions& o, const Condition& c, const std::string& pattern,
                      bool renderer_option) {
    std::vector<std::string> args;
    if (log_level() == LogLevel::Quiet) args.push_back("--quiet");  // global options first
    args.insert(args.end(), {"render", o.scene, "--frames", o.frames, "-o", pattern,
                             "--skip-existing", "--progress", "none"});
    if (renderer_option) args.insert(args.end(), {"--renderer", c.renderer});
    const std::optional<int> spp = c.spp ? c.spp : o.spp;
    if (spp) args.insert(args.end(), {"--spp", std::to_string(*spp)});
    if (c.seed) args.insert(args.end(), {"--seed", std::to_string(*c.seed)});
    if (!o.res.empty()) args.insert(args.end(), {"--res", o.res});
    if (!o.camera.empty()) args.insert(args.end(), {"--camera", o.camera});
    if (!c.subjects.empty()) args.insert(args.end(), {"-D", "render.subjects=" + c.subjects});
    inform("compare: rendering condition '" + c.label + "' (frames " + o.frames + ")");
    std::fflush(stdout);
    const ChildResult r = run_self(args, false);
    if (r.exit_code == 0) return;
    const std::string why = r.exit_code >= 0 ? "exited with " + std::to_string(r.exit_code)
                                             : "was killed by signal " + std::to_string(r.signal);
    const std::string message = "rendering condition '" + c.label + "' failed (iamatree render " +
                                why + "; its message is above)";
    if (r.exit_code == 2) throw_input_error(SourceLoc{o.scene}, message);
    throw_internal_error(message);
}

// A frame in DIR/LABEL/ must come from the condition's renderer (EXR attribute `renderer`,
// written by renderers that have one), so a stray file is never compared as the wrong condition.
void check_renderer(const std::string& exr, const Condition& c) {
    const std::string renderer = image::image_string_attribute(exr, "renderer");
    if (!renderer.empty() && renderer != c.renderer)
        throw_input_error(SourceLoc{exr}, "rendered by '" + renderer + "' but condition '" +
                                              c.label + "' expects '" + c.renderer +
                                              "' (remove the file to re-render it)");
}

// Running mean/min/max of one metric column.
struct Stats {
    double sum = 0.0, min = std::numeric_limits<double>::infinity(),
           max = -std::numeric_limits<double>::infinity();
    int count = 0;
    void add(double v) {
        sum += v;
        min = std::min(min, v);
        max = std::max(max, v);
        ++count;
    }
    nlohmann::ordered_json json() const {
        return {{"mean", metric_json(count ? sum / count : 0.0)},
                {"min", metric_json(min)},
                {"max", metric_json(max)}};
    }
};

}  // namespace

int run_scene_compare(const SceneCompareOptions& o) {
    if (o.frames.empty())
        throw_input_error("", 0, "compare SCENE needs --frames (e.g. --frames 1-120)");
    if (o.output_dir.empty())
        throw_input_error("", 0, "compare SCENE needs -o DIR (where frames and results go)");
    std::error_code ec;
    if (!fs::is_regular_file(o.scene, ec))
        throw_input_error(SourceLoc{o.scene}, "no such scene file");
    const std::vector<int> frames = scene::parse_frame_range(o.frames, "--frames");
    const std::vector<Metric> metrics = parse_metric_list(o.metrics, "--metric");
    const bool renderer_option = render_has_renderer_option();
    const std::vector<Condition> conditions = parse_conditions(o.conditions, renderer_option);
    const std::size_t ref = reference_condition(conditions);
    // A scene the character condition cannot draw (no [[performer]]) is refused before any
    // condition is rendered.
    for (const Condition& c : conditions)
        if (!c.subjects.empty()) scene::load_scene(o.scene, {"render.subjects=" + c.subjects});
    const fs::path dir = fs::absolute(o.output_dir);
    const std::string stem = fs::path(o.scene).stem().string();

    std::vector<std::string> patterns;
    for (const Condition& c : conditions) {
        patterns.push_back(frame_pattern(dir, c, stem));
        render_condition(o, c, patterns.back(), renderer_option);
    }

    // CSV: one row per frame and compared condition; columns per metric, linear then display.
    std::ostringstream csv;
    csv << "frame,condition,reference";
    for (Metric m : metrics)
        csv << ',' << metric_name(m) << "_linear," << metric_name(m) << "_display";
    csv << '\n';
    // stats[condition][column]
    std::vector<std::map<std::string, Stats>> stats(conditions.size());
    nlohmann::ordered_json mosaics = nlohmann::ordered_json::array();

    const std::string mosaic_pattern = (dir / "mosaic" / (stem + ".####.png")).string();
    for (int f : frames) {
        std::vector<CompareInput> inputs;
        std::vector<image::MosaicTile> tiles;
        for (std::size_t i = 0; i < conditions.size(); ++i) {
            inputs.push_back(load_compare_input(scene::expand_output_pattern(patterns[i], f)));
            check_renderer(inputs.back().path, conditions[i]);
            if (i > 0) check_same_size(inputs.front(), inputs.back());
            tiles.push_back(
                {inputs.back().display, conditions[i].label + "  frame " + std::to_string(f)});
        }
        const image::Rgb8Image mosaic = image::compose_mosaic(tiles);
        const std::string mosaic_path = scene::expand_output_pattern(mosaic_pattern, f);
        image::write_srgb8_image(mosaic_path, mosaic.width, mosaic.height, mosaic.rgb,
                                 {{"Software", "iamatree compare"}});
        mosaics.push_back(mosaic_path);

        for (std::size_t i = 0; i < conditions.size(); ++i) {
            if (i == ref || !conditions[i].compared) continue;
            const auto lin =
                compute_metrics(inputs[ref], inputs[i], metrics, Domain::Linear, o.flip_ppd);
            const auto disp =
                compute_metrics(inputs[ref], inputs[i], metrics, Domain::Display, o.flip_ppd);
            csv << f << ',' << conditions[i].label << ',' << conditions[ref].label;
            for (std::size_t k = 0; k < metrics.size(); ++k) {
                csv << ',' << metric_text(lin[k].second) << ',' << metric_text(disp[k].second);
                stats[i][std::string(metric_name(metrics[k])) + "_linear"].add(lin[k].second);
                stats[i][std::string(metric_name(metrics[k])) + "_display"].add(disp[k].second);
            }
            csv << '\n';
        }
        std::printf("Saved: '%s'\n", mosaic_path.c_str());
    }

    const fs::path csv_path = dir / "metrics.csv", summary_path = dir / "summary.json";
    write_file_atomically(csv_path, csv.str());

    nlohmann::ordered_json summary;
    summary["scene"] = o.scene;
    summary["frames"] = scene::format_frame_range(frames);
    summary["frame_count"] = frames.size();
    nlohmann::ordered_json conds = nlohmann::ordered_json::array();
    for (std::size_t i = 0; i < conditions.size(); ++i)
        conds.push_back(
            {{"label", conditions[i].label},
             {"renderer", conditions[i].renderer},
             {"subjects", conditions[i].subjects.empty() ? "all" : conditions[i].subjects},
             {"compared", conditions[i].compared},
             {"frames", patterns[i]}});
    summary["conditions"] = conds;
    summary["reference"] = conditions[ref].label;
    summary["flip_ppd"] = o.flip_ppd;
    nlohmann::ordered_json comparisons = nlohmann::ordered_json::array();
    for (std::size_t i = 0; i < conditions.size(); ++i) {
        if (i == ref || !conditions[i].compared) continue;
        nlohmann::ordered_json m;
        for (Metric metric : metrics)
            for (const char* domain : {"_linear", "_display"}) {
                const std::string column = std::string(metric_name(metric)) + domain;
                m[column] = stats[i][column].json();
            }
        comparisons.push_back({{"condition", conditions[i].label},
                               {"reference", conditions[ref].label},
                               {"metrics", m}});
    }
    summary["comparisons"] = comparisons;
    summary["csv"] = csv_path.string();
    summary["mosaics"] = mosaics;
    write_file_atomically(summary_path, summary.dump(2) + "\n");
    std::printf("Saved: '%s'\nSaved: '%s'\n", csv_path.c_str(), summary_path.c_str());
    std::fflush(stdout);
    return 0;
}

}  // namespace iamatree::app
