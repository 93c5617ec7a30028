#pragma once
// Figures like the paper's Figures 3–10: per descriptor, every motion overlaid over time, drawn
// by gnuplot (pngcairo + pdfcairo) from a generated script reading the descriptor CSVs.
// Output: DIR/plots/<descriptor>.png and .pdf, the script DIR/plots/descriptors.gp.
#include <string>
#include <vector>

namespace iamatree::descriptors {

struct PlotSeries {
    std::string label;     // legend (file stem)
    std::string csv_path;  // a descriptor CSV (header of descriptor_csv.h)
};

// Unit label of a descriptor column ("m", "m³", "1/m", "m/s³", ...).
std::string descriptor_unit(const std::string& name);

// True if `gnuplot` is on PATH.
bool gnuplot_available();

// Writes the script and runs gnuplot; the figures appear atomically (rendered to temporary names,
// renamed when gnuplot succeeds). Throws an input error if gnuplot is missing, an internal error
// if it fails.
void write_plots(const std::vector<PlotSeries>& series, const std::string& out_dir);

}  // namespace iamatree::descriptors
