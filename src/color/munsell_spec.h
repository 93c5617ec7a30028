#pragma once
// Munsell notation <-> numbers. Accepted forms (case-insensitive hue letters, spaces optional
// around '/'):
//   "5GY 6/8", "7.5R 4.5/10.2"   hue number (0..10] + hue family, value / chroma
//   "N 5", "N5", "N 5/0"          neutral (chroma 0)
//   "37.5 6/8"                   hue100 form: hue on the 100-step circle, value / chroma
// hue100 convention (as munsell.js): R = (0, 10], YR = (10, 20], ..., RP = (90, 100]; hue100 =
// 10 * family index + hue number, kept as written like munsell.js does (10RP -> 100, 0R -> 0:
// the same hue; every conversion takes hue100 mod 100).
#include <string>
#include <string_view>

namespace iamatree::color {

struct MunsellColor {
    double hue100 = 0.0;  // [0, 100]; no effect on the colour when chroma == 0 (N V has 0)
    double value = 5.0;   // Munsell Value [0, 10]
    double chroma = 0.0;  // >= 0; 0 = neutral grey
};

// Message fragment listing the accepted forms (used by every parse error).
extern const char* const kMunsellFormsHelp;

// Parses a spec; throws an input error "bad Munsell spec '...': expected ..." on anything else
// (value outside [0, 10], negative chroma, hue number outside [0, 10], unknown family).
MunsellColor parse_munsell(std::string_view spec);

// Canonical form: "5GY 6/8", "7.5R 4.5/10.2", "N 5" (chroma 0 with hue100 0; a chroma-0 colour
// with another hue keeps it: "5R 5/0"). Numbers are printed with the shortest
// round-trip representation, so parse_munsell(format_munsell(c)) == c exactly for hue100 in
// (0, 100]. The hue is written with its family and a number in (0, 10] (hue100 0 -> "10RP", as
// munsell.js does, which parses back as 100, the same hue).
std::string format_munsell(const MunsellColor& c);

// A hue alone: "5R", "7.5GY", "10RP" or a hue100 number "37.5" -> hue100 in [0, 100].
double parse_munsell_hue(std::string_view hue);
// Canonical hue text ("5R", "10RP"), the hue part of format_munsell.
std::string format_munsell_hue(double hue100);

// Hue family names in hue100 order: R YR Y GY G BG B PB P RP.
extern const char* const kHueFamilies[10];

}  // namespace iamatree::color
