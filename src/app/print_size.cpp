#include "app/print_size.h"

#include <cmath>
#include <cstdlib>
#include <string_view>

#include "core/error.h"

namespace iamatree::app {
namespace {

// Inches per unit, or 0 for an unknown one.
double inches_per(std::string_view unit) {
    if (unit == "in") return 1.0;
    if (unit == "cm") return 1.0 / 2.54;
    if (unit == "mm") return 1.0 / 25.4;
    return 0.0;
}

// "3.5in" -> 3.5 and "in"; the unit may be empty.
bool split_length(std::string_view s, double& value, std::string& unit) {
    const std::string text(s);
    char* end = nullptr;
    value = std::strtod(text.c_str(), &end);
    if (end == text.c_str() || !(value > 0.0) || !std::isfinite(value)) return false;
    unit = end;
    return unit.empty() || inches_per(unit) > 0.0;
}

}  // namespace

PrintSize parse_print_inches(const std::string& text, const std::string& option) {
    auto bad = [&](const std::string& why) -> PrintSize {
        throw_input_error("", 0,
                          option + " '" + text + "': " + why +
                              " (expected WIDTHxHEIGHT with in, cm or mm, e.g. 3.5inx2in, "
                              "9cmx5cm, 3.5x2in)");
    };
    const std::size_t x = text.find('x');
    if (x == std::string::npos) return bad("no 'x' between width and height");
    double w = 0.0, h = 0.0;
    std::string wu, hu;
    if (!split_length(std::string_view(text).substr(0, x), w, wu) ||
        !split_length(std::string_view(text).substr(x + 1), h, hu))
        return bad("not two positive lengths");
    if (hu.empty()) return bad("no unit");
    if (wu.empty()) wu = hu;
    return {w * inches_per(wu), h * inches_per(hu)};
}

}  // namespace iamatree::app
