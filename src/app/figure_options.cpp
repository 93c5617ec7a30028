#include "app/figure_options.h"

#include <cmath>
#include <cstdio>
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

PixelSize parse_print_size(const std::string& text, double dpi) {
    auto bad = [&](const std::string& why) -> PixelSize {
        throw_input_error("", 0,
                          "--size '" + text + "': " + why +
                              " (expected WIDTHxHEIGHT with in, cm or mm, e.g. 3.5inx2in, "
                              "9cmx5cm, 3.5x2in)");
    };
    if (!(dpi > 0.0)) return bad("--dpi must be positive");
    const std::size_t x = text.find('x');
    if (x == std::string::npos) return bad("no 'x' between width and height");
    double w = 0.0, h = 0.0;
    std::string wu, hu;
    if (!split_length(std::string_view(text).substr(0, x), w, wu) ||
        !split_length(std::string_view(text).substr(x + 1), h, hu))
        return bad("not two positive lengths");
    if (hu.empty()) return bad("no unit");
    if (wu.empty()) wu = hu;
    const double pw = std::round(w * inches_per(wu) * dpi),
                 ph = std::round(h * inches_per(hu) * dpi);
    if (pw < 1.0 || ph < 1.0 || pw > 16384.0 || ph > 16384.0)
        return bad("gives " + std::to_string(static_cast<long long>(pw)) + "x" +
                   std::to_string(static_cast<long long>(ph)) +
                   " pixels at that dpi (1 to 16384 each)");
    return {static_cast<int>(pw), static_cast<int>(ph)};
}

std::string crop_define(const std::string& text) {
    std::string out = "[";
    int count = 0;
    std::size_t start = 0;
    while (true) {
        const std::size_t comma = text.find(',', start);
        const std::string part =
            text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
        char* end = nullptr;
        const double v = std::strtod(part.c_str(), &end);
        if (part.empty() || *end != '\0' || !std::isfinite(v))
            throw_input_error(
                "", 0,
                "--crop '" + text + "': expected four fractions x0,x1,y0,y1, e.g. 0.25,0.75,0,0.5");
        out += (count++ ? ", " : "") + toml_number(v);
        if (comma == std::string::npos) break;
        start = comma + 1;
    }
    if (count != 4)
        throw_input_error("", 0,
                          "--crop '" + text + "': expected four fractions x0,x1,y0,y1, got " +
                              std::to_string(count));
    return out + "]";
}

std::string toml_number(double v) {
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.17g", v);
    std::string s = buf;
    if (s.find_first_of(".eEn") == std::string::npos) s += ".0";  // a float, not an integer
    return s;
}

}  // namespace iamatree::app
