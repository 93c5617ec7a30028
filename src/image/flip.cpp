#include "image/flip.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "core/error.h"
#include "image/convolve.h"

namespace iamatree::image {
namespace {

using detail::Plane;
using Mat3 = std::array<std::array<double, 3>, 3>;
using Rgb = std::array<double, 3>;
constexpr double kPi = std::numbers::pi;

// Linear Rec.709/sRGB -> CIE XYZ (D65), the exact rational form the FLIP authors use.
constexpr Mat3 kRgbToXyz = {{{10135552.0 / 24577794, 8788810.0 / 24577794, 4435075.0 / 24577794},
                             {2613072.0 / 12288897, 8788810.0 / 12288897, 887015.0 / 12288897},
                             {1425312.0 / 73733382, 8788810.0 / 73733382, 70074185.0 / 73733382}}};

Rgb mul(const Mat3& m, const Rgb& v) {
    return {m[0][0] * v[0] + m[0][1] * v[1] + m[0][2] * v[2],
            m[1][0] * v[0] + m[1][1] * v[1] + m[1][2] * v[2],
            m[2][0] * v[0] + m[2][1] * v[1] + m[2][2] * v[2]};
}

Mat3 inverse(const Mat3& m) {
    const double det = m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
                       m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
                       m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
    Mat3 r{};
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
            // Cofactor of m[j][i] (transposed) over the determinant.
            const int r0 = (j + 1) % 3, r1 = (j + 2) % 3, c0 = (i + 1) % 3, c1 = (i + 2) % 3;
            r[i][j] = (m[r0][c0] * m[r1][c1] - m[r0][c1] * m[r1][c0]) / det;
        }
    return r;
}

const Mat3& xyz_to_rgb() {
    static const Mat3 m = inverse(kRgbToXyz);
    return m;
}

// XYZ of linear RGB white (1,1,1): the reference white of both YyCxCz and L*a*b*.
const Rgb& white_xyz() {
    static const Rgb w = mul(kRgbToXyz, {1.0, 1.0, 1.0});
    return w;
}

double srgb_to_linear(double v) {
    v = std::clamp(v, 0.0, 1.0);
    return v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4);
}

// YyCxCz (the paper's linearised L*a*b*, §3.1): like L*a*b* without the cube root, so spatial
// filtering acts on quantities linear in the cone responses.
Rgb xyz_to_ycxcz(const Rgb& xyz) {
    const Rgb& w = white_xyz();
    const double x = xyz[0] / w[0], y = xyz[1] / w[1], z = xyz[2] / w[2];
    return {116.0 * y - 16.0, 500.0 * (x - y), 200.0 * (y - z)};
}

Rgb ycxcz_to_xyz(const Rgb& ycc) {
    const Rgb& w = white_xyz();
    const double y = (ycc[0] + 16.0) / 116.0;
    const double x = y + ycc[1] / 500.0, z = y - ycc[2] / 200.0;
    return {x * w[0], y * w[1], z * w[2]};
}

// CIE L*a*b* relative to white_xyz().
Rgb xyz_to_lab(const Rgb& xyz) {
    const Rgb& w = white_xyz();
    constexpr double delta = 6.0 / 29.0;
    auto f = [](double t) {
        return t > delta * delta * delta ? std::cbrt(t) : t / (3.0 * delta * delta) + 4.0 / 29.0;
    };
    const double fx = f(xyz[0] / w[0]), fy = f(xyz[1] / w[1]), fz = f(xyz[2] / w[2]);
    return {116.0 * fy - 16.0, 500.0 * (fx - fy), 200.0 * (fy - fz)};
}

// Hunt effect (§3.2): colourfulness falls with luminance, so a* and b* are scaled by L*/100.
Rgb hunt_adjust(const Rgb& lab) { return {lab[0], 0.01 * lab[0] * lab[1], 0.01 * lab[0] * lab[2]}; }

Rgb linear_rgb_to_hunt_lab(const Rgb& rgb) { return hunt_adjust(xyz_to_lab(mul(kRgbToXyz, rgb))); }

// HyAB (Abasi, Amani Tehran & Fairchild 2020): city-block in L, Euclidean in (a, b); better than
// Euclidean ΔE for large colour differences.
double hyab(const Rgb& p, const Rgb& q) {
    return std::fabs(p[0] - q[0]) + std::hypot(p[1] - q[1], p[2] - q[2]);
}

struct YccPlanes {
    Plane y, cx, cz;
};

