#include "app/figure_options.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "app/print_size.h"
#include "core/error.h"

namespace iamatree::app {

PixelSize parse_print_size(const std::string& text, double dpi) {
    if (!(dpi > 0.0)) throw_input_error("", 0, "--size '" + text + "': --dpi must be positive");
    const PrintSize in = parse_print_inches(text, "--size");
    const double pw = std::round(in.width_in * dpi), ph = std::round(in.height_in * dpi);
    if (pw < 1.0 || ph < 1.0 || pw > 16384.0 || ph > 16384.0)
        throw_input_error("", 0,
                          "--size '" + text + "': gives " +
                              std::to_string(static_cast<long long>(pw)) + "x" +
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
