#pragma once
// Shared by both modes of `iamatree compare` (docs/COMPARE.md): loading an image as its linear
// beauty and its displayed picture, and computing the chosen metrics over each.
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "image/image_reader.h"

namespace iamatree::app {

enum class Metric { Rmse, Psnr, Ssim, Flip };

// "psnr,ssim,flip,rmse" (any order, any subset) -> metrics in that order; throws an input error
// naming `what` for an unknown or repeated name or an empty list.
std::vector<Metric> parse_metric_list(const std::string& list, const std::string& what);
const char* metric_name(Metric m);

// One side of a comparison.
struct CompareInput {
    std::string path;
    image::FloatImage linear;   // EXR: the beauty R,G,B; PNG: the PNG through the inverse sRGB OETF
    image::FloatImage display;  // what a viewer sees, RGB in [0,1]
    std::string display_source;  // where `display` came from (for the JSON)
};

// An EXR (linear beauty; display = the PNG beside it, else the default view transform) or an
// 8-bit image such as a PNG. Throws an input error naming the file.
CompareInput load_compare_input(const std::string& path);

// Throws an input error naming test.path if the sizes differ.
void check_same_size(const CompareInput& reference, const CompareInput& test);

enum class Domain { Linear, Display };

// The metrics of `test` against `reference` over one domain, in the order given.
std::vector<std::pair<Metric, double>> compute_metrics(const CompareInput& reference,
                                                       const CompareInput& test,
                                                       const std::vector<Metric>& metrics,
                                                       Domain domain, double flip_ppd);

// A metric value for JSON: a number, or the string "inf" (PSNR of identical images).
nlohmann::ordered_json metric_json(double v);
// The same for CSV.
std::string metric_text(double v);

}  // namespace iamatree::app