YccPlanes to_ycxcz(const FloatImage& srgb) {
    const int n = srgb.width * srgb.height;
    YccPlanes p;
    for (Plane* q : {&p.y, &p.cx, &p.cz})
        *q = Plane{srgb.width, srgb.height, std::vector<double>(n)};
    for (int i = 0; i < n; ++i) {
        const Rgb lin = {srgb_to_linear(srgb.pixels[3 * i]), srgb_to_linear(srgb.pixels[3 * i + 1]),
                         srgb_to_linear(srgb.pixels[3 * i + 2])};
        const Rgb ycc = xyz_to_ycxcz(mul(kRgbToXyz, lin));
        p.y.v[i] = ycc[0];
        p.cx.v[i] = ycc[1];
        p.cz.v[i] = ycc[2];
    }
    return p;
}

// One contrast sensitivity function of §3.1 as the spatial filter
//   s(x) = a1 sqrt(pi/b1) exp(-pi² |x|² / b1) + a2 sqrt(pi/b2) exp(-pi² |x|² / b2),
// |x| in degrees, normalised to unit sum over the (2r+1)² window. Each term is a separable
// Gaussian, so the filter is applied as the weighted sum of separable passes.
struct Csf {
    double a1, b1, a2, b2;
};
constexpr Csf kCsfAchromatic{1.0, 0.0047, 0.0, 1e-5};
constexpr Csf kCsfRedGreen{1.0, 0.0053, 0.0, 1e-5};
constexpr Csf kCsfBlueYellow{34.1, 0.04, 13.5, 0.025};

// The radius covers 3 standard deviations of the widest Gaussian of all three filters
// (b = 0.04): r = ceil(3 sqrt(b / (2 pi²)) ppd), the same for every channel.
int csf_radius(double ppd) {
    return static_cast<int>(std::ceil(3.0 * std::sqrt(0.04 / (2.0 * kPi * kPi)) * ppd));
}

Plane csf_filter(const Plane& in, const Csf& csf, double ppd, int radius) {
    struct Term {
        double weight;
        std::vector<double> taps;  // exp(-pi² (i/ppd)² / b), unnormalised
    };
    std::vector<Term> terms;
    double total = 0.0;  // sum of s over the 2D window
    for (auto [a, b] : {std::pair{csf.a1, csf.b1}, std::pair{csf.a2, csf.b2}}) {
        if (a == 0.0) continue;
        Term t{a * std::sqrt(kPi / b), {}};
        double s1 = 0.0;
        for (int i = -radius; i <= radius; ++i) {
            const double x = i / ppd;
            t.taps.push_back(std::exp(-kPi * kPi * x * x / b));
            s1 += t.taps.back();
        }
        total += t.weight * s1 * s1;
        terms.push_back(std::move(t));
    }
    Plane out{in.width, in.height, std::vector<double>(in.v.size(), 0.0)};
    for (const Term& t : terms) {
        const Plane f = detail::filter_separable(in, t.taps, t.taps);
        for (std::size_t i = 0; i < out.v.size(); ++i) out.v[i] += t.weight / total * f.v[i];
    }
    return out;
}

// Colour pipeline up to the Hunt-adjusted L*a*b* of every pixel.
std::vector<Rgb> filtered_hunt_lab(const YccPlanes& ycc, double ppd) {
    const int r = csf_radius(ppd);
    const Plane y = csf_filter(ycc.y, kCsfAchromatic, ppd, r);
    const Plane cx = csf_filter(ycc.cx, kCsfRedGreen, ppd, r);
    const Plane cz = csf_filter(ycc.cz, kCsfBlueYellow, ppd, r);
    std::vector<Rgb> lab(y.v.size());
    for (std::size_t i = 0; i < lab.size(); ++i) {
        Rgb rgb = mul(xyz_to_rgb(), ycxcz_to_xyz({y.v[i], cx.v[i], cz.v[i]}));
        for (double& c : rgb) c = std::clamp(c, 0.0, 1.0);  // back into the RGB cube
        lab[i] = linear_rgb_to_hunt_lab(rgb);
    }
    return lab;
}

constexpr double kQc = 0.7, kPc = 0.4, kPt = 0.95, kQf = 0.5;

// §3.3: (HyAB)^qc remapped so that errors up to pc·cmax fill [0, pt] and the rest (pt, 1].
double remap_colour_error(double power_hyab, double cmax) {
    const double pccmax = kPc * cmax;
    if (power_hyab < pccmax) return kPt / pccmax * power_hyab;
    return std::min(1.0, kPt + (power_hyab - pccmax) / (cmax - pccmax) * (1.0 - kPt));
}

// The largest colour difference in the RGB cube after the Hunt adjustment: green vs blue.
double colour_cmax() {
    return std::pow(hyab(linear_rgb_to_hunt_lab({0, 1, 0}), linear_rgb_to_hunt_lab({0, 0, 1})),
                    kQc);
}

