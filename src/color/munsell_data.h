#pragma once
// The Munsell renotation data as CIE LCHab under illuminant C on the regular grid used by
// munsell.js 1.1.6 (module MRD), embedded into the binary from materials/munsell/*.csv.
//   main: hue40 0..39 (hue100 = 2.5 * hue40), value 0..10, half_chroma 0..25 (chroma 0..50)
//   dark: hue40 0..39, scaled value 0..5 (value = scaled / 5, i.e. 0, 0.2, ..., 1), half_chroma
//   0..25
#include <array>

namespace iamatree::color {

struct LchEntry {
    double cstar = 0.0;  // C*ab
    double hab = 0.0;    // hab in degrees [0, 360)
};

struct RenotationTables {
    static constexpr int kHues = 40;
    static constexpr int kValues = 11;       // main table: values 0..10
    static constexpr int kDarkValues = 6;    // dark table: values 0, 0.2, ..., 1
    static constexpr int kHalfChromas = 26;  // half chroma 0..25

    std::array<std::array<std::array<LchEntry, kHalfChromas>, kValues>, kHues> main{};
    std::array<std::array<std::array<LchEntry, kHalfChromas>, kDarkValues>, kHues> dark{};
    std::array<double, kValues> lstar{};                       // L* of value 0..10
    std::array<double, kDarkValues> lstar_dark{};              // L* of value 0, 0.2, ..., 1
    std::array<std::array<int, kValues>, kHues> max_chroma{};  // largest measured chroma
    std::array<std::array<int, kDarkValues>, kHues> max_chroma_dark{};
};

// Parsed once from the embedded CSV (thread-safe static initialisation); the row count of every
// table is checked, so a truncated data file fails loudly as an internal error.
const RenotationTables& renotation_tables();

}  // namespace iamatree::color
