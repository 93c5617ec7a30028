#include "image/image_check.h"

#include <OpenImageIO/imageio.h>

#include <filesystem>
#include <memory>
#include <vector>

#include "core/hash.h"
#include "image/pixel_hash.h"

namespace iamatree::image {

ImageCheck check_image_file(const std::string& path) {
    ImageCheck r;
    std::error_code ec;
    if (!std::filesystem::exists(path, ec)) return r;
    r.state = FileState::Torn;
    if (!std::filesystem::is_regular_file(path, ec)) {
        r.problem = "not a regular file";
        return r;
    }
    const auto header = read_image_header(path);
    if (!header) {
        r.problem = "not a readable image";
        return r;
    }
    r.header = *header;
    std::unique_ptr<OIIO::ImageInput> in = OIIO::ImageInput::open(path);
    if (!in) {
        r.problem = "cannot open: " + OIIO::geterror();
        return r;
    }
    const OIIO::ImageSpec& spec = in->spec();
    const std::size_t n = static_cast<std::size_t>(spec.width) * spec.height;
    std::vector<float> px(n * static_cast<std::size_t>(spec.nchannels));
    const bool ok = in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, px.data());
    if (!ok) {
        r.problem = "pixels do not decode (truncated or corrupt): " + in->geterror();
        return r;
    }
    const std::string stored = header->attribute("pixelHash");
    if (!stored.empty()) {
        std::vector<bool> half(static_cast<std::size_t>(spec.nchannels));
        for (int c = 0; c < spec.nchannels; ++c)
            half[static_cast<std::size_t>(c)] = spec.channelformat(c) == OIIO::TypeDesc::HALF;
        if (hex16(pixel_hash(spec.channelnames, half, px.data(), n)) != stored) {
            r.problem = "pixel data does not match its pixelHash (overwritten or corrupt)";
            return r;
        }
    }
    r.state = FileState::Whole;
    return r;
}

}  // namespace iamatree::image
