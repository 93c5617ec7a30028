#pragma once
// A printed size on the command line (render --size, analyze --plot-size): one parser, so both
// options take the same forms and say the same things about a bad one.
#include <string>

namespace iamatree::app {

struct PrintSize {
    double width_in = 0.0, height_in = 0.0;
};

// "3.5inx2in", "9cmx5cm", "90mmx50mm"; a unit on the last number alone applies to both
// ("3.5x2in"). Input error naming `option` and `text` otherwise: "no 'x' between width and
// height", "not two positive lengths", "no unit".
PrintSize parse_print_inches(const std::string& text, const std::string& option);

}  // namespace iamatree::app
