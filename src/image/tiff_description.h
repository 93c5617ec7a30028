#pragma once
// Text attributes of a TIFF, kept in its ImageDescription tag (270). OpenImageIO's TIFF writer
// stores only the attributes it knows (ImageDescription, Software, DateTime, resolution, EXIF…)
// and drops any other name, so `contentHash` and `viewTransform` would not survive a .tif.
// They are written as ImageJ does its own metadata: a first line naming the writer, then one
// "name=value" line each:
//   iamatree
//   contentHash=6b3fde7e386fbf7e
//   viewTransform=sRGB …
// read_image_header (image_header.h) maps such a description back to the attributes, so
// `render --skip-existing` and `check` read a TIFF's contentHash like a PNG's or an EXR's.
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace iamatree::image {

// The ImageDescription text for these attributes (names and values without line breaks; a
// line break in a value is written as a space).
std::string attributes_description(const std::vector<std::pair<std::string, std::string>>& attrs);

// The attributes of a description made by attributes_description; empty for any other text
// (a description someone else wrote is left alone).
std::map<std::string, std::string> description_attributes(const std::string& description);

}  // namespace iamatree::image
