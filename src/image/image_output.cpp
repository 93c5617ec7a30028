#include "image/image_output.h"

#include <OpenImageIO/filesystem.h>

#include <algorithm>
#include <cctype>
#include <memory>
#include <string_view>
#include <vector>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/strings.h"
#include "image/image_output_oiio.h"

namespace iamatree::image {

namespace detail {
void write_oiio_atomically(const std::filesystem::path& path, const std::string& format,
                           const OIIO::ImageSpec& spec, OIIO::TypeDesc pixel_type,
                           const void* pixels) {
    std::unique_ptr<OIIO::ImageOutput> out = OIIO::ImageOutput::create(format);
    if (!out) throw_internal_error("OpenImageIO has no " + format + " writer: " + OIIO::geterror());
    // Encoded in memory (OIIO's IOProxy), then written by core/atomic_file: every write(2) is
    // checked and fsynced there. OIIO 2.4 reports success even when the final flush of a file
    // it writes itself fails on a full disk, so its own file writing is never trusted.
    // OIIO 2.4's TIFF writer claims IOProxy support but loses the directory it writes last into
    // an in-memory proxy (the file has no ImageLength): TIFF takes the read-back path below.
    if (out->supports("ioproxy") && format != "tiff") {
        std::vector<unsigned char> bytes;
        OIIO::Filesystem::IOVecOutput memory(bytes);
        if (!out->set_ioproxy(&memory))
            throw_internal_error("OpenImageIO " + format + " writer refused an in-memory proxy");
        if (!out->open(path.filename().string(), spec) || !out->write_image(pixel_type, pixels) ||
            !out->close())
            throw_input_error(SourceLoc{path.string()},
                              format + " encoding failed: " + out->geterror());
        write_file_atomically(
            path, std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
        return;
    }
    // Writers without (working) IOProxy support (TIFF, JPEG): the file OIIO wrote is decoded back
    // in full before the rename, so a torn file never reaches the final path.
    write_atomically(
        path,
        [&](const std::filesystem::path& tmp) {
            if (!out->open(tmp.string(), spec))
                throw_input_error(SourceLoc{path.string()},
                                  "cannot open for writing: " + out->geterror());
            if (!out->write_image(pixel_type, pixels) || !out->close())
                throw_input_error(SourceLoc{path.string()},
                                  format + " write failed: " + out->geterror());
        },
        [&](const std::filesystem::path& tmp) {
            auto in = OIIO::ImageInput::open(tmp.string());
            std::vector<float> back(static_cast<std::size_t>(spec.width) * spec.height *
                                    spec.nchannels);
            if (!in || !in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, back.data()))
                throw_input_error(SourceLoc{path.string()},
                                  "the written file does not read back whole (disk full?): " +
                                      (in ? in->geterror() : OIIO::geterror()));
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
