#include "color/leaf_palette.h"

#include <algorithm>
#include <cmath>

#include "color/gamut.h"
#include "core/error.h"
#include "core/toml_reader.h"

namespace iamatree::color {
namespace {

// Lookup table: 65 x 65 nodes over the control square. A cell whose bilinear interpolation is off
// by more than kLutTolerance at its centre or an edge midpoint is evaluated exactly instead (the
// albedo has kinks where the gamut mapping engages and along the renotation grid lines).
// tests/color/leaf_palette_test.cpp asserts < 1e-3 against the exact conversion.
constexpr int kDefaultLutSize = 65;
constexpr double kLutTolerance = 3e-4;

double control01(double x) {
    if (!(x >= 0.0)) return 0.0;  // also NaN -> 0
    return x > 1.0 ? 1.0 : x;
}

double wrap100(double h) {
    double r = std::fmod(h, 100.0);
    if (r < 0) r += 100.0;
    return r >= 100.0 ? 0.0 : r;
}

// Chroma on the ellipsoid of the palette at hue100 h and value v (see leaf_palette.h).
double ellipse_chroma(const LeafPalette& p, double h, double v) {
    const double d = 2.0 * kPi * (h - p.ellipse_major_hue) / 100.0;
    const double a = p.ellipse_major, b = p.ellipse_minor;
    // Polar form of an origin-centred ellipse: r(φ) = a b / sqrt((b cos φ)^2 + (a sin φ)^2).
    const double bc = b * std::cos(d), as = a * std::sin(d);
    const double denom = std::sqrt(bc * bc + as * as);
    double c = denom > 0.0 ? a * b / denom : 0.0;
    if (p.ellipse_value_height > 0.0) {
        const double z = (v - p.ellipse_value_center) / p.ellipse_value_height;
        c *= std::sqrt(std::max(0.0, 1.0 - z * z));
    }
    return std::max(c, p.chroma_min);
}

// A hue given as a Munsell hue string ("5R") or a hue100 number.
double read_hue(const TomlTable& t, const std::string& key, double default_value) {
    if (!t.has(key)) return default_value;
    const toml::node* n = t.raw().get(key);
    if (n->is_string()) {
        const std::string s = t.string(key, "");
        try {
            return parse_munsell_hue(s);
        } catch (const Error& e) {
            t.fail(key, e.message());
        }
    }
    return t.number(key, default_value, 0.0, 100.0);
}

}  // namespace

MunsellColor leaf_munsell(const LeafPalette& p, double hue_control, double value_control) {
    const double u = control01(hue_control), w = control01(value_control);
    MunsellColor m;
    m.hue100 = wrap100(p.hue_start + p.hue_span * u);
    m.value = p.value_direction == ValueDirection::Result
                  ? p.value_lo + (p.value_hi - p.value_lo) * w
                  : p.value_hi - (p.value_hi - p.value_lo) * w;
    m.chroma = p.chroma_mode == ChromaMode::Fixed ? p.chroma : ellipse_chroma(p, m.hue100, m.value);
    return m;
}

Vec3 leaf_albedo_exact(const LeafPalette& p, double hue_control, double value_control) {
    const MunsellColor m = leaf_munsell(p, hue_control, value_control);
    return map_to_gamut(m.hue100, m.value, m.chroma).linear;
}

Vec3 leaf_albedo(const LeafPalette& p, double hue_control, double value_control) {
    if (!p.lut || p.lut->size < 2) return leaf_albedo_exact(p, hue_control, value_control);
    // Bilinear interpolation over the node grid: node (i, j) holds the exact albedo at
    // (u, w) = (i, j) / (n - 1). Corners lie in [0, 1]^3, so the blend does too.
    const int n = p.lut->size;
    const double x = control01(hue_control) * (n - 1), y = control01(value_control) * (n - 1);
    const int i = std::min(static_cast<int>(x), n - 2), j = std::min(static_cast<int>(y), n - 2);
    if (p.lut->exact[static_cast<std::size_t>(j) * (n - 1) + i])
        return leaf_albedo_exact(p, hue_control, value_control);
    const double fx = x - i, fy = y - j;
    const std::vector<Vec3>& t = p.lut->nodes;
    const Vec3& a = t[static_cast<std::size_t>(j) * n + i];
    const Vec3& b = t[static_cast<std::size_t>(j) * n + i + 1];
    const Vec3& c = t[static_cast<std::size_t>(j + 1) * n + i];
    const Vec3& d = t[static_cast<std::size_t>(j + 1) * n + i + 1];
    return (a * (1.0 - fx) + b * fx) * (1.0 - fy) + (c * (1.0 - fx) + d * fx) * fy;
}

void build_leaf_lut(LeafPalette& p) {
    const int n = p.lut_size >= 2 ? p.lut_size : kDefaultLutSize;
    auto lut = std::make_shared<LeafPalette::Lut>();
    lut->size = n;
    lut->nodes.resize(static_cast<std::size_t>(n) * n);
    lut->exact.assign(static_cast<std::size_t>(n - 1) * (n - 1), 0);
    const double step = 1.0 / (n - 1);
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i)
            lut->nodes[static_cast<std::size_t>(j) * n + i] =
                leaf_albedo_exact(p, i * step, j * step);
    auto max_diff = [](const Vec3& a, const Vec3& b) {
        const Vec3 d = glm::abs(a - b);
        return std::max({d.x, d.y, d.z});
    };
    // Horizontal and vertical edge midpoints are shared by neighbouring cells: evaluate each once.
    std::vector<double> h_err(static_cast<std::size_t>(n) * (n - 1)), v_err(h_err.size());
    for (int j = 0; j < n; ++j)
        for (int i = 0; i + 1 < n; ++i) {
            const Vec3 mid = leaf_albedo_exact(p, (i + 0.5) * step, j * step);
            const Vec3 lin = 0.5 * (lut->nodes[j * n + i] + lut->nodes[j * n + i + 1]);
            h_err[static_cast<std::size_t>(j) * (n - 1) + i] = max_diff(mid, lin);
            const Vec3 vmid = leaf_albedo_exact(p, j * step, (i + 0.5) * step);
            const Vec3 vlin = 0.5 * (lut->nodes[i * n + j] + lut->nodes[(i + 1) * n + j]);
            v_err[static_cast<std::size_t>(j) * (n - 1) + i] =
                max_diff(vmid, vlin);  // column j, row i
        }
    for (int j = 0; j + 1 < n; ++j)
        for (int i = 0; i + 1 < n; ++i) {
            const std::size_t k = static_cast<std::size_t>(j) * n + i;
            const Vec3 centre = leaf_albedo_exact(p, (i + 0.5) * step, (j + 0.5) * step);
            const Vec3 bil = 0.25 * (lut->nodes[k] + lut->nodes[k + 1] + lut->nodes[k + n] +
                                     lut->nodes[k + n + 1]);
            const double err =
                std::max({max_diff(centre, bil), h_err[static_cast<std::size_t>(j) * (n - 1) + i],
                          h_err[static_cast<std::size_t>(j + 1) * (n - 1) + i],
                          v_err[static_cast<std::size_t>(i) * (n - 1) + j],
                          v_err[static_cast<std::size_t>(i + 1) * (n - 1) + j]});
            lut->exact[static_cast<std::size_t>(j) * (n - 1) + i] = err > kLutTolerance ? 1 : 0;
        }
    p.lut_size = n;
    p.lut = std::move(lut);
}

