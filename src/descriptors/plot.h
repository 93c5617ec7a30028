#pragma once
// Figures like the paper's Figures 3–10, drawn by gnuplot (pngcairo + pdfcairo) from a generated
// script reading the descriptor CSVs (docs/DESCRIPTORS.md "--plot"). Views:
//   descriptors: DIR/plots/<descriptor>.{png,pdf}, one per column, every motion overlaid;
//   figure:      DIR/plots/figure.{png,pdf}, the paper's seven descriptors stacked (one panel
//                each, motions overlaid, one legend below).
// The kept script DIR/plots/descriptors.gp names every file relative to itself, so the folder
// can be moved and the script rerun from anywhere (`gnuplot path/to/descriptors.gp`).
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "core/enum_names.h"

namespace iamatree::descriptors {

struct PlotSeries {
    std::string label;     // legend (file stem, or its --labels name)
    std::string csv_path;  // a descriptor CSV (header of descriptor_csv.h)
};

enum class PlotView { Descriptors, Figure, Both };
inline constexpr EnumName<PlotView> kPlotViewNames[] = {
    {PlotView::Descriptors, "descriptors"}, {PlotView::Figure, "figure"}, {PlotView::Both, "both"}};
constexpr std::span<const EnumName<PlotView>> enum_names(PlotView) { return kPlotViewNames; }

// A figure's printed size.
struct PlotSize {
    double width_in = 0.0, height_in = 0.0;
};
struct PlotOptions {
    PlotView view = PlotView::Descriptors;
    std::optional<PlotSize> size;  // none: 3.5x2.2in per descriptor, 3.5in wide figure
    int png_dpi = 200;             // PNG pixels per inch of the printed size
};

// The colour-blind-safe line colours, in order (Okabe & Ito 2008 without its yellow, which is
// too faint on white): "#0072B2", "#D55E00", … Series past the last repeat them dashed.
std::span<const char* const> plot_palette();

// The descriptors of the `figure` view, top to bottom: the paper's Figures 3, 4, 5, 6, 7, 9, 10.
std::span<const char* const> figure_descriptors();

// True if `gnuplot` is on PATH.
bool gnuplot_available();

// The gnuplot script for `series`, writing into `plots_dir` (names relative to it); with
// `temporary` the figures get ".tmp." names. For tests and write_plots.
std::string plot_script(const std::vector<PlotSeries>& series, const std::string& plots_dir,
                        const PlotOptions& options, bool temporary);

// Writes the script and runs gnuplot; the figures appear atomically (rendered to temporary names,
// renamed when gnuplot succeeds and every figure is complete). Throws an input error if gnuplot
// is missing or a figure is incomplete, an internal error if gnuplot fails.
void write_plots(const std::vector<PlotSeries>& series, const std::string& out_dir,
                 const PlotOptions& options = {});

}  // namespace iamatree::descriptors
