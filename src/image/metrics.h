#pragma once
// Full-reference image metrics between two RGB images of the same size (FloatImage with 3
// channels, row 0 at the top). Definitions, references and the conventions chosen here are in
// docs/COMPARE.md; FLIP is in image/flip.h.
//   RMSE  sqrt(mean over every pixel and channel of (a - b)²)
//   PSNR  10 log10(peak² / MSE), +infinity for identical images
//   SSIM  Wang, Bovik, Sheikh & Simoncelli 2004 on ONE grey channel (as Wang's reference
//         ssim_index.m and MATLAB's ssim on rgb2gray): 11-tap Gaussian window, sigma 1.5,
//         K1 = 0.01, K2 = 0.03, C1 = (K1 L)², C2 = (K2 L)², mean of the SSIM map over the
//         windows that lie wholly inside the image ('valid', no padding, no downsampling).
#include <vector>

#include "image/image_reader.h"

namespace iamatree::image {

double rmse(const FloatImage& a, const FloatImage& b);
double psnr(const FloatImage& a, const FloatImage& b, double peak = 1.0);

// How SSIM turns RGB into its one grey channel.
enum class GreyConversion {
    Rec601Luma,       // 0.299 R' + 0.587 G' + 0.114 B' of display-encoded values (rgb2gray)
    Rec709Luminance,  // 0.2126 R + 0.7152 G + 0.0722 B of scene-linear values
};

struct SsimOptions {
    double dynamic_range = 1.0;  // L: 1 for [0,1] values (255 on the 8-bit scale is the same)
    GreyConversion grey = GreyConversion::Rec601Luma;
};

inline constexpr int kSsimWindowRadius = 5;  // 11 taps
inline constexpr double kSsimSigma = 1.5;

// Mean SSIM in [-1, 1] (1 = identical). Symmetric in a and b. Images smaller than the 11×11
// window are an input error.
double ssim(const FloatImage& a, const FloatImage& b, const SsimOptions& options = {});

// The grey channel SSIM works on, as a 1-channel FloatImage.
FloatImage grey_image(const FloatImage& rgb, GreyConversion grey);

// Per-pixel |a - b| for each channel (a 3-channel image): the --diff image of `compare`.
FloatImage abs_difference(const FloatImage& a, const FloatImage& b);

}  // namespace iamatree::image
