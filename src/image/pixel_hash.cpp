#include "image/pixel_hash.h"

#include <Imath/half.h>

#include <algorithm>
#include <cstring>
#include <numeric>

#include "core/hash.h"

namespace iamatree::image {

std::uint64_t pixel_hash(const std::vector<std::string>& channels, const std::vector<bool>& half,
                         const float* pixels, std::size_t pixel_count) {
    const std::size_t n = channels.size();
    std::vector<std::size_t> order(n);
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(),
              [&](std::size_t a, std::size_t b) { return channels[a] < channels[b]; });
    std::uint64_t h = kFnv1aOffsetBasis;
    std::vector<char> row(pixel_count * sizeof(float));
    for (std::size_t c : order) {
        for (std::size_t i = 0; i < pixel_count; ++i) {
            float v = pixels[i * n + c];
            if (half[c]) v = static_cast<float>(Imath::half(v));
            std::memcpy(row.data() + i * sizeof(float), &v, sizeof(float));
        }
        h = fnv1a(std::string_view(row.data(), row.size()), h);
    }
    return h;
}

}  // namespace iamatree::image
