#include "descriptors/bounding_volume.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace iamatree::descriptors {

void bounding_volume(const SeriesView& x, const JointSet& joints, std::vector<double>& out) {
    out.resize(static_cast<std::size_t>(x.frames));
    for (int k = 0; k < x.frames; ++k) {
        Vec3 lo(std::numeric_limits<double>::infinity()),
            hi(-std::numeric_limits<double>::infinity());
        bool gap = false;
        for (int i : joints.index) {
            const Vec3& p = x.at(k, i);
            gap |= std::isnan(p.x) || std::isnan(p.y) || std::isnan(p.z);
            lo = glm::min(lo, p);
            hi = glm::max(hi, p);
        }
        const Vec3 e = hi - lo;
        out[static_cast<std::size_t>(k)] =
            gap ? std::numeric_limits<double>::quiet_NaN() : e.x * e.y * e.z;
    }
}

}  // namespace iamatree::descriptors
