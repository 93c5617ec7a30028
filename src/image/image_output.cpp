#include "image/image_output.h"

#include <algorithm>
#include <cctype>
#include <memory>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/strings.h"
#include "image/image_output_oiio.h"

namespace iamatree::image {

namespace detail {
void write_oiio_atomically(const std::filesystem::path& path, const std::string& format,
                           const OIIO::ImageSpec& spec, OIIO::TypeDesc pixel_type,
                           const void* pixels) {
    write_atomically(path, [&](const std::filesystem::path& tmp) {
        std::unique_ptr<OIIO::ImageOutput> out = OIIO::ImageOutput::create(format);
        if (!out)
            throw_internal_error("OpenImageIO has no " + format + " writer: " + OIIO::geterror());
        if (!out->open(tmp.string(), spec))
            throw_input_error(SourceLoc{path.string()},
                              "cannot open for writing: " + out->geterror());
        if (!out->write_image(pixel_type, pixels) || !out->close())
            throw_input_error(SourceLoc{path.string()},
                              format + " write failed: " + out->geterror());
    });
}
}  // namespace detail

void write_srgb8_image(const std::filesystem::path& path, int width, int height,
                       const std::vector<std::uint8_t>& rgb,
                       const std::vector<std::pair<std::string, std::string>>& attributes) {
    const std::string ext = lower(path.extension().string());
    std::string format;
    if (ext == ".png")
        format = "png";
    else if (ext == ".tif" || ext == ".tiff")
        format = "tiff";
    else if (ext == ".jpg" || ext == ".jpeg")
        format = "jpeg";
    else
        throw_input_error(path.string(), 0,
                          "unsupported image format '" + ext + "' (expected .png, .tif or .jpg)");
    IAT_CHECK(rgb.size() == static_cast<std::size_t>(width) * height * 3);
    OIIO::ImageSpec spec(width, height, 3, OIIO::TypeDesc::UINT8);
    spec.attribute("oiio:ColorSpace", "sRGB");
    for (const auto& [name, value] : attributes) spec.attribute(name, value);
    detail::write_oiio_atomically(path, format, spec, OIIO::TypeDesc::UINT8, rgb.data());
}

}  // namespace iamatree::image
