#pragma once
// Leaf palette: the path in Munsell space that the two colour controls drive (paper: hue from
// Extensiveness, value from Weight Effort; "any elliptic path in this space will result in an
// aesthetic change of colour"). See docs/COLOR.md for the file format and the default.
//
//   hue    H = wrap100(hue_start + hue_span * u)                   u = n(Extensiveness)
//   value  V = V_lo + (V_hi - V_lo) * w        (direction "result", brighter for larger Weight)
//          V = V_hi - (V_hi - V_lo) * w        (direction "text", the paper's literal wording)
//   chroma fixed C, or on an ellipsoid centred on the neutral axis (mode "ellipse"):
//          (C cos(θ-θm)/a)^2 + (C sin(θ-θm)/b)^2 + ((V-Vc)/h)^2 = 1,  θ = 2π H / 100
//          i.e. every constant-value slice is an ellipse (semi-axes a, b, major axis at hue θm),
//          every constant-hue slice an ellipse in (chroma, value); h = 0 means no value term.
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "color/munsell_spec.h"
#include "core/enum_names.h"
#include "core/math.h"

namespace iamatree {
class TomlTable;
}

namespace iamatree::color {

enum class ValueDirection { Result, Text };
inline constexpr EnumName<ValueDirection> kValueDirectionNames[] = {
    {ValueDirection::Result, "result"}, {ValueDirection::Text, "text"}};
constexpr std::span<const EnumName<ValueDirection>> enum_names(ValueDirection) {
    return kValueDirectionNames;
}
enum class ChromaMode { Fixed, Ellipse };
inline constexpr EnumName<ChromaMode> kChromaModeNames[] = {{ChromaMode::Fixed, "fixed"},
                                                            {ChromaMode::Ellipse, "ellipse"}};
constexpr std::span<const EnumName<ChromaMode>> enum_names(ChromaMode) { return kChromaModeNames; }

struct LeafPalette {
    std::string name = "autumn-to-spring";
    double hue_start = 5.0;  // Munsell hue100 at u = 0 (5R)
    double hue_span = 40.0;  // hue100 steps from u = 0 to u = 1 (may be negative)
    double value_lo = 3.0;   // Munsell Value range
    double value_hi = 8.0;
    ValueDirection value_direction = ValueDirection::Result;
    ChromaMode chroma_mode = ChromaMode::Fixed;
    double chroma = 8.0;                // Fixed mode
    double ellipse_major = 10.0;        // Ellipse mode: semi-axis a (chroma units) along major_hue
    double ellipse_minor = 6.0;         // semi-axis b (chroma units) across it
    double ellipse_major_hue = 20.0;    // hue100 of the major axis direction θm
    double ellipse_value_center = 5.5;  // Vc
    double ellipse_value_height = 0.0;  // h (Value units); 0 = chroma independent of value
    double chroma_min = 0.0;            // floor for the ellipse chroma

    // Precomputed albedo over the control square: lut_size x lut_size nodes, bilinear inside a
    // cell. Cells where bilinear interpolation is not accurate (a gamut-boundary or renotation
    // grid kink crosses them; checked at build time at the cell centre and edge midpoints) are
    // flagged and computed exactly at lookup. Built by default_leaf_palette / load_leaf_palette /
    // build_leaf_lut; if empty, leaf_albedo always computes exactly (slower, allocation-free).
    int lut_size = 0;
    struct Lut {
        int size = 0;                      // nodes per control (the lut_size it was built with)
        std::vector<Vec3> nodes;           // (lut_size)^2, row j = value control, column i = hue
        std::vector<unsigned char> exact;  // (lut_size - 1)^2 cell flags
    };
    std::shared_ptr<const Lut> lut;
};

LeafPalette default_leaf_palette();                      // = materials/leaves.toml
LeafPalette load_leaf_palette(const std::string& path);  // strict TOML; errors with file:line
// Reads a palette from a TOML table (a palette file's root, or an inline table of a scene).
LeafPalette parse_leaf_palette(const TomlTable& table);
// (Re)builds the lookup table after changing fields by hand.
void build_leaf_lut(LeafPalette& p);

// hue_control = n(Extensiveness), value_control = n(Weight Effort), both clamped to [0, 1].
MunsellColor leaf_munsell(const LeafPalette& p, double hue_control, double value_control);
// Linear Rec.709 (D65) reflectance, gamut-mapped (chroma reduced at constant hue and value),
// each channel in [0, 1]. Cheap: bilinear lookup, no allocation, no file access.
Vec3 leaf_albedo(const LeafPalette& p, double hue_control, double value_control);
// The same without the lookup table (exact conversion + gamut mapping).
Vec3 leaf_albedo_exact(const LeafPalette& p, double hue_control, double value_control);

}  // namespace iamatree::color
