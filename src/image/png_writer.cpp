#include "image/png_writer.h"

#include <OpenImageIO/imageio.h>

#include <cmath>
#include <cstdint>
#include <memory>
#include <vector>

#include "core/error.h"
#include "image/image_output_oiio.h"

namespace iamatree::image {

void write_png(const Film& film, const std::filesystem::path& path, const ViewTransform& view,
               const std::string& software) {
    if (film.pixel_count() == 0) throw_internal_error("write_png: empty film");
    std::vector<std::uint8_t> pixels(film.pixel_count() * 3);
    for (std::size_t i = 0; i < film.pixel_count(); ++i) {
        const Vec4f& c = film.beauty[i];
        const Vec3f d = view.apply(Vec3f(c.r, c.g, c.b));
        for (int k = 0; k < 3; ++k)
            pixels[i * 3 + k] = static_cast<std::uint8_t>(std::lround(d[k] * 255.0f));
    }
    OIIO::ImageSpec spec(film.width, film.height, 3, OIIO::TypeDesc::UINT8);
    spec.attribute("Software", software);
    spec.attribute("oiio:ColorSpace", "sRGB");
    spec.attribute("viewTransform", view.describe());
    detail::write_oiio_atomically(path, "png", spec, OIIO::TypeDesc::UINT8, pixels.data());
}

}  // namespace iamatree::image
