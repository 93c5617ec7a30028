#pragma once
// RGB images for the image metrics (image/metrics.h, image/flip.h) and `iamatree compare`:
// reading the beauty of an EXR by channel name or the pixels of an 8-bit PNG, converting
// between scene-linear and display-encoded RGB, and writing a float EXR (the --diff image).
// Every FloatImage here has 3 channels, row 0 at the top.
#include <filesystem>
#include <string>
#include <vector>

#include "image/image_reader.h"
#include "image/view_transform.h"

namespace iamatree::image {

// The channels named R, G, B of an image file (an EXR of `render`: the half beauty), as float.
// Throws an input error naming the file if it is unreadable or lacks one of them.
FloatImage read_beauty_rgb(const std::filesystem::path& path);

// An 8-bit (or any integer) display image such as a PNG, as display-encoded RGB in [0,1]: a
// grey image is replicated to RGB, alpha is dropped. Throws an input error naming the file.
FloatImage read_display_rgb(const std::filesystem::path& path);

// True if the file's format stores scene-linear floats (OpenEXR), judged from its contents.
bool is_float_image_file(const std::filesystem::path& path);

// A string attribute of an image file's header (e.g. an EXR's `renderer`), "" when absent.
// Throws an input error naming the file if it is unreadable.
std::string image_string_attribute(const std::filesystem::path& path, const std::string& name);

// Scene-linear -> display through `view` (what `render` writes to the PNG, before 8-bit
// quantisation).
FloatImage to_display(const FloatImage& linear, const ViewTransform& view);
// Display sRGB -> linear through the inverse sRGB OETF (for a PNG input's "linear" metrics).
FloatImage srgb_to_linear_image(const FloatImage& display);

// A float OpenEXR (ZIP) with `channel_names` (one per channel of `image`), written atomically.
void write_float_exr(const std::filesystem::path& path, const FloatImage& image,
                     const std::vector<std::string>& channel_names);

}  // namespace iamatree::image
