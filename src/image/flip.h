#pragma once
// LDR-FLIP (Andersson, Nilsson, Akenine-Möller, Oskarsson, Åström & Fairchild, "FLIP: A
// Difference Evaluator for Alternating Images", Proc. ACM Comput. Graph. Interact. Tech. 3(2),
// 2020): the perceived difference, in [0, 1] per pixel, between a reference and a test image
// flipped back and forth at a given viewing distance. Written from the paper (§3-4):
//   colour:  sRGB -> linear -> XYZ -> YyCxCz; each opponent channel filtered by the paper's
//            contrast-sensitivity functions (sums of Gaussians in the spatial domain); back to
//            linear RGB clamped to [0,1]; CIE L*a*b* (D65) with the Hunt adjustment
//            (a,b scaled by 0.01 L); HyAB distance; raised to qc = 0.7 and remapped to [0,1]
//            (pc = 0.4, pt = 0.95) against the green-blue distance cmax.
//   feature: edges (1st derivative of Gaussian) and points (2nd derivative) on the achromatic
//            channel of the unfiltered images, feature width 0.082°; the larger of the edge and
//            point magnitude differences, scaled by 1/sqrt(2) and raised to qf = 0.5.
//   error:   colour^(1 - feature).
// The inputs are display-encoded sRGB in [0,1] (values outside are clamped).
#include <vector>

#include "image/image_reader.h"

namespace iamatree::image {

// Pixels per degree of visual angle for a screen `screen_width_m` wide showing `width_px`
// pixels, seen from `distance_m`: distance · (width_px / screen_width_m) · π/180 (the paper's
// small-angle formula).
double pixels_per_degree(double distance_m, double screen_width_m, int width_px);

// The paper's default observer: 0.7 m from a 0.7 m wide 3840-pixel (4K) monitor, ≈ 67.0 ppd.
double default_flip_ppd();

struct FlipResult {
    double mean = 0.0;             // the FLIP value of the pair: mean of the error map
    std::vector<float> error_map;  // per pixel, row 0 at the top
};

// `reference` and `test`: 3-channel images of the same size. The result is symmetric in the two
// (HyAB and the difference of feature magnitudes both are), but the paper names a reference and
// so does this function.
FlipResult flip(const FloatImage& reference, const FloatImage& test, double ppd);

}  // namespace iamatree::image
