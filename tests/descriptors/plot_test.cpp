// The gnuplot script of analyze --plot: labels with units from one table, relative paths, the
// colour-blind-safe palette, legends outside the data, the stacked `figure` view.
#include "descriptors/plot.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "descriptors/descriptor_labels.h"
#include "descriptors/descriptor_table.h"

namespace iamatree::descriptors {
namespace {
namespace fs = std::filesystem;

std::size_t count(const std::string& text, const std::string& what) {
    std::size_t n = 0;
    for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
    return n;
}

TEST(DescriptorLabels, EveryColumnHasTitleAndUnitInOrder) {
    const auto& names = descriptor_names();
    const auto labels = descriptor_labels();
    ASSERT_EQ(labels.size(), names.size());
    for (std::size_t i = 0; i < names.size(); ++i) {
        EXPECT_EQ(labels[i].column, names[i]);
        EXPECT_FALSE(labels[i].title.empty());
        EXPECT_FALSE(labels[i].unit.empty());
    }
    EXPECT_EQ(descriptor_axis_label("com_offset_y"), "CoM offset y [m]");
    EXPECT_EQ(descriptor_axis_label("weight_effort"), "Weight Effort [m²/s²]");
    EXPECT_EQ(descriptor_axis_label("bounding_volume"), "Bounding Volume [m³]");
    EXPECT_THROW(descriptor_label("no_such_column"), Error);
}

TEST(PlotScript, RelativePathsPaletteAndLegendBelow) {
    const fs::path dir = fs::temp_directory_path() / "iat_plot_script" / "plots";
    const std::vector<PlotSeries> series = {
        {"Happy", (dir.parent_path() / "happy.descriptors.csv").string()},
        {"Sad", (dir.parent_path() / "sad.descriptors.csv").string()}};
    const std::string gp = plot_script(series, dir.string(), {}, false);
    // Every file relative to the script, which changes to its own directory first.
    EXPECT_NE(gp.find("cd script_dir"), std::string::npos);
    EXPECT_NE(gp.find("'../happy.descriptors.csv'"), std::string::npos);
    EXPECT_EQ(gp.find(dir.string()), std::string::npos) << "absolute path in the script";
    EXPECT_NE(gp.find("set output 'flow_effort.pdf'"), std::string::npos);
    // Labels from the table, legend titles from the series.
    EXPECT_NE(gp.find("set ylabel 'Flow Effort [m/s³]'"), std::string::npos);
    EXPECT_NE(gp.find("set xlabel 'Time [s]'"), std::string::npos);
    EXPECT_NE(gp.find("title 'Happy'"), std::string::npos);
    EXPECT_NE(gp.find("set key outside below"), std::string::npos);
    // Okabe-Ito without the faint yellow; default size 3.5 x 2.2 in.
    EXPECT_NE(gp.find("#0072B2"), std::string::npos);
    EXPECT_EQ(gp.find("#F0E442"), std::string::npos);
    for (const char* c : plot_palette()) EXPECT_NE(std::string(c), "#F0E442");
    EXPECT_NE(gp.find("pdfcairo enhanced size 3.5in,2.2in"), std::string::npos);
    EXPECT_NE(gp.find("pngcairo enhanced size 700,440"), std::string::npos);  // 200 dpi
    EXPECT_EQ(count(gp, "\nset output "), 2 * descriptor_names().size());
    // Temporary names for the run.
    const std::string tmp = plot_script(series, dir.string(), {}, true);
    EXPECT_NE(tmp.find("set output 'flow_effort.tmp.png'"), std::string::npos);
}

TEST(PlotScript, FigureViewStacksThePapersDescriptors) {
    const fs::path dir = fs::temp_directory_path() / "iat_plot_fig" / "plots";
    PlotOptions o;
    o.view = PlotView::Figure;
    o.size = PlotSize{7.0, 9.0};
    const std::string gp = plot_script(
        {{"a", (dir / "a.csv").string()}, {"b", (dir / "b.csv").string()}}, dir.string(), o, false);
    EXPECT_EQ(count(gp, "\nset output "), 2u);  // figure.png, figure.pdf
    EXPECT_NE(gp.find("set output 'figure.pdf'"), std::string::npos);
    EXPECT_NE(gp.find("set multiplot layout 7,1"), std::string::npos);
    EXPECT_NE(gp.find("pdfcairo enhanced size 7in,9in"), std::string::npos);
    ASSERT_EQ(figure_descriptors().size(), 7u);
    for (const char* d : figure_descriptors())
        EXPECT_NE(gp.find(descriptor_axis_label(d)), std::string::npos) << d;
    // One legend (on the last panel), per figure terminal.
    EXPECT_EQ(count(gp, "set key at screen"), 2u);
    o.view = PlotView::Both;
    EXPECT_EQ(count(plot_script({{"a", "a.csv"}}, dir.string(), o, false), "\nset output "),
              2 * (descriptor_names().size() + 1));
}

}  // namespace
}  // namespace iamatree::descriptors