LeafPalette parse_leaf_palette(const TomlTable& root) {
    LeafPalette p;
    p.lut.reset();
    p.lut_size = 0;
    p.name = root.string("name", p.name);

    if (auto hue = root.table("hue")) {
        p.hue_start = read_hue(*hue, "start", p.hue_start);
        p.hue_span = hue->number("span", p.hue_span, -100.0, 100.0);
        hue->reject_unknown();
    }
    if (auto value = root.table("value")) {
        p.value_lo = value->number("low", p.value_lo, 0.0, 10.0);
        p.value_hi = value->number("high", p.value_hi, 0.0, 10.0);
        p.value_direction = value->choice("direction", p.value_direction);
        value->reject_unknown();
    }
    if (auto chroma = root.table("chroma")) {
        p.chroma_mode = chroma->choice("mode", p.chroma_mode);
        // Every key is read in both modes, so switching `mode` is a one-word edit.
        p.chroma = chroma->number("value", p.chroma, 0.0, 50.0);
        p.ellipse_major = chroma->number("major", p.ellipse_major, 0.0, 50.0);
        p.ellipse_minor = chroma->number("minor", p.ellipse_minor, 0.0, 50.0);
        p.ellipse_major_hue = read_hue(*chroma, "major_hue", p.ellipse_major_hue);
        p.ellipse_value_center = chroma->number("value_center", p.ellipse_value_center, 0.0, 10.0);
        p.ellipse_value_height = chroma->number("value_height", p.ellipse_value_height, 0.0, 100.0);
        p.chroma_min = chroma->number("min", p.chroma_min, 0.0, 50.0);
        chroma->reject_unknown();
    }
    if (auto lut = root.table("lut")) {
        p.lut_size = static_cast<int>(lut->integer("size", kDefaultLutSize, 2, 1025));
        lut->reject_unknown();
    }
    root.reject_unknown();
    build_leaf_lut(p);
    return p;
}

LeafPalette load_leaf_palette(const std::string& path) {
    const TomlDocument doc = parse_toml_file(path);
    return parse_leaf_palette(doc.root());
}

LeafPalette default_leaf_palette() {
    // The defaults of LeafPalette are those of materials/leaves.toml (a test checks they agree).
    static const LeafPalette p = [] {
        LeafPalette q;
        build_leaf_lut(q);
        return q;
    }();
    return p;
}

}  // namespace iamatree::color
