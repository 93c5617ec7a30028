#include "app/plot_cli.h"

#include <charconv>
#include <optional>
#include <utility>

#include "app/split_list.h"
#include "core/error.h"

namespace iamatree::app {
namespace {

std::optional<double> whole_number(const std::string& s) {
    double v = 0.0;
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (ec != std::errc{} || end != s.data() + s.size()) return std::nullopt;
    return v;
}

}  // namespace

descriptors::PlotSize parse_plot_size(const std::string& text) {
    auto bad = [&](const std::string& why) -> descriptors::PlotSize {
        throw_input_error("", 0,
                          "--plot-size '" + text + "': " + why +
                              " (expected WIDTHxHEIGHT with a unit, e.g. 3.5x2in or 9x5cm)");
    };
    const std::size_t x = text.find('x');
    if (x == std::string::npos) return bad("no 'x' between width and height");
    std::string h = text.substr(x + 1);
    double per_in = 0.0;
    for (const auto& [unit, factor] :
         {std::pair<std::string, double>{"in", 1.0}, {"cm", 2.54}, {"mm", 25.4}})
        if (per_in == 0.0 && h.size() > unit.size() &&
            h.compare(h.size() - unit.size(), unit.size(), unit) == 0) {
            per_in = factor;
            h.resize(h.size() - unit.size());
        }
    if (per_in == 0.0) return bad("no unit (in, cm or mm)");
    const auto w = whole_number(text.substr(0, x)), hv = whole_number(h);
    if (!w || !hv) return bad("width and height must be numbers");
    const descriptors::PlotSize s{*w / per_in, *hv / per_in};
    if (!(s.width_in > 0.5 && s.width_in <= 40.0 && s.height_in > 0.5 && s.height_in <= 40.0))
        return bad("each side must be more than 0.5 in and at most 40 in");
    return s;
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
