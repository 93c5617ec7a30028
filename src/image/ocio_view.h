#pragma once
// An OpenColorIO view as the display transform (render.view = "ocio:VIEW"), through
// OpenImageIO's ColorConfig (OIIO links OpenColorIO; no other module sees either). The config is
// render.ocio_config, else the OCIO environment variable; the view belongs to the config's
// default display and is applied from the config's `scene_linear` role (our working space,
// linear Rec.709 — docs/COLOR.md).
#include <memory>
#include <string>
#include <vector>

#include "core/math.h"
#include "image/view_transform.h"

namespace iamatree::image {

class OcioView {
public:
    virtual ~OcioView() = default;
    // Scene-linear RGB (exposure already applied) -> display RGB, clamped to [0,1].
    virtual Vec3f apply(const Vec3f& linear) const = 0;
    virtual std::string describe() const = 0;  // "ocio:VIEW (display D, config FILE)"
};

// Which config `config_path` ("" = the OCIO environment variable) names: the path, or an input
// error when neither is given.
std::string ocio_config_path(const std::string& config_path);

// The views of the config's default display (an input error if the config cannot be read).
std::vector<std::string> ocio_view_names(const std::string& config_path);

// The view transform for "ocio:VIEW": an input error (exit 2) when no config is found, the
// config does not load, has no scene_linear role, or lacks the view (listing the views it has).
ViewTransform make_ocio_view_transform(const std::string& view, const std::string& config_path,
                                       double exposure_ev);

}  // namespace iamatree::image
