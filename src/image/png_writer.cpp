#include "image/png_writer.h"

#include <OpenImageIO/imageio.h>

#include <cmath>
#include <cstdint>
#include <memory>
#include <vector>

#include "core/error.h"
#include "image/display_frame.h"
#include "image/image_output_oiio.h"

namespace iamatree::image {

void write_png(const Film& film, const std::filesystem::path& path, const ViewTransform& view,
               const std::string& software, const std::string& content_hash) {
    if (film.pixel_count() == 0) throw_internal_error("write_png: empty film");
    std::vector<std::uint8_t> pixels(film.pixel_count() * 3);
    encode_display_rgb8(&film.beauty[0].r, film.pixel_count(), 4, view, pixels.data());
    OIIO::ImageSpec spec(film.width, film.height, 3, OIIO::TypeDesc::UINT8);
    spec.attribute("Software", software);
    spec.attribute("oiio:ColorSpace", "sRGB");
    spec.attribute("viewTransform", view.describe());
    if (!content_hash.empty()) spec.attribute("contentHash", content_hash);
    detail::write_oiio_atomically(path, "png", spec, OIIO::TypeDesc::UINT8, pixels.data());
}

}  // namespace iamatree::image