// §4: separable feature detectors. The 2D kernels are d(x)·g(y) and their transposes, where g is
// a Gaussian of sd = 0.5 · 0.082° · ppd and d is -x g(x) (edges) or (x²/sd² - 1) g(x) (points);
// positive weights are scaled to sum to 1 and negative ones to -1. Because g(y) factors out of
// both sums, normalising d over x and g over y gives exactly the normalised 2D kernel.
struct FeatureKernels {
    std::vector<double> gauss, edge, point;
};

FeatureKernels feature_kernels(double ppd) {
    const double sd = 0.5 * 0.082 * ppd;
    const int radius = static_cast<int>(std::ceil(3.0 * sd));
    FeatureKernels k;
    for (int i = -radius; i <= radius; ++i) {
        const double g = std::exp(-(i * i) / (2.0 * sd * sd));
        k.gauss.push_back(g);
        k.edge.push_back(-i * g);
        k.point.push_back((i * i / (sd * sd) - 1.0) * g);
    }
    auto normalise_signed = [](std::vector<double>& d) {
        double pos = 0.0, neg = 0.0;
        for (double v : d) (v > 0 ? pos : neg) += std::fabs(v);
        for (double& v : d) v /= v > 0 ? pos : (neg > 0 ? neg : 1.0);
    };
    normalise_signed(k.edge);
    normalise_signed(k.point);
    double gs = 0.0;
    for (double v : k.gauss) gs += v;
    for (double& v : k.gauss) v /= gs;
    return k;
}

// Magnitude of the (x, y) response of a detector at each pixel.
std::vector<double> feature_magnitude(const Plane& y01, const std::vector<double>& d,
                                      const std::vector<double>& g) {
    const Plane fx = detail::filter_separable(y01, d, g);
    const Plane fy = detail::filter_separable(y01, g, d);
    std::vector<double> m(fx.v.size());
    for (std::size_t i = 0; i < m.size(); ++i) m[i] = std::hypot(fx.v[i], fy.v[i]);
    return m;
}

// Achromatic channel normalised to [0, 1]: (Yy + 16) / 116 = Y / Y_white.
Plane normalised_luminance(const Plane& yy) {
    Plane p = yy;
    for (double& v : p.v) v = (v + 16.0) / 116.0;
    return p;
}

}  // namespace

double pixels_per_degree(double distance_m, double screen_width_m, int width_px) {
    return distance_m * (width_px / screen_width_m) * (kPi / 180.0);
}

double default_flip_ppd() { return pixels_per_degree(0.7, 0.7, 3840); }

FlipResult flip(const FloatImage& reference, const FloatImage& test, double ppd) {
    IAT_CHECK(reference.channels == 3 && test.channels == 3);
    IAT_CHECK(reference.width == test.width && reference.height == test.height);
    IAT_CHECK(ppd > 0.0);
    const YccPlanes ref = to_ycxcz(reference), tst = to_ycxcz(test);

    // Colour pipeline.
    const std::vector<Rgb> lab_ref = filtered_hunt_lab(ref, ppd);
    const std::vector<Rgb> lab_tst = filtered_hunt_lab(tst, ppd);
    const double cmax = colour_cmax();

    // Feature pipeline.
    const FeatureKernels k = feature_kernels(ppd);
    const Plane y_ref = normalised_luminance(ref.y), y_tst = normalised_luminance(tst.y);
    const std::vector<double> edge_ref = feature_magnitude(y_ref, k.edge, k.gauss);
    const std::vector<double> edge_tst = feature_magnitude(y_tst, k.edge, k.gauss);
    const std::vector<double> point_ref = feature_magnitude(y_ref, k.point, k.gauss);
    const std::vector<double> point_tst = feature_magnitude(y_tst, k.point, k.gauss);

    FlipResult result;
    result.error_map.resize(lab_ref.size());
    double sum = 0.0;
    for (std::size_t i = 0; i < lab_ref.size(); ++i) {
        const double colour = remap_colour_error(std::pow(hyab(lab_ref[i], lab_tst[i]), kQc), cmax);
        const double feature_diff =
            std::max(std::fabs(edge_ref[i] - edge_tst[i]), std::fabs(point_ref[i] - point_tst[i]));
        const double feature = std::pow(std::min(1.0, feature_diff / std::sqrt(2.0)), kQf);
        const double e = std::pow(colour, 1.0 - feature);
        result.error_map[i] = static_cast<float>(e);
        sum += e;
    }
    result.mean = lab_ref.empty() ? 0.0 : sum / static_cast<double>(lab_ref.size());
    return result;
}

}  // namespace iamatree::image
