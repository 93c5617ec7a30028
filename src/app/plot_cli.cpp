#include "app/plot_cli.h"

#include <utility>

#include "app/print_size.h"
#include "app/split_list.h"
#include "core/error.h"

namespace iamatree::app {

descriptors::PlotSize parse_plot_size(const std::string& text) {
    const PrintSize in = parse_print_inches(text, "--plot-size");
    if (!(in.width_in > 0.5 && in.width_in <= 40.0 && in.height_in > 0.5 && in.height_in <= 40.0))
        throw_input_error(
            "", 0,
            "--plot-size '" + text + "': each side must be more than 0.5 in and at most 40 in");
    return {in.width_in, in.height_in};
}

std::map<std::string, std::string> parse_plot_labels(const std::string& text) {
    std::map<std::string, std::string> out;
    for (const std::string& entry : split_list(text, ',')) {
        const std::size_t eq = entry.find('=');
        if (eq == std::string::npos || eq == 0 || eq + 1 == entry.size())
            throw_input_error(
                "", 0,
                "--labels entry '" + entry + "': expected STEM=LABEL (e.g. happy=Happy,sad=Sad)");
        const std::string stem = entry.substr(0, eq);
        if (!out.emplace(stem, entry.substr(eq + 1)).second)
            throw_input_error("", 0, "--labels: stem '" + stem + "' is given twice");
    }
    return out;
}

}  // namespace iamatree::app
