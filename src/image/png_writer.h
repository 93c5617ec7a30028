#pragma once
// 8-bit sRGB PNG of a Film's beauty through a view transform (view_transform.h); the transform
// is recorded in the PNG's text metadata. Written to a temporary name and renamed.
#include <filesystem>
#include <string>

#include "image/film.h"
#include "image/view_transform.h"

namespace iamatree::image {

// `content_hash` (if any) is stored as the `contentHash` text attribute, as in the EXR, so a
// PNG-only job can be resumed and checked too.
void write_png(const Film& film, const std::filesystem::path& path, const ViewTransform& view,
               const std::string& software = "iamatree", const std::string& content_hash = "");

}  // namespace iamatree::image
