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

namespace iamatree::app {
namespace {

struct AnalyzeOptions {
    DescriptorCliOptions common;
    std::string out_dir = "output";
    std::string calibration;
    bool plot = false;
    std::optional<descriptors::PlotView> plot_view;  // none: descriptors
    std::string plot_size, labels;
};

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
    const std::vector<std::string> stems = unique_stems(o.common.motions);
    // Fail before any work: a bad calibration or a missing gnuplot should not cost an analysis.
    std::optional<Calibration> cal;
    if (!o.calibration.empty()) cal = load_calibration(o.calibration);
    if (!o.plot && (o.plot_view || !o.plot_size.empty() || !o.labels.empty()))
        throw_input_error("", 0,
                          "--plot-view, --plot-size and --labels apply to --plot (add --plot)");
    PlotOptions plot_options;
    plot_options.view = o.plot_view.value_or(PlotView::Descriptors);
    if (!o.plot_size.empty()) plot_options.size = parse_plot_size(o.plot_size);
    const std::map<std::string, std::string> labels = legend_labels(o, stems);
    if (o.plot && !gnuplot_available())
        throw_input_error("", 0,
                          "--plot needs gnuplot on PATH (Debian package gnuplot-nox); not found");
    std::vector<PlotSeries> series;
    for (std::size_t i = 0; i < o.common.motions.size(); ++i) {
        const std::string& path = o.common.motions[i];
        const DescriptorTable t = load_and_analyze(path, o.common);
        if (cal) check_compatible(*cal, t, o.calibration);
        const fs::path csv = fs::path(o.out_dir) / (stems[i] + ".descriptors.csv");
        const fs::path summary = fs::path(o.out_dir) / (stems[i] + ".summary.json");
        write_descriptor_csv(t, cal ? &*cal : nullptr, csv.string());
        AnalysisOptions used = o.common.analysis;
        used.lowpass = o.common.lowpass_hz > 0.0;
        if (used.lowpass) used.lowpass_hz = o.common.lowpass_hz;
        write_file_atomically(summary, summary_json(t, path, used));
        inform("wrote " + csv.string() + " (" + std::to_string(t.frame_count()) + " frames) and " +
               summary.string());
        const auto label = labels.find(stems[i]);
        series.push_back({label == labels.end() ? stems[i] : label->second, csv.string()});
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
    add_descriptor_cli_options(*sub, o->common);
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
    sub->callback([&exit_code, o] { exit_code = run_analyze(*o); });
}

}  // namespace iamatree::app
