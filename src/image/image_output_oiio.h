#pragma once
// Private to src/image/: the one place an OIIO ImageOutput is opened. Writes to a temporary name
// beside `path` (core write_atomically) and renames; OIIO failures become input errors naming
// the target file.
#include <OpenImageIO/imageio.h>

#include <filesystem>
#include <string>

namespace iamatree::image::detail {

// `format` is an OIIO format name ("openexr", "png", "tiff", "jpeg"): the temporary name's
// extension must not decide it.
void write_oiio_atomically(const std::filesystem::path& path, const std::string& format,
                           const OIIO::ImageSpec& spec, OIIO::TypeDesc pixel_type,
                           const void* pixels);

}  // namespace iamatree::image::detail
