// `iamatree compare`: image metrics between two renders, or between the conditions of a scene.
//   compare REFERENCE TEST [--metric …] [--diff out.exr]   -> JSON on stdout
//   compare SCENE --frames RANGE -o DIR [--conditions …]    -> mosaics, metrics.csv, summary.json
// Metrics, formats and exit codes: docs/COMPARE.md.
#include <cctype>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "app/commands.h"
#include "app/compare_metrics.h"
#include "app/compare_scene.h"
#include "core/error.h"
#include "image/flip.h"
#include "image/metrics.h"
#include "image/rgb_image_io.h"

namespace iamatree::app {
namespace {
namespace fs = std::filesystem;

struct CompareOptions {
    std::vector<std::string> inputs;
    std::string metrics = "psnr,ssim,flip,rmse", diff;
    std::optional<double> ppd;
    SceneCompareOptions scene;
};

nlohmann::ordered_json metrics_json(const std::vector<std::pair<Metric, double>>& values) {
    nlohmann::ordered_json j = nlohmann::ordered_json::object();
    for (const auto& [m, v] : values) j[metric_name(m)] = metric_json(v);
    return j;
}

// --diff: |reference - test| of the linear beauty as R, G, B and the display FLIP error map as
// `flip`, one float EXR.
void write_diff(const std::string& path, const CompareInput& ref, const CompareInput& test,
                double ppd) {
    const image::FloatImage abs = image::abs_difference(ref.linear, test.linear);
    const image::FlipResult f = image::flip(ref.display, test.display, ppd);
    image::FloatImage out{abs.width, abs.height, 4, {}};
    out.pixels.reserve(f.error_map.size() * 4);
    for (std::size_t i = 0; i < f.error_map.size(); ++i)
        out.pixels.insert(out.pixels.end(), {abs.pixels[3 * i], abs.pixels[3 * i + 1],
                                             abs.pixels[3 * i + 2], f.error_map[i]});
    image::write_float_exr(path, out, {"R", "G", "B", "flip"});
}

int run_image_compare(const CompareOptions& o, double ppd) {
    const std::vector<Metric> metrics = parse_metric_list(o.metrics, "--metric");
    const CompareInput ref = load_compare_input(o.inputs[0]);
    const CompareInput test = load_compare_input(o.inputs[1]);
    check_same_size(ref, test);
    nlohmann::ordered_json j;
    j["reference"] = ref.path;
    j["test"] = test.path;
    j["width"] = ref.linear.width;
    j["height"] = ref.linear.height;
    j["flip_ppd"] = ppd;
    j["linear"] = metrics_json(compute_metrics(ref, test, metrics, Domain::Linear, ppd));
    j["display"] = metrics_json(compute_metrics(ref, test, metrics, Domain::Display, ppd));
    j["display_source"] = {{"reference", ref.display_source}, {"test", test.display_source}};
    if (!o.diff.empty()) {
        write_diff(o.diff, ref, test, ppd);
        j["diff"] = o.diff;
    }
    std::printf("%s\n", j.dump(2).c_str());
    return 0;
}

bool looks_like_image(const std::string& path) {
    std::string ext = fs::path(path).extension().string();
    for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return ext == ".exr" || ext == ".png" || ext == ".tif" || ext == ".tiff" || ext == ".jpg" ||
           ext == ".jpeg";
}

// Options of one mode given to the other are mistakes, not something to ignore silently.
void check_mode_options(const CompareOptions& o, bool scene_mode) {
    const SceneCompareOptions defaults;
    if (scene_mode && !o.diff.empty())
        throw_input_error("", 0, "--diff applies to image mode only (compare REFERENCE TEST)");
    if (!scene_mode &&
        (!o.scene.frames.empty() || !o.scene.output_dir.empty() ||
         o.scene.conditions != defaults.conditions || o.scene.spp || !o.scene.res.empty()))
        throw_input_error("", 0,
                          "--frames, -o, --conditions, --spp and --res apply to scene mode only "
                          "(compare SCENE ...)");
}

int run_compare(CompareOptions& o) {
    const double ppd = o.ppd ? *o.ppd : image::default_flip_ppd();
    if (o.inputs.size() == 2) {
        check_mode_options(o, false);
        return run_image_compare(o, ppd);
    }
    if (o.inputs.size() != 1 || looks_like_image(o.inputs[0]))
        throw_input_error("", 0,
                          "compare takes two images (REFERENCE TEST) or one scene file (SCENE "
                          "--frames RANGE -o DIR)");
    check_mode_options(o, true);
    o.scene.scene = o.inputs[0];
    o.scene.metrics = o.metrics;
    o.scene.flip_ppd = ppd;
    return run_scene_compare(o.scene);
}

}  // namespace

void add_compare_command(CLI::App& app, int& exit_code) {
    auto o = std::make_shared<CompareOptions>();
    CLI::App* sub = app.add_subcommand(
        "compare",
        "Image metrics (RMSE, PSNR, SSIM, FLIP) between two renders, or render a scene's "
        "conditions and compare them frame by frame");
    sub->add_option("inputs", o->inputs,
                    "REFERENCE TEST (EXR or PNG), or one SCENE file (TOML) for scene mode")
        ->required()
        ->expected(1, 2);
    sub->add_option("--metric", o->metrics, "Metrics, comma-separated: psnr,ssim,flip,rmse (all)");
    sub->add_option("--diff", o->diff,
                    "Image mode: write |REFERENCE-TEST| (R,G,B) and the FLIP map (flip) as EXR");
    sub->add_option("--ppd", o->ppd,
                    "FLIP pixels per degree (default 67.02: 0.7 m from a 0.7 m wide 3840 px "
                    "screen)")
        ->check(CLI::Range(1.0, 1000.0));
    sub->add_option("-f,--frames", o->scene.frames, "Scene mode: frames to render and compare");
    sub->add_option("-o,--output", o->scene.output_dir,
                    "Scene mode: directory for frames, mosaics, metrics.csv, summary.json");
    sub->add_option("--conditions", o->scene.conditions,
                    "Scene mode: raster,path (default); path@seed=N / path@spp=N variants")
        ->capture_default_str();
    sub->add_option("--spp", o->scene.spp, "Scene mode: samples per pixel for every condition")
        ->check(CLI::Range(1, 1 << 20));
    sub->add_option("--res", o->scene.res, "Scene mode: resolution WIDTHxHEIGHT");
    sub->add_option("--camera", o->scene.camera, "Scene mode: camera shot of every condition");
    sub->callback([o, &exit_code] { exit_code = run_compare(*o); });
}

}  // namespace iamatree::app
