#include "app/compare_metrics.h"

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "app/split_list.h"
#include "core/error.h"
#include "image/flip.h"
#include "image/metrics.h"
#include "image/rgb_image_io.h"
#include "image/view_transform.h"
#include "scene/output_pattern.h"

namespace iamatree::app {
namespace fs = std::filesystem;

namespace {

struct MetricEntry {
    Metric metric;
    const char* name;
};
constexpr MetricEntry kMetrics[] = {
    {Metric::Rmse, "rmse"}, {Metric::Psnr, "psnr"}, {Metric::Ssim, "ssim"}, {Metric::Flip, "flip"}};

// The view a PNG-less EXR is shown through: ViewTransform's defaults (aces-narkowicz, 0 EV), as
// a scene that does not set render.view / render.exposure.
const image::ViewTransform& default_view() {
    static const image::ViewTransform view{};
    return view;
}

// LDR-FLIP needs display-encoded input: linear values clamped to [0,1] and sRGB-encoded, with no
// tone curve, so the linear FLIP sees the renderer's values rather than a look.
image::FloatImage plain_srgb(const image::FloatImage& linear) {
    return image::to_display(linear, image::ViewTransform{image::ViewKind::Srgb, 0.0, nullptr});
}

}  // namespace

std::vector<Metric> parse_metric_list(const std::string& list, const std::string& what) {
    std::vector<Metric> out;
    for (const std::string& name : split_list(list, ',')) {
        if (name.empty()) continue;
        const MetricEntry* found = nullptr;
        for (const MetricEntry& e : kMetrics)
            if (name == e.name) found = &e;
        if (!found)
            throw_input_error(
                "", 0,
                what + " '" + name + "': unknown metric (expected psnr, ssim, " + "flip or rmse)");
        for (Metric m : out)
            if (m == found->metric)
                throw_input_error("", 0, what + ": '" + name + "' is listed twice");
        out.push_back(found->metric);
    }
    if (out.empty())
        throw_input_error("", 0, what + " is empty (expected e.g. psnr,ssim,flip,rmse)");
    return out;
}

const char* metric_name(Metric m) {
    for (const MetricEntry& e : kMetrics)
        if (e.metric == m) return e.name;
    throw_internal_error("metric without a name");
}

CompareInput load_compare_input(const std::string& path) {
    CompareInput in;
    in.path = path;
    if (image::is_float_image_file(path)) {
        in.linear = image::read_beauty_rgb(path);
        const std::string png = scene::replace_extension(path, ".png");
        std::error_code ec;
        if (fs::is_regular_file(png, ec)) {
            in.display = image::read_display_rgb(png);
            if (in.display.width != in.linear.width || in.display.height != in.linear.height)
                throw_input_error(SourceLoc{png},
                                  "size differs from the EXR beside it (" + path +
                                      "); expected the PNG that render wrote with it");
            in.display_source = png;
        } else {
            in.display = image::to_display(in.linear, default_view());
            in.display_source = "view transform: " + default_view().describe();
        }
    } else {
        in.display = image::read_display_rgb(path);
        in.linear = image::srgb_to_linear_image(in.display);
        in.display_source = path;
    }
    return in;
}

void check_same_size(const CompareInput& reference, const CompareInput& test) {
    const auto size = [](const image::FloatImage& i) {
        return std::to_string(i.width) + "x" + std::to_string(i.height);
    };
    if (reference.linear.width != test.linear.width ||
        reference.linear.height != test.linear.height)
        throw_input_error(SourceLoc{test.path},
                          "image is " + size(test.linear) + " but " + reference.path + " is " +
                              size(reference.linear) + " (expected the same size)");
}

std::vector<std::pair<Metric, double>> compute_metrics(const CompareInput& reference,
                                                       const CompareInput& test,
                                                       const std::vector<Metric>& metrics,
                                                       Domain domain, double flip_ppd) {
    const bool linear = domain == Domain::Linear;
    const image::FloatImage& a = linear ? reference.linear : reference.display;
    const image::FloatImage& b = linear ? test.linear : test.display;
    std::vector<std::pair<Metric, double>> out;
    for (Metric m : metrics) {
        double v = 0.0;
        switch (m) {
            case Metric::Rmse:
                v = image::rmse(a, b);
                break;
            case Metric::Psnr:
                v = image::psnr(a, b, 1.0);
                break;
            case Metric::Ssim:
                v = image::ssim(a, b,
                                {1.0, linear ? image::GreyConversion::Rec709Luminance
                                             : image::GreyConversion::Rec601Luma});
                break;
            case Metric::Flip:
                v = linear ? image::flip(plain_srgb(a), plain_srgb(b), flip_ppd).mean
                           : image::flip(a, b, flip_ppd).mean;
                break;
        }
        out.emplace_back(m, v);
    }
    return out;
}

nlohmann::ordered_json metric_json(double v) {
    if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
    return v;
}

std::string metric_text(double v) {
    if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.6g", v);
    return buf;
}

}  // namespace iamatree::app
