#include "image/ocio_view.h"

#include <OpenImageIO/color.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>

#include "core/error.h"
#include "core/strings.h"

namespace iamatree::image {
namespace {

std::string joined(const std::vector<std::string>& names) {
    std::string s;
    for (const std::string& n : names) s += (s.empty() ? "" : ", ") + n;
    return s.empty() ? "none" : s;
}

// One loaded config; OIIO reports a broken file through has_error(), not an exception.
std::unique_ptr<OIIO::ColorConfig> load_config(const std::string& path) {
    if (!std::filesystem::is_regular_file(path))
        throw_input_error(path, 0, "OCIO config not found (render.ocio_config or OCIO)");
    auto config = std::make_unique<OIIO::ColorConfig>(path);
    if (config->has_error() || config->getNumDisplays() == 0)
        throw_input_error(
            path, 0,
            "cannot load the OCIO config: " +
                (config->has_error() ? config->geterror() : std::string("it has no display")));
    return config;
}

class OiioOcioView final : public OcioView {
public:
    OiioOcioView(OIIO::ColorProcessorHandle processor, std::string view, std::string display,
                 std::string config)
        : m_processor(std::move(processor)),
          m_view(std::move(view)),
          m_display(std::move(display)),
          m_config(std::move(config)) {}

    Vec3f apply(const Vec3f& linear) const override {
        float rgb[3] = {linear.r, linear.g, linear.b};
        m_processor->apply(rgb);  // OCIO CPU processors are safe to share between threads
        Vec3f out;
        for (int c = 0; c < 3; ++c)
            out[c] = std::isfinite(rgb[c]) ? std::clamp(rgb[c], 0.0f, 1.0f) : 0.0f;
        return out;
    }
    std::string describe() const override {
        return "ocio:" + m_view + " (display " + m_display + ", config " + m_config + ")";
    }

private:
    OIIO::ColorProcessorHandle m_processor;
    std::string m_view, m_display, m_config;
};

}  // namespace

std::string ocio_config_path(const std::string& config_path) {
    if (!config_path.empty()) return config_path;
    const char* env = std::getenv("OCIO");
    if (env && *env) return env;
    throw_input_error(SourceLoc{},
                      "render.view \"ocio:...\" needs an OpenColorIO config: set "
                      "render.ocio_config = \"FILE.ocio\" or the OCIO environment variable");
}

std::vector<std::string> ocio_view_names(const std::string& config_path) {
    const std::string path = ocio_config_path(config_path);
    const auto config = load_config(path);
    return config->getViewNames(config->getDefaultDisplayName());
}

ViewTransform make_ocio_view_transform(const std::string& view, const std::string& config_path,
                                       double exposure_ev) {
    const std::string path = ocio_config_path(config_path);
    const auto config = load_config(path);
    const std::string display = config->getDefaultDisplayName();
    const std::vector<std::string> views = config->getViewNames(display);
    if (std::find(views.begin(), views.end(), view) == views.end())
        throw_input_error(path, 0,
                          "view '" + view + "' is not in this OCIO config (display '" + display +
                              "' has views: " + joined(views) + ")");
    const char* linear = config->getColorSpaceNameByRole("scene_linear");
    if (!linear || !*linear)
        throw_input_error(path, 0,
                          "the OCIO config has no scene_linear role (the render's working space, "
                          "linear Rec.709, is read through it)");
    OIIO::ColorProcessorHandle processor = config->createDisplayTransform(display, view, linear);
    if (!processor)
        throw_input_error(path, 0,
                          "OCIO cannot make the display transform " + display + "/" + view + ": " +
                              config->geterror());
    ViewTransform vt;
    vt.exposure_ev = exposure_ev;
    vt.ocio =
        std::make_shared<OiioOcioView>(std::move(processor), view, display,
                                       std::filesystem::absolute(path).lexically_normal().string());
    return vt;
}

}  // namespace iamatree::image
