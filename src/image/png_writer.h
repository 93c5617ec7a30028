#pragma once
// 8-bit sRGB PNG of a Film's beauty through a view transform (view_transform.h); the transform
// is recorded in the PNG's text metadata. Written to a temporary name and renamed.
#include <filesystem>
#include <string>

#include "image/film.h"
#include "image/view_transform.h"

namespace iamatree::image {

void write_png(const Film& film, const std::filesystem::path& path, const ViewTransform& view,
               const std::string& software = "iamatree");

}  // namespace iamatree::image
