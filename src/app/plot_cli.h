#pragma once
// The values of `analyze --plot-size` and `--labels` (docs/DESCRIPTORS.md "--plot").
#include <map>
#include <string>

#include "descriptors/plot.h"

namespace iamatree::app {

// "3.5x2in", "9x5cm", "90x50mm" (a unit is required; each side more than 0.5 in, at most 40 in).
// Throws an input error quoting the option and the text.
descriptors::PlotSize parse_plot_size(const std::string& text);

// "happy=Happy,sad=Sad" -> {happy: Happy, sad: Sad}. Throws an input error for an entry without
// '=', an empty side, or a stem given twice.
std::map<std::string, std::string> parse_plot_labels(const std::string& text);

}  // namespace iamatree::app
