// `iamatree analyze MOTION... [-o DIR] [--calibration FILE] [--plot] ...`: per motion
// DIR/<stem>.descriptors.csv (+ n_* columns with a calibration) and DIR/<stem>.summary.json;
// --plot adds DIR/plots/<descriptor>.{png,pdf} with every motion overlaid (gnuplot), or the
// stacked figure.{png,pdf} (--plot-view figure), sized by --plot-size, legends from --labels.
#include <algorithm>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>

#include "app/cli_choice.h"
#include "app/commands.h"
#include "app/descriptor_cli.h"
#include "app/plot_cli.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "core/log.h"
#include "core/strings.h"
#include "descriptors/calibration.h"
#include "descriptors/descriptor_csv.h"
#include "descriptors/plot.h"
#include "descriptors/summary.h"
#include "pipeline/motion_options.h"
#include "scene/scene.h"

namespace iamatree::app {
namespace {

struct AnalyzeOptions {
    DescriptorCliOptions common;
    std::string out_dir = "output";
    std::string calibration;
    std::string scene;  // --scene: the scene's trees, each with its own options
    bool plot = false;
    std::optional<descriptors::PlotView> plot_view;  // none: descriptors
    std::string plot_size, labels;
};

// What to analyse: the motion files with the flags, or a scene's trees with their options (the
// same table: scene/motion_option_table.h), each output named by the tree.
struct Input {
    std::string motion, stem;
    pipeline::MotionOptions options;
};

std::vector<Input> inputs_of(const AnalyzeOptions& o) {
    std::vector<Input> in;
    if (o.scene.empty()) {
        if (o.common.motions.empty())
            throw_input_error("", 0, "no motion files given (or --scene SCENE for its trees)");
        const std::vector<std::string> stems = unique_stems(o.common.motions);
        for (std::size_t i = 0; i < stems.size(); ++i)
            in.push_back({o.common.motions[i], stems[i], o.common});
        return in;
    }
    if (!o.common.motions.empty())
        throw_input_error("", 0, "give motion files or --scene, not both");
    const scene::Scene s = scene::load_scene(o.scene);
    if (s.trees.empty()) throw_input_error(s.file, 0, "no [[tree]] table to analyse");
    for (const scene::TreeSpec& t : s.trees) {
        for (const Input& seen : in)
            if (seen.stem == t.name)
                throw_input_error(s.file, t.source_line,
                                  "two trees are named '" + t.name + "'; outputs would collide");
        pipeline::MotionOptions options = pipeline::motion_options(t.options);
        options.analysis.rate_hz = o.common.analysis.rate_hz;
        in.push_back({t.motion, t.name, options});
    }
    return in;
}

// --labels, checked against the inputs' stems before any work.
std::map<std::string, std::string> legend_labels(const AnalyzeOptions& o,
                                                 const std::vector<std::string>& stems) {
    if (o.labels.empty()) return {};
    std::map<std::string, std::string> labels = parse_plot_labels(o.labels);
    for (const auto& [stem, label] : labels)
        if (std::find(stems.begin(), stems.end(), stem) == stems.end())
            throw_input_error("", 0,
                              "--labels: '" + stem + "' is not the file stem of an input (stems: " +
                                  join(stems) + ")");
    return labels;
}

int run_analyze(const AnalyzeOptions& o) {
    namespace fs = std::filesystem;
    using namespace descriptors;
    const std::vector<Input> inputs = inputs_of(o);
    // Fail before any work: a bad calibration or a missing gnuplot should not cost an analysis.
    std::optional<Calibration> cal;
    if (!o.calibration.empty()) cal = load_calibration(o.calibration);
    if (!o.plot && (o.plot_view || !o.plot_size.empty() || !o.labels.empty()))
        throw_input_error("", 0,
                          "--plot-view, --plot-size and --labels apply to --plot (add --plot)");
    PlotOptions plot_options;
    plot_options.view = o.plot_view.value_or(PlotView::Descriptors);
    if (!o.plot_size.empty()) plot_options.size = parse_plot_size(o.plot_size);
    std::vector<std::string> stems;
    for (const Input& input : inputs) stems.push_back(input.stem);
    const std::map<std::string, std::string> labels = legend_labels(o, stems);
    if (o.plot && !gnuplot_available())
        throw_input_error("", 0,
                          "--plot needs gnuplot on PATH (Debian package gnuplot-nox); not found");
    std::vector<PlotSeries> series;
    for (const Input& input : inputs) {
        const std::string& path = input.motion;
        const DescriptorTable t = pipeline::load_and_analyze(path, input.options);
        if (cal) {
            check_compatible(*cal, t, o.calibration);
            pipeline::check_calibration_options(*cal, o.calibration, input.options, "", 0, path);
        }
        const fs::path csv = fs::path(o.out_dir) / (input.stem + ".descriptors.csv");
        const fs::path summary = fs::path(o.out_dir) / (input.stem + ".summary.json");
        write_descriptor_csv(t, cal ? &*cal : nullptr, csv.string());
        write_file_atomically(summary, summary_json(t, path, input.options.analysis_used()));
        inform("wrote " + csv.string() + " (" + std::to_string(t.frame_count()) + " frames) and " +
               summary.string());
        const auto label = labels.find(input.stem);
        series.push_back({label == labels.end() ? input.stem : label->second, csv.string()});
    }
    if (o.plot) {
        write_plots(series, o.out_dir, plot_options);
        const PlotView v = plot_options.view;
        const std::string what = v == PlotView::Figure        ? "figure"
                                 : v == PlotView::Descriptors ? "<descriptor>"
                                                              : "{<descriptor>,figure}";
        inform("wrote " + (fs::path(o.out_dir) / "plots").string() + "/" + what + ".{png,pdf}");
    }
    return 0;
}

}  // namespace

void add_analyze_command(CLI::App& app, int& exit_code) {
    auto o = std::make_shared<AnalyzeOptions>();
    auto* sub = app.add_subcommand(
        "analyze",
        "Expressive descriptors of motions: per-frame CSV at 200 Hz, JSON summary, optional plots");
    add_descriptor_cli_options(*sub, o->common, /*motions_required=*/false);
    sub->add_option("--scene", o->scene,
                    "Analyse a scene's trees instead, each with its own load and analysis options "
                    "(outputs named by the tree)")
        ->check(CLI::ExistingFile);
    sub->add_option("-o,--output", o->out_dir, "Output directory (default output/)");
    sub->add_option(
           "--calibration", o->calibration,
           "Calibration JSON from `iamatree calibrate`: adds normalised n_* columns in [0, 1]")
        ->check(CLI::ExistingFile);
    sub->add_flag("--plot", o->plot,
                  "Also draw one figure per descriptor with every motion overlaid (gnuplot)");
    add_choice_option(*sub, "--plot-view", o->plot_view,
                      "descriptors: one figure per column; figure: the paper's seven descriptors "
                      "stacked in one figure; both (default descriptors)");
    sub->add_option("--plot-size", o->plot_size,
                    "Printed size of each figure, WIDTHxHEIGHT with a unit: 3.5x2in, 9x5cm "
                    "(default 3.5x2.2in; figure view 3.5x7.9in)");
    sub->add_option("--labels", o->labels,
                    "Legend names for the inputs' file stems: happy=Happy,sad=Sad (default the "
                    "stems)");
    sub->callback([&exit_code, o, sub] {
        if (const std::string flag = given_motion_option(*sub); !o->scene.empty() && !flag.empty())
            throw_input_error("", 0,
                              flag +
                                  " with --scene: a scene's trees carry their own options "
                                  "(the [[tree]] keys of docs/SCENES.md \"Loading and "
                                  "analysis\"); set them there");
        exit_code = run_analyze(*o);
    });
}

}  // namespace iamatree::app
