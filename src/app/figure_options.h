#pragma once
// `render`'s figure options as scene overrides (docs/CLI.md): --size (a print size, with --dpi)
// and --crop (a crop window), parsed here so the messages name the option.
#include <string>

namespace iamatree::app {

struct PixelSize {
    int width = 0, height = 0;
};

// "3.5inx2in", "9cmx5cm", "90mmx50mm" (a unit on the last number alone applies to both: "3.5x2in")
// at `dpi` pixels per inch -> pixels, rounded to the nearest; each side 1 to 16384. Input error
// naming --size otherwise.
PixelSize parse_print_size(const std::string& text, double dpi);

// "x0,x1,y0,y1" (fractions, as pbrt's --cropwindow) -> the TOML array "[x0, x1, y0, y1]" for
// render.crop (which checks the ranges). Input error naming --crop if it is not four numbers.
std::string crop_define(const std::string& text);

// A double as TOML text that reads back to the same value ("300.0", "2.5").
std::string toml_number(double v);

}  // namespace iamatree::app
