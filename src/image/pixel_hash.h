#pragma once
// A checksum of an image's pixel data as stored in its file, written into every EXR as the
// `pixelHash` attribute and recomputed by `iamatree check` / render --skip-existing after a full
// decode: a torn, truncated or overwritten frame never passes for a finished one.
//
// Definition (docs/RENDERING.md): FNV-1a 64 (core/hash.h) over the channels in sorted name
// order, each channel's values over all pixels in row order, each value as the little-endian
// bytes of the float32 the file decodes to (half channels: the value rounded to half).
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace iamatree::image {

// `pixels` interleaved, `channels` names in buffer order; `half[c]` = channel c is stored as
// half. Values are rounded to half where stored so, as the file holds them.
std::uint64_t pixel_hash(const std::vector<std::string>& channels, const std::vector<bool>& half,
                         const float* pixels, std::size_t pixel_count);

}  // namespace iamatree::image
