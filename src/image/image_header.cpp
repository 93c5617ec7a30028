#include "image/image_header.h"

#include <OpenImageIO/imageio.h>

#include <filesystem>
#include <memory>

#include "image/tiff_description.h"

namespace iamatree::image {

std::optional<ImageHeader> read_image_header(const std::string& path) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec)) return std::nullopt;
    std::unique_ptr<OIIO::ImageInput> in = OIIO::ImageInput::open(path);
    if (!in) {
        OIIO::geterror();  // clear OIIO's per-thread error so it does not leak into later calls
        return std::nullopt;
    }
    const OIIO::ImageSpec& spec = in->spec();
    ImageHeader h;
    h.width = spec.width;
    h.height = spec.height;
    h.channels = spec.nchannels;
    for (const OIIO::ParamValue& p : spec.extra_attribs) {
        if (p.type() == OIIO::TypeString)
            h.attributes[p.name().string()] = p.get_string();
        else if (p.type() == OIIO::TypeInt)
            h.attributes[p.name().string()] = std::to_string(p.get_int());
    }
    // A TIFF keeps the attributes its writer drops in ImageDescription (tiff_description.h).
    if (std::string(in->format_name()) == "tiff")
        for (const auto& [name, value] : description_attributes(h.attribute("ImageDescription")))
            h.attributes.emplace(name, value);
    in->close();
    return h;
}

}  // namespace iamatree::image
