#include "descriptors/com_offset.h"

#include <cmath>

namespace iamatree::descriptors {

void com_offset(const SeriesView& x, const std::vector<Vec3>& com, int root, int left_hip,
                int right_hip, std::vector<Vec3>& out) {
    out.resize(static_cast<std::size_t>(x.frames));
    const bool heading = left_hip >= 0 && right_hip >= 0;
    for (int k = 0; k < x.frames; ++k) {
        const Vec3 d = com[static_cast<std::size_t>(k)] - x.at(k, root);
        double c = 1.0, s = 0.0;  // cos/sin of the yaw
        if (heading) {
            const Vec3 h = x.at(k, left_hip) - x.at(k, right_hip);
            const double len = std::hypot(h.x, h.y);
            if (len > 1e-9) {
                c = h.x / len;
                s = h.y / len;
            } else if (std::isnan(len)) {
                c = s = len;  // a gap in the hips makes the row a gap
            }
        }
        // R_yaw^T d = (c·dx + s·dy, −s·dx + c·dy, dz)
        out[static_cast<std::size_t>(k)] = Vec3(c * d.x + s * d.y, -s * d.x + c * d.y, d.z);
    }
}

}  // namespace iamatree::descriptors
